//! Caps that keep a bad or hostile input from costing unbounded time or memory.

/// Largest scenario file read (bytes).
pub const FILE_BYTES: usize = 1 << 20;
/// Most segments a routine may have.
pub const SEGMENTS: usize = 1000;
/// Longest segment (s).
pub const SEGMENT_S: f64 = 3600.0;
/// Longest routine (s).
pub const ROUTINE_S: f64 = 36_000.0;
/// Most integration steps a run may take.
pub const STEPS: f64 = 1e7;
/// Shortest integration step (s).
pub const DT_MIN: f64 = 1e-5;
/// Longest integration step (s).
pub const DT_MAX: f64 = 1.0;
/// Largest linear speed (mm/s) and turn rate (rad/s) of a twist.
pub const SPEED: f64 = 10_000.0;
/// Largest turn rate of a twist (rad/s).
pub const TURN_RATE: f64 = 100.0;
/// Largest wheel speed command (rad/s).
pub const WHEEL_SPEED: f64 = 10_000.0;
/// Largest start coordinate (mm) and heading (rad).
pub const POSITION: f64 = 1e7;
/// Largest start heading (rad).
pub const HEADING: f64 = 1e6;
/// Most walls a floor (or a scenario) may hold.
pub const WALLS: usize = 64;
/// Longest side of a wall (mm): 100 m, a large hall.
pub const WALL_SIZE: f64 = 100_000.0;
