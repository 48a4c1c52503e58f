//! The desktop's open and save dialog: a small egui window over the app, so
//! that no platform dialog library (and its system dependencies) is needed.

use std::path::{Path, PathBuf};

use super::FileEvent;
use super::disk::{self, Entry, Listing};

/// Tall enough rows and buttons to hit with a finger on a touch screen.
const ROW_HEIGHT: f32 = 34.0;
const BUTTON_WIDTH: f32 = 96.0;

#[derive(Debug, Default)]
pub struct Desktop {
    dialog: Option<Dialog>,
    /// The folder of the last dialog, so that a save lands next to the file just opened.
    last_folder: Option<PathBuf>,
}

impl Desktop {
    pub fn open(&mut self, title: &str, extension: &str) {
        self.dialog = Some(Dialog::new(title, extension, Purpose::Open, &self.folder()));
    }

    pub fn save(&mut self, suggested_name: &str, bytes: Vec<u8>, _mime: &str) {
        let extension = Path::new(suggested_name)
            .extension()
            .map(|e| e.to_string_lossy().into_owned())
            .unwrap_or_default();
        let mut dialog = Dialog::new("Save", &extension, Purpose::Save(bytes), &self.folder());
        dialog.name = suggested_name.to_owned();
        self.dialog = Some(dialog);
    }

    pub fn show(&mut self, ctx: &egui::Context) -> Option<FileEvent> {
        let dialog = self.dialog.as_mut()?;
        let outcome = dialog.show(ctx)?;
        self.last_folder = Some(dialog.folder.clone());
        self.dialog = None;
        match outcome {
            Outcome::Cancelled => None,
            Outcome::Done(event) => Some(event),
        }
    }

    pub fn is_open(&self) -> bool {
        self.dialog.is_some()
    }

    fn folder(&self) -> PathBuf {
        self.last_folder.clone().unwrap_or_else(disk::start_folder)
    }
}

#[derive(Debug)]
enum Purpose {
    Open,
    Save(Vec<u8>),
}

/// How a dialog ended.
enum Outcome {
    Cancelled,
    Done(FileEvent),
}

/// What a click in the window asks for; applied after drawing, when nothing is borrowed.
enum Action {
    Enter(PathBuf),
    Select(String),
    Confirm,
    Cancel,
}

#[derive(Debug)]
struct Dialog {
    title: String,
    extension: String,
    purpose: Purpose,
    folder: PathBuf,
    /// The folder field as typed; Enter goes there.
    folder_text: String,
    listing: Listing,
    name: String,
    /// A problem the user can fix without leaving (a folder that cannot be read, a bad name).
    problem: Option<String>,
    /// The file the user was told exists; OK again replaces it.
    replacing: Option<PathBuf>,
}

impl Dialog {
    fn new(title: &str, extension: &str, purpose: Purpose, folder: &Path) -> Self {
        let mut dialog = Self {
            title: title.to_owned(),
            extension: extension.trim_start_matches('.').to_owned(),
            purpose,
            folder: PathBuf::new(),
            folder_text: String::new(),
            listing: Listing::default(),
            name: String::new(),
            problem: None,
            replacing: None,
        };
        // The remembered folder may have gone since; the working folder is the fallback.
        if !dialog.enter(folder) {
            let start = disk::start_folder();
            if start == folder || !dialog.enter(&start) {
                dialog.folder = disk::clean_folder(folder);
                dialog.folder_text = dialog.folder.display().to_string();
            }
        }
        dialog
    }

    fn is_save(&self) -> bool {
        matches!(self.purpose, Purpose::Save(_))
    }

    /// Lists `folder` and moves there; on failure stays put and says why.
    fn enter(&mut self, folder: &Path) -> bool {
        let folder = disk::clean_folder(folder);
        match disk::list_folder(&folder, &self.extension) {
            Ok(listing) => {
                self.folder_text = folder.display().to_string();
                self.folder = folder;
                self.listing = listing;
                self.problem = None;
                self.replacing = None;
                true
            }
            Err(e) => {
                self.problem = Some(format!("cannot show {}: {e}", folder.display()));
                false
            }
        }
    }

    fn show(&mut self, ctx: &egui::Context) -> Option<Outcome> {
        let mut open = true;
        let mut action = None;
        egui::Window::new(self.title.as_str())
            .id(egui::Id::unique("omnimod_file_dialog"))
            .collapsible(false)
            .resizable(true)
            .default_size([560.0, 460.0])
            .pivot(egui::Align2::CENTER_CENTER)
            .default_pos(ctx.content_rect().center())
            .open(&mut open)
            .show(ctx, |ui| action = self.contents(ui));
        if !open {
            action = Some(Action::Cancel);
        }
        // Consumed, so that the app under the dialog does not act on it too.
        if ctx.input_mut(|i| i.consume_key(egui::Modifiers::NONE, egui::Key::Escape)) {
            action = Some(Action::Cancel);
        }
        match action? {
            Action::Enter(folder) => {
                self.enter(&folder);
                None
            }
            Action::Select(name) => {
                self.name = name;
                self.replacing = None;
                None
            }
            Action::Confirm => self.confirm(),
            Action::Cancel => Some(Outcome::Cancelled),
        }
    }

    fn contents(&mut self, ui: &mut egui::Ui) -> Option<Action> {
        let mut action = None;
        ui.horizontal(|ui| {
            ui.label("Folder");
            let field = ui.add(
                egui::TextEdit::singleline(&mut self.folder_text)
                    .desired_width(ui.available_width()),
            );
            if field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
                action = Some(Action::Enter(PathBuf::from(self.folder_text.trim())));
            }
        });
        ui.separator();
        // The rows below the list need about this much room.
        let list_height = (ui.available_height() - 3.5 * ROW_HEIGHT).max(3.0 * ROW_HEIGHT);
        if let Some(a) = self.list(ui, list_height) {
            action = Some(a);
        }
        if self.listing.truncated {
            ui.weak(format!(
                "Only the first {} entries are shown.",
                disk::MAX_ENTRIES
            ));
        }
        if let Some(problem) = &self.problem {
            ui.colored_label(ui.visuals().error_fg_color, problem);
        }
        ui.horizontal(|ui| {
            ui.label("File name");
            let field = ui.add(
                egui::TextEdit::singleline(&mut self.name)
                    .hint_text(format!("name.{}", self.extension))
                    .desired_width(ui.available_width()),
            );
            if field.changed() {
                self.replacing = None;
            }
            if field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
                action = Some(Action::Confirm);
            }
        });
        ui.horizontal(|ui| {
            let size = egui::vec2(BUTTON_WIDTH, ROW_HEIGHT);
            let confirm = match (self.is_save(), self.replacing.is_some()) {
                (false, _) => "Open",
                (true, false) => "Save",
                (true, true) => "Replace",
            };
            if ui.add(egui::Button::new(confirm).min_size(size)).clicked() {
                action = Some(Action::Confirm);
            }
            if ui.add(egui::Button::new("Cancel").min_size(size)).clicked() {
                action = Some(Action::Cancel);
            }
        });
        action
    }

    /// The parent entry, the folders, then the files: only the visible rows are laid out.
    fn list(&self, ui: &mut egui::Ui, height: f32) -> Option<Action> {
        let parent = self.folder.parent().map(Path::to_path_buf);
        let first_folder = usize::from(parent.is_some());
        let first_file = first_folder + self.listing.folders.len();
        let rows = first_file + self.listing.files.len();
        let mut action = None;
        egui::ScrollArea::vertical()
            .max_height(height)
            .auto_shrink([false, false])
            .show_rows(ui, ROW_HEIGHT, rows.max(1), |ui, range| {
                if rows == 0 {
                    ui.weak(self.empty_note());
                    return;
                }
                let width = ui.available_width();
                for row in range {
                    let (label, selected, on_click, on_double) = if row < first_folder {
                        let Some(parent) = &parent else { continue };
                        let enter = || Action::Enter(parent.clone());
                        ("⬆ Parent folder".to_owned(), false, enter(), enter())
                    } else if let Some(Entry { name, path }) =
                        self.listing.folders.get(row - first_folder)
                    {
                        let enter = || Action::Enter(path.clone());
                        (format!("🗀 {name}"), false, enter(), enter())
                    } else if let Some(Entry { name, .. }) =
                        self.listing.files.get(row - first_file)
                    {
                        let selected = self.name.trim() == name;
                        let pick = Action::Select(name.clone());
                        (format!("🗋 {name}"), selected, pick, Action::Confirm)
                    } else {
                        continue;
                    };
                    let button = egui::Button::selectable(selected, (label, egui::Atom::grow()))
                        .min_size(egui::vec2(width, ROW_HEIGHT - ui.spacing().item_spacing.y));
                    let response = ui.add(button);
                    if response.double_clicked() {
                        action = Some(on_double);
                    } else if response.clicked() {
                        action = Some(on_click);
                    }
                }
            });
        action
    }

    fn empty_note(&self) -> String {
        if self.extension.is_empty() {
            "This folder is empty.".to_owned()
        } else {
            format!("No folders or .{} files here.", self.extension)
        }
    }

    /// OK pressed: a folder's name goes into the folder; a file is read or written.
    fn confirm(&mut self) -> Option<Outcome> {
        let chosen = match disk::file_in(&self.folder, &self.name) {
            Ok(path) => path,
            Err(problem) => {
                self.problem = Some(problem);
                return None;
            }
        };
        if chosen.is_dir() {
            self.enter(&chosen);
            self.name.clear();
            return None;
        }
        let event = match &self.purpose {
            Purpose::Open => match disk::read_text(&chosen) {
                Ok(text) => FileEvent::Opened {
                    name: disk::display_name(&chosen),
                    text,
                },
                Err(message) => FileEvent::Failed(message),
            },
            Purpose::Save(bytes) => {
                let path = match disk::save_path(&self.folder, &self.name, &self.extension) {
                    Ok(path) => path,
                    Err(problem) => {
                        self.problem = Some(problem);
                        return None;
                    }
                };
                // Asking before replacing: the student's last hour of work may be in there.
                if path.exists() && self.replacing.as_ref() != Some(&path) {
                    self.problem = Some(format!(
                        "{} already exists; press Replace to write over it.",
                        disk::display_name(&path)
                    ));
                    self.replacing = Some(path);
                    return None;
                }
                let name = disk::display_name(&path);
                match disk::write_atomic(&path, bytes) {
                    Ok(()) => FileEvent::Saved { name },
                    Err(e) => FileEvent::Failed(format!("cannot save {name}: {e}")),
                }
            }
        };
        Some(Outcome::Done(event))
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use std::fs;

    use omnimod_sim::limits;

    use super::*;
    use crate::files::disk::TempFolder;

    fn frame(
        ctx: &egui::Context,
        events: Vec<egui::Event>,
        dialog: &mut Dialog,
    ) -> Option<Outcome> {
        let input = egui::RawInput {
            events,
            ..Default::default()
        };
        let mut outcome = None;
        let _ = ctx.run_pass(input, |ctx| outcome = dialog.show(ctx));
        outcome
    }

    fn escape() -> egui::Event {
        egui::Event::Key {
            key: egui::Key::Escape,
            physical_key: None,
            pressed: true,
            repeat: false,
            modifiers: egui::Modifiers::NONE,
        }
    }

    fn event(outcome: Option<Outcome>) -> Option<FileEvent> {
        match outcome {
            Some(Outcome::Done(event)) => Some(event),
            Some(Outcome::Cancelled) | None => None,
        }
    }

    #[test]
    fn the_window_draws_and_escape_cancels() {
        let dir = TempFolder::new("draw");
        fs::create_dir(dir.0.join("lessons")).unwrap();
        dir.file("a.json", b"{}");
        let mut dialog = Dialog::new("Open a scenario", "json", Purpose::Open, &dir.0);
        assert_eq!(dialog.listing.count(), 2);
        let ctx = egui::Context::default();
        for _ in 0..3 {
            assert!(frame(&ctx, Vec::new(), &mut dialog).is_none());
        }
        assert!(matches!(
            frame(&ctx, vec![escape()], &mut dialog),
            Some(Outcome::Cancelled)
        ));
    }

    #[test]
    fn opening_reads_the_chosen_file() {
        let dir = TempFolder::new("open");
        dir.file("a.json", "{\"chain\": [\"I\"]}".as_bytes());
        let mut dialog = Dialog::new("Open", ".json", Purpose::Open, &dir.0);
        dialog.name = "a.json".to_owned();
        assert_eq!(
            event(dialog.confirm()),
            Some(FileEvent::Opened {
                name: "a.json".to_owned(),
                text: "{\"chain\": [\"I\"]}".to_owned()
            })
        );
    }

    #[test]
    fn opening_refuses_large_and_missing_files_with_a_message() {
        let dir = TempFolder::new("refuse");
        dir.file("big.json", &vec![b' '; limits::FILE_BYTES + 1]);
        let mut dialog = Dialog::new("Open", "json", Purpose::Open, &dir.0);
        dialog.name = "big.json".to_owned();
        assert!(
            matches!(event(dialog.confirm()), Some(FileEvent::Failed(m)) if m.contains("big.json"))
        );
        dialog.name = "gone.json".to_owned();
        assert!(
            matches!(event(dialog.confirm()), Some(FileEvent::Failed(m)) if m.contains("gone.json"))
        );
        dialog.name = "../x.json".to_owned();
        assert!(dialog.confirm().is_none());
        assert!(dialog.problem.is_some());
    }

    #[test]
    fn a_folder_name_enters_the_folder() {
        let dir = TempFolder::new("enter");
        fs::create_dir(dir.0.join("inner")).unwrap();
        dir.file("inner/b.json", b"{}");
        let mut dialog = Dialog::new("Open", "json", Purpose::Open, &dir.0);
        dialog.name = "inner".to_owned();
        assert!(dialog.confirm().is_none());
        assert_eq!(dialog.folder, dir.0.join("inner"));
        assert_eq!(dialog.listing.files[0].name, "b.json");
        assert!(dialog.name.is_empty());
    }

    #[test]
    fn a_folder_that_cannot_be_listed_keeps_the_dialog_where_it_was() {
        let dir = TempFolder::new("stay");
        let mut dialog = Dialog::new("Open", "json", Purpose::Open, &dir.0);
        assert!(!dialog.enter(&dir.0.join("missing")));
        assert_eq!(dialog.folder, dir.0);
        assert!(dialog.problem.as_deref().unwrap().contains("missing"));
    }

    #[test]
    fn a_missing_start_folder_falls_back_to_the_working_folder() {
        let dir = TempFolder::new("fallback");
        let dialog = Dialog::new("Open", "json", Purpose::Open, &dir.0.join("deleted"));
        assert_eq!(dialog.folder, disk::clean_folder(&disk::start_folder()));
    }

    #[test]
    fn saving_adds_the_extension_and_asks_before_replacing() {
        let dir = TempFolder::new("save");
        let save = |bytes: &[u8]| {
            let mut dialog = Dialog::new("Save", "json", Purpose::Save(bytes.to_vec()), &dir.0);
            dialog.name = "run".to_owned();
            dialog
        };
        let mut first = save(b"one");
        assert_eq!(
            event(first.confirm()),
            Some(FileEvent::Saved {
                name: "run.json".to_owned()
            })
        );
        assert_eq!(fs::read(dir.0.join("run.json")).unwrap(), b"one");

        let mut second = save(b"two");
        assert!(second.confirm().is_none(), "asks first");
        assert!(
            second
                .problem
                .as_deref()
                .unwrap()
                .contains("already exists")
        );
        assert_eq!(fs::read(dir.0.join("run.json")).unwrap(), b"one");
        assert!(matches!(
            event(second.confirm()),
            Some(FileEvent::Saved { .. })
        ));
        assert_eq!(fs::read(dir.0.join("run.json")).unwrap(), b"two");
    }

    #[test]
    fn a_failed_save_is_a_message() {
        let dir = TempFolder::new("save-fail");
        fs::create_dir(dir.0.join("taken.json")).unwrap();
        fs::create_dir(dir.0.join("taken.json").join("x")).unwrap();
        let mut dialog = Dialog::new("Save", "json", Purpose::Save(b"x".to_vec()), &dir.0);
        // "taken" becomes taken.json, a folder: the write fails, nothing panics.
        dialog.name = "taken".to_owned();
        dialog.replacing = Some(dir.0.join("taken.json"));
        assert!(
            matches!(event(dialog.confirm()), Some(FileEvent::Failed(m)) if m.contains("taken.json"))
        );
    }

    #[test]
    fn the_last_folder_is_remembered() {
        let dir = TempFolder::new("remember");
        let mut desktop = Desktop {
            last_folder: Some(dir.0.clone()),
            ..Desktop::default()
        };
        desktop.save("lesson.json", b"{}".to_vec(), "application/json");
        assert!(desktop.is_open());
        let dialog = desktop.dialog.as_ref().unwrap();
        assert_eq!(dialog.folder, dir.0);
        assert_eq!(dialog.name, "lesson.json");
        assert_eq!(dialog.extension, "json");

        let ctx = egui::Context::default();
        let mut shown = None;
        let _ = ctx.run_pass(egui::RawInput::default(), |ctx| shown = desktop.show(ctx));
        assert!(shown.is_none() && desktop.is_open());
        let input = egui::RawInput {
            events: vec![escape()],
            ..Default::default()
        };
        let _ = ctx.run_pass(input, |ctx| shown = desktop.show(ctx));
        assert!(shown.is_none() && !desktop.is_open(), "cancelled");
        assert_eq!(desktop.last_folder.as_ref(), Some(&dir.0));
    }
}
