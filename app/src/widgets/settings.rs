//! Putting the settings into effect in egui (theme, scale, touch targets), and the
//! View menu that edits them.

use super::palette::{self, Palette};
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
    palette::set_theme(ctx, theme);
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

/// egui's look for `theme`, its text in the palette's readable colours.
pub fn visuals(theme: Theme) -> egui::Visuals {
    let mut v = base_visuals(theme);
    let p = Palette::of(theme);
    v.panel_fill = p.panel;
    v.widgets.noninteractive.fg_stroke.color = p.text;
    v.weak_text_color = Some(p.weak);
    v.hyperlink_color = p.link;
    v.warn_fg_color = p.warning;
    v.error_fg_color = p.over_limit;
    v
}

fn base_visuals(theme: Theme) -> egui::Visuals {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_module_chips_white_text_was_dim_on_orange() {
        // White on the orange fill was 2.6:1, on the blue 4.0:1.
        for theme in [Theme::Dark, Theme::Light, Theme::HighContrast] {
            for ty in [omnimod_sim::ModuleType::I, omnimod_sim::ModuleType::II] {
                let (fill, ink) = palette::module_chip(&ty.into(), theme);
                let ratio = palette::contrast(ink, fill);
                assert!(
                    ratio >= palette::required_contrast(theme),
                    "{theme:?} {ty}: {ratio:.2}"
                );
            }
        }
    }

    #[test]
    fn high_contrast_text_was_dim_on_black() {
        for theme in [Theme::Dark, Theme::Light, Theme::HighContrast] {
            let p = Palette::of(theme);
            let v = visuals(theme);
            let need = palette::required_contrast(theme);
            // egui's own text colours, as the widgets read them, and the palette's.
            let mut texts = vec![
                ("egui text", v.text_color()),
                ("egui weak", v.weak_text_color()),
                ("egui strong", v.strong_text_color()),
                ("egui warning", v.warn_fg_color),
                ("egui error", v.error_fg_color),
                ("egui link", v.hyperlink_color),
            ];
            texts.extend(p.texts());
            for background in [v.panel_fill, v.window_fill] {
                for (name, colour) in &texts {
                    let ratio = palette::contrast(*colour, background);
                    assert!(
                        ratio >= need,
                        "{theme:?}: {name} {colour:?} on {background:?} is {ratio:.2}:1, under {need}:1"
                    );
                }
            }
        }
    }

    #[test]
    fn contrast_follows_wcag() {
        let ratio = palette::contrast(egui::Color32::BLACK, egui::Color32::WHITE);
        assert!((ratio - 21.0).abs() < 0.01, "{ratio}");
        assert!((palette::contrast(egui::Color32::RED, egui::Color32::RED) - 1.0).abs() < 1e-6);
        // #767676 on white is the lightest grey that passes 4.5:1.
        let grey = palette::contrast(egui::Color32::from_gray(0x76), egui::Color32::WHITE);
        assert!((grey - 4.54).abs() < 0.01, "{grey}");
    }
}
