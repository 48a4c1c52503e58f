//! A chain of modules docked one behind the other, and its geometry.

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::error::ModelError;
use crate::module::{ModuleType, Side, Wheel};

/// Most modules a chain may have: enough for any classroom, small enough that
/// the 128 x 3 Jacobian and its null spaces stay cheap.
pub const MAX_MODULES: usize = 64;

/// Lengths of the robot (mm). Defaults are the paper's: `r = 27.3`, `w = d = 66`, `p = 2d = 132`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    /// Wheel radius.
    pub r: f64,
    /// Half-track: each wheel sits at `y = +-w` from the module's centre line.
    pub w: f64,
    /// Pitch: the distance between the axles of two docked modules.
    pub p: f64,
}

impl Geometry {
    /// The range every length must fall in (mm). Outside it the robot is not a
    /// physical version of the paper's (a 0.1 mm wheel, a 100 m module) and
    /// the arithmetic gains nothing from allowing it.
    pub const RANGE: std::ops::RangeInclusive<f64> = 1.0..=5000.0;

    /// Checks every length, naming the first that is wrong.
    pub fn validate(&self) -> Result<(), ModelError> {
        for (name, v) in [("r", self.r), ("w", self.w), ("p", self.p)] {
            if !v.is_finite() || !Self::RANGE.contains(&v) {
                return Err(ModelError::Geometry {
                    field: name,
                    value: v,
                });
            }
        }
        Ok(())
    }
}

impl Default for Geometry {
    fn default() -> Self {
        Self {
            r: 27.3,
            w: 66.0,
            p: 132.0,
        }
    }
}

/// Modules docked front (index 0) to rear, with one geometry. Always valid:
/// 1 to [`MAX_MODULES`] modules and a geometry inside [`Geometry::RANGE`].
#[derive(Clone, Debug, PartialEq)]
pub struct Chain {
    modules: Vec<ModuleType>,
    geometry: Geometry,
}

impl Chain {
    /// Builds a chain, refusing an empty or over-long one and absurd lengths.
    pub fn new(modules: Vec<ModuleType>, geometry: Geometry) -> Result<Self, ModelError> {
        if modules.is_empty() || modules.len() > MAX_MODULES {
            return Err(ModelError::ChainLength(modules.len()));
        }
        geometry.validate()?;
        Ok(Self { modules, geometry })
    }

    /// A chain with the paper's geometry.
    pub fn with_types(modules: &[ModuleType]) -> Result<Self, ModelError> {
        Self::new(modules.to_vec(), Geometry::default())
    }

    /// The paper's chain of `n` modules (clamped to 1..=[`MAX_MODULES`]): type I in
    /// front (`k <= ceil(n/2)`), type II behind, default geometry.
    #[must_use]
    pub fn paper(n: usize) -> Self {
        let n = n.clamp(1, MAX_MODULES);
        let front = n.div_ceil(2);
        let modules = (0..n)
            .map(|k| {
                if k < front {
                    ModuleType::I
                } else {
                    ModuleType::II
                }
            })
            .collect();
        Self {
            modules,
            geometry: Geometry::default(),
        }
    }

    /// Module types, front (index 0) to rear.
    #[must_use]
    pub fn modules(&self) -> &[ModuleType] {
        &self.modules
    }

    /// The chain's lengths (mm).
    #[must_use]
    pub fn geometry(&self) -> Geometry {
        self.geometry
    }

    /// Number of modules (at least 1).
    #[must_use]
    pub fn len(&self) -> usize {
        self.modules.len()
    }

    /// Never true: a chain has at least one module. Present for clippy's `len_without_is_empty`.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.modules.is_empty()
    }

    /// A lone module is nonholonomic and uses the no-lateral-slip closure.
    #[must_use]
    pub fn is_lone(&self) -> bool {
        self.modules.len() == 1
    }

    /// Axle position of module `k` (0-based) on the `x_R` axis: `((n+1)/2 - (k+1)) p`,
    /// so that R sits at the centroid of the contact points.
    #[must_use]
    pub fn axle_x(&self, k: usize) -> f64 {
        let n = self.modules.len() as f64;
        ((n + 1.0) / 2.0 - (k as f64 + 1.0)) * self.geometry.p
    }

    /// All wheels in the Jacobian's row order: (left, module 1), (right, module 1), (left, module 2), ...
    #[must_use]
    pub fn wheels(&self) -> Vec<Wheel> {
        let g = self.geometry;
        let half_pi = std::f64::consts::FRAC_PI_2;
        self.modules
            .iter()
            .enumerate()
            .flat_map(|(k, ty)| {
                let x = self.axle_x(k);
                let (gamma_left, gamma_right) = ty.roller_angles();
                [
                    Wheel {
                        position: DVec2::new(x, g.w),
                        beta: -half_pi,
                        gamma: gamma_left,
                        radius: g.r,
                        module: k,
                        side: Side::Left,
                    },
                    Wheel {
                        position: DVec2::new(x, -g.w),
                        beta: half_pi,
                        gamma: gamma_right,
                        radius: g.r,
                        module: k,
                        side: Side::Right,
                    },
                ]
            })
            .collect()
    }

    /// Number of wheels, `2n`.
    #[must_use]
    pub fn wheel_count(&self) -> usize {
        2 * self.modules.len()
    }

    /// The point Q of a lone module whose velocity its wheels fix completely,
    /// where the two roller-axis lines cross; the module is free to turn about it.
    /// `None` for a chain of several modules.
    #[must_use]
    pub fn free_rotation_point(&self) -> Option<DVec2> {
        let [_] = self.modules.as_slice() else {
            return None;
        };
        let wheels = self.wheels();
        let (a, b) = (wheels[0], wheels[1]);
        // Lines through each contact along its roller axis: a.pos + s a.axis = b.pos + t b.axis.
        let (da, db) = (a.roller_axis(), b.roller_axis());
        let det = da.perp_dot(db);
        if det.abs() < 1e-12 {
            return None;
        }
        let s = (b.position - a.position).perp_dot(db) / det;
        Some(a.position + da * s)
    }
}
