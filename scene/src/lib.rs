//! # omnimod-scene
//!
//! The 3D scene: a read-only snapshot of the simulation, drawn by a wgpu renderer
//! that knows nothing of eframe or egui, into any texture: the app's window, a
//! screenshot, an image test. Like rerun's `re_renderer`, it takes a snapshot and
//! draws it.

pub mod body;
pub mod camera;
pub mod draw;
pub mod gpu;
pub mod mesh;
#[cfg(not(target_arch = "wasm32"))]
pub mod offscreen;
pub mod paint;
mod pipelines;
pub mod snapshot;
pub mod text;
pub mod theme;
pub mod trail;

pub use camera::{Camera, Projection};
pub use gpu::{FrameStats, SceneRenderer};
pub use snapshot::SceneSnapshot;
pub use text::{Label, LabelKind, PlacedLabel};
pub use theme::SceneTheme;
