//! The inverse Jacobian of a chain and what its structure says about mobility.

use glam::DVec3;
use serde::Serialize;

use crate::chain::Chain;
use crate::linalg::{self, Svd};

/// The `2n x 3` inverse Jacobian: wheel speeds (rad/s) = `J . xi_R` (mm/s, mm/s, rad/s).
#[derive(Clone, Debug, PartialEq)]
pub struct Jacobian {
    rows: Vec<DVec3>,
    svd: Svd,
}

/// The structure of J: its rank, singular values and the two null spaces, in
/// orthonormal bases whose largest entry is positive.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Mobility {
    /// Number of independent twists the wheels control (3 = holonomic).
    pub rank: usize,
    /// Singular values of J, largest first.
    pub singular_values: [f64; 3],
    /// Twists the wheels neither produce nor resist (each `[vx, vy, omega]`).
    pub null_j: Vec<[f64; 3]>,
    /// Wheel-speed combinations no rigid motion produces (each of length 2n).
    pub null_jt: Vec<Vec<f64>>,
}

impl Mobility {
    /// Holonomic: every planar twist can be commanded.
    #[must_use]
    pub fn holonomic(&self) -> bool {
        self.rank == 3
    }
}

/// Relative size under which a singular value counts as zero: far above the
/// `1e-16` rounding of the SVD, far below the `1e-5` of the most lopsided
/// geometry a chain admits (64 modules, `p = 5000`, `w = 1`).
pub const RANK_TOLERANCE: f64 = 1e-9;

impl Jacobian {
    /// Stacks the wheels' rows in the chain's wheel order.
    #[must_use]
    pub fn of(chain: &Chain) -> Self {
        Self::from_rows(
            chain
                .wheels()
                .iter()
                .map(crate::Wheel::jacobian_row)
                .collect(),
        )
    }

    /// A Jacobian from explicit rows (one per wheel).
    #[must_use]
    pub fn from_rows(rows: Vec<DVec3>) -> Self {
        let svd = linalg::svd(&rows);
        Self { rows, svd }
    }

    #[must_use]
    pub fn rows(&self) -> &[DVec3] {
        &self.rows
    }

    /// Wheel speeds for a body twist.
    #[must_use]
    pub fn apply(&self, xi: DVec3) -> Vec<f64> {
        self.rows.iter().map(|row| row.dot(xi)).collect()
    }

    /// Rank, counted against [`RANK_TOLERANCE`].
    #[must_use]
    pub fn rank(&self) -> usize {
        let threshold = RANK_TOLERANCE * self.svd.sigma[0];
        self.svd.sigma.iter().filter(|s| **s > threshold).count()
    }

    /// Rank, singular values and bases of both null spaces.
    #[must_use]
    pub fn mobility(&self) -> Mobility {
        let rank = self.rank();
        let null_j = self.svd.v[rank..].iter().map(DVec3::to_array).collect();
        let null_jt = linalg::orthogonal_complement(&self.svd.u[..rank], self.rows.len());
        Mobility {
            rank,
            singular_values: self.svd.sigma,
            null_j,
            null_jt,
        }
    }

    /// Least-squares twist for wheel speeds, `J^+ phi`: the minimum-norm twist
    /// where J is rank-deficient.
    #[must_use]
    pub fn least_squares(&self, wheel_speeds: &[f64]) -> DVec3 {
        let rank = self.rank();
        (0..rank)
            .map(|i| {
                self.svd.v[i] * (linalg::dot(&self.svd.u[i], wheel_speeds) / self.svd.sigma[i])
            })
            .sum()
    }
}
