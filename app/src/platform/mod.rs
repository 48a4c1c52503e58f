//! The entry points and what differs between the desktop and the browser: the web
//! start and its LMS session (SCORM), the desktop command line, screenshots, the
//! contact model's speed test, and the wall clock the simulation is paced by.

pub mod bench;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
pub mod clock;
#[cfg(target_arch = "wasm32")]
pub mod lms;
#[cfg(not(target_arch = "wasm32"))]
pub mod screenshot;
#[cfg(target_arch = "wasm32")]
pub mod web;
pub mod widget_map;
