//! The modules' bodies as solids: their footprints, which pairs of them may collide,
//! and the `Bumped` event when two start to touch.
//!
//! A footprint is the module's body without its connectors (see
//! [`FloorParams::body_half_length`](super::FloorParams::body_half_length)): two
//! modules squarely in line with their connectors seated stand a few millimetres
//! apart, so the male connector meets the socket without the bodies colliding. The
//! modules of one coupling, whatever its stage, never collide: the mechanism holds them.

use glam::DVec2;

use super::Floor;
use super::collide::{Separation, rectangle, separation};
use super::events::FloorEventKind;
use crate::twist::Pose;

/// Bodies closer than this (mm) touch: a contact lasts while they stay this close.
pub(super) const TOUCH: f64 = 0.5;

impl Floor {
    /// The footprint of module `m`'s body on the floor, counter-clockwise from its
    /// front left corner (world, mm).
    #[must_use]
    pub fn footprint(&self, m: usize) -> Option<[DVec2; 4]> {
        Some(self.body_at(m, self.modules.get(m)?.pose))
    }

    /// Module `m`'s footprint were its origin (the paper's axle) at `pose`.
    pub(super) fn body_at(&self, m: usize, pose: Pose) -> [DVec2; 4] {
        let (l, w) = self.modules.get(m).map_or(
            (
                self.params.body_half_length(),
                self.params.body_half_width(),
            ),
            |s| (s.design.body.length / 2.0, s.design.body.width / 2.0),
        );
        rectangle(pose.position(), pose.theta, l, w)
    }

    /// Radius of the circle about its origin that holds any module's footprint (mm).
    pub(super) fn body_radius(&self) -> f64 {
        self.body_reach
    }

    /// Whether modules `a` and `b` are solid to each other: in different robots and
    /// not the two ends of a coupling.
    pub(super) fn solid_pair(&self, a: usize, b: usize) -> bool {
        let coupled = self.links.iter().any(|e| {
            let l = &e.link;
            (l.front == a && l.rear == b) || (l.front == b && l.rear == a)
        });
        let same = self.robot_of(a).is_some_and(|r| r.modules.contains(&b));
        a != b && !coupled && !same
    }

    /// Each module's robot (its index in `robots`), to tell a chain's own modules apart
    /// from another robot's without a search per pair.
    pub(super) fn owners(&self) -> Vec<usize> {
        let mut owner = vec![usize::MAX; self.modules.len()];
        for (i, r) in self.robots.iter().enumerate() {
            for &m in &r.modules {
                if let Some(o) = owner.get_mut(m) {
                    *o = i;
                }
            }
        }
        owner
    }

    /// How modules `a` and `b` stand apart, when close enough to matter.
    pub(super) fn body_separation(&self, a: usize, b: usize, reach: f64) -> Option<Separation> {
        let (pa, pb) = (self.modules[a].pose, self.modules[b].pose);
        if (pa.position() - pb.position()).length() > 2.0 * self.body_radius() + reach {
            return None;
        }
        separation(&self.body_at(a, pa), &self.body_at(b, pb))
    }

    /// Logs `Bumped` for each pair of solid modules that touch now and did not in the
    /// last step. `bumpers` names, front first, the pairs where the model knows who ran
    /// into whom; otherwise the module moving faster towards the other bumped.
    pub(super) fn note_contacts(&mut self, bumpers: &[(usize, usize)]) {
        let n = self.modules.len();
        let owner = self.owners();
        let mut touching = Vec::new();
        for a in 0..n {
            for b in a + 1..n {
                // A chain's own modules sit 4 mm apart: no need to measure them.
                if owner[a] == owner[b] {
                    continue;
                }
                let Some(s) = self.body_separation(a, b, TOUCH) else {
                    continue;
                };
                if s.distance < TOUCH && self.solid_pair(a, b) {
                    touching.push((a, b, s.normal));
                }
            }
        }
        let before = std::mem::take(&mut self.touching);
        for &(a, b, normal) in &touching {
            if before.contains(&(a, b)) {
                continue;
            }
            let (by, into) = if bumpers.contains(&(b, a)) {
                (b, a)
            } else if bumpers.contains(&(a, b)) {
                (a, b)
            } else {
                let towards_b = self.modules[a].velocity.truncate().dot(normal);
                let towards_a = -self.modules[b].velocity.truncate().dot(normal);
                if towards_a > towards_b {
                    (b, a)
                } else {
                    (a, b)
                }
            };
            self.log(
                FloorEventKind::Bumped,
                by,
                into,
                true,
                format!("module {by} bumped into module {into}"),
            );
        }
        self.touching = touching.into_iter().map(|(a, b, _)| (a, b)).collect();
    }
}
