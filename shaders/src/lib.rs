//! # omnimod-shaders
//!
//! The scene's WGSL, embedded with `include_str!` so the app and the web build
//! carry no shader files. Both shaders share the `Frame` uniform layout that
//! `omnimod::scene::gpu` writes; the test in `tests/validate.rs` checks that each
//! parses, validates and translates to the GLSL ES 3.0 a WebGL2 browser runs.

/// Lit, instanced meshes: chassis, wheels, rollers, casters, arrows, trails, glyphs.
pub const MESH: &str = include_str!("mesh.wgsl");

/// The floor: a procedural metric grid (100 mm cells, 1 m lines, coloured axes).
pub const GROUND: &str = include_str!("ground.wgsl");

/// Every shader, by file name, for validation.
pub const ALL: [(&str, &str); 2] = [("mesh.wgsl", MESH), ("ground.wgsl", GROUND)];
