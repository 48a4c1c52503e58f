//! The paper's lengths: wheel radius, half-track and pitch.

use serde::{Deserialize, Serialize};

use crate::error::ModelError;

/// Lengths of the robot (mm). Defaults are the paper's: `r = 27.3`, `w = d = 66`, `p = 2d = 132`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    /// Wheel radius.
    pub r: f64,
    /// Half-track: each wheel sits at `y = +-w` from the module's centre line.
    pub w: f64,
    /// Pitch: the distance between the axles of two docked modules.
    pub p: f64,
}

impl Geometry {
    /// The range every length must fall in (mm). Outside it the robot is not a
    /// physical version of the paper's (a 0.1 mm wheel, a 100 m module) and
    /// the arithmetic gains nothing from allowing it.
    pub const RANGE: std::ops::RangeInclusive<f64> = 1.0..=5000.0;

    /// Checks every length, naming the first that is wrong.
    pub fn validate(&self) -> Result<(), ModelError> {
        for (name, v) in [("r", self.r), ("w", self.w), ("p", self.p)] {
            if !v.is_finite() || !Self::RANGE.contains(&v) {
                return Err(ModelError::Geometry {
                    field: name,
                    value: v,
                });
            }
        }
        Ok(())
    }
}

impl Default for Geometry {
    fn default() -> Self {
        Self {
            r: 27.3,
            w: 66.0,
            p: 132.0,
        }
    }
}
