//! A read-only picture of the simulation for one frame: what the renderer draws.
//! It is built from sim-core's state (poses, wheel and roller phases, contacts)
//! and holds no behaviour; the renderer never reaches back into the model.

use std::sync::Arc;

use omnimod_sim::glam::DVec2;
use omnimod_sim::{
    Chain, Design, Latch, ModuleKind, ModuleType, Pose, Rollers, Twist, Wall, Wheel, WheelContact,
    WheelKind, WheelPhases,
};

use crate::trail::Trail;

#[derive(Clone, Debug, Default, PartialEq)]
pub struct SceneSnapshot {
    /// Every robot on the floor: a coupled chain, or a lone module.
    pub robots: Vec<RobotView>,
    /// Paths, each drawn in its colour and fading with age.
    pub trails: Vec<TrailView>,
    pub rollers: Rollers,
    pub latch: Latch,
    /// Simulated time (s), for the trails' fading.
    pub time: f64,
    /// Capture zones behind robots that another one is approaching.
    pub zones: Vec<ZoneView>,
    /// The picked exercise's target: where the robot must end, and how closely.
    pub goal: Option<GoalView>,
    /// A socket's axis and how far an approaching module is off it, while one is close
    /// behind or a dock was just refused.
    pub guides: Vec<GuideView>,
    /// Boxes fixed to the floor, as the floor holds them.
    pub walls: Vec<Wall>,
}

/// An exercise's target pose with its tolerances.
#[derive(Clone, Debug, PartialEq)]
pub struct GoalView {
    /// The robot as it must end: its chain at the goal pose (only its outline is drawn, so
    /// it is never mistaken for the real one).
    pub ghost: RobotView,
    /// How far R may end from the goal's position (mm); `None` when anywhere will do.
    pub position: Option<f64>,
    /// How far the heading may end from the goal's, either way (rad); `None` when any
    /// heading will do, and then no ghost is drawn, as it would show a heading.
    pub heading: Option<f64>,
}

/// The axis of a female socket and a male tip's offset from it: what a student
/// steering a lone module into the socket has to line up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GuideView {
    /// The front robot's female socket (world mm) and heading; the axis runs back from it.
    pub socket: DVec2,
    pub heading: f64,
    /// The approaching male tip: sideways off the axis (mm, to its left positive) and
    /// the distance still to go along it (mm), as `Floor::capture` measures them.
    pub lateral: f64,
    pub gap: f64,
    /// The sideways offset capture accepts (mm): the offset shows green within it.
    pub tolerance: f64,
}

impl GuideView {
    /// The male tip (world mm).
    pub fn tip(&self) -> DVec2 {
        self.foot() + DVec2::from_angle(self.heading).perp() * self.lateral
    }

    /// The point of the axis beside the tip (world mm).
    pub fn foot(&self) -> DVec2 {
        self.socket - DVec2::from_angle(self.heading) * self.gap
    }
}

/// Where a male connector must arrive to be captured by a female socket.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ZoneView {
    /// The socket (world, mm) and the heading the approaching module must share.
    pub socket: DVec2,
    pub heading: f64,
    /// The capture tolerances: sideways half-width and depth (mm).
    pub lateral: f64,
    pub gap: f64,
    /// The approaching connector is in capture now: a dock would be accepted.
    pub inside: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct RobotView {
    /// Pose of the reference point R in the world.
    pub pose: Pose,
    /// The body twist it performs now (robot frame).
    pub twist: Twist,
    pub modules: Vec<ModuleView>,
    /// In the Jacobian's order.
    pub wheels: Vec<WheelView>,
    /// A lone module's free rotation point Q (robot frame), where it can turn with no wheel turning.
    pub free_rotation: Option<DVec2>,
    /// Whether the scene marks the instantaneous centre of rotation: an exercise that
    /// asks where it is turns the marker off.
    pub show_icr: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ModuleView {
    /// The paper's type or a design.
    pub kind: ModuleKind,
    /// Its design at the floor's geometry: body, connectors, wheels, castors.
    pub design: Arc<Design>,
    /// Axle position along `x_R` (mm).
    pub axle_x: f64,
    /// Latch servo angle (rad, 0 unlocked, `Latch::travel` locked).
    pub latch_angle: f64,
    /// A module is docked to the one in front of it (its male connector is in that one's female).
    pub docked_front: bool,
    /// How the chassis sits on its wheels: level and at rest in the planar models.
    pub tilt: Tilt,
}

/// A chassis's attitude and height on its wheels, from the multibody model's state: the
/// chassis and everything fixed to it turn about the axle's midpoint and rise by `heave`.
/// The wheels stay on the floor.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Tilt {
    /// Nose down positive (rad), about the module's y axis.
    pub pitch: f64,
    /// Left side up positive (rad), about the module's x axis.
    pub roll: f64,
    /// Above where the chassis rests on a level floor (mm).
    pub heave: f64,
}

impl Tilt {
    pub const LEVEL: Self = Self {
        pitch: 0.0,
        roll: 0.0,
        heave: 0.0,
    };

    /// Whether it changes nothing drawn (a non-finite value counts as level: never a
    /// chassis flung off the screen).
    pub fn is_level(&self) -> bool {
        let all = [self.pitch, self.roll, self.heave];
        all.iter().any(|v| !v.is_finite()) || all.iter().all(|v| *v == 0.0)
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WheelView {
    /// The module it belongs to (an index into `RobotView::modules`).
    pub module: usize,
    /// Contact point in R (mm).
    pub position: DVec2,
    /// Direction a positive wheel speed drives the contact, in R.
    pub drive: DVec2,
    /// Swedish or fixed.
    pub kind: WheelKind,
    /// Roller angle (rad).
    pub gamma: f64,
    /// Rollers around it, as its design has them (0 for a fixed wheel); the scene
    /// draws the paper's modules with the floor's `Rollers::count`.
    pub rollers: u32,
    pub radius: f64,
    /// Direction of the ground roller's axle in R.
    pub roller_axis: DVec2,
    /// Wheel angle in the wheel-speed convention (rad).
    pub phase: f64,
    /// Roller angle about its axle (rad).
    pub roller_phase: f64,
    /// Velocity of the wheel centre over the ground, robot frame (mm/s).
    pub ground_velocity: DVec2,
    /// Spinning faster than its motor can.
    pub over_limit: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct TrailView {
    pub kind: TrailKind,
    /// World points (mm) with their times (s), oldest first.
    pub points: Vec<(f64, DVec2)>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrailKind {
    /// The chain's reference point R.
    Reference,
    /// One module's axle centre, coloured by its paper type (`None`: another design).
    Module(Option<ModuleType>),
    /// R's path in the kinematic and in the contact model, from a comparison.
    Kinematic,
    Contact,
}

impl TrailView {
    pub fn new(kind: TrailKind, trail: &Trail) -> Self {
        Self {
            kind,
            points: trail.points().to_vec(),
        }
    }
}

/// What one robot is doing in a frame, in sim-core's terms.
#[derive(Clone, Copy, Debug)]
pub struct RobotState<'a> {
    pub chain: &'a Chain,
    pub pose: Pose,
    pub twist: Twist,
    pub wheel_speeds: &'a [f64],
    pub over_limit: &'a [bool],
    pub phases: &'a WheelPhases,
    /// Each module's latch angle, front first (a missing one is unlocked).
    pub latch_angles: &'a [f64],
}

impl RobotView {
    pub fn new(state: &RobotState<'_>, rollers: &Rollers) -> Self {
        let chain = state.chain;
        let modules = chain
            .modules()
            .iter()
            .enumerate()
            .map(|(k, kind)| ModuleView {
                kind: kind.clone(),
                design: Arc::clone(&chain.designs()[k]),
                axle_x: chain.axle_x(k),
                latch_angle: state.latch_angles.get(k).copied().unwrap_or(0.0),
                docked_front: k > 0,
                tilt: Tilt::LEVEL,
            })
            .collect();
        let wheels = chain
            .wheels()
            .iter()
            .enumerate()
            .map(|(i, w)| {
                let speed = state.wheel_speeds.get(i).copied().unwrap_or(0.0);
                wheel_view(w, w.contact(state.twist, speed, rollers), state, i)
            })
            .collect();
        Self {
            pose: state.pose,
            twist: state.twist,
            modules,
            wheels,
            free_rotation: chain.free_rotation_point(),
            show_icr: true,
        }
    }

    /// The same robot with each module's chassis at its tilt, front first (a module
    /// past the list's end stays level).
    #[must_use]
    pub fn tilted(mut self, tilts: &[Tilt]) -> Self {
        for (module, tilt) in self.modules.iter_mut().zip(tilts) {
            module.tilt = *tilt;
        }
        self
    }
}

fn wheel_view(w: &Wheel, contact: WheelContact, state: &RobotState<'_>, i: usize) -> WheelView {
    WheelView {
        module: w.module,
        position: w.position,
        drive: w.drive_direction(),
        kind: w.kind,
        gamma: w.gamma,
        rollers: w.rollers,
        radius: w.radius,
        roller_axis: w.roller_axis(),
        phase: state.phases.wheel.get(i).copied().unwrap_or(0.0),
        roller_phase: state.phases.roller.get(i).copied().unwrap_or(0.0),
        ground_velocity: contact.ground_velocity,
        over_limit: state.over_limit.get(i).copied().unwrap_or(false),
    }
}
