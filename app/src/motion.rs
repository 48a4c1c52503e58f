//! The robot's pose in the world and the trail its reference point leaves.

use std::collections::VecDeque;

use omnimod_sim::glam::DVec2;
use omnimod_sim::{Integrator, Pose, Twist};

/// Enough for a couple of minutes of driving; the oldest points go first, so
/// memory and drawing time stay bounded however long the app runs.
pub const TRAIL_MAX: usize = 2000;

/// A frame longer than this (the window was hidden, the laptop slept) is not
/// replayed in full: the robot would jump across the floor.
pub const MAX_DT: f64 = 0.1;

/// Closer points than this (mm) add nothing visible and would crowd out the history.
const TRAIL_SPACING: f64 = 1.0;

#[derive(Debug, Default)]
pub struct Motion {
    pose: Pose,
    trail: VecDeque<DVec2>,
}

impl Motion {
    pub fn pose(&self) -> Pose {
        self.pose
    }

    /// Oldest point first (world, mm).
    pub fn trail(&self) -> &VecDeque<DVec2> {
        &self.trail
    }

    /// Advances the pose by `dt` seconds of `twist`.
    pub fn step(&mut self, twist: Twist, dt: f64) {
        if !dt.is_finite() || dt <= 0.0 {
            return;
        }
        let next = Integrator::Exact.step(self.pose, twist, dt.min(MAX_DT));
        // A non-finite pose would poison every later frame; stay put instead.
        if !next.is_finite() {
            return;
        }
        self.pose = next;
        self.record(next.position());
    }

    pub fn reset(&mut self) {
        *self = Self::default();
    }

    fn record(&mut self, point: DVec2) {
        if let Some(last) = self.trail.back()
            && last.distance(point) < TRAIL_SPACING
        {
            return;
        }
        self.trail.push_back(point);
        while self.trail.len() > TRAIL_MAX {
            self.trail.pop_front();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_trail_stays_bounded() {
        let mut motion = Motion::default();
        for _ in 0..3 * TRAIL_MAX {
            motion.step(Twist::new(200.0, 0.0, 0.3), 0.05);
        }
        assert_eq!(motion.trail().len(), TRAIL_MAX);
        let newest = motion.trail().back().copied().unwrap_or_default();
        assert!(newest.distance(motion.pose().position()) < 1e-9);
    }

    #[test]
    fn long_frames_are_clamped() {
        let mut motion = Motion::default();
        motion.step(Twist::new(100.0, 0.0, 0.0), 5.0);
        assert!((motion.pose().x - 100.0 * MAX_DT).abs() < 1e-9);
    }

    #[test]
    fn standing_still_adds_no_points() {
        let mut motion = Motion::default();
        for _ in 0..100 {
            motion.step(Twist::new(0.0, 0.0, 1.0), 0.016);
        }
        assert!(motion.trail().len() <= 1);
        motion.reset();
        assert!(motion.trail().is_empty());
        assert_eq!(motion.pose(), Pose::ORIGIN);
    }

    #[test]
    fn bad_time_steps_are_ignored() {
        let mut motion = Motion::default();
        for dt in [f64::NAN, f64::INFINITY, -1.0, 0.0] {
            motion.step(Twist::new(100.0, 0.0, 0.0), dt);
        }
        assert_eq!(motion.pose(), Pose::ORIGIN);
    }
}
