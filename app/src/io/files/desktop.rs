//! The desktop's side: the platform's dialog behind [`Dialog`], answered while the
//! app keeps drawing, then the read or the atomic write; a path field where the
//! desktop has no dialog.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::task::{Context, Poll, Wake, Waker};

use super::dialog::{Answers, Ask, AskKind, Dialog};
use super::native::NativeDialog;
use super::typed::{PathField, Typed};
use super::{FileEvent, MAX_AT_ONCE, OpenedFile, disk};

/// What the answer is used for.
#[derive(Debug)]
enum Purpose {
    Open,
    OpenMany,
    Save(Vec<u8>),
}

enum State {
    Idle,
    /// One dialog's answer, as paths: a single open or a save gives one at most.
    Asking {
        answer: Answers,
        purpose: Purpose,
    },
    Typing {
        field: PathField,
        purpose: Purpose,
    },
}

impl std::fmt::Debug for State {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Idle => f.write_str("Idle"),
            Self::Asking { purpose, .. } => write!(f, "Asking({purpose:?})"),
            Self::Typing { purpose, .. } => write!(f, "Typing({purpose:?})"),
        }
    }
}

#[derive(Debug)]
pub struct Desktop {
    dialog: Box<dyn Dialog>,
    state: State,
    /// The folder of the last file, so that a save lands next to the file just opened.
    last_folder: Option<PathBuf>,
}

impl Default for Desktop {
    fn default() -> Self {
        Self::new(Box::new(NativeDialog::default()))
    }
}

/// Wakes the app when the dialog answers, so that it does not have to redraw to find out.
struct Repaint(egui::Context);

impl Wake for Repaint {
    fn wake(self: Arc<Self>) {
        self.0.request_repaint();
    }
}

impl Desktop {
    pub fn new(dialog: Box<dyn Dialog>) -> Self {
        Self {
            dialog,
            state: State::Idle,
            last_folder: None,
        }
    }

    pub fn open(&mut self, title: &str, extension: &str) {
        let ask = self.open_ask(title, extension);
        self.start(ask, Purpose::Open);
    }

    pub fn open_many(&mut self, title: &str, extension: &str) {
        let ask = self.open_ask(title, extension);
        self.start(ask, Purpose::OpenMany);
    }

    fn open_ask(&self, title: &str, extension: &str) -> Ask {
        Ask {
            kind: AskKind::Open,
            title: title.to_owned(),
            extension: extension.trim_start_matches('.').to_owned(),
            file_name: String::new(),
            folder: self.last_folder.clone(),
        }
    }

    pub fn save(&mut self, suggested_name: &str, bytes: Vec<u8>, _mime: &str) {
        let suggested = Path::new(suggested_name);
        let ask = Ask {
            kind: AskKind::Save,
            title: "Save as".to_owned(),
            extension: suggested
                .extension()
                .map(|e| e.to_string_lossy().into_owned())
                .unwrap_or_default(),
            file_name: disk::display_name(suggested),
            folder: self.last_folder.clone(),
        };
        self.start(ask, Purpose::Save(bytes));
    }

    /// A new request replaces one still waiting: its answer, if it comes, is dropped.
    fn start(&mut self, ask: Ask, purpose: Purpose) {
        self.state = if self.dialog.available() {
            let answer = if matches!(purpose, Purpose::OpenMany) {
                self.dialog.ask_many(ask)
            } else {
                let one = self.dialog.ask(ask);
                Box::pin(async move { one.await.into_iter().collect() })
            };
            State::Asking { answer, purpose }
        } else {
            let folder = self
                .last_folder
                .clone()
                .or_else(|| std::env::current_dir().ok());
            State::Typing {
                field: PathField::new(ask, folder),
                purpose,
            }
        };
    }

    pub fn show(&mut self, ctx: &egui::Context) -> Option<FileEvent> {
        match &mut self.state {
            State::Idle => None,
            State::Asking { answer, .. } => {
                let waker = Waker::from(Arc::new(Repaint(ctx.clone())));
                let Poll::Ready(chosen) = answer.as_mut().poll(&mut Context::from_waker(&waker))
                else {
                    return None;
                };
                let State::Asking { purpose, .. } = std::mem::replace(&mut self.state, State::Idle)
                else {
                    return None;
                };
                // The platform's save dialog has asked before replacing a file.
                self.finish(&purpose, &chosen)
            }
            State::Typing { field, purpose } => {
                let typed = field.show(ctx, matches!(purpose, Purpose::Save(_)))?;
                let State::Typing { purpose, .. } = std::mem::replace(&mut self.state, State::Idle)
                else {
                    return None;
                };
                match typed {
                    Typed::Cancelled => None,
                    Typed::Chosen(path) => self.finish(&purpose, &[path]),
                }
            }
        }
    }

    pub fn is_open(&self) -> bool {
        !matches!(self.state, State::Idle)
    }

    /// Reads or writes the chosen files and says how it went; none chosen is a cancel.
    fn finish(&mut self, purpose: &Purpose, paths: &[PathBuf]) -> Option<FileEvent> {
        let path = paths.first()?;
        if let Some(folder) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
            self.last_folder = Some(folder.to_path_buf());
        }
        let name = disk::display_name(path);
        Some(match purpose {
            Purpose::Open => match disk::read_text(path) {
                Ok(text) => FileEvent::Opened { name, text },
                Err(message) => FileEvent::Failed(message),
            },
            Purpose::OpenMany => FileEvent::OpenedMany(read_many(paths)),
            Purpose::Save(bytes) => match disk::write_atomic(path, bytes) {
                Ok(()) => FileEvent::Saved { name },
                Err(e) => FileEvent::Failed(format!("cannot save {name}: {e}")),
            },
        })
    }
}

/// Each file read by the rules of one; those past [`MAX_AT_ONCE`] are named, not read.
fn read_many(paths: &[PathBuf]) -> Vec<OpenedFile> {
    paths
        .iter()
        .enumerate()
        .map(|(i, path)| OpenedFile {
            name: disk::display_name(path),
            text: if i < MAX_AT_ONCE {
                disk::read_text(path)
            } else {
                Err(format!(
                    "{} was not read: at most {MAX_AT_ONCE} files are opened at once",
                    disk::display_name(path)
                ))
            },
        })
        .collect()
}

#[cfg(test)]
#[path = "desktop_tests.rs"]
mod tests;
