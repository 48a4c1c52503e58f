//! Motor limits: the prototype's gear motors turn at most 30 rpm.

use serde::{Deserialize, Serialize};

use crate::error::ModelError;

/// The wheels' speed limit, and whether a command beyond it is scaled down.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorLimit {
    /// No-load speed of the motors (rpm). The paper's are 30 rpm.
    pub max_rpm: f64,
    /// Scale over-limit commands down (true), or only flag them (false, the paper's routines).
    pub enforce: bool,
}

impl Default for MotorLimit {
    fn default() -> Self {
        Self {
            max_rpm: 30.0,
            enforce: true,
        }
    }
}

/// What the limit did to one command.
#[derive(Clone, Debug, PartialEq)]
pub struct Saturation {
    /// Factor (0, 1] applied uniformly to every wheel speed and so to the twist.
    pub scale: f64,
    /// Which wheels the unscaled command would drive beyond the limit.
    pub over_limit: Vec<bool>,
}

impl MotorLimit {
    /// Most motors a school could buy spin slower than this; above it the limit is a typo.
    pub const MAX_RPM: f64 = 100_000.0;

    /// A limit, refusing zero, negative, non-finite or absurd values.
    pub fn new(max_rpm: f64, enforce: bool) -> Result<Self, ModelError> {
        if !max_rpm.is_finite() || max_rpm <= 0.0 || max_rpm > Self::MAX_RPM {
            return Err(ModelError::MotorLimit(max_rpm));
        }
        Ok(Self { max_rpm, enforce })
    }

    /// Refuses a limit built field by field that [`MotorLimit::new`] would refuse.
    pub fn check(&self) -> Result<(), ModelError> {
        Self::new(self.max_rpm, self.enforce).map(|_| ())
    }

    /// The limit in rad/s.
    #[must_use]
    pub fn max_wheel_speed(&self) -> f64 {
        self.max_rpm * std::f64::consts::TAU / 60.0
    }

    /// Scales `speeds` in place when enforced, so the fastest wheel sits exactly
    /// at the limit and the direction of the command is kept.
    pub fn apply(&self, speeds: &mut [f64]) -> Saturation {
        let limit = self.max_wheel_speed();
        // A hair of tolerance so a command computed to sit exactly at the limit is not flagged.
        let over_limit: Vec<bool> = speeds
            .iter()
            .map(|s| s.abs() > limit * (1.0 + 1e-12))
            .collect();
        let fastest = speeds.iter().fold(0.0_f64, |m, s| m.max(s.abs()));
        let scale = if self.enforce && fastest > limit {
            limit / fastest
        } else {
            1.0
        };
        if scale < 1.0 {
            speeds.iter_mut().for_each(|s| *s *= scale);
        }
        Saturation { scale, over_limit }
    }
}
