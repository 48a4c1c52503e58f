//! Module designs: what a module is made of. A body, two connectors and 1 to
//! [`MAX_WHEELS`] wheels, each a Swedish wheel of any roller angle (an omni wheel at
//! `gamma = 0`, Mecanum at +-45 deg), a fixed conventional wheel or a castor.
//!
//! The paper's modules I and II are two designs among these ([`ModuleKind::Paper`]),
//! sized by the floor's [`Geometry`]; the gallery (`gallery.rs`) holds the others.

mod file;
mod gallery;
mod validate;

use std::sync::Arc;

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::geometry::Geometry;
use crate::module::ModuleType;
pub use crate::module::WheelKind;

pub use file::{ROBOT_FILE_VERSION, RobotFile};
pub(crate) use gallery::{BODY_LENGTH_RATIO, WHEEL_HALF_WIDTH};
pub use gallery::{GALLERY, gallery, gallery_design};
pub use validate::DesignError;

/// Most wheels one module may have: enough for any planar design in a textbook.
pub const MAX_WHEELS: usize = 8;

/// Rollers on a Swedish wheel when a file does not say.
pub const DEFAULT_ROLLERS: u32 = 10;

/// One wheel of a design, in the module's frame (mm, rad; x forward, y left), with
/// the paper's angle conventions: `beta` is the wheel's angle from `x`, a positive
/// wheel speed drives the contact along `(-sin beta, cos beta)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum WheelSpec {
    /// A driven wheel with free rollers at `gamma` to its driving direction.
    Swedish {
        /// Contact point, forward (mm).
        x: f64,
        /// Contact point, left (mm).
        y: f64,
        /// Wheel angle (rad).
        beta: f64,
        /// Roller angle (rad), strictly inside (-90, 90) deg: 0 an omni wheel, +-45 deg Mecanum.
        gamma: f64,
        /// Wheel radius (mm).
        radius: f64,
        /// Rollers around the wheel.
        #[serde(default = "default_rollers")]
        rollers: u32,
    },
    /// A driven conventional wheel: it rolls, and it does not slip sideways.
    Fixed {
        /// Contact point, forward (mm).
        x: f64,
        /// Contact point, left (mm).
        y: f64,
        /// Wheel angle (rad).
        beta: f64,
        /// Wheel radius (mm).
        radius: f64,
    },
    /// A free castor: it carries load and constrains nothing.
    Castor {
        /// Contact point, forward (mm).
        x: f64,
        /// Contact point, left (mm).
        y: f64,
    },
}

fn default_rollers() -> u32 {
    DEFAULT_ROLLERS
}

impl WheelSpec {
    /// Which sort of wheel this is.
    #[must_use]
    pub fn kind(&self) -> WheelKind {
        match self {
            Self::Swedish { .. } => WheelKind::Swedish,
            Self::Fixed { .. } => WheelKind::Fixed,
            Self::Castor { .. } => WheelKind::Castor,
        }
    }

    /// Contact point in the module frame (mm).
    #[must_use]
    pub fn position(&self) -> DVec2 {
        match *self {
            Self::Swedish { x, y, .. } | Self::Fixed { x, y, .. } | Self::Castor { x, y } => {
                DVec2::new(x, y)
            }
        }
    }

    /// Moves the contact point, keeping everything else.
    pub fn set_position(&mut self, p: DVec2) {
        match self {
            Self::Swedish { x, y, .. } | Self::Fixed { x, y, .. } | Self::Castor { x, y } => {
                (*x, *y) = (p.x, p.y);
            }
        }
    }

    /// Whether a motor drives it (a row of J).
    #[must_use]
    pub fn driven(&self) -> bool {
        !matches!(self, Self::Castor { .. })
    }

    /// Wheel angle (rad); 0 for a castor, which has none.
    #[must_use]
    pub fn beta(&self) -> f64 {
        match *self {
            Self::Swedish { beta, .. } | Self::Fixed { beta, .. } => beta,
            Self::Castor { .. } => 0.0,
        }
    }

    /// Roller angle (rad): a fixed wheel's rolling row is a Swedish row at 0.
    #[must_use]
    pub fn gamma(&self) -> f64 {
        match *self {
            Self::Swedish { gamma, .. } => gamma,
            Self::Fixed { .. } | Self::Castor { .. } => 0.0,
        }
    }

    /// Wheel radius (mm); a castor's is drawn at [`CASTOR_RADIUS`].
    #[must_use]
    pub fn radius(&self) -> f64 {
        match *self {
            Self::Swedish { radius, .. } | Self::Fixed { radius, .. } => radius,
            Self::Castor { .. } => CASTOR_RADIUS,
        }
    }

    /// Rollers around the wheel; 0 for a fixed wheel or a castor.
    #[must_use]
    pub fn rollers(&self) -> u32 {
        match *self {
            Self::Swedish { rollers, .. } => rollers,
            Self::Fixed { .. } | Self::Castor { .. } => 0,
        }
    }

    /// The same wheel as another kind, keeping what the kinds share.
    #[must_use]
    pub fn with_kind(&self, kind: WheelKind) -> Self {
        let p = self.position();
        let (x, y) = (p.x, p.y);
        let beta = self.beta();
        let radius = if self.driven() {
            self.radius()
        } else {
            Geometry::default().r
        };
        match kind {
            WheelKind::Swedish => Self::Swedish {
                x,
                y,
                beta,
                gamma: self.gamma(),
                radius,
                rollers: if self.rollers() > 0 {
                    self.rollers()
                } else {
                    DEFAULT_ROLLERS
                },
            },
            WheelKind::Fixed => Self::Fixed { x, y, beta, radius },
            WheelKind::Castor => Self::Castor { x, y },
        }
    }
}

/// Radius a castor is drawn with (mm): the paper's ball caster.
pub const CASTOR_RADIUS: f64 = 12.0;

/// A module's solid body: its footprint about the module's origin and its mass.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Body {
    /// Footprint along x (mm), centred on the origin.
    pub length: f64,
    /// Footprint across, wheels included (mm), centred on the origin.
    pub width: f64,
    /// Mass (kg), for the contact model.
    pub mass: f64,
}

impl Default for Body {
    /// The paper's module at its default geometry: 128 x 176 mm, 0.625 kg.
    fn default() -> Self {
        Self {
            length: 128.0,
            width: 176.0,
            mass: 0.625,
        }
    }
}

impl Body {
    /// Moment of inertia about the origin of a uniform box (kg mm^2).
    #[must_use]
    pub fn inertia(&self) -> f64 {
        self.mass * (self.length * self.length + self.width * self.width) / 12.0
    }
}

/// Where a design's connectors are on its x axis (mm): the female socket at the
/// rear, the male cone at the front. A module docks behind another with its `front`
/// on the other's `rear`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Connectors {
    /// The male connector's tip, ahead of the origin (mm, > 0).
    pub front: f64,
    /// The female socket, behind the origin (mm, < 0).
    pub rear: f64,
}

impl Default for Connectors {
    /// The paper's: half the 132 mm pitch each way.
    fn default() -> Self {
        Self {
            front: 66.0,
            rear: -66.0,
        }
    }
}

/// A module design.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Design {
    /// The name a chain and the palette know it by.
    pub name: String,
    /// Its wheels, in J's row order (castors skipped there).
    pub wheels: Vec<WheelSpec>,
    /// Its body.
    #[serde(default)]
    pub body: Body,
    /// Its connectors.
    #[serde(default)]
    pub connectors: Connectors,
}

impl Design {
    /// The wheels a motor drives, in J's row order.
    pub fn driven(&self) -> impl Iterator<Item = &WheelSpec> {
        self.wheels.iter().filter(|w| w.driven())
    }

    /// How many wheels a motor drives: the design's rows of J.
    #[must_use]
    pub fn driven_count(&self) -> usize {
        self.driven().count()
    }

    /// The driven wheels as wheels of chain module `module`, whose origin is at
    /// `x` on the chain's axis.
    #[must_use]
    pub fn wheels_at(&self, module: usize, x: f64) -> Vec<crate::module::Wheel> {
        self.driven_wheels(module, x).collect()
    }

    /// [`Design::wheels_at`] without collecting them.
    pub fn driven_wheels(
        &self,
        module: usize,
        x: f64,
    ) -> impl Iterator<Item = crate::module::Wheel> + '_ {
        self.driven()
            .enumerate()
            .map(move |(index, w)| crate::module::Wheel {
                position: w.position() + DVec2::new(x, 0.0),
                beta: w.beta(),
                gamma: w.gamma(),
                radius: w.radius(),
                module,
                index,
                kind: w.kind(),
                rollers: w.rollers(),
            })
    }

    /// The castors' contact points (mm, module frame).
    pub fn castors(&self) -> impl Iterator<Item = DVec2> + '_ {
        self.wheels
            .iter()
            .filter(|w| !w.driven())
            .map(WheelSpec::position)
    }
}

/// What `name` names: the paper's `I` or `II`, one of `designs`, or a design of the
/// gallery (at geometry `g`), looked for in that order.
#[must_use]
pub fn kind_named(name: &str, designs: &[Design], g: &Geometry) -> Option<ModuleKind> {
    if let Some(ty) = ModuleType::parse(name) {
        return Some(ModuleKind::Paper(ty));
    }
    if let Some(d) = designs.iter().find(|d| d.name == name) {
        return Some(ModuleKind::Design(Arc::new(d.clone())));
    }
    gallery_design(name, g).map(|d| ModuleKind::Design(Arc::new(d)))
}

/// The designs `kinds` use that are not the paper's, each once (by name), in order.
#[must_use]
pub fn designs_of<'a>(kinds: impl IntoIterator<Item = &'a ModuleKind>) -> Vec<Design> {
    let mut out: Vec<Design> = Vec::new();
    for k in kinds {
        if let ModuleKind::Design(d) = k
            && !out.iter().any(|e| e.name == d.name)
        {
            out.push(Design::clone(d));
        }
    }
    out
}

/// What a chain's module is: one of the paper's two types, sized by the floor's
/// geometry, or a design of its own. Written as its name.
#[derive(Clone, Debug, PartialEq)]
pub enum ModuleKind {
    /// Module I or II of the paper.
    Paper(ModuleType),
    /// Any other design (the gallery's or a student's).
    Design(Arc<Design>),
}

impl From<ModuleType> for ModuleKind {
    fn from(ty: ModuleType) -> Self {
        Self::Paper(ty)
    }
}

impl From<Design> for ModuleKind {
    fn from(d: Design) -> Self {
        Self::Design(Arc::new(d))
    }
}

impl PartialEq<ModuleType> for ModuleKind {
    fn eq(&self, other: &ModuleType) -> bool {
        self.paper() == Some(*other)
    }
}

impl ModuleKind {
    /// The paper's type, if it is one.
    #[must_use]
    pub fn paper(&self) -> Option<ModuleType> {
        match self {
            Self::Paper(ty) => Some(*ty),
            Self::Design(_) => None,
        }
    }

    /// Its name: `I`, `II` or the design's.
    #[must_use]
    pub fn name(&self) -> &str {
        match self {
            Self::Paper(ty) => ty.name(),
            Self::Design(d) => &d.name,
        }
    }

    /// The design it stands for at geometry `g` (the paper's types take their
    /// lengths from it; a design keeps its own).
    #[must_use]
    pub fn design(&self, g: &Geometry) -> Arc<Design> {
        match self {
            Self::Paper(ty) => Arc::new(gallery::paper(*ty, g)),
            Self::Design(d) => Arc::clone(d),
        }
    }

    /// The kind with mirrored rollers: II for I and I for II; a design keeps its own.
    #[must_use]
    pub fn mirrored(&self) -> Self {
        match self {
            Self::Paper(ty) => Self::Paper(ty.mirrored()),
            Self::Design(d) => Self::Design(Arc::clone(d)),
        }
    }
}

impl std::fmt::Display for ModuleKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl Serialize for ModuleKind {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}
