//! How the app looks: a theme (light, dark, or high contrast for projectors), a UI
//! scale, and larger touch targets for tablets.

use serde::{Deserialize, Serialize};

pub const SCALE_RANGE: std::ops::RangeInclusive<f32> = 0.75..=2.5;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Theme {
    #[default]
    Dark,
    Light,
    /// White on black with thick outlines: readable on a washed-out projector.
    HighContrast,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Settings {
    pub theme: Theme,
    pub scale: f32,
    pub touch: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            theme: Theme::Dark,
            scale: 1.0,
            touch: false,
        }
    }
}

impl Settings {
    /// The settings with an out-of-range or non-number scale brought back into range.
    #[must_use]
    pub fn checked(self) -> Self {
        let scale = if self.scale.is_finite() {
            self.scale.clamp(*SCALE_RANGE.start(), *SCALE_RANGE.end())
        } else {
            1.0
        };
        Self { scale, ..self }
    }
}
