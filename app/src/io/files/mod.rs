//! Opening and saving files from the UI, on the desktop and in the browser.
//!
//! One API for both, ask then poll: `open` or `save` starts, and `show` (once a
//! frame) hands back what came of it, because in the browser every answer
//! arrives later, from the browser's own event loop.

#[cfg(not(target_arch = "wasm32"))]
mod dialog;
#[cfg(not(target_arch = "wasm32"))]
pub(crate) mod disk;
#[cfg(target_arch = "wasm32")]
mod web;

#[cfg(not(target_arch = "wasm32"))]
type Backend = dialog::Desktop;
#[cfg(target_arch = "wasm32")]
type Backend = web::Web;

/// What came of an [`Files::open`] or [`Files::save`]. A cancelled dialog gives none.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FileEvent {
    /// A file was read; `name` is its file name, without the folder.
    Opened { name: String, text: String },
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
    /// Asks the user for a file to open, showing only files ending in `.extension`
    /// (every file when it is empty). Desktop: an egui window; web: the browser's picker.
    pub fn open(&mut self, title: &str, extension: &str) {
        self.backend.open(title, extension);
    }

    /// Offers `bytes` to be saved, suggesting `suggested_name` (its extension
    /// filters the desktop dialog's listing). Desktop: pick a folder and name, then
    /// an atomic write; web: a download of type `mime`.
    pub fn save(&mut self, suggested_name: &str, bytes: Vec<u8>, mime: &str) {
        self.backend.save(suggested_name, bytes, mime);
    }

    /// Call once per frame: draws the desktop dialog while one is open and returns
    /// what finished since the last call.
    pub fn show(&mut self, ctx: &egui::Context) -> Option<FileEvent> {
        self.backend.show(ctx)
    }

    /// Whether a dialog is showing (desktop; the browser's picker is not ours to see).
    pub fn is_open(&self) -> bool {
        self.backend.is_open()
    }
}
