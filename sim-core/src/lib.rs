//! # omnimod-sim
//!
//! The kinematics of the modular omnidirectional robot of Lucio-Reyna et al.,
//! "Development of an Omnidirectional Modular Robot": differential-drive modules
//! with two Mecanum wheels that dock into chains of 2n-wheel robots.
//!
//! Pure maths: no clocks (every step takes `dt`), no global state, no I/O,
//! deterministic. Units are mm, s and rad. Wheel speeds follow the paper's
//! mirrored-motor convention: a positive speed drives a left wheel towards
//! `+x_R` and a right wheel towards `-x_R`.
//!
//! ```
//! use omnimod_sim::{Chain, Kinematics, ModuleType, MotorLimit, Twist};
//! let chain = Chain::with_types(&[ModuleType::I, ModuleType::II])?;
//! let kin = Kinematics::new(chain);
//! assert!(kin.mobility().holonomic());
//! let strafe = kin.inverse(Twist::new(0.0, 50.0, 0.0), &MotorLimit::default())?;
//! let back = kin.forward(&strafe.wheel_speeds)?;
//! assert!((back.twist.vy - 50.0).abs() < 1e-9);
//! # Ok::<(), omnimod_sim::ModelError>(())
//! ```

#![warn(missing_docs)]

mod chain;
pub mod compare;
mod dc_motor;
pub mod design;
mod error;
pub mod exercise;
#[cfg(not(target_arch = "wasm32"))]
pub mod files;
pub mod floor;
mod geometry;
mod identified;
mod integrate;
mod jacobian;
mod kinematics;
mod latch;
pub mod limits;
pub mod linalg;
mod module;
mod motor;
pub mod rng;
mod roller;
mod routine;
mod run;
pub mod scenario;
pub mod text;
mod twist;

pub use chain::{Chain, MAX_MODULES};
pub use compare::{
    BodyRmse, CompareError, Comparing, Comparison, FloorRun, Rmse, Runner, compare, floor_of,
    run_floor, segment_note, segment_seconds, step_of,
};
pub use dc_motor::DcMotor;
pub use design::{Design, ModuleKind, WheelKind, WheelSpec};
pub use error::ModelError;
pub use exercise::{Attempt, Exercise, Verdict};
pub use floor::{
    ContactParams, DockRefusal, DockingParams, Floor, FloorEvent, FloorEventKind, FloorParams,
    Model, MultibodyParams, Wall, WallTouch,
};
pub use geometry::Geometry;
pub use identified::FITTED_ON;
pub use integrate::Integrator;
pub use jacobian::{Jacobian, Mobility, RANK_TOLERANCE, RobotKind};
pub use kinematics::{Closure, ForwardResult, Kinematics, WheelCommand};
pub use latch::Latch;
pub use module::{ModuleType, Wheel};
pub use motor::{MotorLimit, Saturation};
pub use roller::{Rollers, WheelContact, WheelPhases, roller_rates};
pub use routine::{Command, PAPER_SEGMENT_S, Preset, Segment};
pub use run::{Motion, RunConfig, Sample, SegmentReport, step_count};
pub use scenario::{Scenario, ScenarioError};
pub use twist::{Pose, Twist};

/// Re-exported so callers can build and read vectors without naming glam's version.
pub use glam;
