//! Running a scenario on the floor in any model, and comparing a model with the
//! kinematic one the way the paper's section IV does: the RMSE of the pose and of the
//! world-frame twist over the routine.

mod rmse;
mod runner;

pub use rmse::{BodyRmse, Rmse};
pub use runner::{FloorRun, Runner, floor_of, run_floor, step_of};

use crate::floor::{FloorError, Model};
use crate::routine::PAPER_SEGMENT_S;
use crate::run::Sample;
use crate::scenario::Scenario;

/// Why a comparison did not run.
#[derive(Debug, thiserror::Error)]
pub enum CompareError {
    /// The kinematic model is what the others are compared with.
    #[error(
        "the kinematic model is the reference of a comparison: compare the contact or the multibody model with it"
    )]
    Kinematic,
    /// A run could not start.
    #[error(transparent)]
    Floor(#[from] FloorError),
}

/// A model and the kinematic one run side by side.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// The model compared with the kinematic one.
    pub model: Model,
    /// The RMSE of each quantity over the routine, velocities in the world frame.
    pub rmse: Rmse,
    /// The RMSE of the velocities in each run's robot frame.
    pub rmse_body: BodyRmse,
    /// The kinematic model's run.
    pub kinematic: FloorRun,
    /// The compared model's run.
    pub compared: FloorRun,
    /// Pairs of samples compared (t = 0 and every step).
    pub samples: usize,
    /// The step both ran at (s): the compared model's.
    pub dt: f64,
}

/// Runs `model` and the kinematic model at `model`'s step and compares them sample by
/// sample. `on_sample` sees each pair of samples (kinematic, `model`), for plots.
pub fn compare(
    scenario: &Scenario,
    model: Model,
    on_sample: impl FnMut(&Sample, &Sample),
) -> Result<Comparison, CompareError> {
    let mut comparing = Comparing::new(scenario, model)?;
    comparing.advance(usize::MAX, on_sample);
    Ok(comparing.finish())
}

/// A comparison under way, advanced a number of steps at a time, so a long routine in
/// a slow model can run over many frames without freezing the app.
#[derive(Debug)]
pub struct Comparing {
    model: Model,
    dt: f64,
    kinematic: Runner,
    compared: Runner,
    squares: rmse::Squares,
    done: bool,
}

impl Comparing {
    /// Both runs at their start; nothing has been compared yet.
    pub fn new(scenario: &Scenario, model: Model) -> Result<Self, CompareError> {
        if model == Model::Kinematic {
            return Err(CompareError::Kinematic);
        }
        let dt = step_of(scenario, model);
        Ok(Self {
            model,
            dt,
            kinematic: Runner::with_step(scenario, Model::Kinematic, dt)?,
            compared: Runner::with_step(scenario, model, dt)?,
            squares: rmse::Squares::default(),
            done: false,
        })
    }

    /// Compares up to `steps` more pairs of samples, passing each to `on_sample`
    /// (kinematic, compared); true while the routine has more.
    pub fn advance(&mut self, steps: usize, mut on_sample: impl FnMut(&Sample, &Sample)) -> bool {
        for _ in 0..steps {
            if self.done {
                break;
            }
            let (a, b) = (self.kinematic.sample(), self.compared.sample());
            on_sample(&a, &b);
            self.squares.add(&a, &b);
            let (more_k, more_c) = (self.kinematic.advance(), self.compared.advance());
            self.done = !(more_k && more_c);
        }
        !self.done
    }

    /// How far through the routine the comparison is (0 to 1).
    #[must_use]
    pub fn progress(&self) -> f64 {
        if self.done {
            1.0
        } else {
            self.compared.progress()
        }
    }

    /// The model compared with the kinematic one.
    #[must_use]
    pub fn model(&self) -> Model {
        self.model
    }

    /// The comparison of the samples taken so far (the whole routine once `advance`
    /// has returned false).
    #[must_use]
    pub fn finish(&self) -> Comparison {
        let (rmse, rmse_body) = self.squares.rmse();
        Comparison {
            model: self.model,
            rmse,
            rmse_body,
            kinematic: self.kinematic.finish(),
            compared: self.compared.finish(),
            samples: self.squares.count(),
            dt: self.dt,
        }
    }
}

/// The one length all of the routine's segments share (s), if they share one.
#[must_use]
pub fn segment_seconds(scenario: &Scenario) -> Option<f64> {
    let first = scenario.routine.first()?.duration;
    scenario
        .routine
        .iter()
        // Durations a file gives in decimals may differ in the last bit.
        .all(|s| (s.duration - first).abs() <= 1e-12 * first.abs())
        .then_some(first)
}

/// What a comparison says beside its numbers about the segments' lengths: the paper
/// gives none, so a preset's are an assumption, the simulator's or the user's.
#[must_use]
pub fn segment_note(seconds: Option<f64>, assumed: bool) -> String {
    match (seconds, assumed) {
        (Some(s), true) => format!(
            "The paper gives no segment durations: {s} s per segment is this simulator's assumption."
        ),
        (Some(s), false) => format!(
            "The paper gives no segment durations: {s} s per segment, as chosen (the presets assume {PAPER_SEGMENT_S} s)."
        ),
        (None, _) => "The routine's segments have their own durations; the paper gives none for its routines.".to_owned(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::routine::Preset;

    #[test]
    fn a_comparison_advanced_in_pieces_is_the_comparison_run_at_once() {
        let scenario = Scenario::preset(Preset::Paper2, 1.0);
        let Ok(whole) = compare(&scenario, Model::Contact, |_, _| {}) else {
            panic!("the preset compares");
        };
        let Ok(mut pieces) = Comparing::new(&scenario, Model::Contact) else {
            panic!("the preset compares");
        };
        let (mut calls, mut seen, mut last) = (0, 0, 0.0);
        while pieces.advance(333, |_, _| seen += 1) {
            calls += 1;
            assert!(pieces.progress() > last && pieces.progress() < 1.0);
            last = pieces.progress();
        }
        assert!(calls >= 10, "4 s at 1 ms in pieces of 333: {calls}");
        assert_eq!(pieces.finish(), whole);
        assert_eq!(seen, whole.samples);
        assert!((pieces.progress() - 1.0).abs() < 1e-12);
        assert!(
            !pieces.advance(10, |_, _| seen += 1),
            "nothing after the end"
        );
        assert_eq!(seen, whole.samples);
    }
}
