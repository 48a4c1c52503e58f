//! The "Export as exercise" window: the robot's start and the routine become an
//! exercise, saved as a file or copied as a link.

use egui::Ui;

use super::view::View;
use crate::command::Command;
use crate::state::AppState;
use crate::state::exercises::export;

/// The exercise's title, while the window is open.
#[derive(Debug, Default)]
pub struct ExportExercisePanel {
    title: Option<String>,
}

impl ExportExercisePanel {
    pub fn open(&mut self) {
        self.title.get_or_insert_with(|| "My exercise".to_owned());
    }
}

impl View for ExportExercisePanel {
    fn ui(&mut self, ui: &mut Ui, _state: &AppState, commands: &mut Vec<Command>) {
        let Some(title) = &mut self.title else {
            return;
        };
        let mut open = true;
        egui::Window::new("Export as exercise")
            .open(&mut open)
            .collapsible(false)
            .show(ui.ctx(), |ui| {
                ui.label(format!(
                    "The robot's start and this routine become an exercise: \"{}\", within {} mm and {}°.",
                    export::TASK,
                    export::POSITION_MM,
                    export::HEADING_DEG
                ));
                ui.horizontal(|ui| {
                    ui.label("Title:");
                    ui.add(
                        egui::TextEdit::singleline(title)
                            .desired_width(260.0)
                            .char_limit(200),
                    );
                });
                ui.horizontal(|ui| {
                    if ui.button("Save file...").clicked() {
                        commands.push(Command::SaveExercise {
                            title: title.clone(),
                        });
                    }
                    let copy = ui
                        .button("Copy link")
                        .on_hover_text("A link that opens this exercise (#exercise=...)")
                        .clicked();
                    if copy {
                        commands.push(Command::CopyExerciseLink {
                            title: title.clone(),
                        });
                    }
                });
            });
        if !open {
            self.title = None;
        }
    }
}
