//! The comparison of section IV (the paper's Figs 7-10): the routine run in the
//! kinematic model and in the contact or multibody one, the RMSE between them in the
//! world and the robot frame beside the paper's values, and the points of both runs
//! kept for the plots and the scene.

mod setup;

use omnimod_sim::glam::DVec2;
use omnimod_sim::{
    BodyRmse, Comparing, Model, PAPER_SEGMENT_S, Preset, Rmse, Sample, Scenario, segment_seconds,
    step_count, step_of,
};

/// Most points kept per model: enough for a smooth plot, bounded for any routine.
pub const MAX_POINTS: usize = 2000;

/// Longest routine compared (s): the comparison advances a slice per frame, so a longer
/// one only takes longer, but ten minutes of routine is already a long wait in the
/// multibody model.
pub const MAX_ROUTINE_S: f64 = 600.0;

/// One kept sample of a run: time (s), pose of R (mm, rad) and body twist (mm/s, rad/s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    pub t: f64,
    pub x: f64,
    pub y: f64,
    pub theta: f64,
    pub vx: f64,
    pub vy: f64,
    pub omega: f64,
}

impl From<&Sample> for Point {
    fn from(s: &Sample) -> Self {
        Self {
            t: s.t,
            x: s.pose.x,
            y: s.pose.y,
            theta: s.pose.theta,
            vx: s.twist.vx,
            vy: s.twist.vy,
            omega: s.twist.omega,
        }
    }
}

/// What a comparison is asked for: the model set against the kinematic one, the
/// paper's routine it is (for its reported values), and the segment length the
/// window chose for every segment, if it chose one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Setup {
    pub model: Model,
    pub preset: Option<Preset>,
    pub chosen_segment_s: Option<f64>,
}

/// A finished comparison, ready to show.
#[derive(Clone, Debug, PartialEq)]
pub struct ComparisonView {
    /// The model set against the kinematic one: contact or multibody.
    pub model: Model,
    /// Over every sample at the compared model's step, not only the kept points;
    /// velocities in the world frame, as the paper compares them.
    pub rmse: Rmse,
    /// The velocities' RMSE in each run's robot frame.
    pub rmse_body: BodyRmse,
    /// The paper's routine this is, for its reported values.
    pub preset: Option<Preset>,
    /// Length of the routine (s) and samples compared.
    pub duration: f64,
    pub samples: usize,
    /// The one length all of the routine's segments share (s); `None` when they differ.
    pub segment_s: Option<f64>,
    /// Whether that length is the presets' assumption (the paper gives none), not a choice.
    pub segment_assumed: bool,
    /// The length the window set for every segment, kept when the model changes.
    pub chosen_segment_s: Option<f64>,
    kinematic: Vec<Point>,
    compared: Vec<Point>,
}

/// A comparison under way: both runs advance a slice of steps at a time (the app
/// gives it a slice per frame), keeping at most `MAX_POINTS` points of each.
#[derive(Debug)]
pub struct Pending {
    comparing: Comparing,
    setup: Setup,
    duration: f64,
    segment_s: Option<f64>,
    stride: usize,
    index: usize,
    kinematic: Vec<Point>,
    compared: Vec<Point>,
    last: Option<(Point, Point)>,
}

impl Pending {
    /// Sets both runs up; a routine too long, or one the model refuses, says why.
    pub fn start(scenario: &Scenario, setup: Setup) -> Result<Self, String> {
        let duration = scenario.duration();
        // A NaN duration is refused too.
        if duration.is_nan() || duration > MAX_ROUTINE_S {
            return Err(format!(
                "the comparison runs routines of at most {MAX_ROUTINE_S:.0} s; this one lasts {duration:.1} s"
            ));
        }
        let comparing = Comparing::new(scenario, setup.model).map_err(|e| e.to_string())?;
        Ok(Self {
            comparing,
            setup,
            duration,
            segment_s: segment_seconds(scenario),
            stride: stride(scenario, setup.model),
            index: 0,
            kinematic: Vec::new(),
            compared: Vec::new(),
            last: None,
        })
    }

    /// Compares up to `steps` more steps; true while the routine has more.
    pub fn advance(&mut self, steps: usize) -> bool {
        let Self {
            comparing,
            stride,
            index,
            kinematic,
            compared,
            last,
            ..
        } = self;
        comparing.advance(steps, |kin, other| {
            let pair = (Point::from(kin), Point::from(other));
            // The cap holds even if the estimate of the samples were off; one place stays for the last.
            if index.is_multiple_of(*stride) && kinematic.len() < MAX_POINTS - 1 {
                kinematic.push(pair.0);
                compared.push(pair.1);
                *last = None;
            } else {
                *last = Some(pair);
            }
            *index += 1;
        })
    }

    /// How far through the routine it is (0 to 1).
    #[must_use]
    pub fn progress(&self) -> f64 {
        self.comparing.progress()
    }

    /// The model being compared.
    #[must_use]
    pub fn model(&self) -> Model {
        self.setup.model
    }

    /// The comparison of what has run (the whole routine once `advance` returned false).
    #[must_use]
    pub fn finish(mut self) -> ComparisonView {
        // The end of the routine is always shown, wherever the stride falls.
        if let Some((kin, other)) = self.last.take() {
            self.kinematic.push(kin);
            self.compared.push(other);
        }
        let comparison = self.comparing.finish();
        let setup = self.setup;
        ComparisonView {
            model: setup.model,
            rmse: comparison.rmse,
            rmse_body: comparison.rmse_body,
            preset: setup.preset,
            duration: self.duration,
            samples: comparison.samples,
            segment_s: self.segment_s,
            segment_assumed: setup.preset.is_some()
                && setup.chosen_segment_s.is_none()
                && self.segment_s == Some(PAPER_SEGMENT_S),
            chosen_segment_s: setup.chosen_segment_s,
            kinematic: self.kinematic,
            compared: self.compared,
        }
    }
}

/// Runs `scenario` in the kinematic and `setup`'s model to the end at once.
pub fn run(scenario: &Scenario, setup: Setup) -> Result<ComparisonView, String> {
    let mut pending = Pending::start(scenario, setup)?;
    while pending.advance(usize::MAX) {}
    Ok(pending.finish())
}

/// Every how many samples one is kept: the compare loop samples t = 0 and every step.
fn stride(scenario: &Scenario, model: Model) -> usize {
    let dt = step_of(scenario, model);
    // Counted in f64: a bad step or segment (refused later by `compare`) must not overflow here.
    let samples = 1.0
        + scenario
            .routine
            .iter()
            .map(|s| step_count(s.duration, dt) as f64)
            .sum::<f64>();
    // MAX_POINTS - 1 strided points, and the last one; `as` saturates, and NaN gives 0.
    ((samples / (MAX_POINTS - 1) as f64).ceil() as usize).max(1)
}

impl ComparisonView {
    #[must_use]
    pub fn kinematic(&self) -> &[Point] {
        &self.kinematic
    }

    /// The compared model's points.
    #[must_use]
    pub fn compared(&self) -> &[Point] {
        &self.compared
    }

    /// (t, world position of R) of the kinematic and of the compared run, for the scene.
    #[must_use]
    pub fn paths(&self) -> [Vec<(f64, DVec2)>; 2] {
        let path = |points: &[Point]| points.iter().map(|p| (p.t, DVec2::new(p.x, p.y))).collect();
        [path(&self.kinematic), path(&self.compared)]
    }
}

#[cfg(test)]
mod tests {
    use omnimod_sim::{Command, PAPER_SEGMENT_S, Segment, Twist};

    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-9
    }

    fn setup(preset: Option<Preset>) -> Setup {
        Setup {
            model: Model::Contact,
            preset,
            chosen_segment_s: None,
        }
    }

    #[test]
    fn paper_2_is_compared_in_full_and_kept_in_bounds() {
        let scenario = Scenario::preset(Preset::Paper2, PAPER_SEGMENT_S);
        let view = match run(&scenario, setup(Some(Preset::Paper2))) {
            Ok(v) => v,
            Err(e) => panic!("paper-2 refused: {e}"),
        };
        let direct = match omnimod_sim::compare(&scenario, Model::Contact, |_, _| {}) {
            Ok(c) => c,
            Err(e) => panic!("compare failed: {e}"),
        };
        assert_eq!(view.rmse, direct.rmse);
        assert_eq!(view.rmse_body, direct.rmse_body);
        assert_eq!(view.samples, direct.samples);
        // The presets' 5 s per segment: the paper gives none, so it is an assumption.
        assert_eq!(view.segment_s, Some(PAPER_SEGMENT_S));
        assert!(view.segment_assumed);
        for points in [view.kinematic(), view.compared()] {
            assert!(points.len() <= MAX_POINTS, "{} points", points.len());
            assert!(points.len() > MAX_POINTS / 2, "{} points", points.len());
            let (Some(first), Some(last)) = (points.first(), points.last()) else {
                panic!("no points");
            };
            assert!(close(first.t, 0.0), "starts at {}", first.t);
            assert!(close(last.t, 20.0), "ends at {}", last.t);
            assert!(points.windows(2).all(|w| w[0].t < w[1].t));
        }
        let [kin, con] = view.paths();
        let ends = [&direct.kinematic.end_pose, &direct.compared.end_pose];
        for (path, end) in [kin, con].iter().zip(ends) {
            let Some((_, at)) = path.last() else {
                panic!("empty path");
            };
            assert!(at.distance(end.position()) < 1e-9, "{at} vs {end:?}");
        }
    }

    #[test]
    fn the_multibody_model_is_compared_at_its_own_step() {
        let mut scenario = Scenario::preset(Preset::Paper2, 1.0);
        scenario.floor.contact.dt = 0.0005;
        scenario.floor.multibody.dt = 0.002;
        let view = match run(
            &scenario,
            Setup {
                model: Model::Multibody,
                ..setup(Some(Preset::Paper2))
            },
        ) {
            Ok(v) => v,
            Err(e) => panic!("multibody refused: {e}"),
        };
        assert_eq!(view.model, Model::Multibody);
        assert_eq!(view.samples, 2001, "4 s at 2 ms and t = 0");
        // Chosen or not, 1 s per segment is not the presets' assumption.
        assert!(!view.segment_assumed);
        assert_eq!(view.segment_s, Some(1.0));
    }

    #[test]
    fn a_routine_over_600_s_is_refused() {
        let mut scenario = Scenario::preset(Preset::Paper1, PAPER_SEGMENT_S);
        scenario.routine = vec![Segment {
            command: Command::Twist(Twist::new(10.0, 0.0, 0.0)),
            duration: 700.0,
        }];
        let Err(message) = run(&scenario, setup(None)) else {
            panic!("a 700 s routine was compared");
        };
        assert_eq!(
            message,
            "the comparison runs routines of at most 600 s; this one lasts 700.0 s"
        );
    }
}
