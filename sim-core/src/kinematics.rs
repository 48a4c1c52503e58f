//! Inverse and forward kinematics of a chain, with the lone module's closure.

use glam::{DVec2, DVec3};

use crate::chain::Chain;
use crate::error::ModelError;
use crate::jacobian::{Jacobian, Mobility};
use crate::motor::{MotorLimit, Saturation};
use crate::twist::Twist;

/// A chain's kinematic model, built once and then evaluated every step.
#[derive(Clone, Debug)]
pub struct Kinematics {
    chain: Chain,
    jacobian: Jacobian,
    /// Column i: the twist produced by a unit speed of wheel i alone (the 3 x 2n forward map).
    forward: Vec<DVec3>,
}

/// Wheel speeds for a commanded twist, after the motor limit.
#[derive(Clone, Debug, PartialEq)]
pub struct WheelCommand {
    /// rad/s, in the Jacobian's wheel order, mirrored-motor convention.
    pub wheel_speeds: Vec<f64>,
    /// What the motor limit did to the command.
    pub saturation: Saturation,
}

/// The twist the wheels produce, and the part of their speeds no rigid motion explains.
#[derive(Clone, Debug, PartialEq)]
pub struct ForwardResult {
    /// The least-squares twist (mm/s, mm/s, rad/s).
    pub twist: Twist,
    /// `phi - J xi` (rad/s): non-zero when the wheels fight and must slip.
    pub residual: Vec<f64>,
}

impl Kinematics {
    /// The kinematics of `chain`, its Jacobian and mobility computed once.
    #[must_use]
    pub fn new(chain: Chain) -> Self {
        let jacobian = Jacobian::of(&chain);
        let forward = if chain.is_lone() {
            lone_forward(&jacobian)
        } else {
            let m = jacobian.rows().len();
            (0..m)
                .map(|i| {
                    let mut e = vec![0.0; m];
                    e[i] = 1.0;
                    jacobian.least_squares(&e)
                })
                .collect()
        };
        Self {
            chain,
            jacobian,
            forward,
        }
    }

    /// The chain these kinematics are of.
    #[must_use]
    pub fn chain(&self) -> &Chain {
        &self.chain
    }

    /// The chain's inverse Jacobian J (wheel speeds = J twist).
    #[must_use]
    pub fn jacobian(&self) -> &Jacobian {
        &self.jacobian
    }

    /// The chain's rank, singular values and null spaces.
    #[must_use]
    pub fn mobility(&self) -> Mobility {
        self.jacobian.mobility()
    }

    /// Inverse kinematics: wheel speeds `J xi` for a twist, scaled by the motor limit if enforced.
    pub fn inverse(&self, twist: Twist, limit: &MotorLimit) -> Result<WheelCommand, ModelError> {
        if !twist.is_finite() {
            return Err(ModelError::NotFinite {
                what: "twist",
                value: twist
                    .to_array()
                    .into_iter()
                    .find(|v| !v.is_finite())
                    .unwrap_or(f64::NAN),
            });
        }
        limit.check()?;
        let mut wheel_speeds = self.jacobian.apply(twist.to_vec());
        let saturation = limit.apply(&mut wheel_speeds);
        Ok(WheelCommand {
            wheel_speeds,
            saturation,
        })
    }

    /// Forward kinematics: the least-squares twist for wheel speeds and its residual.
    /// A lone module uses the no-lateral-slip closure (`vy = 0` at the axle midpoint).
    pub fn forward(&self, wheel_speeds: &[f64]) -> Result<ForwardResult, ModelError> {
        if wheel_speeds.len() != self.forward.len() {
            return Err(ModelError::WheelCount {
                expected: self.forward.len(),
                got: wheel_speeds.len(),
            });
        }
        if let Some(bad) = wheel_speeds.iter().find(|v| !v.is_finite()) {
            return Err(ModelError::NotFinite {
                what: "wheel speed",
                value: *bad,
            });
        }
        let xi: DVec3 = self
            .forward
            .iter()
            .zip(wheel_speeds)
            .map(|(c, w)| *c * *w)
            .sum();
        let residual = self
            .jacobian
            .apply(xi)
            .iter()
            .zip(wheel_speeds)
            .map(|(j, w)| w - j)
            .collect();
        Ok(ForwardResult {
            twist: Twist::from_vec(xi),
            residual,
        })
    }

    /// The twist the robot really performs when commanded `twist`: inverse then forward
    /// kinematics. Equal to `twist` (times the saturation scale) for a holonomic chain;
    /// a lone module turns instead of strafing.
    pub fn achieved(
        &self,
        twist: Twist,
        limit: &MotorLimit,
    ) -> Result<(Twist, WheelCommand), ModelError> {
        let command = self.inverse(twist, limit)?;
        let result = self.forward(&command.wheel_speeds)?;
        Ok((result.twist, command))
    }

    /// For a lone module, the point Q its wheels pin and the free twist (turning about Q).
    #[must_use]
    pub fn free_motion(&self) -> Option<(DVec2, Twist)> {
        let q = self.chain.free_rotation_point()?;
        Some((q, Twist::new(q.y, -q.x, 1.0)))
    }
}

/// The lone module's forward map: solve the 2 x 2 system in (vx, omega) with vy = 0.
fn lone_forward(j: &Jacobian) -> Vec<DVec3> {
    let [a, b] = j.rows() else {
        return vec![DVec3::ZERO; j.rows().len()];
    };
    // [a.x a.z; b.x b.z] (vx, omega) = phi
    let det = a.x * b.z - a.z * b.x;
    vec![
        DVec3::new(b.z / det, 0.0, -b.x / det),
        DVec3::new(-a.z / det, 0.0, a.x / det),
    ]
}
