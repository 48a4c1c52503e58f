//! One step of the floor: the mechanism moves on, auto-docks steer, then the chosen
//! model moves every robot with the command it is given.

use super::docking::Stage;
use super::{Floor, Model};
use crate::routine::Command;
use crate::twist::Twist;

impl Floor {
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
            Model::Multibody => self.step_multibody(dt),
        }
        self.time += dt;
    }

    /// What robot `i` is told this step: a mechanism holding it, an auto-dock, or its command.
    pub(super) fn command_of(&self, i: usize) -> Command {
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
}
