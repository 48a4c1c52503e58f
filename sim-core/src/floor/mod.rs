//! The floor: modules that drive alone or docked into chains, in the kinematic
//! or the contact model, with the docking mechanism between them.
//!
//! Modules are numbered in the order they were placed and keep their number.
//! A robot is a run of modules whose couplings are locked; it is named by any of
//! its modules, and it follows the command given to its front module.
//!
//! | file | holds |
//! | --- | --- |
//! | `params` | every parameter: [`FloorParams`], [`ContactParams`], [`DockingParams`], their ranges |
//! | `state` | the modules' and robots' state and the floor's bookkeeping |
//! | `events` | what the mechanism did or refused: [`FloorEvent`] |
//! | `mechanism` | docking and undocking: capture, the couplings' stages, the latch arms |
//! | `docking` | the capture check and the stages a coupling goes through |
//! | `advice` | the manoeuvre that fixes a sideways offset: strafe, or turn-drive-turn |
//! | `autodock` | the controller that drives a robot into capture |
//! | `step` | one step of the floor: the mechanism, then the chosen model |
//! | `collide` | overlap of convex polygons by separating axes, and where they touch |
//! | `solid` | the modules' bodies as solids: footprints, which pairs collide, `Bumped` |
//! | `wall` | boxes fixed to the floor: [`Wall`], which modules touch them, `HitWall` |
//! | `kinematic` | the kinematic model's step: a robot stops where it would overlap another or a wall |
//! | `contact` | the contact model's step, its banded solver, and the bodies' contact forces |
//! | `multibody` | the multibody model: chassis, wheels, rollers and casters as rapier bodies |

mod advice;
mod autodock;
pub mod collide;
mod contact;
mod docking;
mod events;
mod kinematic;
mod manoeuvre;
mod mechanism;
mod multibody;
pub mod params;
mod solid;
mod state;
mod step;
mod wall;

pub use autodock::AutoDockPhase;
pub use docking::{Capture, DockRefusal, Link, Stage, check, measure};
pub use events::{FloorEvent, FloorEventKind, MAX_EVENTS, WallTouch};
pub use manoeuvre::Manoeuvre;
pub use mechanism::SocketAxis;
pub use multibody::MultibodyParams;
pub use params::{ContactParams, DockingParams, FloorParams, ParamError};
pub use state::{ModuleState, Robot};
pub use wall::Wall;

use serde::{Deserialize, Serialize};

use crate::chain::MAX_MODULES;
use crate::error::ModelError;
use crate::routine::Command;

use autodock::AutoDock;
use contact::BandCholesky;
use state::LinkEntry;

/// Which model moves the modules.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Model {
    /// The paper's kinematics: wheels never slip, chains are rigid.
    #[default]
    Kinematic,
    /// Planar rigid bodies on friction contacts, motors, backlash between modules.
    Contact,
    /// Every chassis, wheel, roller and caster a rigid body in 3D (rapier), on joints.
    Multibody,
}

impl Model {
    /// The model a name (`kinematic`, `contact`) means.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "kinematic" => Some(Self::Kinematic),
            "contact" => Some(Self::Contact),
            "multibody" => Some(Self::Multibody),
            _ => None,
        }
    }

    /// The model's name, as files and the CLI write it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Kinematic => "kinematic",
            Self::Contact => "contact",
            Self::Multibody => "multibody",
        }
    }

    /// Every model, simplest first.
    pub const ALL: [Self; 3] = [Self::Kinematic, Self::Contact, Self::Multibody];
}

/// The floor and everything on it.
#[derive(Clone, Debug)]
pub struct Floor {
    params: FloorParams,
    model: Model,
    modules: Vec<ModuleState>,
    links: Vec<LinkEntry>,
    /// Each robot's command, kept at its front module's number.
    commands: Vec<Option<Command>>,
    robots: Vec<Robot>,
    autodocks: Vec<AutoDock>,
    events: Vec<FloorEvent>,
    dropped_events: usize,
    /// Pairs of solid modules (lower number first) touching after the last step.
    touching: Vec<(usize, usize)>,
    /// Fixed boxes no body passes through, by number.
    walls: Vec<Wall>,
    /// Modules and the walls they touched after the last step, as (module, wall).
    wall_touching: Vec<(usize, usize)>,
    time: f64,
    /// The contact step's matrix, kept between steps so its memory is reused.
    solver: BandCholesky,
    /// Radius about its origin of the largest module's footprint (mm), kept as modules
    /// are added: the broad phase of every contact test asks for it.
    body_reach: f64,
    /// The multibody model's rapier world, built on its first step.
    world: Option<Box<multibody::World>>,
}

/// Why a floor could not be set up or commanded.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FloorError {
    /// The model refused a chain, geometry or motor limit.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A contact or docking parameter is outside its range.
    #[error("{0}")]
    Param(#[from] ParamError),
    /// The floor already holds [`MAX_MODULES`] modules.
    #[error("a floor holds at most {MAX_MODULES} modules")]
    Full,
    /// No module has this number.
    #[error("there is no module {0}")]
    NoModule(usize),
    /// A robot was placed at a non-finite pose.
    #[error("the pose must be finite")]
    Pose,
    /// A wall that is not finite, not positive in size, or too large or far.
    #[error(
        "a wall must be finite, its length and width between 0 and {} mm, its centre within {} mm",
        crate::limits::WALL_SIZE,
        crate::limits::POSITION
    )]
    Wall,
    /// The floor already holds `limits::WALLS` walls.
    #[error("a floor holds at most {} walls", crate::limits::WALLS)]
    TooManyWalls,
}
