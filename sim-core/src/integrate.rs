//! Pose integration under a body twist that is constant over the step.

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

use crate::twist::{Pose, Twist};

/// How poses are advanced in time.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Integrator {
    /// Classical fourth-order Runge-Kutta, the paper's Simulink `ode4`.
    #[default]
    Rk4,
    /// The closed-form SE(2) motion under a constant body twist (an arc or a line).
    Exact,
}

impl Integrator {
    /// The integrator a name (`rk4`, `exact`) means.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "rk4" => Some(Self::Rk4),
            "exact" => Some(Self::Exact),
            _ => None,
        }
    }

    /// The pose after `dt` seconds of `twist`.
    #[must_use]
    pub fn step(self, pose: Pose, twist: Twist, dt: f64) -> Pose {
        match self {
            Self::Rk4 => rk4(pose, twist.to_vec(), dt),
            Self::Exact => exact(pose, twist.to_vec(), dt),
        }
    }
}

fn world_velocity(theta: f64, xi: DVec3) -> DVec2 {
    DVec2::from_angle(theta).rotate(xi.truncate())
}

/// RK4 on `(x, y, theta)' = R(theta) xi`. The right-hand side depends on theta
/// alone, which advances linearly, so each stage needs only the heading.
fn rk4(pose: Pose, xi: DVec3, dt: f64) -> Pose {
    let w = xi.z;
    let k1 = world_velocity(pose.theta, xi);
    let k2 = world_velocity(pose.theta + 0.5 * dt * w, xi);
    let k3 = k2; // theta at the midpoint does not depend on k2 (its rate is the constant w)
    let k4 = world_velocity(pose.theta + dt * w, xi);
    let d = (k1 + 2.0 * k2 + 2.0 * k3 + k4) * (dt / 6.0);
    Pose::new(pose.x + d.x, pose.y + d.y, pose.theta + dt * w)
}

/// `integral_0^dt R(theta + w s) ds . v`, in closed form, with a Taylor series where
/// `w dt` is small enough that `sin(w dt)/w` would lose digits.
fn exact(pose: Pose, xi: DVec3, dt: f64) -> Pose {
    let w = xi.z;
    let phi = w * dt;
    // a = sin(phi)/w, b = (1 - cos(phi))/w
    let (a, b) = if phi.abs() < 1e-3 {
        let p2 = phi * phi;
        (
            dt * (1.0 - p2 / 6.0 * (1.0 - p2 / 20.0)),
            dt * phi * (0.5 - p2 / 24.0 * (1.0 - p2 / 30.0)),
        )
    } else {
        // 2 sin^2(phi/2) is 1 - cos(phi) without the cancellation.
        (phi.sin() / w, 2.0 * (0.5 * phi).sin().powi(2) / w)
    };
    let local = DVec2::new(a * xi.x - b * xi.y, b * xi.x + a * xi.y);
    let d = DVec2::from_angle(pose.theta).rotate(local);
    Pose::new(pose.x + d.x, pose.y + d.y, pose.theta + phi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_and_closed_form_agree_where_they_meet() {
        // Just under the 1e-3 switch the series is used; the closed form is still
        // accurate there (to ~1e-10 relative), so the two must agree.
        let (dt, w, v) = (0.5, 0.999e-3 / 0.5, DVec2::new(120.0, 40.0));
        let series = Integrator::Exact.step(Pose::ORIGIN, Twist::new(v.x, v.y, w), dt);
        let (a, b) = ((w * dt).sin() / w, (1.0 - (w * dt).cos()) / w);
        let closed = DVec2::new(a * v.x - b * v.y, b * v.x + a * v.y);
        assert!((series.x - closed.x).abs() < 1e-9 && (series.y - closed.y).abs() < 1e-9);
    }

    #[test]
    fn a_straight_line_is_exact_in_both() {
        let pose = Pose::new(0.0, 0.0, std::f64::consts::FRAC_PI_2);
        for i in [Integrator::Rk4, Integrator::Exact] {
            let p = i.step(pose, Twist::new(100.0, 0.0, 0.0), 2.0);
            assert!(p.x.abs() < 1e-12 && (p.y - 200.0).abs() < 1e-12, "{p:?}");
        }
    }
}
