//! Bodies of different robots pushing each other: a penalty spring and damper along
//! the separating axis at each point where one footprint reaches into the other.
//!
//! A penalty rather than a hard constraint row: the solver is one implicit linear
//! system per step with no inequality handling, and a spring as stiff as a coupling's
//! pin, taken implicitly like the pin, stays stable at any admissible step while the
//! push a robot's wheels can give (a few newtons) sinks the bodies a fraction of a
//! millimetre into each other. Contacts between bodies carry no friction.
//!
//! A wall pushes a body the same way, as a body of infinite mass would: the spring
//! acts on the module alone, and joins no groups into one system.

use glam::DVec2;

use super::band::BandCholesky;
use super::{JOINT_DAMPING, reduced};
use crate::floor::Floor;
use crate::floor::collide::contact_points;

/// Normal stiffness of a body contact (N/mm): the couplings' default pin stiffness.
const STIFFNESS: f64 = 50.0;

/// One point where module `b`'s body reaches into module `a`'s.
#[derive(Clone, Copy, Debug)]
pub(super) struct BodyContact {
    a: usize,
    b: usize,
    point: DVec2,
    /// Unit normal from `a` towards `b`.
    normal: DVec2,
    depth: f64,
}

/// One point where module `m`'s body reaches into a wall.
#[derive(Clone, Copy, Debug)]
pub(super) struct WallContact {
    m: usize,
    point: DVec2,
    /// Unit normal from the wall towards the body.
    normal: DVec2,
    depth: f64,
}

impl Floor {
    /// Every point where a module's body overlaps a wall.
    pub(super) fn wall_contacts(&self) -> Vec<WallContact> {
        let mut contacts = Vec::new();
        for m in 0..self.modules.len() {
            for w in 0..self.walls.len() {
                let Some(sep) = self.wall_separation(m, w, 0.0) else {
                    continue;
                };
                if sep.distance >= 0.0 {
                    continue;
                }
                let (wall, body) = (
                    self.walls[w].corners(),
                    self.body_at(m, self.modules[m].pose),
                );
                // Where none of either's corners is inside (a body across a thin wall),
                // contact_points gives the middle of the overlap.
                contacts.extend(contact_points(&wall, &body, &sep).into_iter().map(|p| {
                    WallContact {
                        m,
                        point: p.point,
                        normal: sep.normal,
                        depth: p.depth,
                    }
                }));
            }
        }
        contacts
    }

    /// The walls' springs and dampers on the modules of `group`.
    pub(super) fn add_wall_pushes(
        &self,
        group: &[usize],
        contacts: &[WallContact],
        solver: &mut BandCholesky,
        rhs: &mut [f64],
        dt: f64,
        dof: usize,
    ) {
        let k = STIFFNESS * 1000.0;
        // Against an immovable wall the whole module's mass bounces on the spring.
        for c in contacts {
            let Some(i) = group.iter().position(|&m| m == c.m) else {
                continue;
            };
            let damping = 2.0 * JOINT_DAMPING * (k * self.mass_of(c.m).0).sqrt();
            let r = c.point - self.modules[c.m].pose.position();
            let n = c.normal;
            // The row gives the speed at which the body leaves the wall at the point.
            let b = i * dof;
            let row = [(b, n.x), (b + 1, n.y), (b + 2, n.dot(r.perp()))];
            solver.add_outer(&row, dt * (damping + dt * k));
            for (i, v) in row {
                rhs[i] += dt * k * c.depth * v;
            }
        }
    }

    /// Every point where the bodies of two solid modules in different groups overlap.
    pub(super) fn body_contacts(&self, groups: &[Vec<usize>]) -> Vec<BodyContact> {
        let n = self.modules.len();
        let mut group_of = vec![usize::MAX; n];
        for (g, group) in groups.iter().enumerate() {
            for &m in group {
                group_of[m] = g;
            }
        }
        let mut contacts = Vec::new();
        for a in 0..n {
            for b in a + 1..n {
                if group_of[a] == group_of[b] {
                    continue;
                }
                let Some(sep) = self.body_separation(a, b, 0.0) else {
                    continue;
                };
                if sep.distance >= 0.0 || !self.solid_pair(a, b) {
                    continue;
                }
                let (ba, bb) = (
                    self.body_at(a, self.modules[a].pose),
                    self.body_at(b, self.modules[b].pose),
                );
                contacts.extend(
                    contact_points(&ba, &bb, &sep)
                        .into_iter()
                        .map(|p| BodyContact {
                            a,
                            b,
                            point: p.point,
                            normal: sep.normal,
                            depth: p.depth,
                        }),
                );
            }
        }
        contacts
    }

    /// The contacts' springs and dampers between modules of `group`.
    pub(super) fn add_pushes(
        &self,
        group: &[usize],
        contacts: &[BodyContact],
        solver: &mut BandCholesky,
        rhs: &mut [f64],
        dt: f64,
        dof: usize,
    ) {
        let k = STIFFNESS * 1000.0;
        for c in contacts {
            let damping = 2.0
                * JOINT_DAMPING
                * (k * reduced(self.mass_of(c.a).0, self.mass_of(c.b).0)).sqrt();
            let (Some(ia), Some(ib)) = (
                group.iter().position(|&m| m == c.a),
                group.iter().position(|&m| m == c.b),
            ) else {
                continue;
            };
            let ra = c.point - self.modules[c.a].pose.position();
            let rb = c.point - self.modules[c.b].pose.position();
            let n = c.normal;
            // The row gives the speed at which the two bodies part at the point.
            let (ba, bb) = (ia * dof, ib * dof);
            let row = [
                (ba, -n.x),
                (ba + 1, -n.y),
                (ba + 2, -n.dot(ra.perp())),
                (bb, n.x),
                (bb + 1, n.y),
                (bb + 2, n.dot(rb.perp())),
            ];
            solver.add_outer(&row, dt * (damping + dt * k));
            for (i, v) in row {
                rhs[i] += dt * k * c.depth * v;
            }
        }
    }
}

/// Groups solved together: those in touch, joined into one list each, in group order.
pub(super) fn islands(groups: &[Vec<usize>], contacts: &[BodyContact]) -> Vec<Vec<usize>> {
    let mut group_of = std::collections::BTreeMap::new();
    for (g, group) in groups.iter().enumerate() {
        for &m in group {
            group_of.insert(m, g);
        }
    }
    let mut root: Vec<usize> = (0..groups.len()).collect();
    fn find(root: &mut [usize], mut g: usize) -> usize {
        while root[g] != g {
            root[g] = root[root[g]];
            g = root[g];
        }
        g
    }
    for c in contacts {
        let (Some(&ga), Some(&gb)) = (group_of.get(&c.a), group_of.get(&c.b)) else {
            continue;
        };
        let (ra, rb) = (find(&mut root, ga), find(&mut root, gb));
        root[ra.max(rb)] = ra.min(rb);
    }
    let mut islands: Vec<(usize, Vec<usize>)> = Vec::new();
    for (g, group) in groups.iter().enumerate() {
        let r = find(&mut root, g);
        match islands.iter_mut().find(|(id, _)| *id == r) {
            Some((_, modules)) => modules.extend(group),
            None => islands.push((r, group.clone())),
        }
    }
    islands.into_iter().map(|(_, m)| m).collect()
}

/// The half-bandwidth the contacts need in a system of `group`'s modules.
pub(super) fn bandwidth(group: &[usize], contacts: &[BodyContact], dof: usize) -> usize {
    contacts
        .iter()
        .filter_map(|c| {
            let ia = group.iter().position(|&m| m == c.a)?;
            let ib = group.iter().position(|&m| m == c.b)?;
            Some(ia.abs_diff(ib) * dof + 2)
        })
        .max()
        .unwrap_or(0)
}
