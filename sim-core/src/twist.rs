//! Body twists and world poses (mm, s, rad).

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

/// Body twist `xi_R` in the robot frame: forward and leftward speed (mm/s), turn rate (rad/s).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Twist {
    /// Forward speed (mm/s).
    pub vx: f64,
    /// Sideways speed, left positive (mm/s).
    pub vy: f64,
    /// Turn rate, counter-clockwise positive (rad/s).
    pub omega: f64,
}

impl Twist {
    /// Standing still.
    pub const ZERO: Self = Self::new(0.0, 0.0, 0.0);

    /// A twist of `vx`, `vy` (mm/s) and `omega` (rad/s).
    #[must_use]
    pub const fn new(vx: f64, vy: f64, omega: f64) -> Self {
        Self { vx, vy, omega }
    }

    /// The twist as (vx, vy, omega).
    #[must_use]
    pub fn to_vec(self) -> DVec3 {
        DVec3::new(self.vx, self.vy, self.omega)
    }

    /// The twist of a vector (vx, vy, omega).
    #[must_use]
    pub fn from_vec(v: DVec3) -> Self {
        Self::new(v.x, v.y, v.z)
    }

    /// The twist as [vx, vy, omega].
    #[must_use]
    pub fn to_array(self) -> [f64; 3] {
        [self.vx, self.vy, self.omega]
    }

    /// Whether every component is finite.
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.to_vec().is_finite()
    }

    /// The instantaneous centre of rotation in R (mm), `None` for a pure translation
    /// (the centre is at infinity) or no motion at all.
    #[must_use]
    pub fn rotation_centre(self) -> Option<DVec2> {
        if self.omega.abs() < 1e-12 {
            return None;
        }
        Some(DVec2::new(-self.vy / self.omega, self.vx / self.omega))
    }
}

/// World pose of R: position (mm) and heading (rad, not wrapped, so turns can be counted).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pose {
    /// Position x (mm).
    pub x: f64,
    /// Position y (mm).
    pub y: f64,
    /// Heading, counter-clockwise from the x axis (rad).
    pub theta: f64,
}

impl Pose {
    /// At the origin, facing +x.
    pub const ORIGIN: Self = Self::new(0.0, 0.0, 0.0);

    /// A pose at (`x`, `y`) mm facing `theta` rad.
    #[must_use]
    pub const fn new(x: f64, y: f64, theta: f64) -> Self {
        Self { x, y, theta }
    }

    /// The pose as [x, y, theta].
    #[must_use]
    pub fn to_array(self) -> [f64; 3] {
        [self.x, self.y, self.theta]
    }

    /// The position (mm).
    #[must_use]
    pub fn position(self) -> DVec2 {
        DVec2::new(self.x, self.y)
    }

    /// A point given in R, in world coordinates.
    #[must_use]
    pub fn transform_point(self, p: DVec2) -> DVec2 {
        self.position() + DVec2::from_angle(self.theta).rotate(p)
    }

    /// The world-frame velocity `xi_I = R(theta) xi_R` (the paper's eq. 9).
    #[must_use]
    pub fn world_twist(self, xi: DVec3) -> DVec3 {
        let v = DVec2::from_angle(self.theta).rotate(xi.truncate());
        v.extend(xi.z)
    }

    /// Whether every component is finite.
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.theta.is_finite()
    }
}
