//! Inverse and forward kinematics of a chain of any designs, with the closure an
//! underactuated robot needs.
//!
//! The forward map is the least-squares twist of `J xi = phi` among the twists the
//! fixed wheels' sliding constraints allow. Where even then a direction is driven by
//! no wheel (the lone Mecanum module's turn about Q, omni wheels all driving along
//! x), nothing in the kinematic model says how the robot moves along it, so it takes
//! the paper's differential-drive closure: no lateral slip at R (`vy = 0`), and if
//! that is not enough, no turn (`omega = 0`), then no forward motion (`vx = 0`). A
//! direction no motor pushes is one friction holds: the closure says it stays still.

use glam::{DVec2, DVec3};

use crate::chain::Chain;
use crate::error::ModelError;
use crate::jacobian::{Jacobian, Mobility, RANK_TOLERANCE, balanced_rank};
use crate::linalg;
use crate::motor::{MotorLimit, Saturation};
use crate::twist::Twist;

/// A chain's kinematic model, built once and then evaluated every step.
#[derive(Clone, Debug)]
pub struct Kinematics {
    chain: Chain,
    jacobian: Jacobian,
    /// Column i: the twist produced by a unit speed of wheel i alone (the 3 x 2n forward map).
    forward: Vec<DVec3>,
    /// The rows the closure adds (none for a robot its wheels determine).
    closure: Vec<Closure>,
}

/// A row the kinematic model adds to determine an underactuated robot's motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Closure {
    /// No lateral slip at R: `vy = 0` (the paper's closure for a lone module).
    NoLateralSlip,
    /// No turn: `omega = 0`.
    NoTurn,
    /// No forward motion: `vx = 0`.
    NoForward,
}

impl Closure {
    /// The row it adds to the forward map: `row . xi = 0`.
    #[must_use]
    pub fn row(self) -> DVec3 {
        match self {
            Self::NoLateralSlip => DVec3::Y,
            Self::NoTurn => DVec3::Z,
            Self::NoForward => DVec3::X,
        }
    }

    /// The equation, as a student reads it.
    #[must_use]
    pub fn equation(self) -> &'static str {
        match self {
            Self::NoLateralSlip => "vy = 0 (no lateral slip at R)",
            Self::NoTurn => "omega = 0 (no turn)",
            Self::NoForward => "vx = 0 (no forward motion)",
        }
    }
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
        let closure = closure_of(&jacobian);
        let mut constraints = jacobian.sliding().to_vec();
        constraints.extend(closure.iter().map(|c| c.row()));
        let forward = forward_map(&jacobian, &constraints);
        Self {
            chain,
            jacobian,
            forward,
            closure,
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

    /// The chain's rank, singular values, null spaces and sliding constraints.
    #[must_use]
    pub fn mobility(&self) -> Mobility {
        self.jacobian.mobility()
    }

    /// The rows the closure adds to determine the motion (empty when the wheels do).
    #[must_use]
    pub fn closure(&self) -> &[Closure] {
        &self.closure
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

    /// Forward kinematics: the least-squares twist for wheel speeds, among those the
    /// sliding constraints and the closure allow, and its residual. A lone module of
    /// the paper uses the no-lateral-slip closure (`vy = 0` at the axle midpoint).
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

    /// For a lone module free to turn about a point Q its wheels do not drive (the
    /// paper's), Q and that free twist (turning about Q at 1 rad/s).
    #[must_use]
    pub fn free_motion(&self) -> Option<(DVec2, Twist)> {
        let q = self.chain.free_rotation_point()?;
        Some((q, Twist::new(q.y, -q.x, 1.0)))
    }
}

/// The closure rows that make `[J; sliding; closure]` of rank 3, in the order
/// no lateral slip, no turn, no forward motion, each taken only where it helps.
fn closure_of(j: &Jacobian) -> Vec<Closure> {
    let length = j.balance_length();
    let mut rows = j.rows().to_vec();
    rows.extend_from_slice(j.sliding());
    let mut rank = balanced_rank(&rows, length);
    let mut closure = Vec::new();
    for c in [Closure::NoLateralSlip, Closure::NoTurn, Closure::NoForward] {
        if rank == 3 {
            break;
        }
        rows.push(c.row());
        let r = balanced_rank(&rows, length);
        if r > rank {
            rank = r;
            closure.push(c);
        } else {
            rows.pop();
        }
    }
    closure
}

/// Column i: the twist a unit speed of wheel i alone produces, the least-squares
/// solution of `J xi = e_i` among the twists with `constraints . xi = 0`, in J's
/// balanced units (so that mm or m give the same answer).
fn forward_map(j: &Jacobian, constraints: &[DVec3]) -> Vec<DVec3> {
    let length = j.balance_length();
    let balance = |r: &DVec3| DVec3::new(r.x, r.y, r.z / length);
    let basis: Vec<DVec3> = if constraints.is_empty() {
        vec![DVec3::X, DVec3::Y, DVec3::Z]
    } else {
        let k: Vec<DVec3> = constraints
            .iter()
            .map(|r| {
                let b = balance(r);
                b / b.length().max(f64::MIN_POSITIVE)
            })
            .collect();
        let svd = linalg::svd(&k);
        svd.v[linalg::rank_of(&svd, RANK_TOLERANCE)..].to_vec()
    };
    let reduced: Vec<DVec3> = j
        .rows()
        .iter()
        .map(|r| {
            let b = balance(r);
            let c = |i: usize| basis.get(i).map_or(0.0, |v| b.dot(*v));
            DVec3::new(c(0), c(1), c(2))
        })
        .collect();
    let svd = linalg::svd(&reduced);
    let rank = linalg::rank_of(&svd, RANK_TOLERANCE);
    (0..reduced.len())
        .map(|i| {
            let coef: DVec3 = (0..rank)
                .map(|k| svd.v[k] * (svd.u[k][i] / svd.sigma[k]))
                .sum();
            let x: DVec3 = basis.iter().enumerate().map(|(c, b)| *b * coef[c]).sum();
            DVec3::new(x.x, x.y, x.z / length)
        })
        .collect()
}
