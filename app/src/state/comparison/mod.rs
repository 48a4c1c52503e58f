//! The comparison of section IV (the paper's Figs 7-10): the routine run in the
//! kinematic and the contact model, the RMSE between them and the paper's values, and
//! the points of both runs kept for the plots and the scene.

use omnimod_sim::glam::DVec2;
use omnimod_sim::{Preset, Rmse, Sample, Scenario, step_count};

/// Most points kept per model: enough for a smooth plot, bounded for any routine.
pub const MAX_POINTS: usize = 2000;

/// Longest routine compared (s). The comparison runs synchronously in the UI
/// thread at the contact step, so a longer one would freeze the app.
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

/// A finished comparison, ready to show.
#[derive(Clone, Debug, PartialEq)]
pub struct ComparisonView {
    /// Over every sample at the contact step, not only the kept points.
    pub rmse: Rmse,
    /// The paper's routine this is, for its reported values.
    pub preset: Option<Preset>,
    /// Length of the routine (s) and samples compared.
    pub duration: f64,
    pub samples: usize,
    kinematic: Vec<Point>,
    contact: Vec<Point>,
}

/// Runs `scenario` in both models and keeps at most `MAX_POINTS` points of each.
pub fn run(scenario: &Scenario, preset: Option<Preset>) -> Result<ComparisonView, String> {
    let duration = scenario.duration();
    // A NaN duration is refused too.
    if duration.is_nan() || duration > MAX_ROUTINE_S {
        return Err(format!(
            "the comparison runs routines of at most {MAX_ROUTINE_S:.0} s; this one lasts {duration:.1} s"
        ));
    }
    let stride = stride(scenario);
    let mut kinematic = Vec::new();
    let mut contact = Vec::new();
    let mut last = None;
    let mut index = 0usize;
    let comparison = omnimod_sim::compare(scenario, |kin, con| {
        let pair = (Point::from(kin), Point::from(con));
        // The cap holds even if the estimate of the samples were off; one place stays for the last.
        if index.is_multiple_of(stride) && kinematic.len() < MAX_POINTS - 1 {
            kinematic.push(pair.0);
            contact.push(pair.1);
            last = None;
        } else {
            last = Some(pair);
        }
        index += 1;
    })
    .map_err(|e| e.to_string())?;
    // The end of the routine is always shown, wherever the stride falls.
    if let Some((kin, con)) = last {
        kinematic.push(kin);
        contact.push(con);
    }
    Ok(ComparisonView {
        rmse: comparison.rmse,
        preset,
        duration,
        samples: comparison.samples,
        kinematic,
        contact,
    })
}

/// Every how many samples one is kept: the compare loop samples t = 0 and every step.
fn stride(scenario: &Scenario) -> usize {
    let dt = scenario.floor.contact.dt;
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

    #[must_use]
    pub fn contact(&self) -> &[Point] {
        &self.contact
    }

    /// (t, world position of R) of the kinematic and of the contact run, for the scene.
    #[must_use]
    pub fn paths(&self) -> [Vec<(f64, DVec2)>; 2] {
        let path = |points: &[Point]| points.iter().map(|p| (p.t, DVec2::new(p.x, p.y))).collect();
        [path(&self.kinematic), path(&self.contact)]
    }
}

/// The RMSE the paper reports between its multibody simulation and its analytical
/// model (mm, rad, mm/s, rad/s), by the names of `quantities`.
#[must_use]
pub fn paper_rmse(preset: Preset) -> Vec<(&'static str, f64)> {
    match preset {
        Preset::Paper1 => vec![
            ("x", 8.7312),
            ("y", 20.1492),
            ("theta", 0.0398),
            ("vx", 2.7257),
            ("vy", 3.7885),
            ("omega", 0.0305),
        ],
        // No velocity errors are reported for the second routine.
        Preset::Paper2 => vec![
            ("x", 72.55),
            ("y", 24.79),
            ("theta", 0.0541),
            ("omega", 0.0306),
        ],
        Preset::Paper3 => vec![
            ("x", 32.47),
            ("y", 57.74),
            ("theta", 0.13),
            ("vx", 8.67),
            ("vy", 11.91),
            ("omega", 0.027),
        ],
        // The paper's x and y values for the fourth routine repeat the third's
        // (32.47, 57.74) word for word, evidently a copying slip, so they are left out.
        Preset::Paper4 => vec![
            ("theta", 0.0364),
            ("vx", 3.6488),
            ("vy", 7.0566),
            ("omega", 0.0173),
        ],
    }
}

#[cfg(test)]
mod tests {
    use omnimod_sim::{Command, PAPER_SEGMENT_S, Segment, Twist};

    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-9
    }

    #[test]
    fn paper_2_is_compared_in_full_and_kept_in_bounds() {
        let scenario = Scenario::preset(Preset::Paper2, PAPER_SEGMENT_S);
        let view = match run(&scenario, Some(Preset::Paper2)) {
            Ok(v) => v,
            Err(e) => panic!("paper-2 refused: {e}"),
        };
        let direct = match omnimod_sim::compare(&scenario, |_, _| {}) {
            Ok(c) => c,
            Err(e) => panic!("compare failed: {e}"),
        };
        assert_eq!(view.rmse, direct.rmse);
        assert_eq!(view.samples, direct.samples);
        for points in [view.kinematic(), view.contact()] {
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
        let ends = [&direct.kinematic.end_pose, &direct.contact.end_pose];
        for (path, end) in [kin, con].iter().zip(ends) {
            let Some((_, at)) = path.last() else {
                panic!("empty path");
            };
            assert!(at.distance(end.position()) < 1e-9, "{at} vs {end:?}");
        }
    }

    #[test]
    fn a_routine_over_600_s_is_refused() {
        let mut scenario = Scenario::preset(Preset::Paper1, PAPER_SEGMENT_S);
        scenario.routine = vec![Segment {
            command: Command::Twist(Twist::new(10.0, 0.0, 0.0)),
            duration: 700.0,
        }];
        let Err(message) = run(&scenario, None) else {
            panic!("a 700 s routine was compared");
        };
        assert_eq!(
            message,
            "the comparison runs routines of at most 600 s; this one lasts 700.0 s"
        );
    }

    #[test]
    fn the_papers_values_are_those_it_reports() {
        let value = |p: Preset, name: &str| {
            paper_rmse(p)
                .into_iter()
                .find(|(n, _)| *n == name)
                .map(|(_, v)| v)
        };
        let expected = [
            (Preset::Paper1, "x", 8.7312),
            (Preset::Paper1, "y", 20.1492),
            (Preset::Paper1, "vx", 2.7257),
            (Preset::Paper1, "vy", 3.7885),
            (Preset::Paper1, "omega", 0.0305),
            (Preset::Paper1, "theta", 0.0398),
            (Preset::Paper2, "x", 72.55),
            (Preset::Paper2, "y", 24.79),
            (Preset::Paper2, "omega", 0.0306),
            (Preset::Paper2, "theta", 0.0541),
            (Preset::Paper3, "x", 32.47),
            (Preset::Paper3, "y", 57.74),
            (Preset::Paper3, "vx", 8.67),
            (Preset::Paper3, "vy", 11.91),
            (Preset::Paper3, "omega", 0.027),
            (Preset::Paper3, "theta", 0.13),
            (Preset::Paper4, "vx", 3.6488),
            (Preset::Paper4, "vy", 7.0566),
            (Preset::Paper4, "omega", 0.0173),
            (Preset::Paper4, "theta", 0.0364),
        ];
        for (p, name, v) in expected {
            assert_eq!(value(p, name), Some(v), "{} {name}", p.name());
        }
        let count: usize = Preset::ALL.into_iter().map(|p| paper_rmse(p).len()).sum();
        assert_eq!(count, expected.len(), "nothing the paper does not report");
        assert_eq!(value(Preset::Paper4, "x"), None);
        assert_eq!(value(Preset::Paper2, "vx"), None);
        // Every name is one the table shows.
        let names = Rmse::NAMES;
        for p in Preset::ALL {
            assert!(paper_rmse(p).iter().all(|(n, _)| names.contains(n)));
        }
    }
}
