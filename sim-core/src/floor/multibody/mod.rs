//! The multibody model: every module's chassis, wheel hubs, rollers, latch arm and
//! caster ball a rigid body in 3D (rapier, in SI units), on revolute and ball joints,
//! the modules coupled by joints with the pin's play and the backlash, the rollers and
//! balls on the floor through friction contacts.
//!
//! | file | holds |
//! | --- | --- |
//! | `params` | [`MultibodyParams`]: the step, substeps, passes, bearings, pin play, rollers on |
//! | `convert` | the one boundary between the floor's mm and glam and rapier's metres |
//! | `world` | rapier's sets, the solver's settings, the ground and the walls |
//! | `parts` | the masses of a module's parts and where its centre of mass is |
//! | `barrel` | a roller's shape: the wheel's outer cylinder swept about its axle |
//! | `build` | one module's bodies and joints: chassis, latch arm, caster and castors |
//! | `wheel` | a wheel's hub on its motored axle and its rollers on their bearings |
//! | `coupling` | the couplings' joints, made and undone as links change stage |
//! | `dispatch` | the narrow phase's contacts, convex shapes only (the default's cases for them) |
//! | `drive` | what each step sets: the wheels' motors, the latch servos, the balls' rolling resistance |
//! | `rollers` | which rollers are bodies: the few nearest the floor |
//! | `readback` | each module's state, wheel loads and caster load after a step |
//!
//! The world is built on the first step and kept in the floor. Modules and walls added
//! later are added to it; a module found somewhere other than where the last step put it
//! (nothing but this model moves modules while it runs, so only a new floor state does
//! that) has the world built again from the floor's state.

mod barrel;
mod build;
mod convert;
mod coupling;
mod dispatch;
mod drive;
mod params;
mod parts;
mod placement;
mod readback;
mod rollers;
mod wheel;
mod world;

pub use params::MultibodyParams;

use crate::dc_motor::DcMotor;
use coupling::{Hold, Wanted};

use super::Floor;
use super::events::FloorEventKind;

use rapier3d_f64::prelude::{
    BroadPhaseBvh, CCDSolver, ColliderHandle, ColliderSet, ImpulseJointSet, IntegrationParameters,
    IslandManager, MultibodyJointSet, NarrowPhase, PhysicsPipeline, RigidBodySet, SoftBodySet,
};

use build::ModuleBodies;
use coupling::Coupling;
use readback::Loads;

use crate::twist::Pose;

/// Most substeps one floor step is cut into: a caller's long frame is simulated, not
/// hung on.
const MAX_SUBSTEPS: f64 = 10_000.0;

/// Everything rapier keeps between steps.
pub(in crate::floor) struct World {
    bodies: RigidBodySet,
    colliders: ColliderSet,
    joints: ImpulseJointSet,
    multibody: MultibodyJointSet,
    islands: IslandManager,
    broad_phase: BroadPhaseBvh,
    narrow_phase: NarrowPhase,
    soft: SoftBodySet,
    ccd: CCDSolver,
    /// Only workspace: a clone starts a fresh one.
    pipeline: PhysicsPipeline,
    integration: IntegrationParameters,
    ground: ColliderHandle,
    walls: Vec<ColliderHandle>,
    /// Each module's bodies, by module number.
    modules: Vec<ModuleBodies>,
    /// The joints of the couplings now joined.
    couplings: Vec<Coupling>,
    /// The floor's push on each tread in the last step (N).
    loads: Loads,
    /// The poses this model wrote into the floor after its last step: a module found
    /// elsewhere was moved by someone else, and the world is built again.
    written: Vec<Pose>,
}

impl Clone for World {
    fn clone(&self) -> Self {
        Self {
            bodies: self.bodies.clone(),
            colliders: self.colliders.clone(),
            joints: self.joints.clone(),
            multibody: self.multibody.clone(),
            islands: self.islands.clone(),
            broad_phase: self.broad_phase.clone(),
            narrow_phase: self.narrow_phase.clone(),
            soft: self.soft.clone(),
            ccd: self.ccd.clone(),
            pipeline: PhysicsPipeline::new(),
            integration: self.integration,
            ground: self.ground,
            walls: self.walls.clone(),
            modules: self.modules.clone(),
            couplings: self.couplings.clone(),
            loads: self.loads.clone(),
            written: self.written.clone(),
        }
    }
}

impl std::fmt::Debug for World {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("World")
            .field("bodies", &self.bodies.len())
            .field("colliders", &self.colliders.len())
            .field("joints", &self.joints.len())
            .field("modules", &self.modules.len())
            .field("couplings", &self.couplings.len())
            .finish_non_exhaustive()
    }
}

impl Floor {
    /// One multibody step of `dt` seconds, in substeps of at most `multibody.dt`.
    pub(super) fn step_multibody(&mut self, dt: f64) {
        self.command_wheels();
        let n = (dt / self.params.multibody.dt)
            .ceil()
            .clamp(1.0, MAX_SUBSTEPS) as usize;
        let h = dt / n as f64;
        let mut world = self.world_now();
        world.sync_couplings(&self.wanted_couplings(), &self.params);
        let motor = self.params.contact.motor();
        let mut finite = true;
        for _ in 0..n {
            let duties = self.drive_motors(&mut world, &motor);
            world.hold_pins();
            world.seat_all_rollers();
            world.step(h);
            world.loads = world.loads(h);
            finite = self.read_back(&world, &duties, &motor, h);
            if !finite {
                break;
            }
        }
        if finite {
            world.written = self.modules.iter().map(|s| s.pose).collect();
            self.world = Some(world);
        } else {
            // Never reached for admissible inputs (tested); a safeguard against carrying
            // NaN: the modules stop where they were and the world is built again.
            for s in &mut self.modules {
                s.velocity = glam::DVec3::ZERO;
                s.wheel_speed.iter_mut().for_each(|w| *w = 0.0);
            }
            self.world = None;
            self.log(
                FloorEventKind::Command,
                0,
                0,
                false,
                "the multibody solver failed; the modules stopped".to_owned(),
            );
        }
        self.update_robots();
        self.note_contacts(&[]);
        self.note_wall_contacts();
    }

    /// Writes every module's state after a substep of `h` seconds at `duties`; `false`
    /// if rapier gave something non-finite.
    fn read_back(&mut self, world: &World, duties: &[Vec<f64>], motor: &DcMotor, h: f64) -> bool {
        let mut finite = true;
        for (m, (s, mb)) in self.modules.iter_mut().zip(&world.modules).enumerate() {
            if !world.read_module(mb, s, &world.loads, m, h) {
                finite = false;
                continue;
            }
            let power: f64 = duties
                .get(m)
                .into_iter()
                .flatten()
                .zip(&s.wheel_speed)
                .map(|(&u, &w)| motor.battery_power(u, w))
                .sum();
            s.energy += power * h;
        }
        finite
    }

    /// The world as the floor is now: kept, patched with new modules and walls, or built
    /// again when a module is not where the last step left it.
    fn world_now(&mut self) -> Box<World> {
        let moved = self.world.as_ref().is_none_or(|w| {
            w.written.len() > self.modules.len()
                || w.written
                    .iter()
                    .zip(&self.modules)
                    .any(|(p, s)| *p != s.pose)
        });
        let mut world = match self.world.take() {
            Some(w) if !moved => w,
            _ => Box::new(World::new(
                &self.params.multibody,
                self.params.contact.friction,
            )),
        };
        for wall in &self.walls[world.walls.len().min(self.walls.len())..] {
            world.add_wall(wall);
        }
        for m in world.modules.len()..self.modules.len() {
            let bodies = world.add_module(m, &self.modules[m], &self.params);
            world.modules.push(bodies);
        }
        world
    }

    /// The couplings whose connectors are joined now, as the world holds them.
    fn wanted_couplings(&self) -> Vec<Wanted> {
        self.links
            .iter()
            .filter_map(|e| {
                let l = &e.link;
                let hold = Hold::of(l.stage)?;
                Some(Wanted {
                    front: l.front,
                    rear: l.rear,
                    hold,
                    masses: [self.mass_of(l.front), self.mass_of(l.rear)],
                    connectors: (self.connectors(l.front).0, self.connectors(l.rear).1),
                })
            })
            .collect()
    }

    /// Sets every wheel's motor from its command, every latch servo's target and every
    /// ball's rolling resistance; returns each module's duties.
    fn drive_motors(&self, world: &mut World, motor: &DcMotor) -> Vec<Vec<f64>> {
        let resistance = self.params.contact.caster_resistance;
        let mut duties = Vec::with_capacity(self.modules.len());
        for (m, s) in self.modules.iter().enumerate() {
            let d: Vec<f64> = s
                .wheel_command
                .iter()
                .zip(&s.wheel_speed)
                .map(|(&cmd, &speed)| motor.duty(cmd, speed))
                .collect();
            if let Some(mb) = world.modules.get(m).cloned() {
                world.drive_wheels(&mb, &s.wheel_command, &s.wheel_speed, motor);
                world.turn_servo(&mb, s.latch);
                let loads = world.loads.balls.get(m).cloned().unwrap_or_default();
                world.resist_rolling(&mb, &loads, resistance);
            }
            duties.push(d);
        }
        duties
    }
}
