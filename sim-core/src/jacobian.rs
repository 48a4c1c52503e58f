//! The inverse Jacobian of a chain and what its structure says about mobility.

use glam::DVec3;

use crate::chain::Chain;
use crate::linalg::{self, Svd};

/// The `2n x 3` inverse Jacobian: wheel speeds (rad/s) = `J . xi_R` (mm/s, mm/s, rad/s).
#[derive(Clone, Debug, PartialEq)]
pub struct Jacobian {
    rows: Vec<DVec3>,
    /// The fixed wheels' sliding constraints (`row . xi = 0`).
    sliding: Vec<DVec3>,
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
    /// The fixed wheels' sliding constraints, `[cos beta, sin beta, x sin beta - y cos beta]`.
    pub sliding_rows: Vec<[f64; 3]>,
    /// Rank of the sliding constraints.
    pub sliding_rank: usize,
}

/// What a robot's wheels let it do, in words a student reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RobotKind {
    /// Degree of mobility 3 and J of rank 3: any twist, at once.
    Holonomic,
    /// A fixed wheel's sliding constraint removes a direction of motion.
    Nonholonomic,
    /// Nothing forbids a direction, but no wheel drives it.
    Underactuated,
}

impl RobotKind {
    /// The word.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Holonomic => "holonomic",
            Self::Nonholonomic => "nonholonomic",
            Self::Underactuated => "underactuated",
        }
    }

    /// Why, in a sentence.
    #[must_use]
    pub fn explanation(self) -> &'static str {
        match self {
            Self::Holonomic => "the wheels drive every planar twist and no wheel forbids one",
            Self::Nonholonomic => {
                "a fixed wheel cannot slip along its axle: that sliding constraint removes a direction of motion"
            }
            Self::Underactuated => {
                "no wheel forbids a direction, but no wheel drives it either: the robot can be pushed that way but cannot go"
            }
        }
    }
}

impl Mobility {
    /// Holonomic: every planar twist can be commanded, and no wheel forbids one.
    #[must_use]
    pub fn holonomic(&self) -> bool {
        self.rank == 3 && self.sliding_rank == 0
    }

    /// Siegwart's degree of mobility, `3 - rank` of the sliding constraints.
    #[must_use]
    pub fn degree_of_mobility(&self) -> usize {
        3 - self.sliding_rank.min(3)
    }

    /// Holonomic, nonholonomic or underactuated.
    #[must_use]
    pub fn kind(&self) -> RobotKind {
        if self.sliding_rank > 0 {
            RobotKind::Nonholonomic
        } else if self.rank < 3 {
            RobotKind::Underactuated
        } else {
            RobotKind::Holonomic
        }
    }
}

/// Relative size under which a singular value of the unit-balanced J (see
/// [`Jacobian`]) counts as zero: far above the `1e-16` rounding of the SVD, far
/// below the smallest ratio an admitted chain reaches away from an exact
/// coincidence (about `1e-5`, tested at the corners of `Geometry::RANGE`). Chains
/// within about `1e-7` of the `p = 2w` coincidence of the II-I order count as rank 2.
pub const RANK_TOLERANCE: f64 = 1e-9;

impl Jacobian {
    /// Stacks the wheels' rows in the chain's wheel order, with the fixed wheels'
    /// sliding constraints.
    #[must_use]
    pub fn of(chain: &Chain) -> Self {
        let mut j = Self::from_rows(
            chain
                .wheels()
                .iter()
                .map(crate::Wheel::jacobian_row)
                .collect(),
        );
        j.sliding = chain.sliding_rows();
        j
    }

    /// The fixed wheels' sliding constraints.
    #[must_use]
    pub fn sliding(&self) -> &[DVec3] {
        &self.sliding
    }

    /// Rank of the sliding constraints, on the same balanced units as J's.
    #[must_use]
    pub fn sliding_rank(&self) -> usize {
        balanced_rank(&self.sliding, self.length)
    }

    /// Length (mm) that balances the omega column against the others.
    #[must_use]
    pub fn balance_length(&self) -> f64 {
        self.length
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
        let length = linalg::balance_length(&rows);
        let balanced = linalg::balanced(&rows, length);
        Self {
            rows,
            sliding: Vec::new(),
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
        linalg::rank_of(&self.balanced, RANK_TOLERANCE)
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
            sliding_rows: self.sliding.iter().map(DVec3::to_array).collect(),
            sliding_rank: self.sliding_rank(),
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

/// Rank of `rows` with their omega column divided by `length`, against [`RANK_TOLERANCE`].
#[must_use]
pub fn balanced_rank(rows: &[DVec3], length: f64) -> usize {
    if rows.is_empty() {
        return 0;
    }
    // Each row scaled to unit length: a constraint's rank does not depend on how it is written.
    let unit: Vec<DVec3> = linalg::balanced(rows, length)
        .into_iter()
        .map(|b| b / b.length().max(f64::MIN_POSITIVE))
        .collect();
    let s = linalg::svd(&unit);
    if s.sigma[0] <= 0.0 {
        return 0;
    }
    linalg::rank_of(&s, RANK_TOLERANCE)
}
