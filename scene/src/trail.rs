//! A path with a bounded number of points however long the run: when it fills,
//! its older half is thinned to every other point, so the recent path stays
//! detailed and the whole path stays visible.

use omnimod_sim::glam::DVec2;

#[derive(Clone, Debug, PartialEq)]
pub struct Trail {
    points: Vec<(f64, DVec2)>,
    capacity: usize,
    /// Points closer than this (mm) to the last one add nothing visible.
    spacing: f64,
}

/// The default bound: with the thinning, enough for an hour of driving at full detail near the robot.
pub const TRAIL_CAPACITY: usize = 2048;

impl Default for Trail {
    fn default() -> Self {
        Self::new(TRAIL_CAPACITY, 1.0)
    }
}

impl Trail {
    pub fn new(capacity: usize, spacing: f64) -> Self {
        let capacity = capacity.max(4);
        Self {
            points: Vec::with_capacity(capacity),
            capacity,
            spacing,
        }
    }

    pub fn points(&self) -> &[(f64, DVec2)] {
        &self.points
    }

    pub fn capacity(&self) -> usize {
        self.capacity
    }

    pub fn last(&self) -> Option<DVec2> {
        self.points.last().map(|&(_, p)| p)
    }

    pub fn clear(&mut self) {
        self.points.clear();
    }

    /// Adds the point `p` (world mm) reached at time `t` (s).
    pub fn push(&mut self, t: f64, p: DVec2) {
        if !(t.is_finite() && p.is_finite()) {
            return;
        }
        if let Some(&(_, last)) = self.points.last()
            && last.distance(p) < self.spacing
        {
            return;
        }
        if self.points.len() >= self.capacity {
            self.thin();
        }
        self.points.push((t, p));
    }

    fn thin(&mut self) {
        let half = self.points.len() / 2;
        let mut k = 0;
        self.points.retain(|_| {
            let keep = k >= half || k % 2 == 0;
            k += 1;
            keep
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_run_never_grows_the_trail_past_its_bound() {
        let mut trail = Trail::new(64, 1.0);
        for i in 0..100_000 {
            trail.push(f64::from(i) * 0.01, DVec2::new(f64::from(i), 0.0));
            assert!(trail.points().len() <= 64);
        }
        // The newest point is always kept; the oldest survives thinning too.
        assert_eq!(trail.last(), Some(DVec2::new(99_999.0, 0.0)));
        assert_eq!(trail.points()[0].1, DVec2::ZERO);
        assert!(trail.points().windows(2).all(|w| w[0].0 < w[1].0));
    }

    #[test]
    fn close_and_bad_points_are_skipped() {
        let mut trail = Trail::new(16, 1.0);
        trail.push(0.0, DVec2::ZERO);
        trail.push(0.1, DVec2::new(0.5, 0.0));
        trail.push(0.2, DVec2::new(f64::NAN, 0.0));
        trail.push(f64::INFINITY, DVec2::new(5.0, 0.0));
        assert_eq!(trail.points().len(), 1);
    }
}
