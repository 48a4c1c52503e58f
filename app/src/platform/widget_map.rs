//! Where each control is, by its accessible name: the browser test clicks "Lone II" or
//! "Play" as a person would, finding them the way a screen reader and `egui_kittest`
//! do, from the AccessKit tree egui builds every frame. Only a page opened with `?e2e`
//! builds it; nothing reads it back into the app.

use std::sync::{Arc, Mutex};

use egui::accesskit::Role;
use serde_json::json;

/// The latest map, as JSON: `[[role, name, x, y, width, height, enabled], ...]` in CSS
/// pixels from the canvas's top left.
#[derive(Clone, Debug, Default)]
pub struct WidgetMap(Arc<Mutex<String>>);

impl WidgetMap {
    /// Turns AccessKit on and keeps the map up to date from the next frame on.
    pub fn install(&self, ctx: &egui::Context) {
        ctx.enable_accesskit();
        ctx.add_plugin(MapPlugin(Arc::clone(&self.0)));
    }

    pub fn latest(&self) -> String {
        self.0.lock().map(|s| s.clone()).unwrap_or_default()
    }
}

struct MapPlugin(Arc<Mutex<String>>);

impl egui::Plugin for MapPlugin {
    fn debug_name(&self) -> &'static str {
        "omnimod widget map"
    }

    fn output_hook(&mut self, ctx: &egui::Context, output: &mut egui::FullOutput) {
        let Some(update) = &output.platform_output.accesskit_update else {
            return;
        };
        // Node bounds are in points; the page's pixels are points times the zoom.
        let zoom = f64::from(ctx.zoom_factor());
        // A field named by the label beside it (`labelled_by`, as "Your answer" is) has no
        // label of its own: it goes by that label's text, as a screen reader reads it.
        let texts: std::collections::HashMap<_, _> = update
            .nodes
            .iter()
            .filter_map(|(id, node)| Some((*id, node.label().or(node.value())?)))
            .collect();
        let controls: Vec<_> = update
            .nodes
            .iter()
            .filter(|(_, node)| actionable(node.role()))
            .filter_map(|(_, node)| {
                let by = || {
                    node.labelled_by()
                        .iter()
                        .find_map(|id| texts.get(id).copied())
                };
                let name = node.label().filter(|l| !l.is_empty()).or_else(by)?;
                let b = node.bounds()?;
                Some(json!([
                    format!("{:?}", node.role()),
                    name,
                    b.x0 * zoom,
                    b.y0 * zoom,
                    (b.x1 - b.x0) * zoom,
                    (b.y1 - b.y0) * zoom,
                    !node.is_disabled(),
                ]))
            })
            .collect();
        if let Ok(mut latest) = self.0.lock() {
            *latest = serde_json::Value::Array(controls).to_string();
        }
    }
}

fn actionable(role: Role) -> bool {
    matches!(
        role,
        Role::Button
            | Role::CheckBox
            | Role::RadioButton
            | Role::ComboBox
            | Role::TextInput
            | Role::MultilineTextInput
            | Role::SpinButton
            | Role::Slider
            | Role::Tab
            | Role::Link
            | Role::MenuItem
            | Role::Switch
            // A collapsing header, such as the physics panel's, opens on a click.
            | Role::DisclosureTriangle
    )
}

#[allow(clippy::unwrap_used)]
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_map_names_each_button_where_it_is() {
        let map = WidgetMap::default();
        let ctx = egui::Context::default();
        map.install(&ctx);
        let mut at = egui::Rect::NOTHING;
        for _ in 0..2 {
            let mut out = ctx.run_ui(egui::RawInput::default(), |ui| {
                at = ui.button("Lone II").rect;
                ui.label("not a control");
                let label = ui.label("Your answer");
                ui.text_edit_singleline(&mut String::new())
                    .labelled_by(label.id);
                egui::CollapsingHeader::new("Physics: model and parameters")
                    .show(ui, |ui| ui.label("inside"));
            });
            // No renderer takes the font atlas here.
            out.textures_delta.clear();
        }
        let controls: serde_json::Value = serde_json::from_str(&map.latest()).unwrap();
        let controls = controls.as_array().unwrap();
        assert_eq!(controls.len(), 3, "{controls:?}");
        let named = |role: &str| {
            controls
                .iter()
                .find(|c| c[0].as_str() == Some(role))
                .and_then(|c| c[1].as_str())
        };
        assert_eq!(
            named("TextInput"),
            Some("Your answer"),
            "a field goes by the label that names it"
        );
        assert_eq!(named("Button"), Some("Lone II"));
        assert_eq!(
            named("DisclosureTriangle"),
            Some("Physics: model and parameters")
        );
        let c = controls
            .iter()
            .find(|c| c[0].as_str() == Some("Button"))
            .unwrap();
        assert!((c[2].as_f64().unwrap() - f64::from(at.min.x)).abs() < 1e-3);
        assert!((c[5].as_f64().unwrap() - f64::from(at.height())).abs() < 1e-3);
    }
}
