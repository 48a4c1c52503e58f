//! # omnimod-shaders
//!
//! The scene's WGSL, embedded with `include_str!` so the app and the web build
//! carry no shader files. The mesh and ground shaders share the `Frame` uniform
//! layout that `omnimod_scene::gpu` writes; the text shader reads only the glyph
//! atlas. The test in `tests/validate.rs` checks that each parses, validates and
//! translates to the GLSL ES 3.0 a WebGL2 browser runs.

/// Lit, instanced meshes: chassis, wheels, rollers, casters, arrows, trails.
pub const MESH: &str = include_str!("mesh.wgsl");

/// The floor: a procedural metric grid (100 mm cells, 1 m lines, coloured axes).
pub const GROUND: &str = include_str!("ground.wgsl");

/// Labels: screen-space glyph quads sampled from a glyph atlas, with a halo.
pub const TEXT: &str = include_str!("text.wgsl");

/// Every shader, by file name, for validation.
pub const ALL: [(&str, &str); 3] = [
    ("mesh.wgsl", MESH),
    ("ground.wgsl", GROUND),
    ("text.wgsl", TEXT),
];
