//! The app's input and output: file dialogs, shared links, the saved session and
//! progress, exports, and teachers' exercise links and files.

pub mod export;
pub mod files;
pub mod memory_storage;
pub mod page;
pub mod progress_store;
pub mod saved;
pub mod scorm;
pub mod share;
pub mod teacher;

#[cfg(not(target_arch = "wasm32"))]
pub mod persist;
