//! What survives a restart: the chain's module types and the commanded twist.

use std::ops::RangeInclusive;

use omnimod_sim::{ModuleType, Twist};
use serde::{Deserialize, Serialize};

use crate::robot::Robot;

/// Slider ranges: 200 mm/s is past what 30 rpm wheels give, so the limit can be seen.
pub const SPEED_RANGE: RangeInclusive<f64> = -200.0..=200.0;
pub const OMEGA_RANGE: RangeInclusive<f64> = -1.5..=1.5;

/// A first run strafes while turning (a 250 mm circle, so it stays in view),
/// which is the motion a lone differential-drive module can never make.
pub const DEFAULT_TWIST: Twist = Twist::new(0.0, 50.0, 0.2);

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Saved {
    pub modules: Vec<ModuleType>,
    pub twist: Twist,
}

impl Saved {
    /// The robot and twist to start with. Anything unreadable or out of range
    /// (an older format, a hand-edited file) falls back to the paper's chain and the default twist.
    pub fn restore(storage: Option<&dyn eframe::Storage>) -> (Robot, Twist) {
        let saved = storage.and_then(|s| eframe::get_value::<Self>(s, eframe::APP_KEY));
        let Some(saved) = saved else {
            return (Robot::paper(), DEFAULT_TWIST);
        };
        match Robot::new(saved.modules) {
            Ok(robot) => (robot, clamp_twist(saved.twist)),
            Err(err) => {
                log::warn!("ignoring the saved chain: {err}");
                (Robot::paper(), DEFAULT_TWIST)
            }
        }
    }

    pub fn store(storage: &mut dyn eframe::Storage, robot: &Robot, twist: Twist) {
        let saved = Self {
            modules: robot.modules().to_vec(),
            twist,
        };
        eframe::set_value(storage, eframe::APP_KEY, &saved);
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
    fn a_saved_chain_comes_back() -> Result<(), omnimod_sim::ModelError> {
        let mut storage = MemoryStorage::default();
        let robot = Robot::new(vec![ModuleType::II, ModuleType::I, ModuleType::I])?;
        Saved::store(&mut storage, &robot, Twist::new(10.0, -20.0, 0.5));
        let (back, twist) = Saved::restore(Some(&storage));
        assert_eq!(back.modules(), robot.modules());
        assert_eq!(twist, Twist::new(10.0, -20.0, 0.5));
        Ok(())
    }

    #[test]
    fn unreadable_state_falls_back_to_the_paper() {
        let mut storage = MemoryStorage::default();
        storage
            .0
            .insert(eframe::APP_KEY.to_owned(), "not ron at all".to_owned());
        let (robot, twist) = Saved::restore(Some(&storage));
        assert_eq!(robot.modules(), [ModuleType::I, ModuleType::II]);
        assert_eq!(twist, DEFAULT_TWIST);

        let empty = Saved {
            modules: vec![],
            twist: Twist::ZERO,
        };
        eframe::set_value(&mut storage, eframe::APP_KEY, &empty);
        let (robot, _) = Saved::restore(Some(&storage));
        assert_eq!(robot.modules().len(), 2);
        assert_eq!(Saved::restore(None).0.modules().len(), 2);
    }

    #[test]
    fn twists_are_clamped_to_the_sliders() {
        let t = clamp_twist(Twist::new(1e6, f64::NAN, -9.0));
        assert_eq!(t, Twist::new(200.0, 0.0, -1.5));
    }
}
