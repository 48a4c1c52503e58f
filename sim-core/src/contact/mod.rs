//! The contact model's parameters: what makes the physical robot differ from the
//! kinematic one (inertia, roller friction, motors with a torque-speed line,
//! free play between modules, the finite number of rollers).
//!
//! Units: mm, kg, s, so forces are kg mm/s^2 (1 N = 1000) and torques kg mm^2/s^2
//! (1 N mm = 1000). Fields are in the units a student reads on a data sheet
//! (N/mm, N m/rad, kg cm, rpm, deg) and converted where the model needs them.

mod band;

pub(crate) use band::BandCholesky;

use serde::{Deserialize, Serialize};

/// Gravity (mm/s^2).
pub const GRAVITY: f64 = 9810.0;

/// One physical parameter outside its admissible range.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("{field} must be between {lo} and {hi} {unit}, got {value}")]
pub struct ParamError {
    pub field: &'static str,
    pub value: f64,
    pub lo: f64,
    pub hi: f64,
    pub unit: &'static str,
}

/// The contact model's physical parameters. Defaults are the paper's prototype
/// where it gives a value (mass, motors); the rest are stated choices.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContactParams {
    /// Fixed step (s). 1 ms resolves the motors and the joints.
    pub dt: f64,
    /// Mass of one module (kg): the paper's coupled pair weighs 1.25 kg.
    pub module_mass: f64,
    /// Coulomb friction of a roller against the floor, along its axle.
    pub friction: f64,
    /// Resistance of a roller to spinning (rolling resistance and bearing friction),
    /// as a fraction of its normal load: what little the rollers resist moving across their axle.
    pub roller_resistance: f64,
    /// Rolling resistance of the spherical caster, a fraction of its load.
    pub caster_resistance: f64,
    /// Fraction of a module's weight its caster carries while it touches the floor.
    pub caster_load: f64,
    /// Slip speed (mm/s) below which friction grows linearly: a regularised Coulomb law.
    pub slip_speed: f64,
    /// Total rotational free play (backlash) of a coupling (deg).
    pub backlash: f64,
    /// Stiffness of a coupling at its pin (N/mm) and in rotation beyond the free play (N m/rad).
    pub joint_stiffness: f64,
    pub joint_torsion: f64,
    /// The motors' torque-speed line: no-load speed (rpm) and stall torque (kg cm).
    pub motor_no_load_rpm: f64,
    pub motor_stall_torque: f64,
    /// Gain of each motor's speed loop on top of the speed feed-forward (dimensionless).
    pub motor_gain: f64,
    /// Inertia of a wheel with its gear motor, seen at the wheel (kg mm^2).
    pub wheel_inertia: f64,
    /// How much the rolling radius dips between two rollers (mm): the rollers' impacts.
    pub roller_ripple: f64,
}

impl Default for ContactParams {
    fn default() -> Self {
        Self {
            dt: 0.001,
            module_mass: 0.625,
            friction: 0.8,
            roller_resistance: 0.05,
            caster_resistance: 0.03,
            caster_load: 0.2,
            slip_speed: 2.0,
            backlash: 1.5,
            joint_stiffness: 50.0,
            joint_torsion: 2.0,
            motor_no_load_rpm: 30.0,
            motor_stall_torque: 2.0,
            motor_gain: 3.0,
            wheel_inertia: 1000.0,
            roller_ripple: 0.3,
        }
    }
}

impl ContactParams {
    /// The paper's multibody comparison. Its routines need wheels of up to 84 rpm, which
    /// the prototype's 30 rpm motors cannot turn; the paper's simulation evidently ran them
    /// unsaturated, so this gives the motors a 120 rpm no-load speed with the prototype's
    /// 2 kg cm stall torque. Everything else is the default.
    #[must_use]
    pub fn paper_comparison() -> Self {
        Self {
            motor_no_load_rpm: 120.0,
            ..Self::default()
        }
    }

    /// The ideal limit: rollers that never slip along their axle, stiff couplings
    /// without free play, strong motors, no ripple and no resistance. The contact
    /// model then tracks the kinematic one.
    #[must_use]
    pub fn ideal() -> Self {
        Self {
            friction: 20.0,
            roller_resistance: 0.05,
            caster_resistance: 0.0,
            slip_speed: 0.5,
            backlash: 0.0,
            joint_stiffness: 500.0,
            joint_torsion: 50.0,
            motor_no_load_rpm: 600.0,
            motor_stall_torque: 50.0,
            motor_gain: 20.0,
            wheel_inertia: 200.0,
            roller_ripple: 0.0,
            ..Self::default()
        }
    }

    /// Every field with its admissible range and unit.
    #[must_use]
    pub fn fields(&self) -> [Field; 15] {
        [
            ("dt", self.dt, 1e-5, 0.005, "s"),
            ("module_mass", self.module_mass, 0.05, 20.0, "kg"),
            ("friction", self.friction, 0.05, 50.0, ""),
            ("roller_resistance", self.roller_resistance, 0.0, 0.5, ""),
            ("caster_resistance", self.caster_resistance, 0.0, 0.5, ""),
            ("caster_load", self.caster_load, 0.0, 0.6, ""),
            ("slip_speed", self.slip_speed, 0.05, 50.0, "mm/s"),
            ("backlash", self.backlash, 0.0, 10.0, "deg"),
            ("joint_stiffness", self.joint_stiffness, 1.0, 2000.0, "N/mm"),
            ("joint_torsion", self.joint_torsion, 0.05, 200.0, "N m/rad"),
            (
                "motor_no_load_rpm",
                self.motor_no_load_rpm,
                1.0,
                1000.0,
                "rpm",
            ),
            (
                "motor_stall_torque",
                self.motor_stall_torque,
                0.05,
                100.0,
                "kg cm",
            ),
            ("motor_gain", self.motor_gain, 0.0, 100.0, ""),
            ("wheel_inertia", self.wheel_inertia, 10.0, 1e5, "kg mm^2"),
            ("roller_ripple", self.roller_ripple, 0.0, 2.0, "mm"),
        ]
    }

    /// Checks every field, naming the first outside its range.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_fields(&self.fields())
    }

    /// Yaw inertia of one module (kg mm^2): a plate of the module's 143.5 x 176 mm footprint.
    #[must_use]
    pub fn module_inertia(&self) -> f64 {
        let (l, w) = (FOOTPRINT_LENGTH, FOOTPRINT_WIDTH);
        self.module_mass * (l * l + w * w) / 12.0
    }

    /// No-load speed (rad/s).
    #[must_use]
    pub fn no_load_speed(&self) -> f64 {
        self.motor_no_load_rpm * std::f64::consts::TAU / 60.0
    }

    /// Stall torque (kg mm^2/s^2): 1 kg cm is 9.81 N x 10 mm.
    #[must_use]
    pub fn stall_torque(&self) -> f64 {
        self.motor_stall_torque * 9.81 * 10.0 * 1000.0
    }
}

/// A parameter as (name, value, lowest, highest, unit).
pub type Field = (&'static str, f64, f64, f64, &'static str);

/// The first field outside its range (or not finite), named with its range.
pub fn check_fields(fields: &[Field]) -> Result<(), ParamError> {
    for &(field, value, lo, hi, unit) in fields {
        if !(value.is_finite() && (lo..=hi).contains(&value)) {
            return Err(ParamError {
                field,
                value,
                lo,
                hi,
                unit,
            });
        }
    }
    Ok(())
}

/// The module's footprint (mm): the paper's coupled pair is 278.5 mm long, so one
/// module with its connectors is about half of it, and 176 mm wide.
pub const FOOTPRINT_LENGTH: f64 = 143.5;
pub const FOOTPRINT_WIDTH: f64 = 176.0;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_admissible_and_the_pair_weighs_the_papers_1_25_kg() {
        for p in [
            ContactParams::default(),
            ContactParams::paper_comparison(),
            ContactParams::ideal(),
        ] {
            assert_eq!(p.validate(), Ok(()));
        }
        assert!((2.0 * ContactParams::default().module_mass - 1.25).abs() < 1e-12);
    }

    #[test]
    fn a_bad_value_is_named_with_its_range() {
        let p = ContactParams {
            backlash: f64::NAN,
            ..ContactParams::default()
        };
        let Err(e) = p.validate() else {
            panic!("NaN accepted");
        };
        assert_eq!(e.field, "backlash");
        assert!(e.to_string().contains("between 0 and 10 deg"), "{e}");
    }
}
