//! A chain of modules docked one behind the other, and its geometry.

use std::sync::Arc;

use glam::{DVec2, DVec3};

use crate::design::{Design, ModuleKind, WheelKind};
use crate::error::ModelError;
use crate::geometry::Geometry;
use crate::linalg;
use crate::module::{ModuleType, Wheel};

/// Most modules a chain may have: enough for any classroom, small enough that
/// the 128 x 3 Jacobian and its null spaces stay cheap.
pub const MAX_MODULES: usize = 64;

/// Modules docked front (index 0) to rear, with one geometry. Always valid:
/// 1 to [`MAX_MODULES`] modules and a geometry inside [`Geometry::RANGE`]. The
/// paper's types take their lengths from the geometry; other designs keep theirs.
#[derive(Clone, Debug, PartialEq)]
pub struct Chain {
    modules: Vec<ModuleKind>,
    geometry: Geometry,
    /// Each module's design, resolved at the geometry.
    designs: Vec<Arc<Design>>,
    /// Each module's origin on the `x_R` axis (mm).
    origins: Vec<f64>,
}

impl Chain {
    /// Builds a chain, refusing an empty or over-long one and absurd lengths.
    pub fn new<K: Into<ModuleKind>>(
        modules: impl IntoIterator<Item = K>,
        geometry: Geometry,
    ) -> Result<Self, ModelError> {
        let modules: Vec<ModuleKind> = modules.into_iter().map(Into::into).collect();
        if modules.is_empty() || modules.len() > MAX_MODULES {
            return Err(ModelError::ChainLength(modules.len()));
        }
        geometry.validate()?;
        for m in &modules {
            if let ModuleKind::Design(d) = m {
                d.validate()
                    .map_err(|e| ModelError::Design(e.to_string()))?;
            }
        }
        Ok(Self::build(modules, geometry))
    }

    fn build(modules: Vec<ModuleKind>, geometry: Geometry) -> Self {
        let designs: Vec<Arc<Design>> = modules.iter().map(|m| m.design(&geometry)).collect();
        // Each module's front connector on the rear connector of the one ahead.
        let mut origins = Vec::with_capacity(designs.len());
        let mut at = 0.0;
        for (k, d) in designs.iter().enumerate() {
            if k > 0 {
                at += designs[k - 1].connectors.rear - d.connectors.front;
            }
            origins.push(at);
        }
        // R at the mean of the origins: the centroid of the paper's contact points.
        let mean = origins.iter().sum::<f64>() / origins.len() as f64;
        origins.iter_mut().for_each(|o| *o -= mean);
        Self {
            modules,
            geometry,
            designs,
            origins,
        }
    }

    /// A chain with the paper's geometry.
    pub fn with_types(modules: &[ModuleType]) -> Result<Self, ModelError> {
        Self::new(modules.to_vec(), Geometry::default())
    }

    /// A lone module of `design`, its origin at R.
    pub fn of_design(design: Design) -> Result<Self, ModelError> {
        Self::new([design], Geometry::default())
    }

    /// The paper's chain of `n` modules (clamped to 1..=[`MAX_MODULES`]): type I in
    /// front (`k <= ceil(n/2)`), type II behind, default geometry.
    #[must_use]
    pub fn paper(n: usize) -> Self {
        let n = n.clamp(1, MAX_MODULES);
        let front = n.div_ceil(2);
        let modules = (0..n)
            .map(|k| {
                ModuleKind::Paper(if k < front {
                    ModuleType::I
                } else {
                    ModuleType::II
                })
            })
            .collect();
        Self::build(modules, Geometry::default())
    }

    /// What each module is, front (index 0) to rear.
    #[must_use]
    pub fn modules(&self) -> &[ModuleKind] {
        &self.modules
    }

    /// Each module's design at the chain's geometry, front to rear.
    #[must_use]
    pub fn designs(&self) -> &[Arc<Design>] {
        &self.designs
    }

    /// The paper's types, if every module is one of them.
    #[must_use]
    pub fn paper_types(&self) -> Option<Vec<ModuleType>> {
        self.modules.iter().map(ModuleKind::paper).collect()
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

    /// One module alone.
    #[must_use]
    pub fn is_lone(&self) -> bool {
        self.modules.len() == 1
    }

    /// Origin of module `k` (0-based; its axle midpoint for the paper's) on the `x_R`
    /// axis: for the paper's chain `((n+1)/2 - (k+1)) p`, so that R sits at the
    /// centroid of the contact points.
    #[must_use]
    pub fn axle_x(&self, k: usize) -> f64 {
        self.origins.get(k).copied().unwrap_or(0.0)
    }

    /// The driven wheels of module `k`, in R, in J's row order.
    #[must_use]
    pub fn module_wheels(&self, k: usize) -> Vec<Wheel> {
        let Some(d) = self.designs.get(k) else {
            return Vec::new();
        };
        d.wheels_at(k, self.axle_x(k))
    }

    /// All driven wheels in the Jacobian's row order: module 1's in its design's
    /// order (the paper's: left, right), then module 2's, ...
    #[must_use]
    pub fn wheels(&self) -> Vec<Wheel> {
        (0..self.len())
            .flat_map(|k| self.module_wheels(k))
            .collect()
    }

    /// The castors' contact points in R (mm), module by module.
    #[must_use]
    pub fn castors(&self) -> Vec<DVec2> {
        self.designs
            .iter()
            .enumerate()
            .flat_map(|(k, d)| {
                let x = self.axle_x(k);
                d.castors().map(move |p| p + DVec2::new(x, 0.0))
            })
            .collect()
    }

    /// The sliding constraints of the fixed wheels, `[cos beta, sin beta, x sin beta - y cos beta] . xi = 0`.
    #[must_use]
    pub fn sliding_rows(&self) -> Vec<DVec3> {
        self.wheels()
            .iter()
            .filter(|w| w.kind == WheelKind::Fixed)
            .map(Wheel::sliding_row)
            .collect()
    }

    /// Number of driven wheels: the rows of J, `2n` for the paper's chain.
    #[must_use]
    pub fn wheel_count(&self) -> usize {
        self.designs.iter().map(|d| d.driven_count()).sum()
    }

    /// Index in J's rows of module `k`'s first wheel.
    #[must_use]
    pub fn first_wheel(&self, k: usize) -> usize {
        self.designs.iter().take(k).map(|d| d.driven_count()).sum()
    }

    /// The point Q of a lone module whose velocity its wheels fix completely, which
    /// it is free to turn about: for the paper's module, where its two roller-axis
    /// lines cross. `None` for a chain of several modules, or a module whose free
    /// motion is no turn (omni wheels all driving along x) or that has none.
    #[must_use]
    pub fn free_rotation_point(&self) -> Option<DVec2> {
        if !self.is_lone() {
            return None;
        }
        let mut rows: Vec<DVec3> = self.wheels().iter().map(Wheel::jacobian_row).collect();
        rows.extend(self.sliding_rows());
        linalg::free_turn_centre(&rows)
    }
}
