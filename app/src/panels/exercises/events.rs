//! The editor of the docking events a student adds to an attempt: only the kinds
//! the exercise allows are offered.

use egui::{Button, DragValue, Role, Ui};
use omnimod_sim::limits;

use crate::state::exercises::events::{EventKind, EventRow, MAX_EVENT_ROWS};

pub(super) fn events(ui: &mut Ui, events: &mut Vec<EventRow>, kinds: &[EventKind], modules: usize) {
    let Some(&first) = kinds.first() else {
        return;
    };
    ui.add_space(4.0);
    ui.strong("Docking events");
    ui.label(
        "Modules are numbered from 0: the start robot's, front to rear, then each other robot's.",
    );
    let top = modules.saturating_sub(1);
    let mut remove = None;
    for (i, e) in events.iter_mut().enumerate() {
        ui.push_id(("event", i), |ui| {
            ui.horizontal_wrapped(|ui| {
                let n = i + 1;
                let kind = egui::ComboBox::from_id_salt("kind")
                    .selected_text(e.kind.label())
                    .show_ui(ui, |ui| {
                        for &k in kinds {
                            ui.selectable_value(&mut e.kind, k, k.label());
                        }
                    });
                named(&kind.response, Role::ComboBox, &format!("event {n} kind"));
                ui.label("at t =");
                let at = ui.add(
                    DragValue::new(&mut e.at)
                        .range(0.0..=limits::ROUTINE_S)
                        .speed(0.1)
                        .suffix(" s"),
                );
                named(&at, Role::SpinButton, &format!("event {n} time (s)"));
                if e.kind == EventKind::Undock {
                    ui.label("after module");
                    let after = ui.add(DragValue::new(&mut e.front).range(0..=top));
                    named(
                        &after,
                        Role::SpinButton,
                        &format!("event {n} undock after module"),
                    );
                } else {
                    ui.label("module");
                    let rear = ui.add(DragValue::new(&mut e.rear).range(0..=top));
                    named(&rear, Role::SpinButton, &format!("event {n} rear module"));
                    ui.label("behind module");
                    let front = ui.add(DragValue::new(&mut e.front).range(0..=top));
                    named(&front, Role::SpinButton, &format!("event {n} front module"));
                }
                if ui.button("Remove").clicked() {
                    remove = Some(i);
                }
            });
        });
    }
    if let Some(i) = remove {
        events.remove(i);
    }
    if ui
        .add_enabled(events.len() < MAX_EVENT_ROWS, Button::new("+ Event"))
        .clicked()
    {
        events.push(EventRow {
            kind: first,
            at: 0.0,
            front: 0,
            rear: 1.min(top),
        });
    }
}

/// A field's name for a screen reader: which event and which number, since the row's
/// short labels ("at t =", "module") do not say.
fn named(response: &egui::Response, role: Role, name: &str) {
    response.widget_info(|| egui::WidgetInfo::labeled(role, true, name));
}
