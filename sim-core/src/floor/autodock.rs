//! Auto-dock, the paper's future work: a closed-loop controller that drives a robot
//! from where it stands into the rear connector of another and docks it.
//!
//! It steers like a differential drive (no sideways speed), so it works for a lone
//! module and for a chain alike: drive to a staging point on the socket's axis,
//! face along it, then follow the axis slowly until the connectors are in capture.

use glam::DVec2;
use serde::Serialize;

use super::{Floor, check};
use crate::twist::Twist;

/// Longest an auto-dock tries before it gives up (s).
pub const TIMEOUT: f64 = 60.0;
/// Distance of the staging point behind the socket, for the male tip (mm).
const STAGING: f64 = 200.0;
/// Speeds of the final approach (mm/s): well inside the capture's approach speed.
const APPROACH: f64 = 50.0;
const CREEP: f64 = 20.0;

/// What an auto-dock is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum AutoDockPhase {
    /// Driving to the staging point behind the socket.
    Travel,
    /// Turning on the spot to the front robot's heading.
    Face,
    /// Following the socket's axis into capture.
    Approach,
}

#[derive(Clone, Debug)]
pub(super) struct AutoDock {
    /// The front robot's tail module and the rear robot's head module.
    pub front: usize,
    pub rear: usize,
    pub phase: AutoDockPhase,
    pub time: f64,
    /// The twist the controller asks of the rear robot this step.
    pub twist: Twist,
}

pub(super) enum Outcome {
    Driving,
    Dock,
    Failed(String),
}

fn wrap(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    (a + PI).rem_euclid(TAU) - PI
}

impl AutoDock {
    pub fn new(front: usize, rear: usize) -> Self {
        Self {
            front,
            rear,
            phase: AutoDockPhase::Travel,
            time: 0.0,
            twist: Twist::ZERO,
        }
    }

    pub fn update(&mut self, floor: &Floor, dt: f64) -> Outcome {
        self.time += dt;
        let (Some(fr), Some(rr)) = (floor.robot_of(self.front), floor.robot_of(self.rear)) else {
            return Outcome::Failed("a module left the floor".to_owned());
        };
        if fr.tail() != self.front || rr.head() != self.rear {
            return Outcome::Failed("the robots were re-coupled while it drove".to_owned());
        }
        let capture = floor.capture_of(self.front, self.rear);
        let limits = floor.params.docking;
        if self.time > TIMEOUT {
            let why = check(&capture, &limits)
                .err()
                .map_or_else(|| "in capture but not seated".to_owned(), |e| e.to_string());
            return Outcome::Failed(format!("gave up after {TIMEOUT} s: {why}"));
        }
        let half = floor.params.geometry.p / 2.0;
        let front = floor.modules[self.front].pose;
        let rear = floor.modules[self.rear].pose;
        let axis = DVec2::from_angle(front.theta);
        let heading = wrap(rear.theta - front.theta);
        self.twist = Twist::ZERO;
        match self.phase {
            AutoDockPhase::Travel => {
                // The axle point that puts the male tip on the staging point.
                let socket = front.transform_point(DVec2::new(-half, 0.0));
                let goal = socket - axis * (STAGING + half);
                let to_goal = goal - rear.position();
                let dist = to_goal.length();
                if dist < 3.0 {
                    self.phase = AutoDockPhase::Face;
                    return Outcome::Driving;
                }
                let bearing = wrap(to_goal.y.atan2(to_goal.x) - rear.theta);
                let turn = (2.5 * bearing).clamp(-1.0, 1.0);
                self.twist = if bearing.abs() > 0.35 {
                    Twist::new(0.0, 0.0, turn)
                } else {
                    Twist::new((1.5 * dist).min(120.0) * bearing.cos(), 0.0, turn)
                };
            }
            AutoDockPhase::Face => {
                if heading.abs() < 0.3f64.to_radians() {
                    self.phase = AutoDockPhase::Approach;
                    return Outcome::Driving;
                }
                self.twist = Twist::new(0.0, 0.0, (-3.0 * heading).clamp(-1.0, 1.0));
            }
            AutoDockPhase::Approach => {
                if capture.lateral.abs() > 4.0 * limits.lateral
                    || heading.abs() > 3.0 * limits.heading.to_radians()
                    || capture.gap > STAGING * 1.5
                {
                    self.phase = AutoDockPhase::Travel;
                    return Outcome::Driving;
                }
                if check(&capture, &limits).is_ok() && capture.gap <= limits.gap / 2.0 {
                    return Outcome::Dock;
                }
                let wanted = -(capture.lateral / 80.0).atan();
                let v = if capture.gap > 30.0 { APPROACH } else { CREEP };
                self.twist = Twist::new(v, 0.0, (4.0 * (wanted - heading)).clamp(-0.8, 0.8));
            }
        }
        Outcome::Driving
    }
}
