//! The desktop's open and save dialog: a small egui window over the app, so
//! that no platform dialog library (and its system dependencies) is needed.

use std::path::{Path, PathBuf};

use egui::IntoAtoms as _;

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
        let mut dialog = Dialog::new("Save as", &extension, Purpose::Save(bytes), &self.folder());
        // The dialog picks the folder; a suggestion with one keeps only its name.
        dialog.name = disk::display_name(Path::new(suggested_name));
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
                // A file picked in the old folder is not in this one.
                if !self.is_save() {
                    self.name.clear();
                }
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
        // The tall fields would otherwise sit their labels at the top.
        let centred_row = egui::Layout::left_to_right(egui::Align::Center);
        let row = egui::vec2(ui.available_width(), ROW_HEIGHT);
        ui.allocate_ui_with_layout(row, centred_row, |ui| {
            let label = ui.label("Folder");
            let field = ui
                .add(
                    egui::TextEdit::singleline(&mut self.folder_text)
                        .desired_width(ui.available_width())
                        .min_size(egui::vec2(0.0, ROW_HEIGHT))
                        .align(egui::Align2::LEFT_CENTER),
                )
                .labelled_by(label.id);
            if field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
                action = Some(Action::Enter(PathBuf::from(self.folder_text.trim())));
            }
        });
        ui.separator();
        // The rows below the list need about this much room.
        let list_height = (ui.available_height() - 4.0 * ROW_HEIGHT).max(3.0 * ROW_HEIGHT);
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
        ui.allocate_ui_with_layout(row, centred_row, |ui| {
            let label = ui.label("File name");
            let field = ui.add(
                egui::TextEdit::singleline(&mut self.name)
                    .hint_text(if self.extension.is_empty() {
                        "name".to_owned()
                    } else {
                        format!("name.{}", self.extension)
                    })
                    .desired_width(ui.available_width())
                    .min_size(egui::vec2(0.0, ROW_HEIGHT))
                    .align(egui::Align2::LEFT_CENTER),
            );
            let field = field.labelled_by(label.id);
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
                    // A double click's second click lands on whatever the first one
                    // brought up: in a folder just entered it must not act, so only a
                    // file already selected by the first click opens on it.
                    let (label, selected, on_click, on_double) = if row < first_folder {
                        let Some(parent) = &parent else { continue };
                        let up = Action::Enter(parent.clone());
                        // egui's default fonts have no emoji: the arrow is Hack's (monospace),
                        // and folders end in a separator, as in `ls -F`, instead of an icon.
                        let arrow = egui::RichText::new("⬆").monospace();
                        let label = (arrow, "Parent folder", egui::Atom::grow()).into_atoms();
                        (label, false, up, None)
                    } else if let Some(Entry { name, path }) =
                        self.listing.folders.get(row - first_folder)
                    {
                        let enter = Action::Enter(path.clone());
                        let label = format!("{name}{}", std::path::MAIN_SEPARATOR);
                        (grown(label), false, enter, None)
                    } else if let Some(Entry { name, .. }) =
                        self.listing.files.get(row - first_file)
                    {
                        let selected = self.name.trim() == name;
                        let pick = Action::Select(name.clone());
                        let open = selected.then_some(Action::Confirm);
                        (grown(name.clone()), selected, pick, open)
                    } else {
                        continue;
                    };
                    let button = egui::Button::selectable(selected, label)
                        .min_size(egui::vec2(width, ROW_HEIGHT));
                    let response = ui.add(button);
                    if response.double_clicked() {
                        if on_double.is_some() {
                            action = on_double;
                        }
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

/// A row's text, left-aligned: the growing space after it takes the rest of the row.
fn grown(text: String) -> egui::Atoms<'static> {
    (text, egui::Atom::grow()).into_atoms()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use std::fs;

    use omnimod_sim::limits;

    use egui_kittest::Harness;
    use egui_kittest::kittest::Queryable as _;

    use super::*;
    use crate::io::files::disk::TempFolder;

    /// One frame with these input events, with no renderer to hand the output to.
    fn run(ctx: &egui::Context, events: Vec<egui::Event>, mut ui: impl FnMut(&egui::Context)) {
        let input = egui::RawInput {
            events,
            ..Default::default()
        };
        ctx.run_pass(input, |ctx| ui(ctx))
            .drop_without_applying_deltas();
    }

    fn frame(
        ctx: &egui::Context,
        events: Vec<egui::Event>,
        dialog: &mut Dialog,
    ) -> Option<Outcome> {
        let mut outcome = None;
        run(ctx, events, |ctx| outcome = dialog.show(ctx));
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
        run(&ctx, Vec::new(), |ctx| shown = desktop.show(ctx));
        assert!(shown.is_none() && desktop.is_open());
        run(&ctx, vec![escape()], |ctx| shown = desktop.show(ctx));
        assert!(shown.is_none() && !desktop.is_open(), "cancelled");
        assert_eq!(desktop.last_folder.as_ref(), Some(&dir.0));
    }

    /// The dialog as the app shows it, driven by clicks (no renderer needed).
    fn clicked_through(desktop: Desktop) -> Harness<'static, (Desktop, Vec<FileEvent>)> {
        let mut harness = Harness::builder().with_size([800.0, 600.0]).build_ui_state(
            |ui, (desktop, events): &mut (Desktop, Vec<FileEvent>)| {
                events.extend(desktop.show(ui.ctx()));
            },
            (desktop, Vec::new()),
        );
        harness.run_steps(2);
        harness
    }

    fn in_folder(folder: &Path) -> Desktop {
        Desktop {
            last_folder: Some(folder.to_path_buf()),
            ..Desktop::default()
        }
    }

    #[test]
    fn a_student_walks_the_folders_and_opens_a_file() {
        let dir = TempFolder::new("clicks");
        fs::create_dir(dir.0.join("lessons")).unwrap();
        dir.file("lessons/inside.json", b"{}");
        dir.file("a.json", b"{\"version\": 1}");
        dir.file("notes.txt", b"not a scenario");
        let mut desktop = in_folder(&dir.0);
        desktop.open("Open a scenario", "json");
        let mut h = clicked_through(desktop);
        assert!(h.query_by_label("notes.txt").is_none(), "filtered out");

        h.get_by_label(&format!("lessons{}", std::path::MAIN_SEPARATOR))
            .click();
        h.run_steps(2);
        assert!(h.query_by_label("inside.json").is_some());
        assert!(h.query_by_label("a.json").is_none());
        h.get_by_label("⬆ Parent folder").click();
        h.run_steps(2);

        h.get_by_label("a.json").click();
        h.run_steps(2);
        h.get_by_label("Open").click();
        h.run_steps(2);
        let (desktop, events) = h.state();
        assert!(!desktop.is_open());
        assert_eq!(
            events,
            &[FileEvent::Opened {
                name: "a.json".to_owned(),
                text: "{\"version\": 1}".to_owned()
            }]
        );
    }

    #[test]
    fn save_and_cancel_buttons() {
        let dir = TempFolder::new("buttons");
        let mut desktop = in_folder(&dir.0);
        desktop.save("lesson.json", b"{}".to_vec(), "application/json");
        let mut h = clicked_through(desktop);
        h.get_by_label("Save").click();
        h.run_steps(2);
        assert_eq!(
            h.state().1,
            [FileEvent::Saved {
                name: "lesson.json".to_owned()
            }]
        );
        assert_eq!(fs::read(dir.0.join("lesson.json")).unwrap(), b"{}");

        h.state_mut().0.open("Open", "json");
        h.run_steps(2);
        assert!(h.query_by_label("lesson.json").is_some());
        h.get_by_label("Cancel").click();
        h.run_steps(2);
        assert!(!h.state().0.is_open());
        assert_eq!(h.state().1.len(), 1, "a cancel is no event");
    }
}
