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
    /// Puts the settings into effect; out-of-range values are brought back into range.
    pub fn apply(&mut self, ctx: &egui::Context) {
        if !self.scale.is_finite() {
            self.scale = 1.0;
        }
        self.scale = self.scale.clamp(*SCALE_RANGE.start(), *SCALE_RANGE.end());
        if (ctx.zoom_factor() - self.scale).abs() > 1e-3 {
            ctx.set_zoom_factor(self.scale);
        }
        let theme = self.theme;
        let touch = self.touch;
        ctx.all_styles_mut(|style| {
            style.visuals = visuals(theme);
            let s = &mut style.spacing;
            if touch {
                // About 9 mm targets on a tablet at the default scale.
                s.interact_size.y = 40.0;
                s.button_padding = egui::vec2(12.0, 8.0);
                s.item_spacing = egui::vec2(10.0, 10.0);
                s.slider_width = 180.0;
            } else {
                let d = egui::Style::default().spacing;
                s.interact_size = d.interact_size;
                s.button_padding = d.button_padding;
                s.item_spacing = d.item_spacing;
                s.slider_width = d.slider_width;
            }
        });
    }

    pub fn menu(&mut self, ui: &mut egui::Ui) {
        ui.label("Theme");
        ui.radio_value(&mut self.theme, Theme::Dark, "Dark");
        ui.radio_value(&mut self.theme, Theme::Light, "Light");
        ui.radio_value(
            &mut self.theme,
            Theme::HighContrast,
            "High contrast (projector)",
        );
        ui.separator();
        ui.label("UI scale");
        ui.add(
            egui::Slider::new(&mut self.scale, SCALE_RANGE)
                .step_by(0.05)
                .suffix("×"),
        );
        ui.checkbox(&mut self.touch, "Large touch targets (tablet)");
    }
}

fn visuals(theme: Theme) -> egui::Visuals {
    match theme {
        Theme::Dark => egui::Visuals::dark(),
        Theme::Light => egui::Visuals::light(),
        Theme::HighContrast => {
            let mut v = egui::Visuals::dark();
            v.override_text_color = Some(egui::Color32::WHITE);
            v.panel_fill = egui::Color32::BLACK;
            v.window_fill = egui::Color32::BLACK;
            v.extreme_bg_color = egui::Color32::BLACK;
            let bright = egui::Stroke::new(2.0, egui::Color32::WHITE);
            for w in [
                &mut v.widgets.noninteractive,
                &mut v.widgets.inactive,
                &mut v.widgets.hovered,
                &mut v.widgets.active,
                &mut v.widgets.open,
            ] {
                w.bg_stroke = bright;
                w.fg_stroke = bright;
            }
            v.widgets.inactive.bg_fill = egui::Color32::from_gray(25);
            v.widgets.hovered.bg_fill = egui::Color32::from_rgb(0, 70, 140);
            v.selection.bg_fill = egui::Color32::from_rgb(0, 90, 200);
            v
        }
    }
}
