//! The "Robot" section: the chain front to rear and the edits it allows.

use egui::{Button, Color32, RichText, Stroke, Ui};
use omnimod_sim::{MAX_MODULES, ModuleType};

use crate::palette;
use crate::robot::{ChainEdit, End, Robot};

/// Shows the chain; `selected` is the module the swap and remove buttons act on.
pub fn show(ui: &mut Ui, robot: &Robot, selected: &mut usize) -> Option<ChainEdit> {
    let modules = robot.modules();
    let n = modules.len();
    *selected = (*selected).min(n.saturating_sub(1));
    let mut edit = None;

    ui.label(format!(
        "{n} module{} and {} Mecanum wheels, front (M1) to rear:",
        if n == 1 { "" } else { "s" },
        2 * n
    ));
    ui.horizontal_wrapped(|ui| {
        for (k, ty) in modules.iter().enumerate() {
            // The type's colour fills the button (as in the top view); the
            // selection is the outline, so the colour is never lost.
            let outline = if *selected == k {
                Stroke::new(2.5, ui.visuals().strong_text_color())
            } else {
                Stroke::NONE
            };
            let text = RichText::new(ty.name()).strong().color(Color32::WHITE);
            let button = ui
                .add(Button::new(text).fill(palette::module(*ty)).stroke(outline))
                .on_hover_text(format!("M{}: module {ty}", k + 1));
            if button.clicked() {
                *selected = k;
            }
        }
    });

    let ty = modules.get(*selected).copied().unwrap_or(ModuleType::I);
    ui.horizontal(|ui| {
        ui.label(format!("M{} (type {ty}):", *selected + 1));
        let swap = format!("Make it {}", ty.mirrored());
        if ui
            .button(swap)
            .on_hover_text("Mirror its rollers: I <-> II")
            .clicked()
        {
            edit = Some(ChainEdit::Swap(*selected));
        }
        let remove = ui
            .add_enabled(n > 1, Button::new("Remove"))
            .on_disabled_hover_text("A chain keeps at least one module");
        if remove.clicked() {
            edit = Some(ChainEdit::Remove(*selected));
        }
    });

    let room = n < MAX_MODULES;
    egui::Grid::new("chain_add").num_columns(2).show(ui, |ui| {
        for end in [End::Front, End::Rear] {
            for ty in [ModuleType::I, ModuleType::II] {
                let at = if end == End::Front { "front" } else { "rear" };
                let add = ui
                    .add_enabled(room, Button::new(format!("Add {ty} at {at}")))
                    .on_disabled_hover_text(format!("A chain has at most {MAX_MODULES} modules"));
                if add.clicked() {
                    edit = Some(ChainEdit::Add(end, ty));
                }
            }
            ui.end_row();
        }
    });
    edit
}
