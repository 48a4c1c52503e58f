//! Opening and saving files from the UI, on the desktop and in the browser.
//!
//! One API for both, ask then poll: `open` or `save` starts, and `show` (once a
//! frame) hands back what came of it, because both the platform's dialog and the
//! browser answer later, while the app keeps drawing.

#[cfg(not(target_arch = "wasm32"))]
mod desktop;
#[cfg(not(target_arch = "wasm32"))]
mod dialog;
#[cfg(not(target_arch = "wasm32"))]
pub(crate) mod disk;
#[cfg(not(target_arch = "wasm32"))]
mod native;
#[cfg(not(target_arch = "wasm32"))]
mod typed;
#[cfg(target_arch = "wasm32")]
mod web;

#[cfg(not(target_arch = "wasm32"))]
pub use dialog::{Answer, Answers, Ask, AskKind, Dialog, NO_DIALOG};
#[cfg(not(target_arch = "wasm32"))]
pub use native::{NativeDialog, dialog_service};

#[cfg(not(target_arch = "wasm32"))]
type Backend = desktop::Desktop;
#[cfg(target_arch = "wasm32")]
type Backend = web::Web;

/// The most files [`Files::open_many`] reads at once; those past it are named, unread.
pub const MAX_AT_ONCE: usize = 300;

/// One of the files [`Files::open_many`] picked: its name, and its text or why it
/// could not be read (naming the file).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OpenedFile {
    pub name: String,
    pub text: Result<String, String>,
}

/// What came of an [`Files::open`] or [`Files::save`]. A cancelled dialog gives none.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FileEvent {
    /// A file was read; `name` is its file name, without the folder.
    Opened { name: String, text: String },
    /// The files [`Files::open_many`] picked, each read or not.
    OpenedMany(Vec<OpenedFile>),
    /// The file was written (desktop) or handed to the browser as a download (web).
    Saved { name: String },
    /// One line for the student: what went wrong, naming the file.
    Failed(String),
}

/// The app's file dialogs. Keep one for the app's lifetime: it remembers the
/// last folder (desktop) and owns the page's file input (web).
#[derive(Debug, Default)]
pub struct Files {
    backend: Backend,
}

impl Files {
    /// Files whose dialog is `dialog` instead of the platform's (a test's fake).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn with_dialog(dialog: Box<dyn Dialog>) -> Self {
        Self {
            backend: desktop::Desktop::new(dialog),
        }
    }

    /// Asks the user for a file to open, showing only files ending in `.extension`
    /// (every file when it is empty). Desktop: the platform's dialog (or a path
    /// field where there is none); web: the browser's picker.
    pub fn open(&mut self, title: &str, extension: &str) {
        self.backend.open(title, extension);
    }

    /// As `open`, but several files may be picked at once: the desktop's dialog
    /// that picks many, or the browser's picker with several allowed.
    pub fn open_many(&mut self, title: &str, extension: &str) {
        self.backend.open_many(title, extension);
    }

    /// Offers `bytes` to be saved, suggesting `suggested_name` (its extension
    /// filters the desktop dialog). Desktop: the platform's save dialog, then an
    /// atomic write; web: a download of type `mime`.
    pub fn save(&mut self, suggested_name: &str, bytes: Vec<u8>, mime: &str) {
        self.backend.save(suggested_name, bytes, mime);
    }

    /// Call once per frame: looks for the dialog's answer (drawing the path field
    /// where the desktop has no dialog) and returns what finished since the last call.
    pub fn show(&mut self, ctx: &egui::Context) -> Option<FileEvent> {
        self.backend.show(ctx)
    }

    /// Whether a dialog is waiting for the user (the browser's picker is not ours to see).
    pub fn is_open(&self) -> bool {
        self.backend.is_open()
    }
}
