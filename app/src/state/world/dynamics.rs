//! What the dynamic models tell beyond the poses: each chassis's tilt on its wheels
//! (the multibody model's pitch, roll and heave; level in the planar models), the
//! battery energy a robot has drawn, and how much floor time has been simulated.

use omnimod_scene::snapshot::Tilt;
use omnimod_sim::Model;

use super::World;

impl World {
    /// Each module's chassis tilt on body `i`, front first.
    pub fn tilts(&self, i: usize) -> Vec<Tilt> {
        self.numbers.get(i).map_or_else(Vec::new, |n| {
            n.iter()
                .filter_map(|&m| self.floor.modules().get(m))
                .map(|s| Tilt {
                    pitch: s.pitch,
                    roll: s.roll,
                    heave: s.heave,
                })
                .collect()
        })
    }

    /// The energy body `i`'s battery has given its motors since the floor started (J,
    /// summed over its modules); `None` in the kinematic model, which has no motors.
    pub fn energy(&self, i: usize) -> Option<f64> {
        if self.model == Model::Kinematic {
            return None;
        }
        let numbers = self.numbers.get(i)?;
        Some(
            numbers
                .iter()
                .filter_map(|&m| self.floor.modules().get(m))
                .map(|s| s.energy)
                .sum(),
        )
    }

    /// Floor seconds simulated since the app started: a frame that did not add to it
    /// moved nothing.
    pub fn stepped(&self) -> f64 {
        self.stepped
    }

    /// The model's own step (s): the least a frame may simulate and still move (0 in
    /// the kinematic model, which takes a frame in one step).
    pub fn model_step(&self) -> f64 {
        match self.model {
            Model::Kinematic => 0.0,
            Model::Contact => self.params.contact.dt,
            Model::Multibody => self.params.multibody.dt,
        }
    }
}

#[cfg(test)]
mod tests {
    use omnimod_sim::{Command, Pose, Twist};

    use super::*;
    use crate::state::chain_model::ChainModel;

    #[test]
    fn the_kinematic_model_has_no_energy_and_every_chassis_is_level() {
        let mut world = World::new(ChainModel::paper(), Pose::ORIGIN);
        let go = Command::Twist(Twist::new(80.0, 0.0, 0.0));
        world.step(Some(&go), 0.1);
        assert_eq!(world.energy(0), None);
        assert_eq!(world.tilts(0), vec![Tilt::LEVEL; 2]);
        assert!((world.stepped() - 0.1).abs() < 1e-12);
        assert!(world.model_step().abs() < 1e-15);
        // A robot that is not on the floor has neither.
        assert_eq!(world.tilts(3), Vec::new());
        world.set_model(Model::Multibody);
        assert_eq!(world.energy(3), None);
        assert!((world.model_step() - world.params().multibody.dt).abs() < 1e-15);
    }

    #[test]
    fn a_model_with_motors_counts_the_energy_from_zero() {
        for model in [Model::Contact, Model::Multibody] {
            let mut world = World::new(ChainModel::paper(), Pose::ORIGIN);
            world.set_model(model);
            assert_eq!(world.energy(0), Some(0.0), "{model:?}");
            let go = Command::Twist(Twist::new(80.0, 0.0, 0.0));
            for _ in 0..10 {
                world.step(Some(&go), 0.1);
            }
            let Some(used) = world.energy(0) else {
                panic!("{model:?} has motors");
            };
            assert!(used > 0.0, "{model:?}: {used} J");
            // A change of model restarts the floor, and its count.
            world.set_model(Model::Kinematic);
            world.set_model(model);
            assert_eq!(world.energy(0), Some(0.0));
        }
    }
}
