//! The menu bar: files, links and exports, the view settings, and the notice line.

use egui::Ui;

use super::view::View;
use crate::command::Command;
use crate::state::{AppState, Notice};
use crate::widgets::palette::Palette;
use crate::widgets::settings;

#[derive(Debug, Default)]
pub struct MenuPanel {
    /// The notice's technical detail is open.
    details: bool,
}

impl View for MenuPanel {
    fn ui(&mut self, ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
        shortcuts(ui.ctx(), commands);
        egui::MenuBar::new().ui(ui, |ui| {
            ui.menu_button("File", |ui| file_menu(ui, commands));
            ui.menu_button("View", |ui| {
                if let Some(s) = settings::menu(ui, state.settings()) {
                    commands.push(Command::SetSettings(s));
                }
            });
            history_buttons(ui, state, commands);
            ui.separator();
            match state.notice() {
                Some(notice) => self.notice(ui, notice, commands),
                None => self.details = false,
            }
        });
    }
}

impl MenuPanel {
    fn notice(&mut self, ui: &mut Ui, notice: &Notice, commands: &mut Vec<Command>) {
        let colour = if notice.error {
            Palette::current(ui.ctx()).over_limit
        } else {
            ui.visuals().text_color()
        };
        ui.colored_label(colour, &notice.text);
        if notice.undo && ui.small_button("Undo").clicked() {
            commands.push(Command::Undo);
        }
        if let Some(details) = &notice.details {
            ui.toggle_value(&mut self.details, "details")
                .on_hover_text("What exactly could not be read");
            if self.details {
                ui.label(egui::RichText::new(details).weak());
            }
        }
        if ui
            .small_button("Dismiss")
            .on_hover_text("Dismiss")
            .clicked()
        {
            commands.push(Command::DismissNotice);
        }
    }
}

/// Undo and Redo, each saying what it would undo.
fn history_buttons(ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
    let undo = ui
        .add_enabled(state.undo_label().is_some(), egui::Button::new("Undo"))
        .on_hover_text(match state.undo_label() {
            Some(what) => format!("Undo: {what} (Ctrl+Z)"),
            None => "Nothing to undo".to_owned(),
        })
        .on_disabled_hover_text("Nothing to undo");
    if undo.clicked() {
        commands.push(Command::Undo);
    }
    let redo = ui
        .add_enabled(state.redo_label().is_some(), egui::Button::new("Redo"))
        .on_hover_text(match state.redo_label() {
            Some(what) => format!("Redo: {what} (Ctrl+Shift+Z)"),
            None => "Nothing to redo".to_owned(),
        })
        .on_disabled_hover_text("Nothing to redo");
    if redo.clicked() {
        commands.push(Command::Redo);
    }
}

/// Ctrl+Z undoes and Ctrl+Shift+Z (or Ctrl+Y) redoes, unless a text field has the
/// keyboard: there they undo the typing, as in any text box.
fn shortcuts(ctx: &egui::Context, commands: &mut Vec<Command>) {
    if ctx.egui_wants_keyboard_input() {
        return;
    }
    use egui::{Key, KeyboardShortcut, Modifiers};
    let redo = KeyboardShortcut::new(Modifiers::COMMAND | Modifiers::SHIFT, Key::Z);
    let redo_y = KeyboardShortcut::new(Modifiers::COMMAND, Key::Y);
    let undo = KeyboardShortcut::new(Modifiers::COMMAND, Key::Z);
    ctx.input_mut(|i| {
        // The longer shortcut first: Ctrl+Z would also match Ctrl+Shift+Z.
        if i.consume_shortcut(&redo) || i.consume_shortcut(&redo_y) {
            commands.push(Command::Redo);
        } else if i.consume_shortcut(&undo) {
            commands.push(Command::Undo);
        }
    });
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
        "Open the module designer…",
        Some(
            "Place wheels of any kind and angle on a module of your own, and save it to the palette",
        ),
        Command::ShowDesigner,
    );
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
