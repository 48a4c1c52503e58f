//! The kinematic model on the floor: each robot's R follows the twist its wheels
//! produce (the paper's model), and its modules are placed rigidly around R. A robot
//! whose step would push its bodies into another robot's, or into a wall, goes only
//! as far as contact.

use glam::DVec2;

use super::collide::separation;
use super::events::FloorEventKind;
use super::{Floor, Stage};
use crate::roller::advance;
use crate::twist::{Pose, Twist};

impl Floor {
    pub(super) fn step_kinematic(&mut self, dt: f64) {
        let mut bumpers = Vec::new();
        for i in 0..self.robots.len() {
            let command = self.command_of(i);
            let limit = self.params.motor_limit;
            let (twist, speeds) = match self.robots[i].kinematics.motion(&command, &limit) {
                Ok(m) => (m.twist, m.wheel_speeds),
                Err(e) => {
                    let head = self.robots[i].head();
                    // Reported once, then the robot is told to stop.
                    self.commands[head] = None;
                    self.log(FloorEventKind::Command, head, head, false, e.to_string());
                    (Twist::ZERO, vec![0.0; self.robots[i].chain().wheel_count()])
                }
            };
            let centring = self.centring(i);
            let (mut twist, mut speeds) = (twist, speeds);
            let pose = match centring {
                Some((from, to, s)) => lerp(from, to, s),
                None => {
                    let from = self.robots[i].pose;
                    let to = self.params.integrator.step(from, twist, dt);
                    match self.contact_along(i, from, to) {
                        None => to,
                        Some((s, bump)) => {
                            // Stopped at contact: the wheels turn only as far as it moved.
                            bumpers.extend(bump);
                            twist = Twist::from_vec(twist.to_vec() * s);
                            speeds.iter_mut().for_each(|w| *w *= s);
                            lerp(from, to, s)
                        }
                    }
                }
            };
            // While centring the pose moves without the wheels: the cone pushes it.
            let robot = &mut self.robots[i];
            let moved = robot.pose;
            robot.pose = pose;
            robot.twist = if centring.is_some() {
                centring_twist(moved, pose, dt)
            } else {
                twist
            };
            robot.wheel_speeds.clone_from(&speeds);
            self.place(i, dt);
        }
        self.note_contacts(&bumpers);
        self.note_wall_contacts();
    }

    /// Where along its step from `from` to `to` robot `i` first overlaps another
    /// robot or a wall deeper than it already did: the fraction of the step it may
    /// take, and (for another robot) which of its modules ran into which. `None` when
    /// the whole step is free.
    fn contact_along(
        &self,
        i: usize,
        from: Pose,
        to: Pose,
    ) -> Option<(f64, Option<(usize, usize)>)> {
        let robot = &self.robots[i];
        let offsets: Vec<(usize, DVec2)> = robot
            .modules
            .iter()
            .enumerate()
            .map(|(k, &m)| (m, DVec2::new(robot.chain().axle_x(k), 0.0)))
            .collect();
        let reach = (to.position() - from.position()).length()
            + (to.theta - from.theta).abs() * robot.chain().axle_x(0).abs()
            + 2.0 * self.body_radius();
        let owner = self.owners();
        let owner = &owner;
        // Each of the robot's modules with what it may run into: another robot's module
        // (named, for the bump) or a wall, as the polygon it must not sink into.
        let mut pairs: Vec<(usize, DVec2, Option<usize>, [DVec2; 4])> = offsets
            .iter()
            .flat_map(|&(m, off)| {
                let at = from.transform_point(off);
                (0..self.modules.len())
                    .filter(move |&o| owner.get(o) != Some(&i))
                    .filter(move |&o| (self.modules[o].pose.position() - at).length() <= reach)
                    .filter(move |&o| self.solid_pair(m, o))
                    .map(move |o| (m, off, Some(o), self.body_at(o, self.modules[o].pose)))
            })
            .collect();
        for &(m, off) in &offsets {
            let at = from.transform_point(off);
            let near = self.walls_near(at, reach - self.body_radius());
            pairs.extend(near.map(|w| (m, off, None, self.walls[w].corners())));
        }
        if pairs.is_empty() {
            return None;
        }
        // Each pair's overlap with the robot a fraction `s` along its step.
        let depths = |s: f64| {
            let pose = lerp(from, to, s);
            pairs.iter().map(move |(m, off, _, theirs)| {
                let at = pose.transform_point(*off);
                let mine = self.body_at(*m, Pose::new(at.x, at.y, pose.theta));
                separation(&mine, theirs).map_or(0.0, |s| (-s.distance).max(0.0))
            })
        };
        // Bodies placed overlapping may part, but never sink deeper.
        let allowed: Vec<f64> = depths(0.0).map(|d| d + 1e-9).collect();
        let sunk = |s: f64| {
            depths(s)
                .zip(&allowed)
                .zip(&pairs)
                .filter(|((d, a), _)| d > a)
                .max_by(|((d, a), _), ((e, b), _)| (d - *a).total_cmp(&(e - *b)))
                .map(|(_, &(m, _, o, _))| o.map(|o| (m, o)))
        };
        let mut bump = sunk(1.0)?;
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..40 {
            let mid = 0.5 * (lo + hi);
            match sunk(mid) {
                Some(b) => {
                    hi = mid;
                    bump = b;
                }
                None => lo = mid,
            }
        }
        Some((lo, bump))
    }

    /// The rear robot of a coupling being centred: its path and how far along it is.
    fn centring(&self, i: usize) -> Option<(Pose, Pose, f64)> {
        let head = self.robots[i].head();
        let d = self.params.docking;
        self.links.iter().find_map(|e| {
            let (from, to) = e.path?;
            if e.link.rear != head {
                return None;
            }
            match e.link.stage {
                Stage::Centring => {
                    let s = if d.centring_time > 0.0 {
                        (e.link.time / d.centring_time).clamp(0.0, 1.0)
                    } else {
                        1.0
                    };
                    Some((from, to, s * s * (3.0 - 2.0 * s)))
                }
                Stage::Latching => Some((from, to, 1.0)),
                _ => None,
            }
        })
    }

    /// Puts robot `i`'s modules where its R and chain say, with their wheels and rollers.
    fn place(&mut self, i: usize, dt: f64) {
        let robot = &self.robots[i];
        let pose = robot.pose;
        let twist = robot.twist;
        let world = pose.world_twist(twist.to_vec());
        let mut first = 0;
        for (k, &m) in robot.modules.iter().enumerate() {
            let x = robot.chain().axle_x(k);
            let offset = DVec2::new(x, 0.0);
            let at = pose.transform_point(offset);
            let arm = DVec2::from_angle(pose.theta).rotate(offset);
            let state = &mut self.modules[m];
            state.pose = Pose::new(at.x, at.y, pose.theta);
            state.velocity = (world.truncate() + world.z * arm.perp()).extend(world.z);
            let design = std::sync::Arc::clone(&state.design);
            for (w, wheel) in design.driven_wheels(k, x).enumerate() {
                let speed = robot.wheel_speeds.get(first + w).copied().unwrap_or(0.0);
                let contact = wheel.contact(twist, speed, &self.params.rollers);
                state.roller_rate[w] = contact.roller_rate;
                state.wheel_speed[w] = speed;
                state.wheel_command[w] = speed;
                state.encoder[w] += dt * speed;
                state.axle_slip[w] = contact.axle_slip;
            }
            first += state.wheel_speed.len();
            advance(&mut state.wheel_angle, &state.wheel_speed, dt);
            advance(&mut state.roller_angle, &state.roller_rate, dt);
        }
    }
}

fn lerp(a: Pose, b: Pose, s: f64) -> Pose {
    Pose::new(
        a.x + (b.x - a.x) * s,
        a.y + (b.y - a.y) * s,
        a.theta + (b.theta - a.theta) * s,
    )
}

/// The robot-frame twist that moved R from `a` to `b` in `dt`.
fn centring_twist(a: Pose, b: Pose, dt: f64) -> Twist {
    let d = DVec2::from_angle(-b.theta).rotate(b.position() - a.position()) / dt;
    Twist::new(d.x, d.y, (b.theta - a.theta) / dt)
}
