//! The file's shape as serde reads and writes it: permissive types whose values are
//! checked afterwards (`validate`), so that every problem is named with its field.
//! Unknown fields are refused so that a typo ("duraton") is reported instead of
//! silently ignored.

use serde::{Deserialize, Serialize};

use crate::design::Design;
use crate::floor::{ContactParams, DockingParams, Model, MultibodyParams};
use crate::geometry::Geometry;
use crate::integrate::Integrator;
use crate::latch::Latch;
use crate::motor::MotorLimit;
use crate::roller::Rollers;
use crate::run::RunConfig;
use crate::twist::{Pose, Twist};

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawScenario {
    pub version: u32,
    /// Each module's name: `I`, `II`, a gallery design's or one of `designs`.
    pub chain: Vec<String>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub designs: Vec<Design>,
    #[serde(default)]
    pub geometry: Geometry,
    #[serde(default)]
    pub start_pose: Pose,
    #[serde(default)]
    pub routine: Vec<RawSegment>,
    #[serde(default = "paper_limit")]
    pub motor_limit: MotorLimit,
    #[serde(default = "default_dt")]
    pub dt: f64,
    #[serde(default)]
    pub integrator: Integrator,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub robots: Vec<RawRobot>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub events: Vec<RawEvent>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub walls: Vec<RawWall>,
    #[serde(default)]
    pub model: Model,
    #[serde(default)]
    pub contact: ContactParams,
    #[serde(default)]
    pub multibody: MultibodyParams,
    #[serde(default)]
    pub docking: DockingParams,
    #[serde(default)]
    pub rollers: Rollers,
    #[serde(default)]
    pub latch: Latch,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawRobot {
    pub chain: Vec<String>,
    #[serde(default)]
    pub pose: Pose,
}

/// A box on the floor, centred at (x, y), `length` along `theta` and `width` across (mm, rad).
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawWall {
    pub x: f64,
    pub y: f64,
    #[serde(default)]
    pub theta: f64,
    pub length: f64,
    pub width: f64,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawEvent {
    pub at: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dock: Option<Pair>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub undock: Option<After>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub auto_dock: Option<Pair>,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Pair {
    pub front: usize,
    pub rear: usize,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct After {
    pub after: usize,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawSegment {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub twist: Option<Twist>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheels: Option<Vec<f64>>,
    pub duration: f64,
}

/// Only the version, read first: a newer file may have fields this build does not know.
#[derive(Deserialize)]
pub(super) struct VersionOnly {
    pub version: u32,
}

fn paper_limit() -> MotorLimit {
    RunConfig::default().motor_limit
}

fn default_dt() -> f64 {
    RunConfig::default().dt
}
