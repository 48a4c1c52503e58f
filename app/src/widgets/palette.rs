//! Colours shared by the panels and the top view, so a module type looks the
//! same everywhere, and each theme's text colours, chosen to be readable on its
//! panels: WCAG contrast of at least 4.5:1 for the dark and light themes and 7:1 for
//! the high-contrast one (a projector washes colours out).

use egui::Color32;
use omnimod_sim::{ModuleKind, ModuleType};

use crate::state::settings::Theme;

/// A module's fill (the robot panel's chips, under white text): the paper's type I
/// blue, II orange, any other design green.
pub fn module(kind: &ModuleKind) -> Color32 {
    match kind.paper() {
        Some(ModuleType::I) => Color32::from_rgb(70, 130, 200),
        Some(ModuleType::II) => Color32::from_rgb(225, 140, 45),
        None => Color32::from_rgb(50, 140, 95),
    }
}

/// A module type's chip in the robot panel: its fill, lighter in the high-contrast
/// theme so that dark ink on it reaches 7:1, and the ink (black or white, whichever
/// reads better on it).
pub fn module_chip(kind: &ModuleKind, theme: Theme) -> (Color32, Color32) {
    let fill = match (theme, kind.paper()) {
        (Theme::HighContrast, Some(ModuleType::I)) => Color32::from_rgb(125, 175, 240),
        (Theme::HighContrast, Some(ModuleType::II)) => Color32::from_rgb(245, 170, 80),
        (Theme::HighContrast, None) => Color32::from_rgb(110, 215, 150),
        _ => module(kind),
    };
    (fill, ink_on(fill))
}

/// Black or white, whichever contrasts more with `fill`.
pub fn ink_on(fill: Color32) -> Color32 {
    if contrast(Color32::BLACK, fill) >= contrast(Color32::WHITE, fill) {
        Color32::BLACK
    } else {
        Color32::WHITE
    }
}

/// One theme's colours. Every field but `panel` is a text colour read on `panel`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Palette {
    pub panel: Color32,
    pub text: Color32,
    /// Secondary text (hints, disabled words); still readable, only quieter.
    pub weak: Color32,
    pub strong: Color32,
    /// A type I module's name ("M1 L" in the Jacobian's table).
    pub module_i: Color32,
    pub module_ii: Color32,
    /// A module of any other design.
    pub module_design: Color32,
    /// A check that passed.
    pub passed: Color32,
    /// Errors and wheels asked to spin faster than the motors can.
    pub over_limit: Color32,
    pub warning: Color32,
    pub link: Color32,
}

const DARK: Palette = Palette {
    panel: Color32::from_gray(27),
    text: Color32::from_gray(140),
    weak: Color32::from_gray(132),
    strong: Color32::WHITE,
    module_i: Color32::from_rgb(110, 165, 235),
    module_ii: Color32::from_rgb(235, 155, 70),
    module_design: Color32::from_rgb(100, 200, 140),
    passed: Color32::from_rgb(80, 190, 110),
    over_limit: Color32::from_rgb(255, 110, 100),
    warning: Color32::from_rgb(255, 160, 40),
    link: Color32::from_rgb(90, 170, 255),
};

const LIGHT: Palette = Palette {
    panel: Color32::from_gray(248),
    text: Color32::from_gray(80),
    weak: Color32::from_gray(105),
    strong: Color32::BLACK,
    module_i: Color32::from_rgb(30, 90, 170),
    module_ii: Color32::from_rgb(160, 80, 0),
    module_design: Color32::from_rgb(20, 110, 60),
    passed: Color32::from_rgb(20, 120, 50),
    over_limit: Color32::from_rgb(190, 30, 30),
    warning: Color32::from_rgb(160, 70, 0),
    link: Color32::from_rgb(0, 95, 190),
};

const HIGH_CONTRAST: Palette = Palette {
    panel: Color32::BLACK,
    text: Color32::WHITE,
    weak: Color32::from_gray(200),
    strong: Color32::WHITE,
    module_i: Color32::from_rgb(130, 190, 255),
    module_ii: Color32::from_rgb(255, 180, 90),
    module_design: Color32::from_rgb(120, 230, 160),
    passed: Color32::from_rgb(90, 230, 120),
    over_limit: Color32::from_rgb(255, 130, 130),
    warning: Color32::from_rgb(255, 200, 80),
    link: Color32::from_rgb(130, 200, 255),
};

impl Palette {
    pub fn of(theme: Theme) -> &'static Self {
        match theme {
            Theme::Dark => &DARK,
            Theme::Light => &LIGHT,
            Theme::HighContrast => &HIGH_CONTRAST,
        }
    }

    /// The palette of the theme in effect (the settings put it into egui's memory).
    pub fn current(ctx: &egui::Context) -> &'static Self {
        Self::of(theme(ctx))
    }

    /// A module type's name written on the panel.
    pub fn module_text(&self, kind: &ModuleKind) -> Color32 {
        match kind.paper() {
            Some(ModuleType::I) => self.module_i,
            Some(ModuleType::II) => self.module_ii,
            None => self.module_design,
        }
    }

    /// The text colours with their names, for checking them against `panel`.
    pub fn texts(&self) -> [(&'static str, Color32); 10] {
        [
            ("text", self.text),
            ("weak", self.weak),
            ("strong", self.strong),
            ("module I", self.module_i),
            ("module II", self.module_ii),
            ("module of another design", self.module_design),
            ("passed", self.passed),
            ("over limit", self.over_limit),
            ("warning", self.warning),
            ("link", self.link),
        ]
    }

    /// The line and key colour of the `k`-th series of a plot: hues a golden angle
    /// apart, so neighbours differ however many lines there are, bright enough for
    /// the theme's background.
    pub fn series(&self, k: usize) -> Color32 {
        let hue = (k as f32 * 0.618_034).fract();
        let value = if self.panel.r() > 128 { 0.6 } else { 0.95 };
        egui::ecolor::Hsva::new(hue, 0.7, value, 1.0).into()
    }
}

fn theme_id() -> egui::Id {
    egui::Id::unique("omnimod_theme")
}

/// Remembers the theme in egui's memory, where every panel's `ui` can find it.
pub fn set_theme(ctx: &egui::Context, theme: Theme) {
    ctx.data_mut(|d| d.insert_temp(theme_id(), theme));
}

pub fn theme(ctx: &egui::Context) -> Theme {
    ctx.data(|d| d.get_temp(theme_id())).unwrap_or_else(|| {
        if ctx.global_style().visuals.dark_mode {
            Theme::Dark
        } else {
            Theme::Light
        }
    })
}

/// WCAG 2's contrast ratio of two opaque colours, from 1 (same) to 21 (black on white).
pub fn contrast(a: Color32, b: Color32) -> f32 {
    fn luminance(c: Color32) -> f32 {
        let lin = |v: u8| {
            let v = f32::from(v) / 255.0;
            if v <= 0.040_45 {
                v / 12.92
            } else {
                ((v + 0.055) / 1.055).powf(2.4)
            }
        };
        0.2126 * lin(c.r()) + 0.7152 * lin(c.g()) + 0.0722 * lin(c.b())
    }
    let (la, lb) = (luminance(a), luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

/// What each theme's text must reach against its panels.
pub fn required_contrast(theme: Theme) -> f32 {
    match theme {
        Theme::HighContrast => 7.0,
        Theme::Dark | Theme::Light => 4.5,
    }
}
