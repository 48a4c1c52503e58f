//! The floor: every robot on it, coupled chains and lone modules alike. sim-core's
//! `Floor` moves them, in the kinematic or the contact model, and runs the docking
//! mechanism; the bodies here mirror its robots, front module first, in its order,
//! with the trails and chain editing the app adds.

use omnimod_sim::floor::{AutoDockPhase, FloorEvent, Stage};
use omnimod_sim::glam::DVec2;
use omnimod_sim::{Command, Floor, FloorParams, Model, ModuleKind, Pose, Twist, Wall, WheelPhases};

use crate::state::chain_model::{ChainEdit, ChainModel};
use crate::state::track::{MAX_DT, Track};

pub mod capture;
mod dynamics;

/// At most this many robots on the floor (each a chain of up to 64 modules).
pub const MAX_ROBOTS: usize = 16;
/// A new robot is placed this far (mm) to the side of the last one.
const SPACING: f64 = 400.0;

#[derive(Debug)]
pub struct Body {
    pub robot: ChainModel,
    pub track: Track,
}

impl Body {
    pub fn new(robot: ChainModel, pose: Pose) -> Self {
        let mut track = Track::default();
        track.place(pose);
        Self { robot, track }
    }
}

/// One change to what is on the floor.
#[derive(Clone, Debug, PartialEq)]
pub enum WorldEdit {
    /// Change the selected robot's chain.
    Chain(ChainEdit),
    /// Put a lone module of this type on the floor, beside the others.
    AddRobot(ModuleKind),
    Select(usize),
    /// Take robot `i` off the floor (the last one stays).
    RemoveRobot(usize),
    /// Ask the mechanism to couple robot `rear` behind robot `front`: it must be in capture.
    Dock {
        front: usize,
        rear: usize,
    },
    /// Drive robot `rear` into the rear connector of robot `front`, then dock.
    AutoDock {
        front: usize,
        rear: usize,
    },
    /// Split robot `robot` between modules `at - 1` and `at`.
    Undock {
        robot: usize,
        at: usize,
    },
}

#[derive(Debug)]
pub struct World {
    pub bodies: Vec<Body>,
    pub selected: usize,
    model: Model,
    params: FloorParams,
    /// The loaded scenario's walls: they stay through every rebuild of the floor.
    walls: Vec<Wall>,
    floor: Floor,
    /// Each body's module numbers on the floor, to notice a dock or undock.
    numbers: Vec<Vec<usize>>,
    /// Floor seconds simulated, every rebuild included (`dynamics.rs`).
    stepped: f64,
}

impl Default for World {
    fn default() -> Self {
        Self::new(ChainModel::paper(), Pose::ORIGIN)
    }
}

impl World {
    pub fn new(robot: ChainModel, pose: Pose) -> Self {
        Self::from_bodies(vec![Body::new(robot, pose)], 0)
    }

    /// A floor of these bodies (at least one; an empty list gets the paper's pair).
    pub fn from_bodies(mut bodies: Vec<Body>, selected: usize) -> Self {
        if bodies.is_empty() {
            bodies.push(Body::new(ChainModel::paper(), Pose::ORIGIN));
        }
        let params = FloorParams {
            geometry: bodies[0].robot.chain().geometry(),
            ..FloorParams::default()
        };
        let mut world = Self {
            selected: selected.min(bodies.len() - 1),
            bodies,
            model: Model::Kinematic,
            params,
            walls: Vec::new(),
            floor: empty_floor(),
            numbers: Vec::new(),
            stepped: 0.0,
        };
        world.rebuild();
        world
    }

    pub fn model(&self) -> Model {
        self.model
    }

    pub fn params(&self) -> &FloorParams {
        &self.params
    }

    pub fn floor(&self) -> &Floor {
        &self.floor
    }

    /// The walls on the floor, by number.
    pub fn walls(&self) -> &[Wall] {
        &self.walls
    }

    /// Puts these walls on the floor instead of any before; it restarts from where
    /// everything stands.
    pub fn set_walls(&mut self, walls: Vec<Wall>) {
        self.walls = walls;
        self.rebuild();
    }

    /// Switches the model; the floor restarts from where everything stands.
    pub fn set_model(&mut self, model: Model) {
        if model != self.model {
            self.model = model;
            self.rebuild();
        }
    }

    /// New physical parameters; refused (nothing changes) if the floor does not accept them.
    pub fn set_params(&mut self, params: FloorParams) -> Result<(), String> {
        Floor::new(params, self.model).map_err(|e| e.to_string())?;
        self.params = params;
        self.rebuild();
        Ok(())
    }

    /// A model and its parameters together; refused (nothing changes, the model
    /// included) if the floor does not accept the parameters.
    pub fn set_physics(&mut self, model: Model, params: FloorParams) -> Result<(), String> {
        Floor::new(params, model).map_err(|e| e.to_string())?;
        self.model = model;
        self.params = params;
        self.rebuild();
        Ok(())
    }

    /// The motor limit the floor applies to every command.
    pub fn set_enforce_limit(&mut self, enforce: bool) {
        if self.params.motor_limit.enforce != enforce {
            self.params.motor_limit.enforce = enforce;
            self.rebuild();
        }
    }

    pub fn selected(&self) -> &Body {
        // `selected` is kept in range by every edit; the first body always exists.
        &self.bodies[self.selected.min(self.bodies.len() - 1)]
    }

    pub fn selected_mut(&mut self) -> &mut Body {
        let i = self.selected.min(self.bodies.len() - 1);
        &mut self.bodies[i]
    }

    /// Puts the selected robot at `pose`, at rest, with no trails.
    pub fn place_selected(&mut self, pose: Pose) {
        self.selected_mut().track.place(pose);
        self.rebuild();
    }

    /// Restarts sim-core's floor from the bodies as they stand: chains locked, lone casters down.
    fn rebuild(&mut self) {
        let mut floor = Floor::new(self.params, self.model).unwrap_or_else(|_| empty_floor());
        self.numbers.clear();
        for body in &self.bodies {
            let start = floor.modules().len();
            // A body always fits: robots and modules are capped below the floor's limits.
            let _ = floor.add_robot(body.robot.modules(), body.track.pose());
            self.numbers.push((start..floor.modules().len()).collect());
        }
        for wall in &self.walls {
            // A scenario's walls were checked when it was read; one refused is left off.
            let _ = floor.add_wall(*wall);
        }
        self.floor = floor;
    }

    /// Applies `edit`; one that cannot be done leaves the floor unchanged and says why.
    /// A dock that is accepted only starts the mechanism: `step` carries it out.
    pub fn apply(&mut self, edit: WorldEdit) -> Result<(), String> {
        match edit {
            WorldEdit::Chain(e) => {
                let body = self.selected_mut();
                if body.robot.edit(e) {
                    self.rebuild();
                    Ok(())
                } else {
                    Err(
                        "that change would leave the chain with 0 or more than 64 modules"
                            .to_owned(),
                    )
                }
            }
            WorldEdit::AddRobot(ty) => self.add_robot(ty),
            WorldEdit::Select(i) if i < self.bodies.len() => {
                self.selected = i;
                Ok(())
            }
            WorldEdit::RemoveRobot(i) if i < self.bodies.len() && self.bodies.len() > 1 => {
                self.bodies.remove(i);
                self.selected = self.selected.min(self.bodies.len() - 1);
                self.rebuild();
                Ok(())
            }
            WorldEdit::Dock { front, rear } | WorldEdit::AutoDock { front, rear } => {
                let (Some(f), Some(r)) = (self.numbers.get(front), self.numbers.get(rear)) else {
                    return Err("docking needs two different robots".to_owned());
                };
                let (f, r) = (f[0], r[0]);
                let result = if matches!(edit, WorldEdit::Dock { .. }) {
                    self.floor.dock(f, r)
                } else {
                    self.floor.auto_dock(f, r)
                };
                result.map_err(|e| format!("cannot dock: {e}"))
            }
            WorldEdit::Undock { robot, at } => {
                let Some(numbers) = self.numbers.get(robot) else {
                    return Err("there is no such robot".to_owned());
                };
                if at == 0 || at >= numbers.len() {
                    return Err("undock between two modules of a chain".to_owned());
                }
                if self.bodies.len() >= MAX_ROBOTS {
                    return Err(format!("the floor holds at most {MAX_ROBOTS} robots"));
                }
                let after = numbers[at - 1];
                self.floor
                    .undock(after)
                    .map_err(|e| format!("cannot undock: {e}"))
            }
            WorldEdit::Select(_) | WorldEdit::RemoveRobot(_) => {
                Err("there is no such robot".to_owned())
            }
        }
    }

    fn add_robot(&mut self, ty: ModuleKind) -> Result<(), String> {
        if self.bodies.len() >= MAX_ROBOTS {
            return Err(format!("the floor holds at most {MAX_ROBOTS} robots"));
        }
        let modules: usize = self.bodies.iter().map(|b| b.robot.modules().len()).sum();
        if modules >= omnimod_sim::MAX_MODULES {
            return Err(format!(
                "the floor holds at most {} modules",
                omnimod_sim::MAX_MODULES
            ));
        }
        let robot = ChainModel::new(vec![ty]).map_err(|e| e.to_string())?;
        // Beside the robot furthest to the right (-y), facing the same way.
        let last = self
            .bodies
            .iter()
            .map(|b| b.track.pose())
            .min_by(|a, b| a.y.total_cmp(&b.y))
            .unwrap_or(Pose::ORIGIN);
        let pose = Pose::new(last.x, last.y - SPACING, 0.0);
        self.bodies.push(Body::new(robot, pose));
        self.selected = self.bodies.len() - 1;
        self.rebuild();
        Ok(())
    }

    /// Whether anything moves on its own: the mechanism, an auto-dock, or (in the
    /// dynamic models) a body still coasting.
    pub fn busy(&self) -> bool {
        self.floor.links().any(|l| l.stage != Stage::Locked)
            || self.floor.auto_docking()
            || (self.model != Model::Kinematic
                && self
                    .floor
                    .modules()
                    .iter()
                    .any(|m| m.velocity.truncate().length() > 0.05 || m.velocity.z.abs() > 1e-4))
    }

    /// The auto-dock phase of body `i`, while one drives it.
    pub fn auto_dock_phase(&self, i: usize) -> Option<AutoDockPhase> {
        self.floor.auto_dock_phase(*self.numbers.get(i)?.first()?)
    }

    /// Advances the floor by `dt` (clamped to `MAX_DT`), the selected robot told `command`,
    /// every other robot holding still unless the mechanism or an auto-dock drives it.
    /// Returns the floor events this step produced, for the notice line.
    pub fn step(&mut self, command: Option<&Command>, dt: f64) -> Vec<FloorEvent> {
        if !(dt.is_finite() && dt > 0.0) {
            return Vec::new();
        }
        let dt = dt.min(MAX_DT);
        for (i, numbers) in self.numbers.iter().enumerate() {
            let told = if i == self.selected {
                command.cloned()
            } else {
                None
            };
            let told = told.unwrap_or(Command::Twist(Twist::ZERO));
            // Every body's front module is on the floor: the numbers come from it.
            let _ = self.floor.set_command(numbers[0], told);
        }
        let before = self.floor.event_count();
        let sub = match self.model {
            Model::Kinematic => 1,
            Model::Contact => (dt / self.params.contact.dt).ceil().max(1.0) as usize,
            Model::Multibody => (dt / self.params.multibody.dt).ceil().max(1.0) as usize,
        };
        for _ in 0..sub {
            self.floor.step(dt / sub as f64);
        }
        self.stepped += dt;
        let events = self.floor.events();
        let new = (self.floor.event_count() - before).min(events.len());
        let happened = events[events.len() - new..].to_vec();
        self.sync(dt);
        happened
    }

    /// A floor module's name as the robot panel shows it: "M3", or "M1 of robot 2"
    /// when there are several robots (the floor counts modules from 0 in placing order).
    pub fn module_name(&self, m: usize) -> String {
        let found = self
            .numbers
            .iter()
            .enumerate()
            .find_map(|(b, numbers)| numbers.iter().position(|&n| n == m).map(|k| (b, k)));
        match found {
            Some((_, k)) if self.bodies.len() == 1 => format!("M{}", k + 1),
            Some((b, k)) => format!("M{} of robot {}", k + 1, b + 1),
            None => "a module no longer on the floor".to_owned(),
        }
    }

    /// Mirrors the floor's robots: new bodies where a dock or undock changed them,
    /// otherwise each body follows its robot.
    fn sync(&mut self, dt: f64) {
        let robots = self.floor.robots();
        let same = robots.len() == self.numbers.len()
            && robots
                .iter()
                .zip(&self.numbers)
                .all(|(r, n)| r.modules() == n.as_slice());
        if !same {
            let selected_head = self
                .numbers
                .get(self.selected)
                .and_then(|n| n.first().copied());
            let bodies = robots
                .iter()
                .map(|r| Body::new(ChainModel::from_chain(r.chain().clone()), r.pose()))
                .collect();
            self.numbers = robots.iter().map(|r| r.modules().to_vec()).collect();
            self.bodies = bodies;
            self.selected = selected_head
                .and_then(|h| self.numbers.iter().position(|n| n.contains(&h)))
                .unwrap_or(0);
            return;
        }
        for (body, robot) in self.bodies.iter_mut().zip(robots) {
            let mut phases = WheelPhases::default();
            for &m in robot.modules() {
                let s = &self.floor.modules()[m];
                phases.wheel.extend_from_slice(&s.wheel_angle);
                phases.roller.extend_from_slice(&s.roller_angle);
            }
            body.track.follow(robot.chain(), robot.pose(), phases, dt);
        }
    }

    /// What body `i` does now: its twist and wheel speeds as the model moves it.
    pub fn live(&self, i: usize) -> (Twist, Vec<f64>) {
        self.robot_of(i).map_or((Twist::ZERO, Vec::new()), |r| {
            (r.twist(), r.wheel_speeds().to_vec())
        })
    }

    /// What body `i`'s wheel encoders read: rad turned since the floor started, in
    /// the Jacobian's order.
    pub fn encoders(&self, i: usize) -> Vec<f64> {
        self.numbers
            .get(i)
            .and_then(|n| n.first())
            .map_or_else(Vec::new, |&m| self.floor.encoders(m))
    }

    /// Each module's latch angle on body `i`, front first.
    pub fn latch_angles(&self, i: usize) -> Vec<f64> {
        self.numbers.get(i).map_or_else(Vec::new, |n| {
            n.iter().map(|&m| self.floor.modules()[m].latch).collect()
        })
    }

    fn robot_of(&self, i: usize) -> Option<&omnimod_sim::floor::Robot> {
        self.floor.robot_of(*self.numbers.get(i)?.first()?)
    }
}

/// A floor that cannot fail to build: default parameters, nothing on it.
fn empty_floor() -> Floor {
    // The default parameters are admissible (a sim-core test checks it).
    match Floor::new(FloorParams::default(), Model::Kinematic) {
        Ok(f) => f,
        Err(_) => unreachable!("default floor parameters are admissible"),
    }
}

/// World position of module `k`'s axle centre on a body.
pub fn module_position(body: &Body, k: usize) -> DVec2 {
    let x = body.robot.chain().axle_x(k);
    body.track.pose().transform_point(DVec2::new(x, 0.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use omnimod_sim::ModuleType::{I, II};

    fn positions(world: &World) -> Vec<DVec2> {
        world
            .bodies
            .iter()
            .flat_map(|b| (0..b.robot.modules().len()).map(move |k| module_position(b, k)))
            .collect()
    }

    fn run(world: &mut World, seconds: f64) {
        for _ in 0..(seconds / 0.02).round() as usize {
            world.step(None, 0.02);
        }
    }

    #[test]
    fn docking_far_apart_is_refused_naming_the_gap() {
        let mut world = World::new(
            ChainModel::new(vec![I]).unwrap_or_else(|_| ChainModel::paper()),
            Pose::ORIGIN,
        );
        assert_eq!(world.apply(WorldEdit::AddRobot(II.into())), Ok(()));
        let before = positions(&world);
        let Err(why) = world.apply(WorldEdit::Dock { front: 0, rear: 1 }) else {
            panic!("docked from 400 mm away");
        };
        assert!(
            why.contains("mm apart") && why.contains("at most 6 mm"),
            "{why}"
        );
        run(&mut world, 1.0);
        assert_eq!(world.bodies.len(), 2);
        assert_eq!(positions(&world), before);
    }

    #[test]
    fn auto_dock_makes_the_papers_pair_without_moving_the_front_one() {
        for model in [Model::Kinematic, Model::Contact] {
            let mut world = World::new(
                ChainModel::new(vec![I]).unwrap_or_else(|_| ChainModel::paper()),
                Pose::new(100.0, 50.0, 0.4),
            );
            world.set_model(model);
            assert_eq!(world.apply(WorldEdit::AddRobot(II.into())), Ok(()));
            let front_before = module_position(&world.bodies[0], 0);
            assert_eq!(
                world.apply(WorldEdit::AutoDock { front: 0, rear: 1 }),
                Ok(())
            );
            assert!(world.busy());
            run(&mut world, 40.0);
            assert!(!world.busy(), "{model:?}");
            assert_eq!(world.bodies.len(), 1, "{model:?}");
            assert_eq!(world.selected().robot.modules(), [I, II]);
            let moved = module_position(&world.bodies[0], 0).distance(front_before);
            // In the contact model the seating pin pulls on both modules, and the front one
            // is held only by its motors: it gives a little.
            let allowed = if model == Model::Kinematic { 1e-6 } else { 5.0 };
            assert!(
                moved < allowed,
                "{model:?}: the front module moved {moved} mm"
            );
            assert!(world.selected().robot.mobility().holonomic());
            let travel = omnimod_sim::Latch::default().travel;
            assert!(
                world
                    .latch_angles(0)
                    .iter()
                    .all(|a| (a - travel).abs() < 1e-9)
            );
        }
    }

    #[test]
    fn undocking_keeps_the_front_in_place_and_backs_the_rear_off() {
        let mut world = World::new(ChainModel::paper(), Pose::new(0.0, 0.0, 1.0));
        let before = positions(&world);
        assert_eq!(world.apply(WorldEdit::Undock { robot: 0, at: 1 }), Ok(()));
        run(&mut world, 3.0);
        let after = positions(&world);
        assert_eq!(world.bodies.len(), 2);
        assert!(after[0].distance(before[0]) < 1e-6);
        assert!((after[1].distance(before[1]) - 60.0).abs() < 1e-6);
        assert_eq!(world.bodies[1].robot.modules(), [II]);
        assert!(!world.bodies[1].robot.mobility().holonomic());
        assert_eq!(world.latch_angles(1), [0.0]);
    }

    #[test]
    fn impossible_edits_change_nothing() {
        let mut world = World::default();
        for edit in [
            WorldEdit::Dock { front: 0, rear: 0 },
            WorldEdit::Dock { front: 0, rear: 5 },
            WorldEdit::AutoDock { front: 0, rear: 0 },
            WorldEdit::Undock { robot: 0, at: 0 },
            WorldEdit::Undock { robot: 0, at: 2 },
            WorldEdit::Undock { robot: 3, at: 1 },
            WorldEdit::Select(4),
            WorldEdit::RemoveRobot(0),
        ] {
            assert!(world.apply(edit.clone()).is_err(), "{edit:?}");
            assert_eq!(world.bodies.len(), 1);
            assert_eq!(world.selected().robot.modules(), [I, II]);
        }
        for _ in 0..MAX_ROBOTS - 1 {
            assert_eq!(world.apply(WorldEdit::AddRobot(I.into())), Ok(()));
        }
        assert!(world.apply(WorldEdit::AddRobot(I.into())).is_err());
    }
}
