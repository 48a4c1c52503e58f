//! The multibody model's own parameters. The robot's mass, floor friction, motors and
//! coupling backlash are the contact model's ([`super::super::ContactParams`]): both
//! models describe one prototype, so a student changes a value once.

use serde::{Deserialize, Serialize};

use crate::floor::params::{Field, ParamError, check_fields};

/// How the multibody model is stepped and what only it has: rollers as bodies on
/// bearings, and free play at the coupling pin.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MultibodyParams {
    /// Fixed step (s, 1e-4 to 0.005).
    pub dt: f64,
    /// Substeps of rapier's solver per step, each one velocity iteration (1 to 16).
    pub solver_iterations: f64,
    /// Friction torque of each roller's bearing (N mm, 0 to 50).
    pub roller_bearing_friction: f64,
    /// Radial free play of the coupling pin in its hole (mm, 0 to 3).
    pub pin_play: f64,
}

impl Default for MultibodyParams {
    fn default() -> Self {
        Self {
            // 2 ms in 4 substeps of 0.5 ms: the rollers (6 g on impulse joints under a
            // 400 g chassis) need 0.5 ms substeps to carry their load without bouncing
            // (fewer substeps do not); 1 ms steps of 4 substeps cost twice as much for
            // the same motion.
            dt: 0.002,
            solver_iterations: 4.0,
            // A plain bearing: friction 0.1 on the 1 mm pin of a roller carrying 1.5 N.
            roller_bearing_friction: 0.15,
            pin_play: 0.2,
        }
    }
}

impl MultibodyParams {
    /// Every field with its admissible range and unit.
    #[must_use]
    pub fn fields(&self) -> [Field; 4] {
        [
            ("dt", self.dt, 1e-4, 0.005, "s"),
            ("solver_iterations", self.solver_iterations, 1.0, 16.0, ""),
            (
                "roller_bearing_friction",
                self.roller_bearing_friction,
                0.0,
                50.0,
                "N mm",
            ),
            ("pin_play", self.pin_play, 0.0, 3.0, "mm"),
        ]
    }

    /// Checks every field, naming the first outside its range.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_fields(&self.fields())
    }
}
