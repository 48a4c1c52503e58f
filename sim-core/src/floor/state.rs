//! The floor's state: each module's pose, velocity, wheels and latch; the robots the
//! locked couplings make of them; and the bookkeeping that regroups them.

use std::sync::Arc;

use glam::{DVec2, DVec3};
use serde::Serialize;

use super::contact::BandCholesky;
use super::docking::{Link, Stage};
use super::{Floor, FloorError, FloorParams, Model};
use crate::chain::{Chain, MAX_MODULES};
use crate::design::{Design, ModuleKind};
use crate::kinematics::Kinematics;
use crate::module::ModuleType;
use crate::routine::Command;
use crate::twist::{Pose, Twist};

/// One module's state.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModuleState {
    /// What the module is: one of the paper's types or a design.
    pub kind: ModuleKind,
    /// Its design at the floor's geometry: wheels, body, connectors.
    #[serde(skip)]
    pub design: Arc<Design>,
    /// Pose of the axle midpoint.
    pub pose: Pose,
    /// World velocity of the axle midpoint (mm/s) and turn rate (rad/s).
    pub velocity: DVec3,
    /// Wheel speeds (rad/s, one per driven wheel in its design's order; the paper's: left then right).
    pub wheel_speed: Vec<f64>,
    /// The speeds the wheels are told (rad/s, left then right).
    pub wheel_command: Vec<f64>,
    /// Wheel angles (rad, wrapped to one turn, left then right).
    pub wheel_angle: Vec<f64>,
    /// What the wheel encoders read: the angle each wheel has turned since the
    /// start (rad, not wrapped), left then right, in the wheel-speed convention.
    pub encoder: Vec<f64>,
    /// Angles of the ground rollers about their axles (rad, wrapped).
    pub roller_angle: Vec<f64>,
    /// The ground rollers' spin rates (rad/s).
    pub roller_rate: Vec<f64>,
    /// Slip of each wheel's contact along its roller's axle (mm/s): zero when rolling cleanly.
    pub axle_slip: Vec<f64>,
    /// Latch servo angle (rad): 0 unlocked with the caster down, `Latch::travel` locked.
    pub latch: f64,
    /// Normal load on each driven wheel (N, its design's order): equal shares of the
    /// weight in the contact model, what the floor pushes back in the multibody model.
    pub wheel_load: Vec<f64>,
    /// Normal load on the latch arm's caster (N; zero once lifted).
    pub caster_load: f64,
    /// Chassis pitch (rad, nose down positive) and roll (rad, left side up positive):
    /// zero in the planar models.
    pub pitch: f64,
    /// See `pitch`.
    pub roll: f64,
    /// Height of the chassis above where it rests on a level floor (mm): zero in the planar models.
    pub heave: f64,
    /// Energy the battery has given the module's motors since the start (J).
    pub energy: f64,
}

impl ModuleState {
    fn new(kind: ModuleKind, design: Arc<Design>, pose: Pose) -> Self {
        let n = design.driven_count();
        Self {
            kind,
            design,
            pose,
            velocity: DVec3::ZERO,
            wheel_speed: vec![0.0; n],
            wheel_command: vec![0.0; n],
            wheel_angle: vec![0.0; n],
            encoder: vec![0.0; n],
            roller_angle: vec![0.0; n],
            roller_rate: vec![0.0; n],
            axle_slip: vec![0.0; n],
            latch: 0.0,
            wheel_load: vec![0.0; n],
            caster_load: 0.0,
            pitch: 0.0,
            roll: 0.0,
            heave: 0.0,
            energy: 0.0,
        }
    }

    /// The paper's type, if the module is one.
    #[must_use]
    pub fn paper(&self) -> Option<ModuleType> {
        self.kind.paper()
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
    pub(super) modules: Vec<usize>,
    pub(super) kinematics: Kinematics,
    /// The reference point R in the kinematic model, where it is integrated.
    pub(super) pose: Pose,
    /// The body twist it performed in the last step (robot frame).
    pub(super) twist: Twist,
    pub(super) wheel_speeds: Vec<f64>,
}

impl Robot {
    /// Module numbers, front to rear.
    #[must_use]
    pub fn modules(&self) -> &[usize] {
        &self.modules
    }

    /// The robot's chain: its modules' types and the floor's geometry.
    #[must_use]
    pub fn chain(&self) -> &Chain {
        self.kinematics.chain()
    }

    /// The robot's kinematics (its Jacobian and mobility).
    #[must_use]
    pub fn kinematics(&self) -> &Kinematics {
        &self.kinematics
    }

    /// Pose of R, the centroid of the wheel contacts.
    #[must_use]
    pub fn pose(&self) -> Pose {
        self.pose
    }

    /// The body twist it performed in the last step (robot frame: mm/s, rad/s).
    #[must_use]
    pub fn twist(&self) -> Twist {
        self.twist
    }

    /// Wheel speeds in the Jacobian's order (rad/s).
    #[must_use]
    pub fn wheel_speeds(&self) -> &[f64] {
        &self.wheel_speeds
    }

    /// The number of its front module, which names it.
    #[must_use]
    pub fn head(&self) -> usize {
        self.modules.first().copied().unwrap_or(0)
    }

    /// The number of its rear module.
    #[must_use]
    pub fn tail(&self) -> usize {
        self.modules.last().copied().unwrap_or(0)
    }
}

/// A coupling and, in the kinematic model, the path the cone centres it along.
#[derive(Clone, Debug)]
pub(super) struct LinkEntry {
    pub(super) link: Link,
    /// Kinematic model: the rear robot's R pose from and to while the cone centres it.
    pub(super) path: Option<(Pose, Pose)>,
}

impl Floor {
    /// An empty floor.
    pub fn new(params: FloorParams, model: Model) -> Result<Self, FloorError> {
        params.validate()?;
        let body_reach = params.body_half_length().hypot(params.body_half_width());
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
            touching: Vec::new(),
            walls: Vec::new(),
            wall_touching: Vec::new(),
            time: 0.0,
            solver: BandCholesky::zeros(0, 0),
            body_reach,
            world: None,
        })
    }

    /// Places a robot of `types` (the paper's types or designs, front first) with R
    /// at `pose`, its couplings locked. Returns its front module's number.
    pub fn add_robot<K: Clone + Into<ModuleKind>>(
        &mut self,
        types: &[K],
        pose: Pose,
    ) -> Result<usize, FloorError> {
        if !pose.is_finite() {
            return Err(FloorError::Pose);
        }
        let chain = Chain::new(types.to_vec(), self.params.geometry)?;
        if self.modules.len() + types.len() > MAX_MODULES {
            return Err(FloorError::Full);
        }
        let first = self.modules.len();
        for (k, kind) in chain.modules().iter().enumerate() {
            let at = pose.transform_point(DVec2::new(chain.axle_x(k), 0.0));
            let design = Arc::clone(&chain.designs()[k]);
            let mut m = ModuleState::new(kind.clone(), design, Pose::new(at.x, at.y, pose.theta));
            if types.len() > 1 {
                m.latch = self.params.latch.travel;
            }
            let b = m.design.body;
            self.body_reach = self.body_reach.max((b.length / 2.0).hypot(b.width / 2.0));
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

    /// The parameters the floor was made with.
    #[must_use]
    pub fn params(&self) -> &FloorParams {
        &self.params
    }

    /// The model that moves the modules.
    #[must_use]
    pub fn model(&self) -> Model {
        self.model
    }

    /// Time since the floor was made (s).
    #[must_use]
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Every module, by number.
    #[must_use]
    pub fn modules(&self) -> &[ModuleState] {
        &self.modules
    }

    /// Every robot, in the order of their front modules' numbers.
    #[must_use]
    pub fn robots(&self) -> &[Robot] {
        &self.robots
    }

    /// Couplings being made, held or undone.
    pub fn links(&self) -> impl Iterator<Item = &Link> {
        self.links.iter().map(|l| &l.link)
    }

    /// The robot module `m` belongs to.
    #[must_use]
    pub fn robot_of(&self, m: usize) -> Option<&Robot> {
        self.robots.iter().find(|r| r.modules.contains(&m))
    }

    /// The wheel encoders of the robot of module `m` (rad turned since the start, not
    /// wrapped), in its Jacobian's wheel order; empty if there is no such module.
    #[must_use]
    pub fn encoders(&self, m: usize) -> Vec<f64> {
        self.robot_of(m)
            .map(|r| {
                r.modules
                    .iter()
                    .filter_map(|&k| self.modules.get(k))
                    .flat_map(|s| s.encoder.iter().copied())
                    .collect()
            })
            .unwrap_or_default()
    }

    /// Tells the robot of module `m` what to do from now on.
    pub fn set_command(&mut self, m: usize, command: Command) -> Result<(), FloorError> {
        let head = self.robot_of(m).ok_or(FloorError::NoModule(m))?.head();
        self.commands[head] = Some(command);
        Ok(())
    }

    /// The pose and robot-frame twist of the robot of module `m` as the comparison sees it.
    #[must_use]
    pub fn robot_state(&self, m: usize) -> Option<(Pose, Twist)> {
        let r = self.robot_of(m)?;
        Some(match self.model {
            Model::Kinematic => (r.pose, r.twist),
            Model::Contact | Model::Multibody => {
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

    /// Regroups modules into robots after a coupling locked or unlocked.
    pub(super) fn rebuild_robots(&mut self) {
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
            let types: Vec<ModuleKind> = modules
                .iter()
                .map(|&m| self.modules[m].kind.clone())
                .collect();
            let Ok(chain) = Chain::new(types, self.params.geometry) else {
                continue;
            };
            let kept = old.iter().find(|r| r.modules == modules);
            let pose = kept.map_or_else(|| self.mean_pose(&modules), |r| r.pose);
            let (twist, wheel_speeds) = kept.map_or_else(
                || (Twist::ZERO, vec![0.0; chain.wheel_count()]),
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
    pub(super) fn mean_pose(&self, modules: &[usize]) -> Pose {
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
}

impl Floor {
    /// Each robot's pose, twist and wheel speeds from its modules (both dynamic models).
    pub(super) fn update_robots(&mut self) {
        for i in 0..self.robots.len() {
            let modules = self.robots[i].modules.clone();
            let Some((pose, twist)) = modules.first().and_then(|&m| self.robot_state(m)) else {
                continue;
            };
            let speeds = modules
                .iter()
                .flat_map(|&m| self.modules[m].wheel_speed.iter().copied())
                .collect();
            let r = &mut self.robots[i];
            r.pose = pose;
            r.twist = twist;
            r.wheel_speeds = speeds;
        }
    }
}
