//! Scenario files: a chain, its geometry, a start pose, a routine and a motor limit,
//! and (version 2) other robots, docking events, walls and the physical model, and
//! (version 3) the module designs its chains name besides the paper's I and II.
//!
//! Reading goes through a permissive "raw" form that serde fills (`raw`), then every
//! value is checked (`validate`) while the raw form becomes a [`Scenario`] (`convert`);
//! the first problem is reported with the field's path.

mod convert;
mod designs;
mod raw;
mod validate;

use serde::{Deserialize, Serialize};

use crate::chain::Chain;
use crate::floor::{ContactParams, DockingParams, Model, MultibodyParams, Wall};
use crate::latch::Latch;
use crate::limits;
use crate::roller::Rollers;
use crate::routine::{Preset, Segment};
use crate::run::RunConfig;
use crate::text::one_line;
use crate::twist::Pose;

pub use designs::MAX_DESIGNS;
use raw::{RawScenario, VersionOnly};
use validate::check_version;

/// The file format this build writes. It reads this one and version 1, which had
/// no other robots, events or physical parameters. Walls came later as an optional
/// field of version 2: a file without them reads in any build that reads version 2.
/// Version 3 names modules by design (`"omni"`, or one of its own `designs`) as well
/// as `I` and `II`; a version 1 or 2 file reads unchanged.
pub const SCENARIO_VERSION: u32 = 3;
const OLDEST_VERSION: u32 = 1;

/// Most docking events a scenario may hold.
pub const MAX_EVENTS: usize = 1000;

/// A validated scenario: everything a run needs.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// The main chain: its module types and geometry.
    pub chain: Chain,
    /// Where R of the main chain starts (mm, rad).
    pub start_pose: Pose,
    /// The segments that drive the robot of module 0.
    pub routine: Vec<Segment>,
    /// The step, integrator and motor limit.
    pub config: RunConfig,
    /// Other robots, docking events and the physical model.
    pub floor: FloorSetup,
}

/// What a scenario puts on the floor besides its main chain, and how it is simulated.
/// Modules are numbered from 0: the main chain's front to rear, then each other robot's.
#[derive(Clone, Debug, PartialEq)]
pub struct FloorSetup {
    /// Other robots and where R of each starts; they hold still unless docked or auto-docked.
    pub robots: Vec<(Chain, Pose)>,
    /// Docking, undocking and auto-docking requests, in time order.
    pub events: Vec<Event>,
    /// Boxes fixed to the floor, numbered in this order; none overlaps a module at the start.
    pub walls: Vec<Wall>,
    /// The model a plain run uses.
    pub model: Model,
    /// The contact model's physical parameters.
    pub contact: ContactParams,
    /// The multibody model's step and its own parameters.
    pub multibody: MultibodyParams,
    /// The connector's capture tolerances and the mechanism's timing.
    pub docking: DockingParams,
    /// Rollers per wheel (the contact model's ripple) and the latch's caster lift.
    pub rollers: Rollers,
    /// The latch arm (only its caster lift may differ from the prototype's).
    pub latch: Latch,
}

impl Default for FloorSetup {
    fn default() -> Self {
        Self {
            robots: Vec::new(),
            events: Vec::new(),
            walls: Vec::new(),
            model: Model::Kinematic,
            contact: ContactParams::default(),
            multibody: MultibodyParams::default(),
            docking: DockingParams::default(),
            rollers: Rollers::default(),
            latch: Latch::default(),
        }
    }
}

/// A request to the docking mechanism at time `at` (s).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Event {
    /// When the request is made (s from the start).
    pub at: f64,
    /// What is requested.
    pub action: Action,
}

/// What an event asks. Robots are named by any of their modules' numbers.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Action {
    /// Dock the robot of `rear` behind the robot of `front`.
    Dock {
        /// A module of the front robot.
        front: usize,
        /// A module of the rear robot.
        rear: usize,
    },
    /// Undock between module `after` and the module behind it.
    Undock {
        /// The module in front of the coupling.
        after: usize,
    },
    /// Drive the robot of `rear` into the rear connector of the robot of `front`, then dock.
    AutoDock {
        /// A module of the front robot.
        front: usize,
        /// A module of the robot driven.
        rear: usize,
    },
}

/// Why a scenario file was refused. Displays as one line naming the field.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ScenarioError {
    /// The file has more than `limits::FILE_BYTES` bytes (its size).
    #[error("the file has more than {max} bytes, the most a scenario may have", max = limits::FILE_BYTES)]
    TooLarge(usize),
    /// The JSON does not parse or has the wrong shape.
    #[error("{path}: {message}")]
    Syntax {
        /// Where in the file (`routine[0].twist`, or `file`).
        path: String,
        /// What is wrong there, one line.
        message: String,
    },
    /// A value outside its range, or a count over its cap.
    #[error("{field}: {problem}")]
    Invalid {
        /// The field's path in the file.
        field: String,
        /// What is wrong with it.
        problem: String,
    },
}

impl Scenario {
    /// The paper's scenario `preset` with `segment_s` seconds per segment.
    #[must_use]
    pub fn preset(preset: Preset, segment_s: f64) -> Self {
        Self {
            chain: preset.chain(),
            start_pose: Pose::ORIGIN,
            routine: preset.routine(segment_s),
            config: RunConfig::default(),
            floor: FloorSetup {
                contact: ContactParams::paper_comparison(),
                ..FloorSetup::default()
            },
        }
    }

    /// Parses and validates a scenario file's text.
    pub fn from_json(text: &str) -> Result<Self, ScenarioError> {
        if text.len() > limits::FILE_BYTES {
            return Err(ScenarioError::TooLarge(text.len()));
        }
        // The version first: a newer file may have fields this build does not know,
        // and "this build reads version 1" is the message that helps.
        if let Ok(VersionOnly { version }) = serde_json::from_str(text) {
            check_version(version)?;
        }
        require_object(text)?;
        let mut de = serde_json::Deserializer::from_str(text);
        let raw: RawScenario =
            serde_path_to_error::deserialize(&mut de).map_err(|e| ScenarioError::Syntax {
                path: error_path(&e.path().to_string()),
                message: one_line(&e.into_inner().to_string()),
            })?;
        raw.into_scenario()
    }

    /// The scenario as a pretty-printed file that [`Scenario::from_json`] reads back.
    #[must_use]
    pub fn to_json(&self) -> String {
        // Plain numbers, strings and vectors always serialise; a non-finite number
        // becomes `null`, which from_json refuses naming the field.
        serde_json::to_string_pretty(&self.to_raw()).unwrap_or_default()
    }

    /// Checks a scenario built in code (for example by the app) by the file's rules.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        self.to_raw().into_scenario().map(|_| ())
    }

    /// Total routine time (s).
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.routine.iter().map(|s| s.duration).sum()
    }

    /// Every module on the floor: the main chain's, then each other robot's.
    #[must_use]
    pub fn module_count(&self) -> usize {
        self.chain.len()
            + self
                .floor
                .robots
                .iter()
                .map(|(c, _)| c.len())
                .sum::<usize>()
    }
}

/// The path of a syntax error as the message names it: the file itself at the top,
/// or where an empty key leaves nothing to name.
pub(crate) fn error_path(path: &str) -> String {
    if path.trim().is_empty() || path == "." {
        "file".to_owned()
    } else {
        one_line(path)
    }
}

/// A file's text must be a JSON object: serde would also read a struct from an array,
/// field by position, a shape nobody writes and whose meaning shifts with the fields.
pub(crate) fn require_object(text: &str) -> Result<(), ScenarioError> {
    match text.trim_start().chars().next() {
        Some('{') | None => Ok(()),
        Some(_) => Err(ScenarioError::Syntax {
            path: "file".to_owned(),
            message: "must be a JSON object, {...}".to_owned(),
        }),
    }
}
