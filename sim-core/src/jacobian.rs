//! The inverse Jacobian of a chain and what its structure says about mobility.

use glam::DVec3;

use crate::chain::Chain;
use crate::linalg::{self, Svd};

/// The `2n x 3` inverse Jacobian: wheel speeds (rad/s) = `J . xi_R` (mm/s, mm/s, rad/s).
#[derive(Clone, Debug, PartialEq)]
pub struct Jacobian {
    rows: Vec<DVec3>,
    /// Singular values of J itself, for display.
    sigma: [f64; 3],
    /// The length L (mm) that balances the omega column, and the SVD of the balanced J.
    length: f64,
    balanced: Svd,
}

/// The structure of J: its rank, singular values and the two null spaces, in
/// orthonormal bases whose largest entry is positive.
#[derive(Clone, Debug, PartialEq)]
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

/// Relative size under which a singular value of the unit-balanced J (see
/// [`Jacobian`]) counts as zero: far above the `1e-16` rounding of the SVD, far
/// below the smallest ratio an admitted chain reaches away from an exact
/// coincidence (about `1e-5`, tested at the corners of `Geometry::RANGE`). Chains
/// within about `1e-7` of the `p = 2w` coincidence of the II-I order count as rank 2.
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
    ///
    /// J mixes units: its vx, vy columns are rad/mm, its omega column is
    /// dimensionless. Rank, null spaces and least squares are computed on
    /// `J diag(1, 1, 1/L)`, with L the chain's largest row length ratio, so that
    /// they do not depend on whether lengths are in mm or m.
    #[must_use]
    pub fn from_rows(rows: Vec<DVec3>) -> Self {
        let sigma = linalg::svd(&rows).sigma;
        let length = rows
            .iter()
            .map(|r| r.z.abs() / r.truncate().length().max(f64::MIN_POSITIVE))
            .fold(1.0, f64::max);
        let balanced: Vec<DVec3> = rows
            .iter()
            .map(|r| DVec3::new(r.x, r.y, r.z / length))
            .collect();
        Self {
            rows,
            sigma,
            length,
            balanced: linalg::svd(&balanced),
        }
    }

    /// The rows, one per wheel in the chain's order (1/mm, 1/mm, 1).
    #[must_use]
    pub fn rows(&self) -> &[DVec3] {
        &self.rows
    }

    /// Wheel speeds for a body twist.
    #[must_use]
    pub fn apply(&self, xi: DVec3) -> Vec<f64> {
        self.rows.iter().map(|row| row.dot(xi)).collect()
    }

    /// Rank, counted against [`RANK_TOLERANCE`] on the unit-balanced J.
    #[must_use]
    pub fn rank(&self) -> usize {
        let s = self.balanced.sigma;
        s.iter().filter(|x| **x > RANK_TOLERANCE * s[0]).count()
    }

    /// Rank, singular values and bases of both null spaces.
    #[must_use]
    pub fn mobility(&self) -> Mobility {
        let rank = self.rank();
        // null(J) = D null(J D): undo the balancing, then re-orthonormalise.
        let mut null_j: Vec<DVec3> = Vec::new();
        for v in &self.balanced.v[rank..] {
            let mut x = DVec3::new(v.x, v.y, v.z / self.length);
            for b in &null_j {
                x -= *b * b.dot(x);
            }
            null_j.push(linalg::canonical_sign(x.normalize()));
        }
        let null_jt = linalg::orthogonal_complement(&self.balanced.u[..rank], self.rows.len());
        Mobility {
            rank,
            singular_values: self.sigma,
            null_j: null_j.iter().map(DVec3::to_array).collect(),
            null_jt,
        }
    }

    /// Least-squares twist for wheel speeds, `J^+ phi`, minimum-norm in the
    /// balanced units where J is rank-deficient. Missing speeds count as zero.
    #[must_use]
    pub fn least_squares(&self, wheel_speeds: &[f64]) -> DVec3 {
        let svd = &self.balanced;
        let xi: DVec3 = (0..self.rank())
            .map(|i| svd.v[i] * (linalg::dot(&svd.u[i], wheel_speeds) / svd.sigma[i]))
            .sum();
        DVec3::new(xi.x, xi.y, xi.z / self.length)
    }
}
