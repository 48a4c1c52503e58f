//! Putting the settings into effect in egui (theme, scale, touch targets), and the
//! View menu that edits them.

use crate::state::settings::{SCALE_RANGE, Settings, Theme};

/// Puts the settings into effect; out-of-range values are brought back into range.
pub fn apply(settings: Settings, ctx: &egui::Context) {
    let Settings {
        theme,
        scale,
        touch,
    } = settings.checked();
    if (ctx.zoom_factor() - scale).abs() > 1e-3 {
        ctx.set_zoom_factor(scale);
    }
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

/// The View menu's items; the edited settings when one changed.
pub fn menu(ui: &mut egui::Ui, settings: Settings) -> Option<Settings> {
    let mut s = settings;
    ui.label("Theme");
    ui.radio_value(&mut s.theme, Theme::Dark, "Dark");
    ui.radio_value(&mut s.theme, Theme::Light, "Light");
    ui.radio_value(
        &mut s.theme,
        Theme::HighContrast,
        "High contrast (projector)",
    );
    ui.separator();
    ui.label("UI scale");
    ui.add(
        egui::Slider::new(&mut s.scale, SCALE_RANGE)
            .step_by(0.05)
            .suffix("×"),
    );
    ui.checkbox(&mut s.touch, "Large touch targets (tablet)");
    (s != settings).then_some(s)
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
