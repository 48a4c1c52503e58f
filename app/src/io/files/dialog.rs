//! The boundary to the platform's file dialog: what the app asks, and the answer that
//! comes some frames later. rfd answers it (`native.rs`), a test in its place.

use std::future::Future;
use std::path::PathBuf;
use std::pin::Pin;

/// What the notice says, and the path field too, where there is no dialog to show.
pub const NO_DIALOG: &str = "no file dialog on this desktop: type a path";

/// Whether a dialog picks a file to read or a place to write.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AskKind {
    Open,
    Save,
}

/// What the app asks a dialog for.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Ask {
    pub kind: AskKind,
    pub title: String,
    /// Files ending in `.extension` are shown (every file when empty); no dot.
    pub extension: String,
    /// The name a save suggests (empty for an open).
    pub file_name: String,
    /// The folder to start in: the last one used, if any.
    pub folder: Option<PathBuf>,
}

/// The path the user chose, or `None` for a cancel, some frames later.
pub type Answer = Pin<Box<dyn Future<Output = Option<PathBuf>> + Send>>;

/// The paths the user chose in a dialog that picks several (none for a cancel).
pub type Answers = Pin<Box<dyn Future<Output = Vec<PathBuf>> + Send>>;

/// The boundary to the platform's dialog, so that a test can answer in its place.
pub trait Dialog: std::fmt::Debug {
    /// Whether this desktop can show the dialog; the path field stands in when not.
    fn available(&self) -> bool;

    /// Shows the dialog `ask` describes; the answer arrives while the app draws on.
    fn ask(&mut self, ask: Ask) -> Answer;

    /// An open dialog where several files can be picked at once. A dialog that can
    /// pick only one answers with that one.
    fn ask_many(&mut self, ask: Ask) -> Answers {
        let one = self.ask(ask);
        Box::pin(async move { one.await.into_iter().collect() })
    }
}
