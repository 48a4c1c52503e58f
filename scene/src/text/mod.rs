//! Labels as real text: set in egui's Hack font, rasterised into an atlas at
//! the pixel size they are shown at, drawn in screen space at a world point, and
//! laid out so that no two overlap. The same path runs in the window, in
//! screenshots and on WebGL2 (one texture, vertex-buffer instances, no storage buffers).

pub mod atlas;
pub mod font;
pub mod gpu;
pub mod layout;

use omnimod_sim::glam::DVec3;

use crate::paint::Paint;

/// What a label names. The order is the priority: when two labels would overlap,
/// the later one moves aside or is left out.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum LabelKind {
    /// A module's type, "I" or "II", on its deck.
    Module,
    /// A capture zone's state.
    Zone,
    /// A docking guide's sideways offset, in mm.
    Guide,
    /// An exercise's target.
    Goal,
    /// A lone module's free rotation point Q.
    Free,
    /// The instantaneous centre of rotation, or that it is at infinity.
    Icr,
    /// The floor's x and y axes.
    Axis,
    /// A metre mark on an axis.
    Metre,
}

impl LabelKind {
    /// The text size in points (pixels at a scale of 1).
    pub fn points(self) -> f32 {
        match self {
            Self::Module | Self::Axis => 17.0,
            Self::Zone | Self::Guide | Self::Goal | Self::Free | Self::Icr => 15.0,
            Self::Metre => 13.0,
        }
    }
}

/// A label at a world point (mm), centred on it on screen.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    pub text: String,
    pub at: DVec3,
    pub kind: LabelKind,
    pub paint: Paint,
    /// Its own halo, for a label on a part of its own colour (a module's type on its
    /// deck); otherwise the theme's.
    pub halo: Option<Paint>,
}

/// Every fixed text the scene draws; metre marks are `metres(n)`, a guide's offset
/// `millimetres(x)` and module types `ModuleType::name`.
pub mod texts {
    pub const CAPTURE: &str = "CAPTURE";
    pub const IN_CAPTURE: &str = "IN CAPTURE";
    pub const ICR: &str = "ICR";
    pub const ICR_AT_INFINITY: &str = "ICR AT INFINITY";
    pub const Q_FREE: &str = "Q FREE";
    pub const X_AXIS: &str = "x";
    pub const Y_AXIS: &str = "y";
    pub const GOAL: &str = "GOAL";
    pub const FIXED: [&str; 8] = [
        CAPTURE,
        IN_CAPTURE,
        ICR,
        ICR_AT_INFINITY,
        Q_FREE,
        X_AXIS,
        Y_AXIS,
        GOAL,
    ];

    /// A metre mark: "-3m".
    pub fn metres(n: i64) -> String {
        format!("{n}m")
    }

    /// A guide's offset: "30 mm", to the nearest mm (a tenth would be lost at a
    /// classroom's distance; the refusal message gives it).
    pub fn millimetres(x: f64) -> String {
        format!("{x:.0} mm")
    }
}

/// A label as laid out for one frame, in pixels of the target (y down).
#[derive(Clone, Debug, PartialEq)]
pub struct PlacedLabel {
    pub text: String,
    pub kind: LabelKind,
    /// The box it covers, halo included: min x, min y, max x, max y.
    pub rect: [f32; 4],
    /// The text's and the halo's colours as drawn (sRGB), once a theme has coloured them.
    pub color: [u8; 3],
    pub halo: [u8; 3],
}

impl PlacedLabel {
    pub fn overlaps(&self, other: &Self) -> bool {
        let (a, b) = (self.rect, other.rect);
        a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]
    }
}
