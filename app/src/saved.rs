//! What survives a restart: the chain's module types and the commanded twist.

use std::ops::RangeInclusive;

use omnimod_sim::{ModuleType, Pose, Preset, Scenario, Segment, Twist, limits};
use serde::{Deserialize, Serialize};

use crate::app::Tab;
use crate::drive::DriveInput;
use crate::robot::Robot;
use crate::settings::Settings;
use crate::world::{Body, World};

/// Slider ranges: 200 mm/s is past what 30 rpm wheels give, so the limit can be seen.
pub const SPEED_RANGE: RangeInclusive<f64> = -200.0..=200.0;
pub const OMEGA_RANGE: RangeInclusive<f64> = -1.5..=1.5;

/// A first run strafes while turning (a 250 mm circle, so it stays in view),
/// which is the motion a lone differential-drive module can never make.
pub const DEFAULT_TWIST: Twist = Twist::new(0.0, 50.0, 0.2);

/// This build writes and reads version 2; anything else falls back to the defaults.
pub const VERSION: u32 = 2;

/// What survives a reload: the robots on the floor, the routine, the drive input, the settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Saved {
    pub version: u32,
    /// Each robot's modules front to rear, and its pose.
    pub robots: Vec<(Vec<ModuleType>, Pose)>,
    pub selected: usize,
    pub routine: Vec<Segment>,
    pub input: DriveInput,
    pub settings: Settings,
    pub tab: Tab,
}

/// The state a fresh start or an unreadable record gives.
#[derive(Debug)]
pub struct Restored {
    pub world: World,
    pub routine: Vec<Segment>,
    pub input: DriveInput,
    pub settings: Settings,
    pub tab: Tab,
}

impl Default for Restored {
    fn default() -> Self {
        Self {
            world: World::default(),
            routine: Preset::Paper2.routine(omnimod_sim::PAPER_SEGMENT_S),
            input: DriveInput::default(),
            settings: Settings::default(),
            tab: Tab::Drive,
        }
    }
}

impl Saved {
    pub fn capture(
        world: &World,
        routine: &[Segment],
        input: &DriveInput,
        settings: Settings,
        tab: Tab,
    ) -> Self {
        Self {
            version: VERSION,
            robots: world
                .bodies
                .iter()
                .map(|b| (b.robot.modules().to_vec(), b.motion.pose()))
                .collect(),
            selected: world.selected,
            routine: routine.to_vec(),
            input: input.clone(),
            settings,
            tab,
        }
    }

    /// The state to start with. Anything unreadable, out of range or of another version
    /// falls back to the defaults, whole: half a restored state would confuse more than none.
    pub fn restore(storage: Option<&dyn eframe::Storage>) -> Restored {
        let saved = storage.and_then(|s| eframe::get_value::<Self>(s, eframe::APP_KEY));
        match saved.map(Self::into_restored) {
            Some(Ok(r)) => r,
            Some(Err(why)) => {
                log::warn!("ignoring the saved state: {why}");
                Restored::default()
            }
            None => Restored::default(),
        }
    }

    fn into_restored(self) -> Result<Restored, String> {
        if self.version != VERSION {
            return Err(format!(
                "version {}, this build reads {VERSION}",
                self.version
            ));
        }
        if self.robots.is_empty() || self.robots.len() > crate::world::MAX_ROBOTS {
            return Err(format!("{} robots", self.robots.len()));
        }
        let mut bodies = Vec::new();
        for (modules, pose) in self.robots {
            let robot = Robot::new(modules).map_err(|e| e.to_string())?;
            if !pose.is_finite()
                || pose.x.abs() > limits::POSITION
                || pose.y.abs() > limits::POSITION
            {
                return Err("a pose is out of range".to_owned());
            }
            bodies.push(Body::new(robot, pose));
        }
        // The routine passes the same checks as a scenario file's.
        let check = Scenario {
            routine: self.routine.clone(),
            ..Scenario::preset(Preset::Paper2, omnimod_sim::PAPER_SEGMENT_S)
        };
        if !self.routine.is_empty() {
            check.validate().map_err(|e| e.to_string())?;
        }
        let mut input = self.input;
        input.twist = clamp_twist(input.twist);
        let selected = self.selected.min(bodies.len() - 1);
        Ok(Restored {
            world: World { bodies, selected },
            routine: self.routine,
            input,
            settings: self.settings,
            tab: self.tab,
        })
    }

    pub fn store(&self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(storage, eframe::APP_KEY, self);
    }
}

/// The twist brought into the sliders' ranges, with non-numbers set to zero.
pub fn clamp_twist(t: Twist) -> Twist {
    let clamp = |v: f64, range: &RangeInclusive<f64>| {
        if v.is_finite() {
            v.clamp(*range.start(), *range.end())
        } else {
            0.0
        }
    };
    Twist::new(
        clamp(t.vx, &SPEED_RANGE),
        clamp(t.vy, &SPEED_RANGE),
        clamp(t.omega, &OMEGA_RANGE),
    )
}

#[cfg(test)]
mod tests {
    use std::collections::HashMap;

    use super::*;

    #[derive(Default)]
    struct MemoryStorage(HashMap<String, String>);

    impl eframe::Storage for MemoryStorage {
        fn get_string(&self, key: &str) -> Option<String> {
            self.0.get(key).cloned()
        }
        fn set_string(&mut self, key: &str, value: String) {
            self.0.insert(key.to_owned(), value);
        }
        fn remove_string(&mut self, key: &str) {
            self.0.remove(key);
        }
        fn flush(&mut self) {}
    }

    #[test]
    fn a_saved_floor_comes_back() -> Result<(), omnimod_sim::ModelError> {
        let mut storage = MemoryStorage::default();
        let mut world = World::new(
            Robot::new(vec![ModuleType::II, ModuleType::I, ModuleType::I])?,
            Pose::new(5.0, 6.0, 0.7),
        );
        assert_eq!(
            world.apply(crate::world::WorldEdit::AddRobot(ModuleType::I)),
            Ok(())
        );
        let mut input = DriveInput::default();
        input.twist = Twist::new(10.0, -20.0, 0.5);
        let routine = Preset::Paper3.routine(2.0);
        Saved::capture(&world, &routine, &input, Settings::default(), Tab::Routine)
            .store(&mut storage);
        let back = Saved::restore(Some(&storage));
        assert_eq!(back.world.bodies.len(), 2);
        assert_eq!(
            back.world.bodies[0].robot.modules(),
            [ModuleType::II, ModuleType::I, ModuleType::I]
        );
        assert_eq!(back.world.bodies[0].motion.pose(), Pose::new(5.0, 6.0, 0.7));
        assert_eq!(back.world.selected, 1);
        assert_eq!(back.input.twist, Twist::new(10.0, -20.0, 0.5));
        assert_eq!(back.routine, routine);
        assert_eq!(back.tab, Tab::Routine);
        Ok(())
    }

    #[test]
    fn unreadable_state_falls_back_to_the_defaults() {
        let mut storage = MemoryStorage::default();
        storage
            .0
            .insert(eframe::APP_KEY.to_owned(), "not ron at all".to_owned());
        let back = Saved::restore(Some(&storage));
        assert_eq!(
            back.world.selected().robot.modules(),
            [ModuleType::I, ModuleType::II]
        );
        assert_eq!(back.input.twist, DEFAULT_TWIST);

        let world = World::default();
        let mut bad = Saved::capture(
            &world,
            &[],
            &DriveInput::default(),
            Settings::default(),
            Tab::Drive,
        );
        bad.robots[0].0.clear();
        bad.store(&mut storage);
        assert_eq!(
            Saved::restore(Some(&storage))
                .world
                .selected()
                .robot
                .modules()
                .len(),
            2
        );
        let mut old = Saved::capture(
            &world,
            &[],
            &DriveInput::default(),
            Settings::default(),
            Tab::Drive,
        );
        old.version = 1;
        old.robots[0].0 = vec![ModuleType::I];
        old.store(&mut storage);
        assert_eq!(
            Saved::restore(Some(&storage))
                .world
                .selected()
                .robot
                .modules()
                .len(),
            2
        );
        assert_eq!(
            Saved::restore(None).world.selected().robot.modules().len(),
            2
        );
    }

    #[test]
    fn twists_are_clamped_to_the_sliders() {
        let t = clamp_twist(Twist::new(1e6, f64::NAN, -9.0));
        assert_eq!(t, Twist::new(200.0, 0.0, -1.5));
    }
}
