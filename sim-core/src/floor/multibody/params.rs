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
    /// Substeps of rapier's solver per step (1 to 16).
    pub solver_iterations: f64,
    /// Passes of rapier's solver over the contacts and joints in each substep (1 to 16).
    pub pgs_iterations: f64,
    /// Friction torque of each roller's bearing (N mm, 0 to 50).
    pub roller_bearing_friction: f64,
    /// Radial free play of the coupling pin in its hole (mm, 0 to 3).
    pub pin_play: f64,
    /// Rollers of each Swedish wheel that are bodies at once, those nearest the floor
    /// (1 to 100; a wheel with no more rollers than this has every roller a body).
    pub active_rollers: f64,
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
            // One pass a substep: with 2 or 4 (or 8 or 16 substeps) halving the step still
            // moves the paper's RMSEs by 3 to 20 %, so they buy no convergence, and the
            // identified values hold here (sim-core/README.md, "Convergence in the step").
            pgs_iterations: 1.0,
            // A plain bearing: friction 0.1 on the 1 mm pin of a roller carrying 1.5 N.
            roller_bearing_friction: 0.15,
            pin_play: 0.2,
            // The roller under the hub and its two neighbours: the only ones a level floor
            // reaches; every roller a body gives paper-1's and paper-2's RMSEs within 7.3 %
            // at twice the cost (sim-core/README.md).
            active_rollers: 3.0,
        }
    }
}

impl MultibodyParams {
    /// Every field with its admissible range and unit.
    #[must_use]
    pub fn fields(&self) -> [Field; 6] {
        [
            ("dt", self.dt, 1e-4, 0.005, "s"),
            ("solver_iterations", self.solver_iterations, 1.0, 16.0, ""),
            ("pgs_iterations", self.pgs_iterations, 1.0, 16.0, ""),
            (
                "roller_bearing_friction",
                self.roller_bearing_friction,
                0.0,
                50.0,
                "N mm",
            ),
            ("pin_play", self.pin_play, 0.0, 3.0, "mm"),
            ("active_rollers", self.active_rollers, 1.0, 100.0, ""),
        ]
    }

    /// Checks every field, naming the first outside its range.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_fields(&self.fields())
    }

    /// [`MultibodyParams::active_rollers`] as a count.
    #[must_use]
    pub(super) fn rollers_on(&self) -> usize {
        self.active_rollers.round().max(1.0) as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_from_before_the_solver_passes_and_active_rollers_loads_with_their_defaults() {
        let p = serde_json::from_str::<MultibodyParams>(
            r#"{"dt": 0.001, "solver_iterations": 8,
                "roller_bearing_friction": 0.5, "pin_play": 0.1}"#,
        );
        let want = MultibodyParams {
            dt: 0.001,
            solver_iterations: 8.0,
            roller_bearing_friction: 0.5,
            pin_play: 0.1,
            ..MultibodyParams::default()
        };
        assert_eq!(p.ok(), Some(want));
        assert_eq!(want.rollers_on(), 3);
        assert_eq!(want.validate(), Ok(()));
    }

    #[test]
    fn solver_passes_and_active_rollers_outside_their_ranges_are_named() {
        let bad = |p: MultibodyParams| p.validate().map_err(|e| e.field);
        let d = MultibodyParams::default();
        for v in [0.0, 17.0, f64::NAN] {
            let p = MultibodyParams {
                pgs_iterations: v,
                ..d
            };
            assert_eq!(bad(p), Err("pgs_iterations"), "{v}");
        }
        for v in [0.5, 101.0] {
            let p = MultibodyParams {
                active_rollers: v,
                ..d
            };
            assert_eq!(bad(p), Err("active_rollers"), "{v}");
        }
        let all = MultibodyParams {
            active_rollers: 100.0,
            ..d
        };
        assert_eq!(all.validate(), Ok(()));
        assert_eq!(all.rollers_on(), 100);
    }
}
