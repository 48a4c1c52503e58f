//! The floor: every robot on it, coupled chains and lone modules alike, and the
//! docking commands that join and split them. Docking snaps here; the mechanism
//! (latch, capture, physical approach) is sim-core's contact-model work.

use omnimod_sim::glam::DVec2;
use omnimod_sim::{Geometry, ModuleType, Pose};

use crate::motion::Motion;
use crate::robot::{ChainEdit, Robot};

/// At most this many robots on the floor (each a chain of up to 64 modules).
pub const MAX_ROBOTS: usize = 16;
/// A new robot is placed this far (mm) to the side of the last one.
const SPACING: f64 = 400.0;
/// Undocked modules back away this far (mm), so the gap shows.
const UNDOCK_GAP: f64 = 60.0;

#[derive(Debug)]
pub struct Body {
    pub robot: Robot,
    pub motion: Motion,
}

impl Body {
    pub fn new(robot: Robot, pose: Pose) -> Self {
        let mut motion = Motion::default();
        motion.place(pose);
        Self { robot, motion }
    }
}

/// One change to what is on the floor.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WorldEdit {
    /// Change the selected robot's chain.
    Chain(ChainEdit),
    /// Put a lone module of this type on the floor, beside the others.
    AddRobot(ModuleType),
    Select(usize),
    /// Take robot `i` off the floor (the last one stays).
    RemoveRobot(usize),
    /// Snap robot `rear` behind robot `front`: its male connector into `front`'s female one.
    Dock {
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
}

impl Default for World {
    fn default() -> Self {
        Self::new(Robot::paper(), Pose::ORIGIN)
    }
}

impl World {
    pub fn new(robot: Robot, pose: Pose) -> Self {
        Self {
            bodies: vec![Body::new(robot, pose)],
            selected: 0,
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

    /// Applies `edit`; one that cannot be done leaves the floor unchanged and says why.
    pub fn apply(&mut self, edit: WorldEdit) -> Result<(), String> {
        match edit {
            WorldEdit::Chain(e) => {
                let body = self.selected_mut();
                if body.robot.edit(e) {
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
                Ok(())
            }
            WorldEdit::Dock { front, rear } => self.dock(front, rear),
            WorldEdit::Undock { robot, at } => self.undock(robot, at),
            WorldEdit::Select(_) | WorldEdit::RemoveRobot(_) => {
                Err("there is no such robot".to_owned())
            }
        }
    }

    fn add_robot(&mut self, ty: ModuleType) -> Result<(), String> {
        if self.bodies.len() >= MAX_ROBOTS {
            return Err(format!("the floor holds at most {MAX_ROBOTS} robots"));
        }
        let robot = Robot::new(vec![ty]).map_err(|e| e.to_string())?;
        // Beside the robot furthest to the right (-y), facing the same way.
        let last = self
            .bodies
            .iter()
            .map(|b| b.motion.pose())
            .min_by(|a, b| a.y.total_cmp(&b.y))
            .unwrap_or(Pose::ORIGIN);
        let pose = Pose::new(last.x, last.y - SPACING, 0.0);
        self.bodies.push(Body::new(robot, pose));
        self.selected = self.bodies.len() - 1;
        Ok(())
    }

    fn dock(&mut self, front: usize, rear: usize) -> Result<(), String> {
        if front == rear || front >= self.bodies.len() || rear >= self.bodies.len() {
            return Err("docking needs two different robots".to_owned());
        }
        let mut modules = self.bodies[front].robot.modules().to_vec();
        let n_rear = self.bodies[rear].robot.modules().len();
        modules.extend_from_slice(self.bodies[rear].robot.modules());
        let robot = Robot::new(modules).map_err(|e| format!("cannot dock: {e}"))?;
        // The front robot stays where it is; the joined chain's reference point is the
        // middle of all its axles, half the rear part's length behind the front one's.
        let pose = self.bodies[front].motion.pose();
        let p = Geometry::default().p;
        let shift = -(n_rear as f64) * p / 2.0;
        let joined = Body::new(robot, along(pose, shift));
        let (keep, drop) = (front.min(rear), front.max(rear));
        self.bodies[keep] = joined;
        self.bodies.remove(drop);
        self.selected = keep;
        Ok(())
    }

    fn undock(&mut self, index: usize, at: usize) -> Result<(), String> {
        let Some(body) = self.bodies.get(index) else {
            return Err("there is no such robot".to_owned());
        };
        let modules = body.robot.modules().to_vec();
        let n = modules.len();
        if at == 0 || at >= n {
            return Err("undock between two modules of a chain".to_owned());
        }
        if self.bodies.len() >= MAX_ROBOTS {
            return Err(format!("the floor holds at most {MAX_ROBOTS} robots"));
        }
        let pose = body.motion.pose();
        let p = Geometry::default().p;
        let front = Robot::new(modules[..at].to_vec()).map_err(|e| e.to_string())?;
        let rear = Robot::new(modules[at..].to_vec()).map_err(|e| e.to_string())?;
        // Each part keeps its modules where they were (poses continuous), then the rear backs off.
        let front_pose = along(pose, (n - at) as f64 * p / 2.0);
        let rear_pose = along(pose, -(at as f64) * p / 2.0 - UNDOCK_GAP);
        self.bodies[index] = Body::new(front, front_pose);
        self.bodies.insert(index + 1, Body::new(rear, rear_pose));
        self.selected = index;
        Ok(())
    }
}

/// `pose` moved `d` mm along its own heading.
fn along(pose: Pose, d: f64) -> Pose {
    let (s, c) = pose.theta.sin_cos();
    let p = pose.position() + DVec2::new(c, s) * d;
    Pose::new(p.x, p.y, pose.theta)
}

/// World position of module `k`'s axle centre on a body.
pub fn module_position(body: &Body, k: usize) -> DVec2 {
    let x = body.robot.chain().axle_x(k);
    body.motion.pose().transform_point(DVec2::new(x, 0.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use ModuleType::{I, II};

    fn positions(world: &World) -> Vec<DVec2> {
        world
            .bodies
            .iter()
            .flat_map(|b| (0..b.robot.modules().len()).map(move |k| module_position(b, k)))
            .collect()
    }

    #[test]
    fn docking_two_lone_modules_makes_the_papers_pair_without_moving_the_front_one() {
        let mut world = World::new(
            Robot::new(vec![I]).unwrap_or_else(|_| Robot::paper()),
            Pose::new(100.0, 50.0, 0.4),
        );
        assert_eq!(world.apply(WorldEdit::AddRobot(II)), Ok(()));
        assert_eq!(world.bodies.len(), 2);
        let front_before = module_position(&world.bodies[0], 0);
        assert_eq!(world.apply(WorldEdit::Dock { front: 0, rear: 1 }), Ok(()));
        assert_eq!(world.bodies.len(), 1);
        assert_eq!(world.selected().robot.modules(), [I, II]);
        assert!(module_position(&world.bodies[0], 0).distance(front_before) < 1e-9);
        assert!(world.selected().robot.mobility().holonomic());
    }

    #[test]
    fn undocking_keeps_every_module_in_place_then_backs_the_rear_off() {
        let mut world = World::new(Robot::paper(), Pose::new(0.0, 0.0, 1.0));
        let before = positions(&world);
        assert_eq!(world.apply(WorldEdit::Undock { robot: 0, at: 1 }), Ok(()));
        let after = positions(&world);
        assert_eq!(world.bodies.len(), 2);
        assert!(after[0].distance(before[0]) < 1e-9);
        assert!((after[1].distance(before[1]) - UNDOCK_GAP).abs() < 1e-9);
        assert_eq!(world.bodies[1].robot.modules(), [II]);
        assert!(!world.bodies[1].robot.mobility().holonomic());
    }

    #[test]
    fn impossible_edits_change_nothing() {
        let mut world = World::default();
        for edit in [
            WorldEdit::Dock { front: 0, rear: 0 },
            WorldEdit::Dock { front: 0, rear: 5 },
            WorldEdit::Undock { robot: 0, at: 0 },
            WorldEdit::Undock { robot: 0, at: 2 },
            WorldEdit::Undock { robot: 3, at: 1 },
            WorldEdit::Select(4),
            WorldEdit::RemoveRobot(0),
        ] {
            assert!(world.apply(edit).is_err(), "{edit:?}");
            assert_eq!(world.bodies.len(), 1);
            assert_eq!(world.selected().robot.modules(), [I, II]);
        }
        for _ in 0..MAX_ROBOTS - 1 {
            assert_eq!(world.apply(WorldEdit::AddRobot(I)), Ok(()));
        }
        assert!(world.apply(WorldEdit::AddRobot(I)).is_err());
    }
}
