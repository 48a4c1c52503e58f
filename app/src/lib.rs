//! Omnimod: a teaching sandbox for the modular robot of Lucio-Reyna et al.
//! Each module is a differential-drive robot with two Mecanum wheels; docked
//! into a chain of n modules it becomes a 2n-wheel robot that can be holonomic.
//!
//! Data flows one way: the panels edit commands, sim-core steps the model, and
//! the scene renderer draws a read-only snapshot of it.

pub mod app;
pub mod bench;
mod chain_panel;
pub mod compare_panel;
pub mod drive;
mod drive_panel;
pub mod exercises;
mod export;
pub mod files;
#[cfg(test)]
mod fonts;
mod format;
mod jacobian_panel;
mod joystick;
pub mod memory_storage;
pub mod motion;
mod palette;
pub mod physics_panel;
mod platform;
pub mod player;
mod plots;
pub mod robot;
mod routine_panel;
pub mod saved;
pub mod scene;
mod scene_view;
pub mod settings;
pub mod share;
pub mod world;

#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
#[cfg(not(target_arch = "wasm32"))]
pub mod persist;
#[cfg(not(target_arch = "wasm32"))]
pub mod screenshot;
#[cfg(target_arch = "wasm32")]
pub mod web;
