//! The menu bar: files, links and exports, the view settings, and the notice line.

use egui::Ui;

use super::view::View;
use crate::command::Command;
use crate::state::AppState;
use crate::widgets::palette::Palette;
use crate::widgets::settings;

#[derive(Debug, Default)]
pub struct MenuPanel;

impl View for MenuPanel {
    fn ui(&mut self, ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
        egui::MenuBar::new().ui(ui, |ui| {
            ui.menu_button("File", |ui| file_menu(ui, commands));
            ui.menu_button("View", |ui| {
                if let Some(s) = settings::menu(ui, state.settings()) {
                    commands.push(Command::SetSettings(s));
                }
            });
            if let Some(notice) = state.notice() {
                let colour = if notice.error {
                    Palette::current(ui.ctx()).over_limit
                } else {
                    ui.visuals().text_color()
                };
                ui.colored_label(colour, &notice.text);
                if ui
                    .small_button("Dismiss")
                    .on_hover_text("Dismiss")
                    .clicked()
                {
                    commands.push(Command::DismissNotice);
                }
            }
        });
    }
}

fn file_menu(ui: &mut Ui, commands: &mut Vec<Command>) {
    let mut item = |ui: &mut Ui, text: &str, hover: Option<&str>, command: Command| {
        let button = ui.button(text);
        let button = match hover {
            Some(h) => button.on_hover_text(h),
            None => button,
        };
        if button.clicked() {
            commands.push(command);
        }
    };
    item(ui, "Open scenario…", None, Command::OpenScenarioFile);
    item(ui, "Save scenario…", None, Command::SaveScenarioFile);
    ui.separator();
    item(
        ui,
        "Open exercise…",
        Some("An exercise file from a teacher: it opens in the Exercises tab"),
        Command::OpenExerciseFile,
    );
    item(
        ui,
        "Export as exercise…",
        Some(
            "For teachers: the robot's start and this routine become an exercise \
             to save or share as a link",
        ),
        Command::ShowExportExercise,
    );
    ui.separator();
    item(ui, "Export run as CSV…", None, Command::ExportCsv);
    item(ui, "Export view as PNG…", None, Command::ExportPng);
    ui.separator();
    item(
        ui,
        "Copy link",
        Some("A link that opens this robot and routine"),
        Command::CopyLink,
    );
    item(ui, "Open link…", None, Command::ShowOpenLink);
}
