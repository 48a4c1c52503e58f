//! Scenario files: a chain, its geometry, a start pose, a routine and a motor limit.
//!
//! Reading goes through a permissive "raw" form that serde fills, then every
//! value is checked and the first problem is reported with the field's path.

use serde::{Deserialize, Serialize};

use crate::chain::{Chain, Geometry, MAX_MODULES};
use crate::contact::{ContactParams, ParamError};
use crate::floor::{DockingParams, Model};
use crate::integrate::Integrator;
use crate::latch::Latch;
use crate::limits;
use crate::module::ModuleType;
use crate::motor::MotorLimit;
use crate::roller::Rollers;
use crate::routine::{Command, Preset, Segment};
use crate::run::RunConfig;
use crate::twist::{Pose, Twist};

/// The file format this build writes. It reads this one and version 1, which had
/// no other robots, events or physical parameters.
pub const SCENARIO_VERSION: u32 = 2;
const OLDEST_VERSION: u32 = 1;

/// Most docking events a scenario may hold.
pub const MAX_EVENTS: usize = 1000;

/// A validated scenario: everything a run needs.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    pub chain: Chain,
    pub start_pose: Pose,
    pub routine: Vec<Segment>,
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
    /// The model a plain run uses.
    pub model: Model,
    pub contact: ContactParams,
    pub docking: DockingParams,
    /// Rollers per wheel (the contact model's ripple) and the latch's caster lift.
    pub rollers: Rollers,
    pub latch: Latch,
}

impl Default for FloorSetup {
    fn default() -> Self {
        Self {
            robots: Vec::new(),
            events: Vec::new(),
            model: Model::Kinematic,
            contact: ContactParams::default(),
            docking: DockingParams::default(),
            rollers: Rollers::default(),
            latch: Latch::default(),
        }
    }
}

/// A request to the docking mechanism at time `at` (s).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Event {
    pub at: f64,
    pub action: Action,
}

/// What an event asks. Robots are named by any of their modules' numbers.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Action {
    /// Dock the robot of `rear` behind the robot of `front`.
    Dock { front: usize, rear: usize },
    /// Undock between module `after` and the module behind it.
    Undock { after: usize },
    /// Drive the robot of `rear` into the rear connector of the robot of `front`, then dock.
    AutoDock { front: usize, rear: usize },
}

/// Why a scenario file was refused. Displays as one line naming the field.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ScenarioError {
    #[error("the file has more than {max} bytes, the most a scenario may have", max = limits::FILE_BYTES)]
    TooLarge(usize),
    #[error("{path}: {message}")]
    Syntax { path: String, message: String },
    #[error("{field}: {problem}")]
    Invalid { field: String, problem: String },
}

fn invalid(field: impl Into<String>, problem: impl Into<String>) -> ScenarioError {
    ScenarioError::Invalid {
        field: field.into(),
        problem: problem.into(),
    }
}

/// The file's shape. Unknown fields are refused so that a typo ("duraton") is
/// reported instead of silently ignored.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScenario {
    version: u32,
    chain: Vec<ModuleType>,
    #[serde(default)]
    geometry: Geometry,
    #[serde(default)]
    start_pose: Pose,
    #[serde(default)]
    routine: Vec<RawSegment>,
    #[serde(default = "paper_limit")]
    motor_limit: MotorLimit,
    #[serde(default = "default_dt")]
    dt: f64,
    #[serde(default)]
    integrator: Integrator,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    robots: Vec<RawRobot>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    events: Vec<RawEvent>,
    #[serde(default)]
    model: Model,
    #[serde(default)]
    contact: ContactParams,
    #[serde(default)]
    docking: DockingParams,
    #[serde(default)]
    rollers: Rollers,
    #[serde(default)]
    latch: Latch,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRobot {
    chain: Vec<ModuleType>,
    #[serde(default)]
    pose: Pose,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawEvent {
    at: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    dock: Option<Pair>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    undock: Option<After>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    auto_dock: Option<Pair>,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Pair {
    front: usize,
    rear: usize,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct After {
    after: usize,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSegment {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    twist: Option<Twist>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    wheels: Option<Vec<f64>>,
    duration: f64,
}

fn paper_limit() -> MotorLimit {
    RunConfig::default().motor_limit
}

fn default_dt() -> f64 {
    RunConfig::default().dt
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
        raw.validate()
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
        self.to_raw().validate().map(|_| ())
    }

    /// Total routine time (s).
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.routine.iter().map(|s| s.duration).sum()
    }

    fn to_raw(&self) -> RawScenario {
        let segment = |s: &Segment| {
            let (twist, wheels) = match &s.command {
                Command::Twist(t) => (Some(*t), None),
                Command::Wheels(w) => (None, Some(w.clone())),
            };
            RawSegment {
                twist,
                wheels,
                duration: s.duration,
            }
        };
        RawScenario {
            version: SCENARIO_VERSION,
            chain: self.chain.modules().to_vec(),
            geometry: self.chain.geometry(),
            start_pose: self.start_pose,
            routine: self.routine.iter().map(segment).collect(),
            motor_limit: self.config.motor_limit,
            dt: self.config.dt,
            integrator: self.config.integrator,
            robots: self
                .floor
                .robots
                .iter()
                .map(|(c, p)| RawRobot {
                    chain: c.modules().to_vec(),
                    pose: *p,
                })
                .collect(),
            events: self.floor.events.iter().map(RawEvent::from_event).collect(),
            model: self.floor.model,
            contact: self.floor.contact,
            docking: self.floor.docking,
            rollers: self.floor.rollers,
            latch: self.floor.latch,
        }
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

impl RawEvent {
    fn from_event(e: &Event) -> Self {
        let mut raw = Self {
            at: e.at,
            dock: None,
            undock: None,
            auto_dock: None,
        };
        match e.action {
            Action::Dock { front, rear } => raw.dock = Some(Pair { front, rear }),
            Action::Undock { after } => raw.undock = Some(After { after }),
            Action::AutoDock { front, rear } => raw.auto_dock = Some(Pair { front, rear }),
        }
        raw
    }

    fn validate(self, at: &str, modules: usize) -> Result<Event, ScenarioError> {
        check_range(&format!("{at}.at"), self.at, 0.0, limits::ROUTINE_S, "s")?;
        let module = |field: &str, m: usize| {
            if m < modules {
                Ok(m)
            } else {
                Err(invalid(
                    format!("{at}.{field}"),
                    format!("there are modules 0 to {}, got {m}", modules - 1),
                ))
            }
        };
        let action = match (self.dock, self.undock, self.auto_dock) {
            (Some(p), None, None) => Action::Dock {
                front: module("dock.front", p.front)?,
                rear: module("dock.rear", p.rear)?,
            },
            (None, Some(u), None) => Action::Undock {
                after: module("undock.after", u.after)?,
            },
            (None, None, Some(p)) => Action::AutoDock {
                front: module("auto_dock.front", p.front)?,
                rear: module("auto_dock.rear", p.rear)?,
            },
            _ => {
                return Err(invalid(
                    at,
                    "needs exactly one of \"dock\", \"undock\" or \"auto_dock\"",
                ));
            }
        };
        Ok(Event {
            at: self.at,
            action,
        })
    }
}

fn param(section: &str, e: ParamError) -> ScenarioError {
    invalid(
        format!("{section}.{}", e.field),
        format!(
            "must be between {} and {} {}, got {}",
            e.lo, e.hi, e.unit, e.value
        ),
    )
}

#[derive(Deserialize)]
struct VersionOnly {
    version: u32,
}

fn check_version(version: u32) -> Result<(), ScenarioError> {
    if (OLDEST_VERSION..=SCENARIO_VERSION).contains(&version) {
        return Ok(());
    }
    Err(invalid(
        "version",
        format!(
            "this build reads versions {OLDEST_VERSION} to {SCENARIO_VERSION}, the file is version {version}"
        ),
    ))
}

/// Most characters of the file's text a message echoes: a pasted megabyte is not a message.
const ECHO_CHARS: usize = 200;

/// Messages echo the file's text; a control character would break the one-line rule,
/// and a long text would drown it.
pub(crate) fn one_line(s: &str) -> String {
    let mut out: String = s
        .chars()
        .take(ECHO_CHARS)
        .flat_map(|c| {
            if c.is_control() {
                c.escape_default().collect::<Vec<_>>()
            } else {
                vec![c]
            }
        })
        .collect();
    if s.chars().nth(ECHO_CHARS).is_some() {
        out.push_str("...");
    }
    out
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

/// `v` within `[-max, max]`, or the message naming `field`.
fn symmetric(field: &str, v: f64, max: f64, unit: &str) -> Result<(), ScenarioError> {
    check_range(field, v, -max, max, unit)
}

fn check_range(field: &str, v: f64, lo: f64, hi: f64, unit: &str) -> Result<(), ScenarioError> {
    if !v.is_finite() {
        return Err(invalid(field, format!("must be a finite number, got {v}")));
    }
    if v < lo || v > hi {
        return Err(invalid(
            field,
            format!("must be between {lo} and {hi} {unit}, got {v}"),
        ));
    }
    Ok(())
}

impl RawScenario {
    fn validate(self) -> Result<Scenario, ScenarioError> {
        check_version(self.version)?;
        let n = self.chain.len();
        if n == 0 || n > MAX_MODULES {
            return Err(invalid(
                "chain",
                format!("must have 1 to {MAX_MODULES} modules, got {n}"),
            ));
        }
        let g = self.geometry;
        let (lo, hi) = (*Geometry::RANGE.start(), *Geometry::RANGE.end());
        for (field, v) in [
            ("geometry.r", g.r),
            ("geometry.w", g.w),
            ("geometry.p", g.p),
        ] {
            check_range(field, v, lo, hi, "mm")?;
        }
        let p = self.start_pose;
        symmetric("start_pose.x", p.x, limits::POSITION, "mm")?;
        symmetric("start_pose.y", p.y, limits::POSITION, "mm")?;
        symmetric("start_pose.theta", p.theta, limits::HEADING, "rad")?;
        self.motor_limit
            .check()
            .map_err(|e| invalid("motor_limit.max_rpm", e.to_string()))?;
        check_range("dt", self.dt, limits::DT_MIN, limits::DT_MAX, "s")?;
        let count = self.routine.len();
        if count > limits::SEGMENTS {
            return Err(invalid(
                "routine",
                format!("has {count} segments; at most {}", limits::SEGMENTS),
            ));
        }
        let routine = self
            .routine
            .into_iter()
            .enumerate()
            .map(|(i, s)| s.validate(&format!("routine[{i}]"), 2 * n))
            .collect::<Result<Vec<_>, _>>()?;
        let total: f64 = routine.iter().map(|s| s.duration).sum();
        if total > limits::ROUTINE_S {
            return Err(invalid(
                "routine",
                format!("lasts {total} s; at most {} s", limits::ROUTINE_S),
            ));
        }
        let steps: f64 = routine.iter().map(|s| (s.duration / self.dt).ceil()).sum();
        if steps > limits::STEPS {
            return Err(invalid(
                "dt",
                format!(
                    "{} s steps over {total} s make {steps:.0} steps; at most {:.0}",
                    self.dt,
                    limits::STEPS
                ),
            ));
        }
        let chain = Chain::new(self.chain, g).map_err(|e| invalid("chain", e.to_string()))?;
        let mut modules = chain.len();
        let mut robots = Vec::with_capacity(self.robots.len());
        for (i, r) in self.robots.into_iter().enumerate() {
            let at = format!("robots[{i}]");
            modules += r.chain.len();
            if r.chain.is_empty() || modules > MAX_MODULES {
                return Err(invalid(
                    format!("{at}.chain"),
                    format!(
                        "the floor holds 1 to {MAX_MODULES} modules in all, this robot makes {modules}"
                    ),
                ));
            }
            symmetric(&format!("{at}.pose.x"), r.pose.x, limits::POSITION, "mm")?;
            symmetric(&format!("{at}.pose.y"), r.pose.y, limits::POSITION, "mm")?;
            symmetric(
                &format!("{at}.pose.theta"),
                r.pose.theta,
                limits::HEADING,
                "rad",
            )?;
            let c = Chain::new(r.chain, g)
                .map_err(|e| invalid(format!("{at}.chain"), e.to_string()))?;
            robots.push((c, r.pose));
        }
        if self.events.len() > MAX_EVENTS {
            return Err(invalid(
                "events",
                format!("has {} events; at most {MAX_EVENTS}", self.events.len()),
            ));
        }
        let mut events = self
            .events
            .into_iter()
            .enumerate()
            .map(|(i, e)| e.validate(&format!("events[{i}]"), modules))
            .collect::<Result<Vec<_>, _>>()?;
        events.sort_by(|a, b| a.at.total_cmp(&b.at));
        self.contact.validate().map_err(|e| param("contact", e))?;
        self.docking.validate().map_err(|e| param("docking", e))?;
        if !(4..=16).contains(&self.rollers.count) {
            return Err(invalid(
                "rollers.count",
                format!(
                    "must be 4 to 16 rollers per wheel, got {}",
                    self.rollers.count
                ),
            ));
        }
        check_range("rollers.radius", self.rollers.radius, 1.0, 30.0, "mm")?;
        check_range("latch.lift", self.latch.lift, 1.0, 40.0, "mm")?;
        let l = self.latch;
        let d = Latch::default();
        let shape = [
            (l.travel, d.travel),
            (l.ball_radius, d.ball_radius),
            (l.rest_angle, d.rest_angle),
            (l.pivot_x, d.pivot_x),
        ];
        if shape
            .iter()
            .any(|(a, b)| (a - b).abs() > 1e-12 || !a.is_finite())
        {
            return Err(invalid(
                "latch",
                "only the caster lift may be changed; the arm's travel and shape are the prototype's",
            ));
        }
        let contact_steps = total / self.contact.dt;
        if self.model == Model::Contact && contact_steps > limits::STEPS {
            return Err(invalid(
                "contact.dt",
                format!(
                    "{} s steps over {total} s make {contact_steps:.0} steps; at most {:.0}",
                    self.contact.dt,
                    limits::STEPS
                ),
            ));
        }
        Ok(Scenario {
            chain,
            start_pose: p,
            routine,
            config: RunConfig {
                dt: self.dt,
                integrator: self.integrator,
                motor_limit: self.motor_limit,
            },
            floor: FloorSetup {
                robots,
                events,
                model: self.model,
                contact: self.contact,
                docking: self.docking,
                rollers: self.rollers,
                latch: self.latch,
            },
        })
    }
}

impl RawSegment {
    fn validate(self, at: &str, wheels: usize) -> Result<Segment, ScenarioError> {
        let duration = format!("{at}.duration");
        check_range(&duration, self.duration, 0.0, limits::SEGMENT_S, "s")?;
        if self.duration == 0.0 {
            return Err(invalid(duration, "must be positive, got 0"));
        }
        let command = match (self.twist, self.wheels) {
            (Some(t), None) => {
                symmetric(&format!("{at}.twist.vx"), t.vx, limits::SPEED, "mm/s")?;
                symmetric(&format!("{at}.twist.vy"), t.vy, limits::SPEED, "mm/s")?;
                symmetric(
                    &format!("{at}.twist.omega"),
                    t.omega,
                    limits::TURN_RATE,
                    "rad/s",
                )?;
                Command::Twist(t)
            }
            (None, Some(w)) => {
                if w.len() != wheels {
                    return Err(invalid(
                        format!("{at}.wheels"),
                        format!("the chain has {wheels} wheels, got {} speeds", w.len()),
                    ));
                }
                for (j, v) in w.iter().enumerate() {
                    symmetric(
                        &format!("{at}.wheels[{j}]"),
                        *v,
                        limits::WHEEL_SPEED,
                        "rad/s",
                    )?;
                }
                Command::Wheels(w)
            }
            (Some(_), Some(_)) => {
                return Err(invalid(at, "give either \"twist\" or \"wheels\", not both"));
            }
            (None, None) => return Err(invalid(at, "needs a \"twist\" or \"wheels\" command")),
        };
        Ok(Segment {
            command,
            duration: self.duration,
        })
    }
}
