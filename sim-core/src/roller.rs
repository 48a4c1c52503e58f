//! The rollers of a Mecanum wheel: how fast they spin, and how far the wheel and
//! its rollers have turned.
//!
//! The wheel fixes the contact point's velocity along the axle of the roller
//! touching the ground; across that axle the roller spins freely. Its spin rate
//! is the contact point's velocity across the axle divided by the roller radius,
//! so rollers stand still in a pure forward drive and spin in a strafe.

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::chain::Chain;
use crate::design::WheelKind;
use crate::module::Wheel;
use crate::twist::Twist;

/// The rollers around one Mecanum wheel.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Rollers {
    /// Rollers per wheel.
    pub count: u32,
    /// Radius of a roller at its middle, where it touches the ground (mm).
    pub radius: f64,
}

impl Default for Rollers {
    /// Ten rollers of 6 mm: a plausible 55 mm Mecanum wheel (the paper does not say).
    fn default() -> Self {
        Self {
            count: 10,
            radius: 6.0,
        }
    }
}

/// One wheel's contact with the ground during a motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WheelContact {
    /// Velocity of the wheel's centre over the ground, robot frame (mm/s).
    pub ground_velocity: DVec2,
    /// Contact point velocity with the wheel turning but its rollers held: what the rollers must absorb (mm/s).
    pub slip: DVec2,
    /// The part of `slip` along the roller axle: nonzero only when the wheels fight (mm/s).
    pub axle_slip: f64,
    /// Spin of the ground roller about its axle (rad/s, right-handed about `roller_axis`).
    pub roller_rate: f64,
}

impl Wheel {
    /// How this wheel meets the ground when the body moves with `twist` and the wheel turns at `speed` (rad/s).
    #[must_use]
    pub fn contact(&self, twist: Twist, speed: f64, rollers: &Rollers) -> WheelContact {
        let p = self.position;
        let ground_velocity =
            DVec2::new(twist.vx - twist.omega * p.y, twist.vy + twist.omega * p.x);
        let slip = ground_velocity - self.drive_direction() * (self.radius * speed);
        let axis = self.roller_axis();
        // A roller spinning at rate s about `axis` moves its bottom point by s * radius * (z x axis);
        // rolling without slip cancels the slip's component across the axle.
        let across = DVec2::new(-axis.y, axis.x);
        if self.kind == WheelKind::Fixed {
            // No rollers: all the slip is the tyre's, along or across.
            return WheelContact {
                ground_velocity,
                slip,
                axle_slip: slip.length(),
                roller_rate: 0.0,
            };
        }
        WheelContact {
            ground_velocity,
            slip,
            axle_slip: slip.dot(axis),
            roller_rate: -slip.dot(across) / rollers.radius,
        }
    }
}

/// The spin rate of each wheel's ground roller (rad/s, in the Jacobian's wheel order)
/// when `chain` moves with `twist` and its wheels turn at `wheel_speeds` (rad/s).
/// Wheels without a speed are left out.
#[must_use]
pub fn roller_rates(
    chain: &Chain,
    twist: Twist,
    wheel_speeds: &[f64],
    rollers: &Rollers,
) -> Vec<f64> {
    chain
        .wheels()
        .iter()
        .zip(wheel_speeds)
        .map(|(w, &s)| w.contact(twist, s, rollers).roller_rate)
        .collect()
}

/// How far each wheel and its rollers have turned (rad, wrapped to one turn so
/// the angles keep their precision however long the run).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct WheelPhases {
    /// Wheel angles in the wheel-speed convention (positive drives a left wheel forward).
    pub wheel: Vec<f64>,
    /// Roller angles about their axles (every roller of a wheel turns alike).
    pub roller: Vec<f64>,
}

impl WheelPhases {
    /// Phases of `wheels` wheels, all at 0.
    #[must_use]
    pub fn new(wheels: usize) -> Self {
        Self {
            wheel: vec![0.0; wheels],
            roller: vec![0.0; wheels],
        }
    }

    /// Turns each wheel by `speeds[i] * dt` and its rollers by `roller_rates[i] * dt`.
    /// Non-finite rates or steps leave the phases as they were.
    pub fn advance(&mut self, speeds: &[f64], roller_rates: &[f64], dt: f64) {
        if !dt.is_finite() {
            return;
        }
        advance(&mut self.wheel, speeds, dt);
        advance(&mut self.roller, roller_rates, dt);
    }
}

/// Turns each phase by its rate times `dt`, wrapped to one turn; a non-finite result
/// leaves the phase as it was.
pub(crate) fn advance(phases: &mut [f64], rates: &[f64], dt: f64) {
    for (phase, rate) in phases.iter_mut().zip(rates) {
        let next = *phase + rate * dt;
        if next.is_finite() {
            *phase = next.rem_euclid(std::f64::consts::TAU);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::Kinematics;
    use crate::module::ModuleType;
    use crate::motor::MotorLimit;

    fn contacts(types: &[ModuleType], twist: Twist) -> Vec<WheelContact> {
        let Ok(chain) = Chain::with_types(types) else {
            panic!("chain");
        };
        let kin = Kinematics::new(chain.clone());
        let Ok(cmd) = kin.inverse(
            twist,
            &MotorLimit {
                enforce: false,
                ..MotorLimit::default()
            },
        ) else {
            panic!("ik");
        };
        chain
            .wheels()
            .iter()
            .zip(&cmd.wheel_speeds)
            .map(|(w, s)| w.contact(twist, *s, &Rollers::default()))
            .collect()
    }

    #[test]
    fn rollers_stand_still_in_a_forward_drive() {
        for c in contacts(
            &[ModuleType::I, ModuleType::II],
            Twist::new(100.0, 0.0, 0.0),
        ) {
            assert!(c.roller_rate.abs() < 1e-9, "{c:?}");
            assert!(c.slip.length() < 1e-9);
        }
    }

    #[test]
    fn rollers_spin_in_a_strafe_and_hold_along_their_axles() {
        for c in contacts(
            &[ModuleType::I, ModuleType::II],
            Twist::new(0.0, 100.0, 0.0),
        ) {
            // 45 deg rollers: the wheel rolls at 100 mm/s, so the slip is 100 mm/s both along
            // x and y, 100 sqrt(2) mm/s across the axle, taken up by the roller's radius.
            let expected = 100.0 * std::f64::consts::SQRT_2 / Rollers::default().radius;
            assert!((c.roller_rate.abs() - expected).abs() < 1e-9, "{c:?}");
            assert!(c.axle_slip.abs() < 1e-9);
        }
    }

    #[test]
    fn roller_rates_are_each_wheels_contact() {
        let Ok(chain) = Chain::with_types(&[ModuleType::I, ModuleType::II]) else {
            panic!("chain");
        };
        let twist = Twist::new(0.0, 100.0, 0.0);
        let speeds = [1.0, -2.0, 0.5, 3.0];
        let rates = roller_rates(&chain, twist, &speeds, &Rollers::default());
        assert_eq!(rates.len(), 4);
        for ((w, s), r) in chain.wheels().iter().zip(speeds).zip(&rates) {
            let want = w.contact(twist, s, &Rollers::default()).roller_rate;
            assert!((r - want).abs() < 1e-12);
        }
        assert_eq!(
            roller_rates(&chain, twist, &speeds[..1], &Rollers::default()).len(),
            1
        );
    }

    #[test]
    fn phases_wrap_and_ignore_bad_rates() {
        let mut phases = WheelPhases::new(2);
        phases.advance(&[1.0, f64::NAN], &[-1.0, 2.0], 10.0);
        assert!((phases.wheel[0] - (10.0 % std::f64::consts::TAU)).abs() < 1e-12);
        assert!(phases.wheel[1].abs() < 1e-12, "a NaN rate leaves the phase");
        assert!((0.0..std::f64::consts::TAU).contains(&phases.roller[0]));
        phases.advance(&[1.0, 1.0], &[1.0, 1.0], f64::INFINITY);
        assert!(phases.wheel.iter().all(|p| p.is_finite()));
    }
}
