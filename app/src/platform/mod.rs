//! The entry points and what differs between the desktop and the browser: the web
//! start and its LMS session (SCORM), the desktop command line, screenshots, and the
//! contact model's speed test.

pub mod bench;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
#[cfg(target_arch = "wasm32")]
pub mod lms;
#[cfg(not(target_arch = "wasm32"))]
pub mod screenshot;
#[cfg(target_arch = "wasm32")]
pub mod web;
pub mod widget_map;
