//! Classroom exercises: a starting scene, what the student may use, a goal the
//! model checks (a pose to reach, or a question whose answer the model computes),
//! hints, an explanation, and a reference solution with plausible wrong attempts.
//!
//! An exercise file is versioned JSON. The student's attempt is a routine, docking
//! events and an answer; the checker simulates it with the floor (it never compares
//! text) and says in words what is wrong.

mod builtin;
mod check;

pub use builtin::{BUILTIN, builtin, builtins};
pub use check::{Verdict, check};

use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::floor::Model;
use crate::limits;
use crate::module::ModuleType;
use crate::scenario::ScenarioError;
use crate::twist::{Pose, Twist};

/// The exercise file format this build reads and writes.
pub const EXERCISE_VERSION: u32 = 1;
/// Most hints, wrong attempts and characters of a text field an exercise may hold.
pub const MAX_HINTS: usize = 20;
/// Most characters of one text field of an exercise.
pub const MAX_TEXT: usize = 4000;

/// A validated exercise.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Exercise {
    /// The file format's version (`EXERCISE_VERSION`).
    pub version: u32,
    /// Short and stable: used in links (`?exercises=id,id`) and in saved progress.
    pub id: String,
    /// Exercises are grouped in levels, 1 first.
    pub level: u32,
    /// The title the list shows.
    pub title: String,
    /// The idea it teaches, one sentence.
    pub concept: String,
    /// The task as the student reads it.
    pub task: String,
    /// The scene the student starts from.
    pub start: Start,
    /// What the student may use.
    #[serde(default)]
    pub allowed: Allowed,
    /// What counts as success.
    pub goal: Goal,
    /// Hints, shown one at a time (at most `MAX_HINTS`).
    #[serde(default)]
    pub hints: Vec<String>,
    /// Shown after success: why it worked.
    pub explanation: String,
    /// A reference attempt that passes (tested).
    pub solution: Attempt,
    /// Plausible wrong attempts: each must fail (tested), and they show teachers what the checker says.
    #[serde(default)]
    pub wrong: Vec<Attempt>,
}

/// The scene the student starts from: a scenario file's floor, without a routine.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Start {
    /// The main chain's module types, front to rear.
    pub chain: Vec<ModuleType>,
    /// Where R of the main chain starts (mm, rad).
    #[serde(default)]
    pub pose: Pose,
    /// Everything else a scenario file may set (other robots, model, motor limit, physics).
    #[serde(default, skip_serializing_if = "Value::is_null")]
    pub floor: Value,
}

/// What the student may use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Allowed {
    /// Whether routine segments may command a twist.
    pub twist: bool,
    /// Whether routine segments may command wheel speeds.
    pub wheels: bool,
    /// Whether the attempt may hold docking events.
    pub docking: bool,
    /// Most routine segments.
    pub max_segments: usize,
}

impl Default for Allowed {
    fn default() -> Self {
        Self {
            twist: true,
            wheels: true,
            docking: false,
            max_segments: 10,
        }
    }
}

/// What counts as success.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Goal {
    /// Drive the robot of module 0 to a pose.
    Reach(Reach),
    /// Answer a question; the model computes the right answer.
    Question(Question),
}

/// A pose to drive to, with its tolerances.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Reach {
    /// The target pose of R (mm, rad).
    pub pose: Pose,
    /// Tolerances on the end position (mm) and heading (deg).
    pub position: f64,
    /// Tolerance on the end heading (deg).
    pub heading_deg: f64,
    /// The heading may never stray from the start's by more than this (deg).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub keep_heading_deg: Option<f64>,
    /// The routine may last at most this long (s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_limit: Option<f64>,
    /// The robot of module 0 must end with this many modules (docked).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub modules: Option<usize>,
}

/// A question about the model. Each names what the answer is.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Question {
    /// The rank of this chain's Jacobian (a number).
    Rank {
        /// The chain asked about, front to rear.
        chain: Vec<ModuleType>,
    },
    /// Where a lone module of this type turns freely: Q's x (mm, a number).
    FreePoint {
        /// The lone module's type.
        module: ModuleType,
    },
    /// The wheel speeds (rad/s, in the Jacobian's order) that make `chain` perform `twist`.
    WheelSpeeds {
        /// The chain asked about, front to rear.
        chain: Vec<ModuleType>,
        /// The twist to perform (mm/s, mm/s, rad/s).
        twist: Twist,
        /// Tolerance on each wheel speed (rad/s).
        tolerance: f64,
    },
    /// Wheel speeds, not all zero (at least 1 rad/s in all), that move `chain` not at all.
    FightingWheels {
        /// The chain asked about, front to rear.
        chain: Vec<ModuleType>,
    },
    /// An order of `modules` modules whose chain is not holonomic (a chain).
    NotHolonomic {
        /// How many modules the chain has.
        modules: usize,
    },
    /// A twist (vx, vy, omega) of `chain` turning about `point` (robot frame, mm).
    Icr {
        /// The chain asked about, front to rear.
        chain: Vec<ModuleType>,
        /// The centre of rotation (robot frame, mm).
        point: [f64; 2],
        /// Tolerance on the centre the answer turns about (mm).
        tolerance: f64,
    },
    /// Which of two chains of the paper's routine 4 has the larger heading error
    /// in the contact model with this backlash (a number of modules).
    BacklashWorse {
        /// The couplings' free play (deg).
        backlash_deg: f64,
        /// The two chains' module counts.
        modules: [usize; 2],
    },
    /// The RMSE of `quantity` between the two models on one of the paper's routines
    /// (a number, within `tolerance` as a fraction).
    Rmse {
        /// The paper's routine.
        preset: crate::routine::Preset,
        /// One of `Rmse::NAMES`.
        quantity: String,
        /// Relative tolerance (a fraction of the right answer).
        tolerance: f64,
    },
}

/// What a student hands in.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Attempt {
    /// The routine, segments as in a scenario file.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub routine: Vec<Value>,
    /// Docking events, as in a scenario file.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub events: Vec<Value>,
    /// The answer to a question goal.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub answer: Option<Answer>,
}

/// An answer to a question.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Answer {
    /// One number.
    Number(f64),
    /// Several numbers (wheel speeds, a twist).
    Numbers(Vec<f64>),
    /// A chain of module types, front to rear.
    Chain(Vec<ModuleType>),
}

fn invalid(field: impl Into<String>, problem: impl Into<String>) -> ScenarioError {
    ScenarioError::Invalid {
        field: field.into(),
        problem: problem.into(),
    }
}

fn parse<T: serde::de::DeserializeOwned>(text: &str, what: &str) -> Result<T, ScenarioError> {
    if text.len() > limits::FILE_BYTES {
        return Err(ScenarioError::TooLarge(text.len()));
    }
    crate::scenario::require_object(text)?;
    let mut de = serde_json::Deserializer::from_str(text);
    serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = crate::scenario::error_path(&e.path().to_string());
        ScenarioError::Syntax {
            path: if path == "file" {
                what.to_owned()
            } else {
                path
            },
            message: crate::text::one_line(&e.into_inner().to_string()),
        }
    })
}

impl Exercise {
    /// Parses and checks an exercise file: its version, sizes, that its start is a
    /// valid scene and that its own solution is a valid attempt.
    pub fn from_json(text: &str) -> Result<Self, ScenarioError> {
        #[derive(Deserialize)]
        struct VersionOnly {
            version: u32,
        }
        if let Ok(VersionOnly { version }) = serde_json::from_str(text)
            && version != EXERCISE_VERSION
        {
            return Err(invalid(
                "version",
                format!(
                    "this build reads version {EXERCISE_VERSION}, the file is version {version}"
                ),
            ));
        }
        let e: Self = parse(text, "file")?;
        e.validate()?;
        Ok(e)
    }

    /// The exercise as a pretty-printed file that `Exercise::from_json` reads back.
    #[must_use]
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    fn validate(&self) -> Result<(), ScenarioError> {
        let id_ok = !self.id.is_empty()
            && self.id.len() <= 64
            && self
                .id
                .chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-');
        if !id_ok {
            return Err(invalid(
                "id",
                "must be 1 to 64 characters of a-z, 0-9 and -",
            ));
        }
        if !(1..=9).contains(&self.level) {
            return Err(invalid(
                "level",
                format!("must be 1 to 9, got {}", self.level),
            ));
        }
        for (field, text) in [
            ("title", &self.title),
            ("concept", &self.concept),
            ("task", &self.task),
            ("explanation", &self.explanation),
        ] {
            if text.trim().is_empty() || text.len() > MAX_TEXT {
                return Err(invalid(
                    field,
                    format!("must be 1 to {MAX_TEXT} characters"),
                ));
            }
        }
        if self.hints.len() > MAX_HINTS || self.hints.iter().any(|h| h.len() > MAX_TEXT) {
            return Err(invalid(
                "hints",
                format!("at most {MAX_HINTS} hints of at most {MAX_TEXT} characters"),
            ));
        }
        if self.wrong.len() > MAX_HINTS {
            return Err(invalid(
                "wrong",
                format!("at most {MAX_HINTS} wrong attempts"),
            ));
        }
        if self.allowed.max_segments > limits::SEGMENTS {
            return Err(invalid(
                "allowed.max_segments",
                format!("at most {}", limits::SEGMENTS),
            ));
        }
        // The start must be a scene the floor can hold.
        self.scenario(&Attempt::default()).map_err(|e| match e {
            ScenarioError::Invalid { field, problem } => invalid(format!("start.{field}"), problem),
            other => other,
        })?;
        check::validate_goal(self)?;
        self.scenario(&self.solution).map_err(|e| match e {
            ScenarioError::Invalid { field, problem } => {
                invalid(format!("solution.{field}"), problem)
            }
            other => other,
        })?;
        Ok(())
    }

    /// The scenario an attempt makes of this exercise's start.
    pub fn scenario(&self, attempt: &Attempt) -> Result<crate::Scenario, ScenarioError> {
        let mut v = match &self.start.floor {
            Value::Object(m) => Value::Object(m.clone()),
            Value::Null => Value::Object(serde_json::Map::new()),
            _ => return Err(invalid("floor", "must be an object of scenario fields")),
        };
        for key in ["version", "chain", "start_pose", "routine", "events"] {
            if v.get(key).is_some() {
                return Err(invalid(
                    format!("floor.{key}"),
                    "is set by the exercise itself",
                ));
            }
        }
        v["version"] = Value::from(crate::scenario::SCENARIO_VERSION);
        v["chain"] = serde_json::to_value(&self.start.chain).unwrap_or(Value::Null);
        v["start_pose"] = serde_json::to_value(self.start.pose).unwrap_or(Value::Null);
        v["routine"] = Value::Array(attempt.routine.clone());
        v["events"] = Value::Array(attempt.events.clone());
        crate::Scenario::from_json(&v.to_string())
    }

    /// The model the attempt is simulated in.
    #[must_use]
    pub fn model(&self) -> Model {
        self.scenario(&Attempt::default())
            .map_or(Model::Kinematic, |s| s.floor.model)
    }
}

impl Attempt {
    /// Parses a student's attempt file (`{"routine": [...], "events": [...], "answer": ...}`).
    pub fn from_json(text: &str) -> Result<Self, ScenarioError> {
        parse(text, "attempt")
    }

    /// The attempt as a pretty-printed file that `Attempt::from_json` reads back.
    #[must_use]
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}
