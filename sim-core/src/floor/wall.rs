//! Walls: boxes fixed to the floor that no module's body passes through. Each is a
//! rectangle tested with `collide` as the modules' footprints are; the kinematic model
//! stops a robot at one, the contact model pushes bodies out of one as out of a body
//! of infinite mass, and both log `HitWall` when a module starts to touch one.

use glam::DVec2;
use serde::{Deserialize, Serialize};

use super::collide::{Separation, rectangle, separation, touch_point};
use super::events::{FloorEvent, FloorEventKind, WallTouch};
use super::solid::TOUCH;
use super::{Floor, FloorError};
use crate::limits;

/// A box on the floor: centred at `centre`, `length` along `theta` and `width` across it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Wall {
    /// The box's centre (world, mm).
    pub centre: DVec2,
    /// The direction its length runs along (rad, counter-clockwise from x).
    pub theta: f64,
    /// Along `theta` (mm).
    pub length: f64,
    /// Across `theta` (mm).
    pub width: f64,
}

impl Wall {
    /// Its outline on the floor, counter-clockwise (world, mm).
    #[must_use]
    pub fn corners(&self) -> [DVec2; 4] {
        rectangle(self.centre, self.theta, self.length / 2.0, self.width / 2.0)
    }

    /// Half its diagonal: the circle about its centre that holds it (mm).
    fn radius(&self) -> f64 {
        0.5 * self.length.hypot(self.width)
    }

    /// Whether a floor can hold it: finite, with a size in `(0, limits::WALL_SIZE]` and its
    /// centre within `limits::POSITION`.
    #[must_use]
    pub fn is_admissible(&self) -> bool {
        let size = |v: f64| v.is_finite() && v > 0.0 && v <= limits::WALL_SIZE;
        self.centre.is_finite()
            && self.centre.abs().max_element() <= limits::POSITION
            && self.theta.is_finite()
            && self.theta.abs() <= limits::HEADING
            && size(self.length)
            && size(self.width)
    }
}

impl Floor {
    /// Puts a wall on the floor; returns its number. A module already overlapping it
    /// may back out but never sinks deeper.
    pub fn add_wall(&mut self, wall: Wall) -> Result<usize, FloorError> {
        if !wall.is_admissible() {
            return Err(FloorError::Wall);
        }
        if self.walls.len() >= limits::WALLS {
            return Err(FloorError::TooManyWalls);
        }
        self.walls.push(wall);
        Ok(self.walls.len() - 1)
    }

    /// Every wall, by number.
    #[must_use]
    pub fn walls(&self) -> &[Wall] {
        &self.walls
    }

    /// How module `m`'s body stands apart from wall `w` (normal from the wall towards
    /// the body), when close enough to matter.
    pub(super) fn wall_separation(&self, m: usize, w: usize, reach: f64) -> Option<Separation> {
        let wall = self.walls.get(w)?;
        let pose = self.modules.get(m)?.pose;
        if (pose.position() - wall.centre).length() > wall.radius() + self.body_radius() + reach {
            return None;
        }
        separation(&wall.corners(), &self.body_at(m, pose))
    }

    /// The walls that a body within `reach` of `at` (an axle, mm) could meet.
    pub(super) fn walls_near(&self, at: DVec2, reach: f64) -> impl Iterator<Item = usize> + '_ {
        let r = self.body_radius() + reach;
        self.walls
            .iter()
            .enumerate()
            .filter(move |(_, w)| (w.centre - at).length() <= w.radius() + r)
            .map(|(i, _)| i)
    }

    /// Logs `HitWall` for each module that touches a wall now and did not in the last step.
    pub(super) fn note_wall_contacts(&mut self) {
        let mut touching = Vec::new();
        for m in 0..self.modules.len() {
            for w in 0..self.walls.len() {
                if self
                    .wall_separation(m, w, TOUCH)
                    .is_some_and(|s| s.distance < TOUCH)
                {
                    touching.push((m, w));
                }
            }
        }
        let before = std::mem::take(&mut self.wall_touching);
        for &(m, w) in &touching {
            if before.contains(&(m, w)) {
                continue;
            }
            let body = self.body_at(m, self.modules[m].pose);
            let point = touch_point(&self.walls[w].corners(), &body);
            let touch = WallTouch { wall: w, point };
            self.log_wall(m, touch);
        }
        self.wall_touching = touching;
    }

    fn log_wall(&mut self, m: usize, touch: WallTouch) {
        let message = format!(
            "module {m} touched wall {} at ({:.0}, {:.0}) mm",
            touch.wall, touch.point.x, touch.point.y
        );
        self.record(FloorEvent {
            t: self.time,
            kind: FloorEventKind::HitWall,
            front: m,
            rear: m,
            ok: true,
            message,
            wall: Some(touch),
        });
    }
}
