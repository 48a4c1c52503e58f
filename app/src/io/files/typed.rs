//! Where the desktop has no file dialog (a bare X server: no D-Bus session, no
//! portal, no zenity): a small window with a path field, saying so.

use std::path::PathBuf;

use super::dialog::{Ask, AskKind, NO_DIALOG};
use super::disk;

/// Tall enough fields and buttons to hit with a finger on a touch screen.
const ROW_HEIGHT: f32 = 34.0;
const BUTTON_WIDTH: f32 = 96.0;

/// How the path field ended.
#[derive(Debug, PartialEq, Eq)]
pub enum Typed {
    Cancelled,
    Chosen(PathBuf),
}

#[derive(Debug)]
pub struct PathField {
    title: String,
    extension: String,
    text: String,
    /// What stops the path from being used, shown under the field.
    problem: Option<String>,
    /// The existing file the user was told about: OK again replaces it.
    replacing: Option<PathBuf>,
}

impl PathField {
    /// The field starts with `folder`, and for a save the suggested name in it.
    pub fn new(ask: Ask, folder: Option<PathBuf>) -> Self {
        let mut start = folder.unwrap_or_default();
        if ask.kind == AskKind::Save {
            start.push(&ask.file_name);
        } else if !start.as_os_str().is_empty() {
            // Ends in a separator, so that typing goes on with a file name.
            start.push("");
        }
        Self {
            title: ask.title,
            extension: ask.extension,
            text: start.display().to_string(),
            problem: None,
            replacing: None,
        }
    }

    /// Draws the window; `Some` once the user has chosen a path or cancelled.
    pub fn show(&mut self, ctx: &egui::Context, save: bool) -> Option<Typed> {
        let mut open = true;
        let mut confirm = false;
        let mut cancel = false;
        egui::Window::new(self.title.as_str())
            .id(egui::Id::unique("omnimod_path_field"))
            .collapsible(false)
            .resizable(false)
            .pivot(egui::Align2::CENTER_CENTER)
            .default_pos(ctx.content_rect().center())
            .open(&mut open)
            .show(ctx, |ui| {
                ui.label(format!(
                    "{}{}.",
                    first_upper(NO_DIALOG),
                    hint(&self.extension)
                ));
                let field = ui.add(
                    egui::TextEdit::singleline(&mut self.text)
                        .desired_width(480.0)
                        .min_size(egui::vec2(0.0, ROW_HEIGHT))
                        .align(egui::Align2::LEFT_CENTER),
                );
                if field.changed() {
                    self.replacing = None;
                }
                if field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
                    confirm = true;
                }
                if let Some(problem) = &self.problem {
                    ui.colored_label(ui.visuals().error_fg_color, problem);
                }
                ui.horizontal(|ui| {
                    let size = egui::vec2(BUTTON_WIDTH, ROW_HEIGHT);
                    let label = match (save, self.replacing.is_some()) {
                        (false, _) => "Open",
                        (true, false) => "Save",
                        (true, true) => "Replace",
                    };
                    confirm |= ui.add(egui::Button::new(label).min_size(size)).clicked();
                    cancel |= ui.add(egui::Button::new("Cancel").min_size(size)).clicked();
                });
            });
        // Consumed, so that the app under the window does not act on it too.
        cancel |= ctx.input_mut(|i| i.consume_key(egui::Modifiers::NONE, egui::Key::Escape));
        if cancel || !open {
            return Some(Typed::Cancelled);
        }
        if confirm {
            return self.confirm(save).map(Typed::Chosen);
        }
        None
    }

    /// The path to use, or `None` with the problem shown.
    fn confirm(&mut self, save: bool) -> Option<PathBuf> {
        let text = self.text.trim();
        if text.is_empty() {
            self.problem = Some("type the path of a file".to_owned());
            return None;
        }
        let mut path = PathBuf::from(text);
        if path.is_dir() {
            self.problem = Some(format!("{} is a folder: add a file name", path.display()));
            return None;
        }
        if !save {
            return Some(path);
        }
        path = disk::with_extension(path, &self.extension);
        // Asking before replacing: the student's last hour of work may be in there.
        if path.exists() && self.replacing.as_ref() != Some(&path) {
            self.problem = Some(format!(
                "{} already exists; press Replace to write over it.",
                disk::display_name(&path)
            ));
            self.replacing = Some(path);
            return None;
        }
        Some(path)
    }
}

fn hint(extension: &str) -> String {
    if extension.is_empty() {
        String::new()
    } else {
        format!(" (a .{extension} file)")
    }
}

fn first_upper(s: &str) -> String {
    let mut chars = s.chars();
    chars
        .next()
        .map(|c| c.to_uppercase().chain(chars).collect())
        .unwrap_or_default()
}
