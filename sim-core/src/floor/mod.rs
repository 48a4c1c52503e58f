//! The floor: modules that drive alone or docked into chains, in the kinematic
//! or the contact model, with the docking mechanism between them.
//!
//! Modules are numbered in the order they were placed and keep their number.
//! A robot is a run of modules whose couplings are locked; it is named by any of
//! its modules, and it follows the command given to its front module.

mod autodock;
mod docking;
mod dynamics;
mod kinematic;

pub use autodock::AutoDockPhase;
pub use docking::{Capture, DockRefusal, DockingParams, Link, Stage, check, measure};

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

use crate::chain::{Chain, Geometry, MAX_MODULES};
use crate::contact::{BandCholesky, ContactParams};
use crate::error::ModelError;
use crate::integrate::Integrator;
use crate::kinematics::Kinematics;
use crate::latch::Latch;
use crate::module::ModuleType;
use crate::motor::MotorLimit;
use crate::roller::Rollers;
use crate::routine::Command;
use crate::twist::{Pose, Twist};

use autodock::AutoDock;

/// Which model moves the modules.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Model {
    /// The paper's kinematics: wheels never slip, chains are rigid.
    #[default]
    Kinematic,
    /// Planar rigid bodies on friction contacts, motors, backlash between modules.
    Contact,
}

impl Model {
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "kinematic" => Some(Self::Kinematic),
            "contact" => Some(Self::Contact),
            _ => None,
        }
    }

    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Kinematic => "kinematic",
            Self::Contact => "contact",
        }
    }
}

/// Everything physical about the floor's modules.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FloorParams {
    pub geometry: Geometry,
    pub contact: ContactParams,
    pub docking: DockingParams,
    pub latch: Latch,
    pub rollers: Rollers,
    pub motor_limit: MotorLimit,
    pub integrator: Integrator,
}

/// Most events a floor keeps: past it the oldest half is dropped (and counted), so a
/// long lesson keeps its latest news in bounded memory.
pub const MAX_EVENTS: usize = 4096;

/// One module's state.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModuleState {
    pub ty: ModuleType,
    /// Pose of the axle midpoint.
    pub pose: Pose,
    /// World velocity of the axle midpoint (mm/s) and turn rate (rad/s).
    pub velocity: DVec3,
    /// Wheel speeds (rad/s, left then right, mirrored-motor convention) and their commands.
    pub wheel_speed: [f64; 2],
    pub wheel_command: [f64; 2],
    /// Wheel and roller angles (rad, wrapped) and the rollers' spin rates (rad/s).
    pub wheel_angle: [f64; 2],
    pub roller_angle: [f64; 2],
    pub roller_rate: [f64; 2],
    /// Slip of each wheel's contact along its roller's axle (mm/s): zero when rolling cleanly.
    pub axle_slip: [f64; 2],
    /// Latch servo angle (rad): 0 unlocked with the caster down, `Latch::travel` locked.
    pub latch: f64,
}

impl ModuleState {
    fn new(ty: ModuleType, pose: Pose) -> Self {
        Self {
            ty,
            pose,
            velocity: DVec3::ZERO,
            wheel_speed: [0.0; 2],
            wheel_command: [0.0; 2],
            wheel_angle: [0.0; 2],
            roller_angle: [0.0; 2],
            roller_rate: [0.0; 2],
            axle_slip: [0.0; 2],
            latch: 0.0,
        }
    }

    /// World velocity of the module's point `local` (mm/s).
    #[must_use]
    pub fn point_velocity(&self, local: DVec2) -> DVec2 {
        let r = DVec2::from_angle(self.pose.theta).rotate(local);
        self.velocity.truncate() + self.velocity.z * r.perp()
    }
}

/// A robot: modules front to rear whose couplings are locked.
#[derive(Clone, Debug)]
pub struct Robot {
    modules: Vec<usize>,
    kinematics: Kinematics,
    /// The reference point R in the kinematic model, where it is integrated.
    pose: Pose,
    /// The body twist it performed in the last step (robot frame).
    twist: Twist,
    wheel_speeds: Vec<f64>,
}

impl Robot {
    /// Module numbers, front to rear.
    #[must_use]
    pub fn modules(&self) -> &[usize] {
        &self.modules
    }

    #[must_use]
    pub fn chain(&self) -> &Chain {
        self.kinematics.chain()
    }

    #[must_use]
    pub fn kinematics(&self) -> &Kinematics {
        &self.kinematics
    }

    /// Pose of R, the centroid of the wheel contacts.
    #[must_use]
    pub fn pose(&self) -> Pose {
        self.pose
    }

    #[must_use]
    pub fn twist(&self) -> Twist {
        self.twist
    }

    /// Wheel speeds in the Jacobian's order (rad/s).
    #[must_use]
    pub fn wheel_speeds(&self) -> &[f64] {
        &self.wheel_speeds
    }

    #[must_use]
    pub fn head(&self) -> usize {
        self.modules.first().copied().unwrap_or(0)
    }

    #[must_use]
    pub fn tail(&self) -> usize {
        self.modules.last().copied().unwrap_or(0)
    }
}

/// Something the docking mechanism did or refused.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FloorEvent {
    pub t: f64,
    /// A request (`dock`, `undock`, `auto_dock`), a stage reached (`locked`, `unlocked`,
    /// `separated`), or a command the robot could not follow (`command`).
    pub kind: &'static str,
    pub front: usize,
    pub rear: usize,
    pub ok: bool,
    pub message: String,
}

/// The floor and everything on it.
#[derive(Clone, Debug)]
pub struct Floor {
    params: FloorParams,
    model: Model,
    modules: Vec<ModuleState>,
    links: Vec<LinkEntry>,
    commands: Vec<Option<Command>>,
    robots: Vec<Robot>,
    autodocks: Vec<AutoDock>,
    events: Vec<FloorEvent>,
    dropped_events: usize,
    time: f64,
    solver: BandCholesky,
}

#[derive(Clone, Debug)]
struct LinkEntry {
    link: Link,
    /// Kinematic model: the rear robot's R pose from and to while the cone centres it.
    path: Option<(Pose, Pose)>,
}

/// Why a floor could not be set up or commanded.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FloorError {
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error("{0}")]
    Param(#[from] crate::contact::ParamError),
    #[error("a floor holds at most {MAX_MODULES} modules")]
    Full,
    #[error("there is no module {0}")]
    NoModule(usize),
    #[error("the pose must be finite")]
    Pose,
}

impl Floor {
    /// An empty floor.
    pub fn new(params: FloorParams, model: Model) -> Result<Self, FloorError> {
        params.geometry.validate()?;
        params.contact.validate()?;
        params.docking.validate()?;
        params.motor_limit.check()?;
        Ok(Self {
            params,
            model,
            modules: Vec::new(),
            links: Vec::new(),
            commands: Vec::new(),
            robots: Vec::new(),
            autodocks: Vec::new(),
            events: Vec::new(),
            dropped_events: 0,
            time: 0.0,
            solver: BandCholesky::zeros(0, 0),
        })
    }

    /// Places a robot of `types` (front first) with R at `pose`, its couplings locked.
    /// Returns its front module's number.
    pub fn add_robot(&mut self, types: &[ModuleType], pose: Pose) -> Result<usize, FloorError> {
        if !pose.is_finite() {
            return Err(FloorError::Pose);
        }
        let chain = Chain::new(types.to_vec(), self.params.geometry)?;
        if self.modules.len() + types.len() > MAX_MODULES {
            return Err(FloorError::Full);
        }
        let first = self.modules.len();
        for (k, ty) in types.iter().enumerate() {
            let at = pose.transform_point(DVec2::new(chain.axle_x(k), 0.0));
            let mut m = ModuleState::new(*ty, Pose::new(at.x, at.y, pose.theta));
            if types.len() > 1 {
                m.latch = self.params.latch.travel;
            }
            self.modules.push(m);
            self.commands.push(None);
        }
        for k in 1..types.len() {
            self.links.push(LinkEntry {
                link: Link {
                    front: first + k - 1,
                    rear: first + k,
                    stage: Stage::Locked,
                    time: 0.0,
                },
                path: None,
            });
        }
        self.rebuild_robots();
        Ok(first)
    }

    #[must_use]
    pub fn params(&self) -> &FloorParams {
        &self.params
    }

    #[must_use]
    pub fn model(&self) -> Model {
        self.model
    }

    #[must_use]
    pub fn time(&self) -> f64 {
        self.time
    }

    #[must_use]
    pub fn modules(&self) -> &[ModuleState] {
        &self.modules
    }

    #[must_use]
    pub fn robots(&self) -> &[Robot] {
        &self.robots
    }

    /// Couplings being made, held or undone.
    pub fn links(&self) -> impl Iterator<Item = &Link> {
        self.links.iter().map(|l| &l.link)
    }

    /// The latest events, oldest first (at most `MAX_EVENTS`).
    #[must_use]
    pub fn events(&self) -> &[FloorEvent] {
        &self.events
    }

    /// How many events there have ever been, kept or dropped: the difference between two
    /// readings is how many happened in between (the newest that many of `events`).
    #[must_use]
    pub fn event_count(&self) -> usize {
        self.dropped_events + self.events.len()
    }

    /// The robot module `m` belongs to.
    #[must_use]
    pub fn robot_of(&self, m: usize) -> Option<&Robot> {
        self.robots.iter().find(|r| r.modules.contains(&m))
    }

    /// The phase of the auto-dock driving the robot of module `m`, if one is.
    #[must_use]
    pub fn auto_dock_phase(&self, m: usize) -> Option<AutoDockPhase> {
        let head = self.robot_of(m)?.head();
        self.autodocks
            .iter()
            .find(|a| a.rear == head)
            .map(|a| a.phase)
    }

    /// Whether an auto-dock is driving any robot.
    #[must_use]
    pub fn auto_docking(&self) -> bool {
        !self.autodocks.is_empty()
    }

    /// Tells the robot of module `m` what to do from now on.
    pub fn set_command(&mut self, m: usize, command: Command) -> Result<(), FloorError> {
        let head = self.robot_of(m).ok_or(FloorError::NoModule(m))?.head();
        self.commands[head] = Some(command);
        Ok(())
    }

    /// How the rear robot's front connector stands behind the front robot's rear one.
    pub fn capture(&self, front: usize, rear: usize) -> Result<Capture, DockRefusal> {
        let (f, r) = self.ends(front, rear)?;
        Ok(self.capture_of(f, r))
    }

    fn capture_of(&self, f: usize, r: usize) -> Capture {
        let half = self.params.geometry.p / 2.0;
        let (mf, mr) = (&self.modules[f], &self.modules[r]);
        measure(
            mf.pose,
            mf.point_velocity(DVec2::new(-half, 0.0)),
            mr.pose,
            mr.point_velocity(DVec2::new(half, 0.0)),
            half,
        )
    }

    /// The front robot's tail and the rear robot's head, if they may be docked at all.
    fn ends(&self, front: usize, rear: usize) -> Result<(usize, usize), DockRefusal> {
        let fr = self.robot_of(front).ok_or(DockRefusal::NoModule(front))?;
        let rr = self.robot_of(rear).ok_or(DockRefusal::NoModule(rear))?;
        if fr.head() == rr.head() {
            return Err(DockRefusal::SameRobot);
        }
        let (f, r) = (fr.tail(), rr.head());
        // A connector is busy while a coupling at it is being made or undone.
        for l in self.links.iter().map(|e| &e.link) {
            let moving = !l.stage.locked() || l.stage == Stage::Unlatching;
            if l.front == f || (moving && l.rear == f) {
                return Err(DockRefusal::Busy(f));
            }
            if l.rear == r || (moving && l.front == r) {
                return Err(DockRefusal::Busy(r));
            }
        }
        let got = fr.modules.len() + rr.modules.len();
        if got > MAX_MODULES {
            return Err(DockRefusal::TooLong {
                got,
                max: MAX_MODULES,
            });
        }
        Ok((f, r))
    }

    /// Asks to dock the robot of `rear` behind the robot of `front`. Outside the
    /// capture tolerances it is refused, naming the measure, and nothing changes.
    pub fn dock(&mut self, front: usize, rear: usize) -> Result<(), DockRefusal> {
        let result = self.try_dock(front, rear);
        let message = match &result {
            Ok(()) => "accepted: the cone centres the modules, then the latch arms turn".to_owned(),
            Err(e) => e.to_string(),
        };
        self.log("dock", front, rear, result.is_ok(), message);
        result
    }

    fn try_dock(&mut self, front: usize, rear: usize) -> Result<(), DockRefusal> {
        let (f, r) = self.ends(front, rear)?;
        check(&self.capture_of(f, r), &self.params.docking)?;
        let path = (self.model == Model::Kinematic).then(|| self.centring_path(f, r));
        self.links.push(LinkEntry {
            link: Link {
                front: f,
                rear: r,
                stage: Stage::Centring,
                time: 0.0,
            },
            path,
        });
        self.autodocks.retain(|a| a.rear != r);
        // The mechanism holds both robots still until the pin locks.
        self.commands[r] = None;
        Ok(())
    }

    /// The rear robot's R pose now and once aligned exactly behind module `f`.
    fn centring_path(&self, f: usize, r: usize) -> (Pose, Pose) {
        let p = self.params.geometry.p;
        let front = self.modules[f].pose;
        let Some(rear) = self.robot_of(r) else {
            return (front, front);
        };
        let head_x = rear.chain().axle_x(0);
        let target = front.transform_point(DVec2::new(-p - head_x, 0.0));
        // The heading nearest the rear robot's, so the path does not spin a whole turn.
        let d = front.theta - rear.pose.theta;
        let theta =
            rear.pose.theta + d - (d / std::f64::consts::TAU).round() * std::f64::consts::TAU;
        (rear.pose, Pose::new(target.x, target.y, theta))
    }

    /// Asks to undock between module `after` and the module behind it.
    pub fn undock(&mut self, after: usize) -> Result<(), DockRefusal> {
        let found = self
            .links
            .iter_mut()
            .find(|l| l.link.front == after && l.link.stage == Stage::Locked);
        let result = match found {
            Some(l) => {
                l.link.stage = Stage::Unlatching;
                l.link.time = 0.0;
                Ok(l.link.rear)
            }
            None if after >= self.modules.len() => Err(DockRefusal::NoModule(after)),
            None => Err(DockRefusal::NotDocked {
                front: after,
                rear: after + 1,
            }),
        };
        let rear = *result.as_ref().unwrap_or(&after);
        let message = match &result {
            Ok(_) => "accepted: the latch arms turn back".to_owned(),
            Err(e) => e.to_string(),
        };
        self.log("undock", after, rear, result.is_ok(), message);
        result.map(|_| ())
    }

    /// Starts the auto-dock controller: it drives the robot of `rear` into the rear
    /// connector of the robot of `front` and docks it, or reports why it cannot.
    pub fn auto_dock(&mut self, front: usize, rear: usize) -> Result<(), DockRefusal> {
        let result = self.ends(front, rear);
        if let Ok((f, r)) = result {
            self.autodocks.retain(|a| a.rear != r);
            self.autodocks.push(AutoDock::new(f, r));
        }
        let message = match &result {
            Ok(_) => "started".to_owned(),
            Err(e) => e.to_string(),
        };
        self.log("auto_dock", front, rear, result.is_ok(), message);
        result.map(|_| ())
    }

    fn log(&mut self, kind: &'static str, front: usize, rear: usize, ok: bool, message: String) {
        if self.events.len() >= MAX_EVENTS {
            let half = MAX_EVENTS / 2;
            self.events.drain(..half);
            self.dropped_events += half;
        }
        self.events.push(FloorEvent {
            t: self.time,
            kind,
            front,
            rear,
            ok,
            message,
        });
    }

    /// Advances the floor by `dt` seconds. A non-finite or non-positive step does nothing.
    pub fn step(&mut self, dt: f64) {
        if !(dt.is_finite() && dt > 0.0) {
            return;
        }
        self.advance_mechanism(dt);
        self.run_autodocks(dt);
        match self.model {
            Model::Kinematic => self.step_kinematic(dt),
            Model::Contact => self.step_contact(dt),
        }
        self.time += dt;
    }

    fn advance_mechanism(&mut self, dt: f64) {
        let d = self.params.docking;
        let travel = self.params.latch.travel;
        let engage = d.engage.to_radians().min(travel);
        let mut changed = false;
        let mut happened = Vec::new();
        let mut i = 0;
        while i < self.links.len() {
            let l = &mut self.links[i].link;
            l.time += dt;
            let arm = self.modules[l.rear].latch;
            let next = match l.stage {
                Stage::Centring if l.time >= d.centring_time => Some(Stage::Latching),
                Stage::Latching if arm >= engage => Some(Stage::Locked),
                Stage::Unlatching if arm < engage => Some(Stage::Separating),
                _ => None,
            };
            if let Some(s) = next {
                l.stage = s;
                l.time = 0.0;
                match s {
                    Stage::Locked => happened.push(("locked", l.front, l.rear)),
                    Stage::Separating => happened.push(("unlocked", l.front, l.rear)),
                    _ => {}
                }
                changed |= matches!(s, Stage::Locked | Stage::Separating);
            }
            if l.stage == Stage::Separating && l.time >= d.separation / d.separation_speed {
                happened.push(("separated", l.front, l.rear));
                self.links.remove(i);
            } else {
                i += 1;
            }
        }
        for (kind, f, r) in happened {
            self.log(kind, f, r, true, format!("modules {f} and {r}"));
        }
        // Each arm turns towards its target at servo speed.
        let rate = d.servo_speed.to_radians() * dt;
        for m in 0..self.modules.len() {
            let target = self.latch_target(m);
            let a = &mut self.modules[m].latch;
            *a += (target - *a).clamp(-rate, rate);
        }
        if changed {
            self.rebuild_robots();
        }
    }

    /// A module's arm is up while any coupling it takes part in is latching or locked,
    /// except that the rear module of a coupling being undone turns its arm back.
    fn latch_target(&self, m: usize) -> f64 {
        let travel = self.params.latch.travel;
        let mut up = false;
        for e in &self.links {
            let l = &e.link;
            if l.rear == m && l.stage == Stage::Unlatching {
                return 0.0;
            }
            if (l.front == m || l.rear == m) && matches!(l.stage, Stage::Latching | Stage::Locked) {
                up = true;
            }
        }
        if up { travel } else { 0.0 }
    }

    /// Regroups modules into robots after a coupling locked or unlocked.
    fn rebuild_robots(&mut self) {
        let n = self.modules.len();
        let mut behind = vec![None; n];
        let mut has_front = vec![false; n];
        for e in &self.links {
            if e.link.stage.locked() {
                behind[e.link.front] = Some(e.link.rear);
                has_front[e.link.rear] = true;
            }
        }
        let old = std::mem::take(&mut self.robots);
        for head in (0..n).filter(|&m| !has_front[m]) {
            let mut modules = vec![head];
            let mut at = head;
            while let Some(next) = behind[at] {
                if modules.len() >= MAX_MODULES || modules.contains(&next) {
                    break;
                }
                modules.push(next);
                at = next;
            }
            let types: Vec<ModuleType> = modules.iter().map(|&m| self.modules[m].ty).collect();
            let Ok(chain) = Chain::new(types, self.params.geometry) else {
                continue;
            };
            let kept = old.iter().find(|r| r.modules == modules);
            let pose = kept.map_or_else(|| self.mean_pose(&modules), |r| r.pose);
            let (twist, wheel_speeds) = kept.map_or_else(
                || (Twist::ZERO, vec![0.0; 2 * modules.len()]),
                |r| (r.twist, r.wheel_speeds.clone()),
            );
            if kept.is_none() {
                // A new robot follows its front module's command.
                for &m in &modules[1..] {
                    self.commands[m] = None;
                }
            }
            self.robots.push(Robot {
                modules,
                kinematics: Kinematics::new(chain),
                pose,
                twist,
                wheel_speeds,
            });
        }
    }

    /// Mean axle position and heading of some modules: R for a chain.
    fn mean_pose(&self, modules: &[usize]) -> Pose {
        let n = modules.len().max(1) as f64;
        let (mut p, mut h) = (DVec2::ZERO, 0.0);
        let ref_theta = modules.first().map_or(0.0, |&m| self.modules[m].pose.theta);
        for &m in modules {
            let pose = self.modules[m].pose;
            p += pose.position();
            // Headings relative to the first, so a wrap at +-pi cannot split the mean.
            let d = pose.theta - ref_theta;
            h += d - (d / std::f64::consts::TAU).round() * std::f64::consts::TAU;
        }
        let p = p / n;
        Pose::new(p.x, p.y, ref_theta + h / n)
    }

    /// What robot `i` is told this step: a mechanism holding it, an auto-dock, or its command.
    fn command_of(&self, i: usize) -> Command {
        let robot = &self.robots[i];
        let d = self.params.docking;
        for e in &self.links {
            let l = &e.link;
            let involved = robot.modules.contains(&l.front) || robot.modules.contains(&l.rear);
            if !involved {
                continue;
            }
            if l.stage == Stage::Separating && robot.modules.contains(&l.rear) {
                return Command::Twist(Twist::new(-d.separation_speed, 0.0, 0.0));
            }
            if l.stage != Stage::Locked {
                return Command::Twist(Twist::ZERO);
            }
        }
        if let Some(a) = self.autodocks.iter().find(|a| a.rear == robot.head()) {
            return Command::Twist(a.twist);
        }
        self.commands[robot.head()]
            .clone()
            .unwrap_or(Command::Twist(Twist::ZERO))
    }

    fn run_autodocks(&mut self, dt: f64) {
        let mut i = 0;
        while i < self.autodocks.len() {
            let mut a = self.autodocks[i].clone();
            let outcome = a.update(self, dt);
            self.autodocks[i] = a.clone();
            match outcome {
                autodock::Outcome::Driving => i += 1,
                autodock::Outcome::Dock => {
                    self.autodocks.remove(i);
                    let ok = self.dock(a.front, a.rear).is_ok();
                    self.log(
                        "auto_dock",
                        a.front,
                        a.rear,
                        ok,
                        if ok {
                            "docked".to_owned()
                        } else {
                            "the final approach was refused".to_owned()
                        },
                    );
                }
                autodock::Outcome::Failed(why) => {
                    self.autodocks.remove(i);
                    self.log("auto_dock", a.front, a.rear, false, why);
                }
            }
        }
    }

    /// The pose and robot-frame twist of the robot of module `m` as the comparison sees it.
    #[must_use]
    pub fn robot_state(&self, m: usize) -> Option<(Pose, Twist)> {
        let r = self.robot_of(m)?;
        Some(match self.model {
            Model::Kinematic => (r.pose, r.twist),
            Model::Contact => {
                let pose = self.mean_pose(&r.modules);
                let n = r.modules.len() as f64;
                let v: DVec3 = r
                    .modules
                    .iter()
                    .map(|&k| self.modules[k].velocity)
                    .sum::<DVec3>()
                    / n;
                let local = DVec2::from_angle(-pose.theta).rotate(v.truncate());
                (pose, Twist::new(local.x, local.y, v.z))
            }
        })
    }

    /// The caster's height above the floor of module `m` (mm), from its latch arm.
    #[must_use]
    pub fn caster_lift(&self, m: usize) -> f64 {
        self.modules
            .get(m)
            .map_or(0.0, |s| self.params.latch.caster_lift(s.latch))
    }
}
