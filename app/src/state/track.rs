//! The robot's motion in the world as the app runs: its pose, how far each wheel
//! and roller has turned, and the trails of its reference point and modules.

use omnimod_sim::glam::DVec2;
use omnimod_sim::{Chain, Integrator, Pose, Rollers, Twist, WheelPhases};

use omnimod_scene::snapshot::{TrailKind, TrailView};
use omnimod_scene::trail::Trail;

/// A frame longer than this (the window was hidden, the laptop slept) is not
/// replayed in full: the robot would jump across the floor.
pub const MAX_DT: f64 = 0.1;

#[derive(Debug, Default)]
pub struct Track {
    pose: Pose,
    /// Time driven (s), for the trails' ages.
    time: f64,
    phases: WheelPhases,
    reference: Trail,
    /// One per module, front first.
    modules: Vec<Trail>,
}

impl Track {
    pub fn pose(&self) -> Pose {
        self.pose
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn phases(&self) -> &WheelPhases {
        &self.phases
    }

    #[cfg(test)]
    pub fn reference_trail(&self) -> &Trail {
        &self.reference
    }

    /// The trails as the scene draws them.
    pub fn trail_views(&self, chain: &Chain) -> Vec<TrailView> {
        let mut views: Vec<TrailView> = chain
            .modules()
            .iter()
            .zip(&self.modules)
            .map(|(ty, t)| TrailView::new(TrailKind::Module(ty.paper()), t))
            .collect();
        views.push(TrailView::new(TrailKind::Reference, &self.reference));
        views
    }

    /// Advances by `dt` seconds of `twist`, with the wheels at `speeds`.
    pub fn step(&mut self, chain: &Chain, twist: Twist, speeds: &[f64], dt: f64) {
        if !dt.is_finite() || dt <= 0.0 {
            return;
        }
        self.fit(chain);
        let dt = dt.min(MAX_DT);
        let next = Integrator::Exact.step(self.pose, twist, dt);
        // A non-finite pose would poison every later frame; stay put instead.
        if !next.is_finite() {
            return;
        }
        let rates = omnimod_sim::roller_rates(chain, twist, speeds, &Rollers::default());
        self.phases.advance(speeds, &rates, dt);
        self.pose = next;
        self.time += dt;
        self.reference.push(self.time, next.position());
        for (k, trail) in self.modules.iter_mut().enumerate() {
            trail.push(
                self.time,
                next.transform_point(DVec2::new(chain.axle_x(k), 0.0)),
            );
        }
    }

    /// Takes the pose and wheel phases the floor's model gave after `dt` seconds, and
    /// extends the trails. A non-finite pose is ignored, as in `step`.
    pub fn follow(&mut self, chain: &Chain, pose: Pose, phases: WheelPhases, dt: f64) {
        if !dt.is_finite() || dt <= 0.0 || !pose.is_finite() {
            return;
        }
        self.fit(chain);
        if phases.wheel.len() == chain.wheel_count() {
            self.phases = phases;
        }
        self.pose = pose;
        self.time += dt.min(MAX_DT);
        self.reference.push(self.time, pose.position());
        for (k, trail) in self.modules.iter_mut().enumerate() {
            trail.push(
                self.time,
                pose.transform_point(DVec2::new(chain.axle_x(k), 0.0)),
            );
        }
    }

    /// A chain of another length starts its module trails and wheel phases afresh.
    fn fit(&mut self, chain: &Chain) {
        if self.modules.len() != chain.len() {
            self.modules = vec![Trail::default(); chain.len()];
        }
        if self.phases.wheel.len() != chain.wheel_count() {
            self.phases = WheelPhases::new(chain.wheel_count());
        }
    }

    /// Starts afresh at `pose`: no trails, wheels at rest.
    pub fn place(&mut self, pose: Pose) {
        *self = Self {
            pose,
            ..Self::default()
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use omnimod_sim::ModuleType;

    fn pair() -> Chain {
        Chain::paper(2)
    }

    #[test]
    fn the_trails_stay_bounded() {
        let mut motion = Track::default();
        let chain = pair();
        for _ in 0..20_000 {
            motion.step(&chain, Twist::new(200.0, 0.0, 0.3), &[0.0; 4], 0.05);
        }
        let cap = motion.reference_trail().capacity();
        assert!(motion.reference_trail().points().len() <= cap);
        for view in motion.trail_views(&chain) {
            assert!(view.points.len() <= cap);
        }
        let newest = motion.reference_trail().last().unwrap_or_default();
        assert!(newest.distance(motion.pose().position()) < 1e-9);
    }

    #[test]
    fn long_frames_are_clamped() {
        let mut motion = Track::default();
        motion.step(&pair(), Twist::new(100.0, 0.0, 0.0), &[0.0; 4], 5.0);
        assert!((motion.pose().x - 100.0 * MAX_DT).abs() < 1e-9);
    }

    #[test]
    fn a_strafe_spins_the_rollers() {
        let chain = pair();
        let kin = omnimod_sim::Kinematics::new(chain.clone());
        let twist = Twist::new(0.0, 100.0, 0.0);
        let Ok(cmd) = kin.inverse(twist, &crate::state::chain_model::LIMIT) else {
            unreachable!("a strafe is within the model");
        };
        let mut motion = Track::default();
        motion.step(&chain, twist, &cmd.wheel_speeds, 0.05);
        assert!(motion.phases().roller.iter().all(|p| p.abs() > 1e-3));
        assert!(motion.phases().wheel.iter().all(|p| p.abs() > 1e-3));
    }

    #[test]
    fn a_new_chain_length_restarts_module_trails() {
        let mut motion = Track::default();
        motion.step(&pair(), Twist::new(100.0, 0.0, 0.0), &[0.0; 4], 0.05);
        let Ok(three) = Chain::with_types(&[ModuleType::I, ModuleType::II, ModuleType::I]) else {
            unreachable!("three modules are a chain");
        };
        motion.step(&three, Twist::new(100.0, 0.0, 0.0), &[0.0; 6], 0.05);
        assert_eq!(motion.trail_views(&three).len(), 4);
        assert_eq!(motion.phases().wheel.len(), 6);
    }

    #[test]
    fn bad_time_steps_are_ignored() {
        let mut motion = Track::default();
        for dt in [f64::NAN, f64::INFINITY, -1.0, 0.0] {
            motion.step(&pair(), Twist::new(100.0, 0.0, 0.0), &[0.0; 4], dt);
        }
        assert_eq!(motion.pose(), Pose::ORIGIN);
    }
}
