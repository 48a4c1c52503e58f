//! Every parameter of the floor, one struct per concern: [`FloorParams`] gathers
//! them, [`ContactParams`] is the physical robot of the contact model, and
//! [`DockingParams`] the connector's capture tolerances and the mechanism's timing.
//! Each field says its unit and its admissible range; `validate` checks them all and
//! names the first outside its range.
//!
//! Units: mm, kg, s, so forces are kg mm/s^2 (1 N = 1000) and torques kg mm^2/s^2
//! (1 N mm = 1000). Fields are in the units a student reads on a data sheet
//! (N/mm, N m/rad, kg cm, rpm, deg) and converted where the model needs them.

use std::ops::RangeInclusive;

use serde::{Deserialize, Serialize};

use super::FloorError;
use super::MultibodyParams;
use crate::geometry::Geometry;
use crate::integrate::Integrator;
use crate::latch::Latch;
use crate::motor::MotorLimit;
use crate::roller::Rollers;

/// Gravity (mm/s^2).
pub const GRAVITY: f64 = 9810.0;

/// Length of a module's footprint (mm): the paper's coupled pair is 278.5 mm long, so
/// one module with its connectors is about half of it.
pub const FOOTPRINT_LENGTH: f64 = 143.5;
/// Width of a module's footprint (mm).
pub const FOOTPRINT_WIDTH: f64 = 176.0;

use crate::design::{BODY_LENGTH_RATIO, WHEEL_HALF_WIDTH};

/// Admissible rollers per wheel ([`Rollers::count`]).
pub const ROLLER_COUNT: RangeInclusive<u32> = 4..=16;
/// Admissible roller radius ([`Rollers::radius`], mm).
pub const ROLLER_RADIUS: RangeInclusive<f64> = 1.0..=30.0;
/// Admissible caster lift of a locked latch ([`Latch::lift`], mm).
pub const CASTER_LIFT: RangeInclusive<f64> = 1.0..=40.0;

/// One physical parameter outside its admissible range.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("{field} must be between {lo} and {hi} {unit}, got {}", crate::text::quoted_number(*.value))]
pub struct ParamError {
    /// The field's name, as files write it.
    pub field: &'static str,
    /// The value given.
    pub value: f64,
    /// Lowest admissible value.
    pub lo: f64,
    /// Highest admissible value.
    pub hi: f64,
    /// The field's unit ("" for a ratio).
    pub unit: &'static str,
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

/// Everything physical about the floor's modules.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FloorParams {
    /// Wheel radius, half-track and pitch (mm, each in [`Geometry::RANGE`]).
    pub geometry: Geometry,
    /// The contact model's physical robot.
    pub contact: ContactParams,
    /// The connector's capture tolerances and the mechanism's timing.
    pub docking: DockingParams,
    /// The latch arm and the caster it lifts.
    pub latch: Latch,
    /// The rollers of each wheel.
    pub rollers: Rollers,
    /// The wheels' speed limit (rpm, above 0 and at most [`MotorLimit::MAX_RPM`]).
    pub motor_limit: MotorLimit,
    /// How the kinematic model advances poses.
    pub integrator: Integrator,
    /// The multibody model's step and what only it has (roller bearings, pin play).
    pub multibody: MultibodyParams,
}

impl FloorParams {
    /// Half the length of a module's solid body, axle to front or rear face (mm): the
    /// drawn chassis, 64 mm at the default 132 mm pitch. It scales with the pitch, so two
    /// docked bodies always stand a little apart and the connectors (at half a pitch)
    /// reach past the faces and meet in between.
    #[must_use]
    pub fn body_half_length(&self) -> f64 {
        self.geometry.p * BODY_LENGTH_RATIO
    }

    /// Half the width of a module's solid body across its wheels (mm): the half-track
    /// plus half a wheel, 88 mm by default.
    #[must_use]
    pub fn body_half_width(&self) -> f64 {
        self.geometry.w + WHEEL_HALF_WIDTH
    }

    /// Checks the geometry, the contact and docking parameters and the motor limit,
    /// naming the first value outside its range.
    pub fn validate(&self) -> Result<(), FloorError> {
        self.geometry.validate()?;
        self.contact.validate()?;
        self.multibody.validate()?;
        self.docking.validate()?;
        self.motor_limit.check()?;
        Ok(())
    }
}

/// The contact model's physical parameters. Defaults are the paper's prototype
/// where it gives a value (mass, motors); the rest are stated choices.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContactParams {
    /// Fixed step (s, 1e-5 to 0.005). 1 ms resolves the motors and the joints.
    pub dt: f64,
    /// Mass of one module (kg, 0.05 to 20): the paper's coupled pair weighs 1.25 kg.
    pub module_mass: f64,
    /// Coulomb friction of a roller against the floor, along its axle (ratio, 0.05 to 50).
    pub friction: f64,
    /// Resistance of a roller to spinning (rolling resistance and bearing friction),
    /// as a fraction of its normal load (0 to 0.5): what little the rollers resist
    /// moving across their axle.
    pub roller_resistance: f64,
    /// Rolling resistance of the spherical caster, a fraction of its load (0 to 0.5).
    pub caster_resistance: f64,
    /// Fraction of a module's weight its caster carries while it touches the floor (0 to 0.6).
    pub caster_load: f64,
    /// Slip speed below which friction grows linearly, a regularised Coulomb law (mm/s, 0.05 to 50).
    pub slip_speed: f64,
    /// Total rotational free play (backlash) of a coupling (deg, 0 to 10).
    pub backlash: f64,
    /// Stiffness of a coupling at its pin (N/mm, 1 to 2000).
    pub joint_stiffness: f64,
    /// Stiffness of a coupling in rotation beyond the free play (N m/rad, 0.05 to 200).
    pub joint_torsion: f64,
    /// The motors' no-load speed on their torque-speed line (rpm, 1 to 1000).
    pub motor_no_load_rpm: f64,
    /// The motors' stall torque on their torque-speed line (kg cm, 0.05 to 100).
    pub motor_stall_torque: f64,
    /// Gain of an optional speed loop on top of the open-loop duty (dimensionless, 0 to 100):
    /// 0, the prototype's firmware, sets the duty from the wanted speed alone.
    pub motor_gain: f64,
    /// The voltage the motors' no-load speed and stall torque are given at (V, 1 to 24).
    pub motor_voltage: f64,
    /// The battery's voltage (V, 1 to 24): the prototype's two Li-ion cells.
    pub battery_voltage: f64,
    /// What the L298N bridge drops at full duty (V, 0 to 5).
    pub bridge_drop: f64,
    /// Inertia of a wheel with its gear motor, seen at the wheel (kg mm^2, 10 to 1e5).
    pub wheel_inertia: f64,
    /// How much the rolling radius dips between two rollers, the rollers' impacts (mm, 0 to 2).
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
            motor_gain: 0.0,
            // The motors' data sheet is given at 6 V; 7.4 V cells less the L298N's drop at
            // a few hundred mA (about 1.4 V) put 6 V across them at full duty.
            motor_voltage: 6.0,
            battery_voltage: 7.4,
            bridge_drop: 1.4,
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
    pub fn fields(&self) -> [Field; 18] {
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
            ("motor_voltage", self.motor_voltage, 1.0, 24.0, "V"),
            ("battery_voltage", self.battery_voltage, 1.0, 24.0, "V"),
            ("bridge_drop", self.bridge_drop, 0.0, 5.0, "V"),
        ]
    }

    /// Checks every field, naming the first outside its range; the bridge must leave the
    /// motors at least half a volt of the battery's.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_fields(&self.fields())?;
        let most = self.battery_voltage - 0.5;
        check_fields(&[("bridge_drop", self.bridge_drop, 0.0, most.max(0.0), "V")])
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

/// Capture tolerances of the pin-hole connector and the mechanism's timing.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DockingParams {
    /// Most heading difference between the two modules (deg, 0.1 to 45).
    pub heading: f64,
    /// Most sideways offset of the male tip from the female axis, the lead-in cone's
    /// reach (mm, 0.1 to 50).
    pub lateral: f64,
    /// Most distance between the connectors: the male must be in the cone's mouth (mm, 0.5 to 200).
    pub gap: f64,
    /// Fastest closing speed the connectors take without bouncing off (mm/s, 1 to 2000).
    pub approach_speed: f64,
    /// Servo speed of the latch arm (deg/s, 1 to 2000).
    pub servo_speed: f64,
    /// Arm angle past which the pin is in the locking holes (deg, 1 to 52).
    pub engage: f64,
    /// Time the lead-in cone takes to centre the modules (s, 0 to 5).
    pub centring_time: f64,
    /// How far the rear part backs away after unlatching (mm, 0 to 500).
    pub separation: f64,
    /// How fast the rear part backs away after unlatching (mm/s, 1 to 500).
    pub separation_speed: f64,
}

impl Default for DockingParams {
    /// The paper gives the 53 deg travel and the pin-hole principle; the tolerances
    /// are those of a 7.5 mm lead-in cone on a 15.5 mm male connector, the servo a hobby servo's.
    fn default() -> Self {
        Self {
            heading: 5.0,
            lateral: 6.0,
            gap: 12.0,
            approach_speed: 100.0,
            servo_speed: 60.0,
            engage: 35.0,
            centring_time: 0.25,
            separation: 60.0,
            separation_speed: 50.0,
        }
    }
}

impl DockingParams {
    /// Every field with its admissible range and unit.
    #[must_use]
    pub fn fields(&self) -> [Field; 9] {
        [
            ("heading", self.heading, 0.1, 45.0, "deg"),
            ("lateral", self.lateral, 0.1, 50.0, "mm"),
            ("gap", self.gap, 0.5, 200.0, "mm"),
            ("approach_speed", self.approach_speed, 1.0, 2000.0, "mm/s"),
            ("servo_speed", self.servo_speed, 1.0, 2000.0, "deg/s"),
            ("engage", self.engage, 1.0, 52.0, "deg"),
            ("centring_time", self.centring_time, 0.0, 5.0, "s"),
            ("separation", self.separation, 0.0, 500.0, "mm"),
            (
                "separation_speed",
                self.separation_speed,
                1.0,
                500.0,
                "mm/s",
            ),
        ]
    }

    /// Checks every field, naming the first outside its range.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_fields(&self.fields())
    }
}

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
        assert_eq!(DockingParams::default().validate(), Ok(()));
        assert!(FloorParams::default().validate().is_ok());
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
        let d = DockingParams {
            engage: 60.0,
            ..DockingParams::default()
        };
        assert_eq!(
            d.validate().map_err(|e| e.to_string()),
            Err("engage must be between 1 and 52 deg, got 60".to_owned())
        );
    }
}
