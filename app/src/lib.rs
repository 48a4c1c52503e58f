//! Omnimod: a teaching sandbox for the modular robot of Lucio-Reyna et al.
//! Each module is a differential-drive robot with two Mecanum wheels; docked
//! into a chain of n modules it becomes a 2n-wheel robot that can be holonomic.
//!
//! Data flows one way: the panels read the state and push commands, the app
//! shell applies them, sim-core steps the model, and the scene renderer draws a
//! read-only snapshot of it. See ARCHITECTURE.md.

pub mod app;
pub mod command;
mod fonts;
pub mod io;
pub mod panels;
pub mod platform;
pub mod state;
pub mod widgets;
