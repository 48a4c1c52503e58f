//! Classroom exercises: a starting scene, what the student may use, a goal the
//! model checks (a pose to reach, or a question whose answer the model computes),
//! hints, an explanation, and a reference solution with plausible wrong attempts.
//!
//! An exercise file is versioned JSON. The student's attempt is a routine, docking
//! events and an answer; the checker simulates it with the floor (it never compares
//! text) and says in words what is wrong.

mod builtin;
mod check;
mod handin;
pub mod judge;
mod rules;
mod stars;
mod validate;
mod variant;

pub use builtin::{BUILTIN, builtin, builtins};
pub use check::{REST_HOLD_S, SETTLE_S, Verdict, check};
pub use handin::{
    GRADES_CSV_HEADER, Graded, HAND_IN_KIND, HAND_IN_VERSION, HandIn, Handed, MAX_HANDED,
};
pub use stars::{STARS_RULE, stars};
pub use variant::{Param, VARIANTS, variant_of};

use std::collections::BTreeMap;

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
    /// The numbers that differ between students' variants: each has the value the
    /// exercise as written uses, and a range or a list the variants draw from.
    /// Anywhere in the file, `{"param": NAME}` (optionally with `"scale"` and
    /// `"offset"`) stands for the value, and `{NAME}` in a text prints it.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub params: BTreeMap<String, Param>,
    /// Which variant this is: 0 for the exercise as written, 1 to `VARIANTS` for a student's.
    #[serde(skip)]
    pub variant: u32,
    /// The file as written, before its parameters were filled in (for variants and saving).
    #[serde(skip)]
    template: Option<Value>,
}

/// The scene the student starts from: a scenario file's floor, without a routine.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Start {
    /// The main chain's modules, front to rear, named as in a scenario file: `I`,
    /// `II`, a gallery design's name or one of the floor's `designs`.
    pub chain: Vec<String>,
    /// Where R of the main chain starts (mm, rad).
    #[serde(default)]
    pub pose: Pose,
    /// Everything else a scenario file may set (other robots, model, motor limit, physics).
    #[serde(default, skip_serializing_if = "Value::is_null")]
    pub floor: Value,
}

/// What the student may use. The checker refuses an attempt that uses anything
/// else, and the app hides what `hide` names while the exercise is open.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Allowed {
    /// Whether routine segments may command a twist.
    pub twist: bool,
    /// Whether routine segments may command wheel speeds.
    pub wheels: bool,
    /// Whether the attempt may hold couple and uncouple events.
    pub docking: bool,
    /// Whether the attempt may hold auto-dock events (only where the exercise is
    /// about auto-docking: otherwise the mechanism would do the student's work).
    pub auto_dock: bool,
    /// Most routine segments.
    pub max_segments: usize,
    /// The longest routine the checker simulates (s); by default
    /// `TIME_LIMIT_FACTOR` times the reference solution's, and at least
    /// `TIME_LIMIT_MIN_S`. A longer attempt is refused before it runs.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time_limit: Option<f64>,
    /// What the app hides while the exercise is open, because it shows the answer.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub hide: Vec<Panel>,
}

impl Default for Allowed {
    fn default() -> Self {
        Self {
            twist: true,
            wheels: true,
            docking: false,
            auto_dock: false,
            max_segments: 10,
            time_limit: None,
            hide: Vec::new(),
        }
    }
}

/// A default time limit is this many times the reference solution's duration...
pub const TIME_LIMIT_FACTOR: f64 = 3.0;
/// ...and at least this long (s).
pub const TIME_LIMIT_MIN_S: f64 = 10.0;

/// A part of the app that gives an answer away, which an exercise may hide.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Panel {
    /// The Jacobian panel's rank, singular values, null spaces and the words on mobility
    /// (J's entries stay).
    Mobility,
    /// The whole Jacobian panel, J's entries too.
    Jacobian,
    /// The Drive tab's list of wheel speeds, and the twist they achieve.
    WheelSpeeds,
    /// The scene's marker of the instantaneous centre of rotation and of Q.
    Icr,
    /// The comparison panel's RMSE table.
    Comparison,
}

impl Panel {
    /// Every panel, in the order the rules list them.
    pub const ALL: [Self; 5] = [
        Self::Mobility,
        Self::Jacobian,
        Self::WheelSpeeds,
        Self::Icr,
        Self::Comparison,
    ];

    /// What is hidden, in the words the exercise panel uses.
    #[must_use]
    pub fn describe(self) -> &'static str {
        match self {
            Self::Mobility => "the Jacobian panel's rank, null spaces and mobility",
            Self::Jacobian => "the Jacobian panel",
            Self::WheelSpeeds => "the Drive tab's wheel-speed list",
            Self::Icr => "the ICR marker",
            Self::Comparison => "the comparison's RMSE table",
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
    /// At rest means slower than this (mm/s, at any point of the robot within
    /// 100 mm of R) for `REST_HOLD_S`: the pose is judged only then.
    #[serde(default = "default_rest_speed")]
    pub rest_speed: f64,
}

/// The speed under which a robot is at rest unless the exercise says otherwise (mm/s).
pub const REST_SPEED: f64 = 2.0;

fn default_rest_speed() -> f64 {
    REST_SPEED
}

/// A question about the model. Each names what the answer is.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Question {
    /// The rank of this chain's Jacobian (a number).
    Rank {
        /// The chain asked about, front to rear (module names, as `Start::chain`).
        chain: Vec<String>,
    },
    /// Where a lone module of this type turns freely: Q's x (mm, a number).
    FreePoint {
        /// The lone module's type.
        module: ModuleType,
    },
    /// The wheel speeds (rad/s, in the Jacobian's order) that make `chain` perform `twist`.
    WheelSpeeds {
        /// The chain asked about, front to rear (module names, as `Start::chain`).
        chain: Vec<String>,
        /// The twist to perform (mm/s, mm/s, rad/s).
        twist: Twist,
        /// Tolerance on each wheel speed (rad/s).
        tolerance: f64,
    },
    /// Wheel speeds, not all zero (at least 1 rad/s in all), that move `chain` not at all.
    FightingWheels {
        /// The chain asked about, front to rear (module names, as `Start::chain`).
        chain: Vec<String>,
    },
    /// An order of `modules` modules whose chain is not holonomic (a chain).
    NotHolonomic {
        /// How many modules the chain has.
        modules: usize,
    },
    /// A twist (vx, vy, omega) of `chain` turning about `point` (robot frame, mm).
    Icr {
        /// The chain asked about, front to rear (module names, as `Start::chain`).
        chain: Vec<String>,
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
    /// The RMSE of `quantity` between the contact and the kinematic model on one of the
    /// paper's routines at its presets' segment length, velocities in the world frame
    /// (a number, within `tolerance` as a fraction).
    Rmse {
        /// The paper's routine.
        preset: crate::routine::Preset,
        /// One of `Rmse::NAMES`.
        quantity: String,
        /// Relative tolerance (a fraction of the right answer).
        tolerance: f64,
    },
    /// Pick one of several answers (the number of the choice, from 1). Each wrong
    /// choice is a known misconception with its own feedback. A variant shuffles them.
    Choice {
        /// The choices, as the student reads them.
        choices: Vec<Choice>,
    },
    /// The top speed (mm/s) of `chain` moving in `direction_deg` (robot frame, from
    /// x towards y) without turning, with motors of `max_rpm`: within 2 %.
    TopSpeed {
        /// The chain asked about, front to rear (module names, as `Start::chain`).
        chain: Vec<String>,
        /// The direction of travel (deg).
        direction_deg: f64,
        /// The motors' top speed (rpm).
        #[serde(default = "default_rpm")]
        max_rpm: f64,
    },
    /// The no-lateral-slip constraint of a lone module at heading `heading_deg`, as a
    /// row `a` of the Pfaffian form `a . (dx/dt, dy/dt, dtheta/dt) = 0` in the world
    /// frame (three numbers: any scale and sign, within 2 deg).
    Constraint {
        /// The module's heading (deg).
        heading_deg: f64,
    },
    /// Siegwart's degree of mobility of `chain` as the kinematic model treats it: 3
    /// less the rank of its sliding constraints, the fixed wheels' sliding rows with
    /// the closure's rows where the model needs one (a lone Mecanum module's no
    /// lateral slip; a chain of Mecanum modules has none). A whole number.
    Mobility {
        /// The chain asked about, front to rear (module names, as `Start::chain`).
        chain: Vec<String>,
    },
    /// Where the instantaneous centre of rotation of `chain` is (robot frame, mm, two
    /// numbers) when its wheels turn at `wheels` (rad/s, the Jacobian's order).
    IcrOfWheels {
        /// The chain asked about, front to rear (module names, as `Start::chain`).
        chain: Vec<String>,
        /// The wheel speeds (rad/s).
        wheels: Vec<f64>,
        /// Tolerance on the centre (mm).
        tolerance: f64,
    },
    /// The pitch p (mm) at which `chain` (with half-track `w`) loses rank: within 1 %.
    SingularPitch {
        /// The chain asked about, front to rear (module names, as `Start::chain`).
        chain: Vec<String>,
        /// The half-track (mm).
        w: f64,
    },
    /// The roller angle gamma (deg, strictly between 0 and 90, within `ANGLE_DEG`) at
    /// which `chain` stops being holonomic. Each module is laid out as the paper's
    /// (two Swedish wheels on one axle, at half-track `w`; axles `p` apart) with its
    /// rollers at +-gamma: `I` with the left wheel's at -gamma and the right's at
    /// +gamma, `II` mirrored.
    SingularRollerAngle {
        /// The modules' layouts, front to rear.
        chain: Vec<ModuleType>,
        /// The pitch (mm).
        p: f64,
        /// The half-track (mm).
        w: f64,
    },
    /// A holonomic chain (the answer: module names, front first) of `modules`
    /// two-wheel modules whose every driven wheel is an omni wheel (Swedish, gamma =
    /// 0), no fixed wheels; if `plain` is set, exactly that many of them the
    /// gallery's `omni` (omni wheels on the paper's axle, all driving along x); if
    /// `offered` is not empty, only the designs it names.
    OmniHolonomic {
        /// How many modules the chain has (2 or more: the point is coupling them).
        modules: usize,
        /// How many of them must be the gallery's `omni`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        plain: Option<usize>,
        /// The designs the chain may use, by name (empty: any).
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        offered: Vec<String>,
    },
    /// The pose the wheel encoders give (odometry: x and y in mm, two numbers) after
    /// `routine` runs on the exercise's floor, within 2 % of the distance or 3 mm.
    Odometry {
        /// The routine the student runs, segments as in a scenario file.
        routine: Vec<Value>,
    },
}

fn default_rpm() -> f64 {
    30.0
}

/// One choice of a `Choice` question.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Choice {
    /// The choice as the student reads it.
    pub text: String,
    /// Whether this is the right answer (exactly one is).
    #[serde(default)]
    pub right: bool,
    /// What the checker says when this is picked: for a wrong one, the misconception it shows.
    pub feedback: String,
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
    /// A chain of modules by name (`I`, `II`, a gallery design's such as `omni-x`, or
    /// one of the exercise floor's `designs`), front to rear.
    Chain(Vec<String>),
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
            // "?" is serde_path_to_error's unknown place: a file cut short ends there.
            path: if path == "file" || path == "?" {
                what.to_owned()
            } else {
                path
            },
            message: crate::text::one_line(&e.into_inner().to_string()),
        }
    })
}

impl Exercise {
    /// Parses and checks an exercise file: its version, sizes, its parameters, that
    /// its start is a valid scene and that its own solution is a valid attempt. The
    /// exercise returned is the one as written (variant 0).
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
        let template: Value = parse(text, "file")?;
        Self::from_template(template, 0)
    }

    /// The exercise `template` makes with variant `variant`'s parameters.
    fn from_template(template: Value, variant: u32) -> Result<Self, ScenarioError> {
        let filled = variant::fill(&template, variant)?;
        let mut e: Self =
            serde_path_to_error::deserialize(filled).map_err(|e| ScenarioError::Syntax {
                path: crate::scenario::error_path(&e.path().to_string()),
                message: crate::text::one_line(&e.into_inner().to_string()),
            })?;
        e.variant = variant;
        if e.has_variants() {
            e.template = Some(template);
        }
        e.validate()?;
        Ok(e)
    }

    /// Variant `k` of this exercise (0: as written; 1 to `VARIANTS`: a student's).
    /// An exercise without parameters has one variant: itself.
    pub fn variant(&self, k: u32) -> Result<Self, ScenarioError> {
        match &self.template {
            Some(t) if k != self.variant => Self::from_template(t.clone(), k.min(VARIANTS)),
            _ => Ok(self.clone()),
        }
    }

    /// The variant the student called `name` works on: the same name always gives
    /// the same one; an empty name, the exercise as written.
    pub fn for_student(&self, name: &str) -> Result<Self, ScenarioError> {
        if !self.has_variants() {
            return Ok(self.clone());
        }
        self.variant(variant_of(name, &self.id))
    }

    /// Whether students get different variants: different numbers, or a choice
    /// question's choices in a different order.
    #[must_use]
    pub fn has_variants(&self) -> bool {
        !self.params.is_empty() || matches!(self.goal, Goal::Question(Question::Choice { .. }))
    }

    /// The exercise as a pretty-printed file that `Exercise::from_json` reads back:
    /// the file as written, parameters and all.
    #[must_use]
    pub fn to_json(&self) -> String {
        match &self.template {
            Some(t) => serde_json::to_string_pretty(t).unwrap_or_default(),
            None => serde_json::to_string_pretty(self).unwrap_or_default(),
        }
    }

    /// The module designs the exercise's floor declares (its `designs`), which its
    /// chains, questions and answers may name besides I, II and the gallery's.
    #[must_use]
    pub fn designs(&self) -> Vec<crate::Design> {
        self.start
            .floor
            .get("designs")
            .and_then(|v| serde_json::from_value(v.clone()).ok())
            .unwrap_or_default()
    }

    /// The longest routine the checker simulates (s).
    #[must_use]
    pub fn time_limit(&self) -> f64 {
        self.allowed.time_limit.unwrap_or_else(|| {
            let reference: f64 = self
                .solution
                .routine
                .iter()
                .filter_map(|s| s.get("duration")?.as_f64())
                .sum();
            (TIME_LIMIT_FACTOR * reference).max(TIME_LIMIT_MIN_S).ceil()
        })
    }

    /// The scenario an attempt makes of this exercise's start. The prototype's motor
    /// limit holds unless the exercise states its own.
    pub fn scenario(&self, attempt: &Attempt) -> Result<crate::Scenario, ScenarioError> {
        self.scenario_with(&attempt.routine, &attempt.events)
    }

    fn scenario_with(
        &self,
        routine: &[Value],
        events: &[Value],
    ) -> Result<crate::Scenario, ScenarioError> {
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
        if v.get("motor_limit").is_none() {
            v["motor_limit"] = serde_json::json!({"max_rpm": PROTOTYPE_RPM, "enforce": true});
        }
        v["version"] = Value::from(crate::scenario::SCENARIO_VERSION);
        v["chain"] = serde_json::to_value(&self.start.chain).unwrap_or(Value::Null);
        v["start_pose"] = serde_json::to_value(self.start.pose).unwrap_or(Value::Null);
        v["routine"] = Value::Array(routine.to_vec());
        v["events"] = Value::Array(events.to_vec());
        crate::Scenario::from_json(&v.to_string())
    }

    /// The scene the exercise starts from, with a question's routine to run if it has one.
    pub fn start_scenario(&self) -> Result<crate::Scenario, ScenarioError> {
        match &self.goal {
            Goal::Question(Question::Odometry { routine }) => self.scenario_with(routine, &[]),
            _ => self.scenario(&Attempt::default()),
        }
    }

    /// The model the attempt is simulated in.
    #[must_use]
    pub fn model(&self) -> Model {
        self.scenario(&Attempt::default())
            .map_or(Model::Kinematic, |s| s.floor.model)
    }

    /// What the student may use and how the attempt is judged, one sentence each,
    /// as the exercise panel and `exercise show` state them.
    #[must_use]
    pub fn rules(&self) -> Vec<String> {
        rules::rules(self)
    }
}

/// The prototype's motors: 30 rpm (with 27.3 mm wheels, about 86 mm/s).
pub const PROTOTYPE_RPM: f64 = 30.0;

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
