//! The RMSE of two runs sample by sample, with the velocities in the world frame (the
//! paper's `X_I`, `Y_I` rates) and in the robot frame.

use serde::Serialize;

use crate::run::Sample;

/// Root-mean-square differences between two runs (mm, rad, mm/s, rad/s), the
/// velocities in the world frame I as the paper compares them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Rmse {
    /// Position x (mm).
    pub x: f64,
    /// Position y (mm).
    pub y: f64,
    /// Heading (rad).
    pub theta: f64,
    /// Speed along the world's `X_I` (mm/s).
    pub vx: f64,
    /// Speed along the world's `Y_I` (mm/s).
    pub vy: f64,
    /// Turn rate (rad/s): the same in either frame.
    pub omega: f64,
}

impl Rmse {
    /// The quantities' names, as files and the CLI write them.
    pub const NAMES: [&'static str; 6] = ["x", "y", "theta", "vx", "vy", "omega"];

    /// The quantity called `name` (one of [`Rmse::NAMES`]).
    #[must_use]
    pub fn by_name(&self, name: &str) -> Option<f64> {
        let values = [self.x, self.y, self.theta, self.vx, self.vy, self.omega];
        Self::NAMES
            .iter()
            .position(|n| *n == name)
            .map(|i| values[i])
    }
}

/// Root-mean-square differences of the velocities in each run's own robot frame R
/// (mm/s): what the robot's odometry would see, not what the paper compares.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct BodyRmse {
    /// Forward speed, along `x_R` (mm/s).
    pub vx: f64,
    /// Sideways speed, along `y_R` (mm/s).
    pub vy: f64,
}

/// Sums of squared differences, one pair of samples at a time.
#[derive(Debug, Default)]
pub(super) struct Squares {
    /// x, y, theta, world vx, world vy, omega, body vx, body vy.
    sum: [f64; 8],
    n: usize,
}

impl Squares {
    /// Adds the pair (`a`, `b`); each run's body twist turns into the world frame by
    /// its own heading.
    pub(super) fn add(&mut self, a: &Sample, b: &Sample) {
        let (wa, wb) = (
            a.pose.world_twist(a.twist.to_vec()),
            b.pose.world_twist(b.twist.to_vec()),
        );
        let d = [
            a.pose.x - b.pose.x,
            a.pose.y - b.pose.y,
            a.pose.theta - b.pose.theta,
            wa.x - wb.x,
            wa.y - wb.y,
            a.twist.omega - b.twist.omega,
            a.twist.vx - b.twist.vx,
            a.twist.vy - b.twist.vy,
        ];
        for (s, d) in self.sum.iter_mut().zip(d) {
            *s += d * d;
        }
        self.n += 1;
    }

    /// Pairs added so far.
    pub(super) fn count(&self) -> usize {
        self.n
    }

    /// The RMSE in the world frame and the body frame's velocities.
    pub(super) fn rmse(&self) -> (Rmse, BodyRmse) {
        // `compare` adds t = 0 before anything else, so n is never 0.
        let n = self.n.max(1) as f64;
        let r = self.sum.map(|s| (s / n).sqrt());
        (
            Rmse {
                x: r[0],
                y: r[1],
                theta: r[2],
                vx: r[3],
                vy: r[4],
                omega: r[5],
            },
            BodyRmse { vx: r[6], vy: r[7] },
        )
    }
}

#[cfg(test)]
mod tests {
    use std::f64::consts::FRAC_PI_2;

    use super::*;
    use crate::twist::{Pose, Twist};

    fn sample(theta: f64, twist: Twist) -> Sample {
        Sample {
            t: 0.0,
            pose: Pose::new(0.0, 0.0, theta),
            twist,
            wheel_speeds: Vec::new(),
        }
    }

    #[test]
    fn a_robot_turned_90_degrees_moving_forward_has_world_vy_equal_to_body_vx() {
        let mut squares = Squares::default();
        // Both face +Y_I; one drives forward at 100 mm/s, the other stands.
        squares.add(
            &sample(FRAC_PI_2, Twist::new(100.0, 0.0, 0.0)),
            &sample(FRAC_PI_2, Twist::ZERO),
        );
        let (world, body) = squares.rmse();
        assert!((world.vy - 100.0).abs() < 1e-9, "{world:?}");
        assert!(world.vx < 1e-9, "{world:?}");
        assert!((body.vx - 100.0).abs() < 1e-9 && body.vy < 1e-9, "{body:?}");
    }

    #[test]
    fn each_run_turns_its_twist_by_its_own_heading() {
        let mut squares = Squares::default();
        // The same body twist at headings 0 and 90 deg: no error in R, all of it in I.
        let forward = Twist::new(100.0, 0.0, 0.0);
        squares.add(&sample(0.0, forward), &sample(FRAC_PI_2, forward));
        let (world, body) = squares.rmse();
        assert!(body.vx < 1e-9 && body.vy < 1e-9, "{body:?}");
        assert!((world.vx - 100.0).abs() < 1e-9, "{world:?}");
        assert!((world.vy - 100.0).abs() < 1e-9, "{world:?}");
        assert!((world.theta - FRAC_PI_2).abs() < 1e-12);
    }
}
