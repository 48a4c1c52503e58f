//! Keeping the app responsive when the model is slower than real time: each frame
//! simulates only as much as fits in its share of the frame, judged from what the last
//! frames cost, and the ratio of simulated to real time is kept for the status line.
//! The times come from the caller (the platform's clock): sim-core and this file read
//! no clock, so a test drives them with made-up durations.

/// The simulation's share of a frame's wall time: the rest is for the UI and the scene.
pub const SHARE: f64 = 0.6;
/// However short the frame, the simulation may take this long (s)...
pub const MIN_BUDGET_S: f64 = 0.008;
/// ...and however long, no more than this (s), so that a frame with the simulation in
/// it is never more than a tenth of a second longer than one without. (Slow frames are
/// mostly slow drawing, a software renderer's: the simulation still gets its share.)
pub const MAX_BUDGET_S: f64 = 0.1;
/// Below this ratio the status line says the simulation runs slower than real time.
pub const BEHIND: f64 = 0.95;
/// How much each new frame's measurement counts (the rest is the frames before): a
/// single slow frame (a garbage collection in the browser) does not halve the pace.
const SMOOTHING: f64 = 0.3;
/// The share of a frame simulated before anything is measured.
const PROBE: f64 = 0.25;
/// A frame's measurement counts at most this many times the cost known before it: a
/// real slowdown is reached within a few frames, one stalled frame moves little.
const MAX_JUMP: f64 = 4.0;

/// What the last frames cost and how fast the simulation kept up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pace {
    /// Wall seconds a second of frame time took to simulate (smoothed); `None` until
    /// a frame has been measured.
    cost: Option<f64>,
    /// Simulated over real time in the last frames (smoothed), 1 when keeping up.
    ratio: f64,
}

impl Default for Pace {
    fn default() -> Self {
        Self {
            cost: None,
            ratio: 1.0,
        }
    }
}

/// How much of a frame of `frame_dt` seconds to simulate, when a second of it costs
/// `cost` wall seconds: what fits in the frame's budget, but never less than `least`
/// (one step of the model, so that each frame still moves) nor more than the frame.
/// With nothing measured yet (a new model, a new floor) a quarter of the frame is the
/// probe: a model far slower than real time costs one short frame, not a frozen one.
#[must_use]
pub fn plan(frame_dt: f64, cost: Option<f64>, least: f64) -> f64 {
    if !(frame_dt.is_finite() && frame_dt > 0.0) {
        return frame_dt;
    }
    let least = if least.is_finite() {
        least.max(0.0)
    } else {
        0.0
    };
    let Some(cost) = cost.filter(|c| c.is_finite() && *c > 0.0) else {
        return (frame_dt * PROBE).max(least).min(frame_dt);
    };
    let budget = (frame_dt * SHARE).clamp(MIN_BUDGET_S, MAX_BUDGET_S);
    (budget / cost).max(least).min(frame_dt)
}

impl Pace {
    /// The part of a frame of `frame_dt` seconds to simulate now (see [`plan`]).
    #[must_use]
    pub fn allow(&self, frame_dt: f64, least: f64) -> f64 {
        plan(frame_dt, self.cost, least)
    }

    /// A frame of `frame_dt` seconds simulated `simulated` of them in `wall` seconds.
    /// A frame that simulated nothing (paused, at rest) tells nothing and is ignored.
    pub fn observe(&mut self, frame_dt: f64, simulated: f64, wall: f64) {
        let fine = |v: f64| v.is_finite() && v > 0.0;
        if !(fine(frame_dt) && fine(simulated) && wall.is_finite() && wall >= 0.0) {
            return;
        }
        let cost = wall / simulated;
        let Some(known) = self.cost else {
            // The probe: short on purpose, so it says nothing about keeping up.
            self.cost = Some(cost);
            return;
        };
        self.cost = Some(known + SMOOTHING * (cost.min(MAX_JUMP * known) - known));
        let ratio = (simulated / frame_dt).min(1.0);
        self.ratio += SMOOTHING * (ratio - self.ratio);
    }

    /// Simulated over real time lately: 1 when the simulation keeps up.
    #[must_use]
    pub fn ratio(&self) -> f64 {
        self.ratio
    }

    /// Whether the simulation has lately run slower than real time.
    #[must_use]
    pub fn behind(&self) -> bool {
        self.ratio < BEHIND
    }

    /// Forgets the measurements: another model, or a floor of other robots, costs differently.
    pub fn forget(&mut self) {
        *self = Self::default();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const FRAME: f64 = 1.0 / 60.0;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-15
    }

    /// A pace that has measured `cost` wall seconds per simulated second in its probe.
    fn measured(cost: f64) -> Pace {
        let mut pace = Pace::default();
        let probe = pace.allow(FRAME, 0.0);
        pace.observe(FRAME, probe, cost * probe);
        pace
    }

    #[test]
    fn the_first_frame_of_a_model_is_a_short_probe_that_says_nothing_about_keeping_up() {
        let mut pace = Pace::default();
        let probe = pace.allow(FRAME, 0.001);
        assert!(close(probe, FRAME / 4.0));
        pace.observe(FRAME, probe, 10.0 * probe);
        assert!(!pace.behind());
        assert!(close(pace.ratio(), 1.0));
        // A model step longer than the probe: the probe takes the step.
        assert!(close(Pace::default().allow(FRAME, 0.008), 0.008));
    }

    #[test]
    fn a_model_that_keeps_up_simulates_every_frame_whole() {
        // 0.2 wall seconds per simulated second: a 60 Hz frame costs 3.3 ms.
        let mut pace = measured(0.2);
        for _ in 0..30 {
            let dt = pace.allow(FRAME, 0.001);
            assert!(close(dt, FRAME));
            pace.observe(FRAME, dt, 0.2 * dt);
        }
        assert!((pace.ratio() - 1.0).abs() < 1e-12);
        assert!(!pace.behind());
    }

    #[test]
    fn a_slow_model_gets_the_frames_budget_and_the_ratio_says_how_slow() {
        // 2 wall seconds per simulated second: a 60 Hz frame's budget (10 ms, 60 % of
        // it) covers 5 ms of simulation, 0.3 of real time.
        let mut pace = measured(2.0);
        for _ in 0..40 {
            let dt = pace.allow(FRAME, 0.001);
            assert!((dt - 0.005).abs() < 1e-9, "{dt}");
            // The frame's simulation took its budget, not the 33 ms a whole frame would.
            assert!(2.0 * dt <= 0.6 * FRAME + 1e-12);
            pace.observe(FRAME, dt, 2.0 * dt);
        }
        assert!((pace.ratio() - 0.3).abs() < 1e-3, "{}", pace.ratio());
        assert!(pace.behind());
        // Another model: measured afresh, from a probe.
        pace.forget();
        assert!(!pace.behind());
        assert!(close(pace.allow(FRAME, 0.001), FRAME / 4.0));
    }

    #[test]
    fn a_model_far_too_slow_still_takes_one_step_a_frame() {
        // 50 wall seconds per simulated second: the budget covers 0.2 ms, less than the
        // model's 1 ms step, which each frame still takes (the frames get slower; the
        // simulation does not stop).
        let pace = measured(50.0);
        assert!(close(pace.allow(FRAME, 0.001), 0.001));
        // A step longer than the frame: the frame, no more.
        assert!(close(pace.allow(FRAME, 0.1), FRAME));
    }

    #[test]
    fn the_budget_is_bounded_for_very_short_and_very_long_frames() {
        // 1 wall second per simulated second.
        let cost = Some(1.0);
        // A 240 Hz frame (4.2 ms) still gets 8 ms of budget: all of it simulated.
        assert!(close(plan(1.0 / 240.0, cost, 0.0), 1.0 / 240.0));
        // A 0.1 s frame gets 60 ms; a 0.5 s frame (a software renderer's) 100, not 300.
        assert!((plan(0.1, cost, 0.0) - 0.060).abs() < 1e-12);
        assert!((plan(0.5, cost, 0.0) - 0.1).abs() < 1e-12);
    }

    #[test]
    fn one_slow_frame_moves_the_pace_only_part_way() {
        let mut pace = measured(0.1);
        // A 100 ms pause in the middle (the browser collecting garbage).
        pace.observe(FRAME, FRAME, 0.1);
        assert!(close(pace.allow(FRAME, 0.001), FRAME));
        assert!(
            !pace.behind(),
            "the ratio counts what was simulated, not the pause"
        );
    }

    #[test]
    fn frames_that_simulate_nothing_or_bad_times_change_nothing() {
        let mut pace = measured(2.0);
        pace.observe(FRAME, FRAME, 2.0 * FRAME);
        let before = pace;
        for (frame, simulated, wall) in [
            (FRAME, 0.0, 0.01),
            (FRAME, FRAME, f64::NAN),
            (FRAME, FRAME, -1.0),
            (0.0, FRAME, 0.01),
            (f64::INFINITY, FRAME, 0.01),
        ] {
            pace.observe(frame, simulated, wall);
            assert_eq!(pace, before, "{frame} {simulated} {wall}");
        }
        assert!(plan(f64::NAN, Some(1.0), 0.0).is_nan());
        assert!(close(plan(FRAME, Some(f64::NAN), 0.0), FRAME / 4.0));
        assert!(close(plan(FRAME, Some(1.0), f64::NAN), 0.6 * FRAME));
    }
}
