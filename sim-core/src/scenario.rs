//! Scenario files: a chain, its geometry, a start pose, a routine and a motor limit.
//!
//! Reading goes through a permissive "raw" form that serde fills, then every
//! value is checked and the first problem is reported with the field's path.

use serde::{Deserialize, Serialize};

use crate::chain::{Chain, Geometry, MAX_MODULES};
use crate::integrate::Integrator;
use crate::module::ModuleType;
use crate::motor::MotorLimit;
use crate::routine::{Command, Preset, Segment};
use crate::run::RunConfig;
use crate::twist::{Pose, Twist};

/// The file format this build writes and reads.
pub const SCENARIO_VERSION: u32 = 1;

/// Caps that keep a bad or hostile file from costing unbounded time or memory.
pub mod limits {
    /// Largest scenario file read (bytes).
    pub const FILE_BYTES: usize = 1 << 20;
    pub const SEGMENTS: usize = 1000;
    /// Longest segment (s).
    pub const SEGMENT_S: f64 = 3600.0;
    /// Longest routine (s).
    pub const ROUTINE_S: f64 = 36_000.0;
    /// Most integration steps a run may take.
    pub const STEPS: f64 = 1e7;
    pub const DT_MIN: f64 = 1e-5;
    pub const DT_MAX: f64 = 1.0;
    /// Largest linear speed (mm/s) and turn rate (rad/s) of a twist.
    pub const SPEED: f64 = 10_000.0;
    pub const TURN_RATE: f64 = 100.0;
    /// Largest wheel speed command (rad/s).
    pub const WHEEL_SPEED: f64 = 10_000.0;
    /// Largest start coordinate (mm) and heading (rad).
    pub const POSITION: f64 = 1e7;
    pub const HEADING: f64 = 1e6;
}

/// A validated scenario: everything a run needs.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    pub chain: Chain,
    pub start_pose: Pose,
    pub routine: Vec<Segment>,
    pub config: RunConfig,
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
        }
    }

    /// Parses and validates a scenario file's text.
    pub fn from_json(text: &str) -> Result<Self, ScenarioError> {
        if text.len() > limits::FILE_BYTES {
            return Err(ScenarioError::TooLarge(text.len()));
        }
        let mut de = serde_json::Deserializer::from_str(text);
        let raw: RawScenario = serde_path_to_error::deserialize(&mut de).map_err(|e| {
            let path = e.path().to_string();
            ScenarioError::Syntax {
                path: if path == "." { "file".to_owned() } else { path },
                message: e.into_inner().to_string(),
            }
        })?;
        raw.validate()
    }

    /// The scenario as a pretty-printed file that [`Scenario::from_json`] reads back.
    #[must_use]
    pub fn to_json(&self) -> String {
        let raw = RawScenario {
            version: SCENARIO_VERSION,
            chain: self.chain.modules().to_vec(),
            geometry: self.chain.geometry(),
            start_pose: self.start_pose,
            routine: self
                .routine
                .iter()
                .map(|s| match &s.command {
                    Command::Twist(t) => RawSegment {
                        twist: Some(*t),
                        wheels: None,
                        duration: s.duration,
                    },
                    Command::Wheels(w) => RawSegment {
                        twist: None,
                        wheels: Some(w.clone()),
                        duration: s.duration,
                    },
                })
                .collect(),
            motor_limit: self.config.motor_limit,
            dt: self.config.dt,
            integrator: self.config.integrator,
        };
        // Serialising plain numbers, strings and vectors cannot fail; an empty
        // string would only ever be a bug, and from_json would refuse it loudly.
        serde_json::to_string_pretty(&raw).unwrap_or_default()
    }

    /// Checks a scenario built in code (for example by the app) with the file's rules.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        Self::from_json(&self.to_json()).map(|_| ())
    }

    /// Total routine time (s).
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.routine.iter().map(|s| s.duration).sum()
    }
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
        if self.version != SCENARIO_VERSION {
            return Err(invalid(
                "version",
                format!(
                    "this build reads version {SCENARIO_VERSION}, the file is version {}",
                    self.version
                ),
            ));
        }
        let n = self.chain.len();
        if n == 0 || n > MAX_MODULES {
            return Err(invalid(
                "chain",
                format!("must have 1 to {MAX_MODULES} modules, got {n}"),
            ));
        }
        let g = self.geometry;
        let (lo, hi) = (*Geometry::RANGE.start(), *Geometry::RANGE.end());
        check_range("geometry.r", g.r, lo, hi, "mm")?;
        check_range("geometry.w", g.w, lo, hi, "mm")?;
        check_range("geometry.p", g.p, lo, hi, "mm")?;
        let p = self.start_pose;
        check_range(
            "start_pose.x",
            p.x,
            -limits::POSITION,
            limits::POSITION,
            "mm",
        )?;
        check_range(
            "start_pose.y",
            p.y,
            -limits::POSITION,
            limits::POSITION,
            "mm",
        )?;
        check_range(
            "start_pose.theta",
            p.theta,
            -limits::HEADING,
            limits::HEADING,
            "rad",
        )?;
        check_range(
            "motor_limit.max_rpm",
            self.motor_limit.max_rpm,
            1e-3,
            MotorLimit::MAX_RPM,
            "rpm",
        )?;
        check_range("dt", self.dt, limits::DT_MIN, limits::DT_MAX, "s")?;
        if self.routine.len() > limits::SEGMENTS {
            return Err(invalid(
                "routine",
                format!(
                    "has {} segments; at most {}",
                    self.routine.len(),
                    limits::SEGMENTS
                ),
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
        let steps = routine
            .iter()
            .map(|s| (s.duration / self.dt).ceil())
            .sum::<f64>();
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
        Ok(Scenario {
            chain,
            start_pose: p,
            routine,
            config: RunConfig {
                dt: self.dt,
                integrator: self.integrator,
                motor_limit: self.motor_limit,
            },
        })
    }
}

impl RawSegment {
    fn validate(self, at: &str, wheels: usize) -> Result<Segment, ScenarioError> {
        check_range(
            &format!("{at}.duration"),
            self.duration,
            0.0,
            limits::SEGMENT_S,
            "s",
        )?;
        if self.duration == 0.0 {
            return Err(invalid(format!("{at}.duration"), "must be positive, got 0"));
        }
        let command = match (self.twist, self.wheels) {
            (Some(t), None) => {
                check_range(
                    &format!("{at}.twist.vx"),
                    t.vx,
                    -limits::SPEED,
                    limits::SPEED,
                    "mm/s",
                )?;
                check_range(
                    &format!("{at}.twist.vy"),
                    t.vy,
                    -limits::SPEED,
                    limits::SPEED,
                    "mm/s",
                )?;
                check_range(
                    &format!("{at}.twist.omega"),
                    t.omega,
                    -limits::TURN_RATE,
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
                    check_range(
                        &format!("{at}.wheels[{j}]"),
                        *v,
                        -limits::WHEEL_SPEED,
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
