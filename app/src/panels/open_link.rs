//! The "Open link" window: paste a link someone shared; the shell opens it.

use egui::Ui;

use super::view::View;
use crate::command::Command;
use crate::state::AppState;

/// The link being typed, while the window is open.
#[derive(Debug, Default)]
pub struct OpenLinkPanel {
    text: Option<String>,
}

impl OpenLinkPanel {
    pub fn open(&mut self) {
        self.text.get_or_insert_with(String::new);
    }
}

impl View for OpenLinkPanel {
    fn ui(&mut self, ui: &mut Ui, _state: &AppState, commands: &mut Vec<Command>) {
        let Some(text) = &mut self.text else {
            return;
        };
        let mut open = true;
        let mut go = false;
        egui::Window::new("Open link")
            .open(&mut open)
            .collapsible(false)
            .show(ui.ctx(), |ui| {
                ui.label("Paste a link someone shared:");
                ui.add(
                    egui::TextEdit::singleline(text)
                        .desired_width(360.0)
                        .char_limit(omnimod_sim::limits::FILE_BYTES * 2),
                );
                go = ui.button("Open").clicked();
            });
        if go {
            if let Some(text) = self.text.take() {
                commands.push(Command::OpenLink(text));
            }
        } else if !open {
            self.text = None;
        }
    }
}
