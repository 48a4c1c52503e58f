//! The paper's multibody comparison: the RMSEs its section IV reports, and the
//! prototype's values it does not give, identified on its routines 1 and 2 with the
//! multibody model (`cargo run --release -p omnimod-sim --example identify`, which
//! prints the table of `sim-core/README.md`). Routines 3 and 4 are then predicted.

use crate::floor::{ContactParams, Model, MultibodyParams};
use crate::routine::Preset;
use crate::scenario::Scenario;

/// The paper's routines the unknowns are fitted on; the others are predicted.
pub const FITTED_ON: [Preset; 2] = [Preset::Paper1, Preset::Paper2];

impl Preset {
    /// The RMSE the paper reports between its multibody simulation and its kinematic
    /// model for this routine (mm, rad, mm/s, rad/s; velocities along the world's `X_I`,
    /// `Y_I`), by the names of [`crate::Rmse::NAMES`].
    #[must_use]
    pub fn reported_rmse(self) -> &'static [(&'static str, f64)] {
        match self {
            Self::Paper1 => &[
                ("x", 8.7312),
                ("y", 20.1492),
                ("theta", 0.0398),
                ("vx", 2.7257),
                ("vy", 3.7885),
                ("omega", 0.0305),
            ],
            // The paper gives no velocity errors for its second routine.
            Self::Paper2 => &[
                ("x", 72.55),
                ("y", 24.79),
                ("theta", 0.0541),
                ("omega", 0.0306),
            ],
            Self::Paper3 => &[
                ("x", 32.47),
                ("y", 57.74),
                ("theta", 0.13),
                ("vx", 8.67),
                ("vy", 11.91),
                ("omega", 0.027),
            ],
            // Its x and y for the fourth routine repeat the third's (32.47, 57.74) word
            // for word, a copying slip, so they are left out.
            Self::Paper4 => &[
                ("theta", 0.0364),
                ("vx", 3.6488),
                ("vy", 7.0566),
                ("omega", 0.0173),
            ],
        }
    }

    /// The preset as the comparison with `model` runs it: the multibody model with the
    /// values identified for it, the others with [`ContactParams::paper_comparison`].
    #[must_use]
    pub fn comparison_scenario(self, segment_s: f64, model: Model) -> Scenario {
        let mut s = Scenario::preset(self, segment_s);
        if model == Model::Multibody {
            s.floor.contact = ContactParams::multibody_comparison();
            s.floor.multibody = MultibodyParams::paper_comparison();
        }
        s
    }
}

impl ContactParams {
    /// The prototype as the multibody model best reproduces the paper's routines 1 and
    /// 2: floor friction and the motors' line identified within their bands (friction 0.3
    /// to 1.2; stall torque 2 kg cm and the comparison's 120 rpm, each +-20 %) by
    /// `examples/identify.rs`. Three of the four end at an edge of their band: the stiffest
    /// motors and the least friction allowed. Everything else is
    /// [`ContactParams::paper_comparison`].
    #[must_use]
    pub fn multibody_comparison() -> Self {
        Self {
            friction: 0.3,
            motor_stall_torque: 2.375,
            motor_no_load_rpm: 96.0,
            ..Self::paper_comparison()
        }
    }
}

impl MultibodyParams {
    /// The multibody model for the paper's comparison: the rollers' bearing friction
    /// identified with [`ContactParams::multibody_comparison`] by `examples/identify.rs`
    /// (band 0.05 to 5 N mm).
    #[must_use]
    pub fn paper_comparison() -> Self {
        Self {
            roller_bearing_friction: 0.67,
            ..Self::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_identified_values_are_admissible_and_inside_the_stated_bands() {
        let c = ContactParams::multibody_comparison();
        assert_eq!(c.validate(), Ok(()));
        assert_eq!(MultibodyParams::paper_comparison().validate(), Ok(()));
        assert!((0.3..=1.2).contains(&c.friction), "{c:?}");
        assert!((1.6..=2.4).contains(&c.motor_stall_torque), "{c:?}");
        assert!((96.0..=144.0).contains(&c.motor_no_load_rpm), "{c:?}");
    }

    #[test]
    fn only_the_multibody_comparison_takes_the_identified_values() {
        let contact = Preset::Paper2.comparison_scenario(5.0, Model::Contact);
        assert_eq!(contact, Scenario::preset(Preset::Paper2, 5.0));
        let mb = Preset::Paper2.comparison_scenario(5.0, Model::Multibody);
        assert_eq!(mb.floor.contact, ContactParams::multibody_comparison());
        assert_eq!(mb.floor.multibody, MultibodyParams::paper_comparison());
        assert_eq!(mb.routine, contact.routine);
    }

    #[test]
    fn every_reported_quantity_is_one_the_comparison_measures() {
        for p in Preset::ALL {
            for (name, value) in p.reported_rmse() {
                assert!(crate::Rmse::default().by_name(name).is_some(), "{name}");
                assert!(*value > 0.0);
            }
        }
    }

    #[test]
    fn the_papers_values_are_those_it_reports_and_nothing_else() {
        let value = |p: Preset, name: &str| {
            p.reported_rmse()
                .iter()
                .find(|(n, _)| *n == name)
                .map(|&(_, v)| v)
        };
        let expected = [
            (Preset::Paper1, "x", 8.7312),
            (Preset::Paper1, "y", 20.1492),
            (Preset::Paper1, "vx", 2.7257),
            (Preset::Paper1, "vy", 3.7885),
            (Preset::Paper1, "omega", 0.0305),
            (Preset::Paper1, "theta", 0.0398),
            (Preset::Paper2, "x", 72.55),
            (Preset::Paper2, "y", 24.79),
            (Preset::Paper2, "omega", 0.0306),
            (Preset::Paper2, "theta", 0.0541),
            (Preset::Paper3, "x", 32.47),
            (Preset::Paper3, "y", 57.74),
            (Preset::Paper3, "vx", 8.67),
            (Preset::Paper3, "vy", 11.91),
            (Preset::Paper3, "omega", 0.027),
            (Preset::Paper3, "theta", 0.13),
            (Preset::Paper4, "vx", 3.6488),
            (Preset::Paper4, "vy", 7.0566),
            (Preset::Paper4, "omega", 0.0173),
            (Preset::Paper4, "theta", 0.0364),
        ];
        for (p, name, v) in expected {
            assert_eq!(value(p, name), Some(v), "{} {name}", p.name());
        }
        let count: usize = Preset::ALL
            .into_iter()
            .map(|p| p.reported_rmse().len())
            .sum();
        assert_eq!(count, expected.len(), "nothing the paper does not report");
        // Routine 4's x and y repeat routine 3's in the paper: left out.
        assert_eq!(value(Preset::Paper4, "x"), None);
        assert_eq!(value(Preset::Paper2, "vx"), None);
    }
}
