//! The paper's two module types, and one driven wheel of any design in the robot frame.

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

/// What sort of wheel a design's wheel is, without its numbers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WheelKind {
    /// Driven, with free rollers.
    Swedish,
    /// Driven, no sideways slip.
    Fixed,
    /// Free, support only.
    Castor,
}

impl WheelKind {
    /// The word a student reads.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Swedish => "Swedish",
            Self::Fixed => "fixed",
            Self::Castor => "castor",
        }
    }
}

/// The two module types of the paper. Their rollers are mirror images, which is
/// what lets a coupled pair move sideways.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum ModuleType {
    /// Left roller at -45 deg, right at +45 deg.
    I,
    /// Left roller at +45 deg, right at -45 deg.
    II,
}

impl ModuleType {
    /// Roller angles `gamma` (left wheel, right wheel), relative to the driving direction.
    #[must_use]
    pub fn roller_angles(self) -> (f64, f64) {
        let q = std::f64::consts::FRAC_PI_4;
        match self {
            Self::I => (-q, q),
            Self::II => (q, -q),
        }
    }

    /// The other type: the module with mirrored rollers.
    #[must_use]
    pub fn mirrored(self) -> Self {
        match self {
            Self::I => Self::II,
            Self::II => Self::I,
        }
    }

    /// The paper's name, `"I"` or `"II"`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::I => "I",
            Self::II => "II",
        }
    }

    /// Parses `"I"` or `"II"` (case-insensitive, also `"1"` and `"2"`).
    pub fn parse(s: &str) -> Option<Self> {
        match s.trim().to_ascii_uppercase().as_str() {
            "I" | "1" => Some(Self::I),
            "II" | "2" => Some(Self::II),
            _ => None,
        }
    }
}

impl std::fmt::Display for ModuleType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One driven wheel (Swedish or fixed) in the robot frame R, with the paper's angle conventions.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Wheel {
    /// Contact point in R (mm): x forward, y left.
    pub position: DVec2,
    /// Wheel angle from the `x_R` axis (rad): -90 deg on the left, +90 deg on the right.
    pub beta: f64,
    /// Roller angle relative to the driving direction (rad).
    pub gamma: f64,
    /// Wheel radius (mm).
    pub radius: f64,
    /// Index of the module (0-based, front first) this wheel belongs to.
    pub module: usize,
    /// Index among its module's driven wheels (the paper's: 0 left, 1 right).
    pub index: usize,
    /// Swedish or fixed.
    pub kind: WheelKind,
    /// Rollers around it (0 for a fixed wheel).
    pub rollers: u32,
}

impl Wheel {
    /// Unit vector along the axle of the roller touching the ground, in R. The
    /// wheel fixes the contact point's velocity along it; across it the roller spins freely.
    #[must_use]
    pub fn roller_axis(&self) -> DVec2 {
        let a = self.beta + self.gamma;
        DVec2::new(a.sin(), -a.cos())
    }

    /// Direction a positive wheel speed drives the contact point, in R: `(-sin beta,
    /// cos beta)`. The paper's mirrored motors send a left wheel (`beta = -90` deg)
    /// forward and a right wheel (`+90` deg) backward.
    #[must_use]
    pub fn drive_direction(&self) -> DVec2 {
        let (s, c) = self.beta.sin_cos();
        DVec2::new(-s, c)
    }

    /// A fixed wheel's sliding constraint, `[cos beta, sin beta, x sin beta - y cos beta] . xi = 0`:
    /// the contact point does not move along the wheel's axle.
    #[must_use]
    pub fn sliding_row(&self) -> DVec3 {
        let (s, c) = self.beta.sin_cos();
        let p = self.position;
        DVec3::new(c, s, p.x * s - p.y * c)
    }

    /// Row of the inverse Jacobian: `phidot = row . xi_R`, i.e.
    /// `-1/(r cos gamma) [sin(beta+gamma), -cos(beta+gamma), -l cos(beta - alpha + gamma)]`.
    ///
    /// The third entry is written with the contact point's Cartesian coordinates,
    /// `-(x cos(beta+gamma) + y sin(beta+gamma))`, which equals `-l cos(beta+gamma-alpha)`
    /// and needs no `atan2` for the polar angle `alpha`.
    #[must_use]
    pub fn jacobian_row(&self) -> DVec3 {
        let a = self.beta + self.gamma;
        let (s, c) = a.sin_cos();
        let p = self.position;
        let k = -1.0 / (self.radius * self.gamma.cos());
        DVec3::new(s, -c, -(p.x * c + p.y * s)) * k
    }
}
