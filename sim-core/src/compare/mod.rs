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
    mut on_sample: impl FnMut(&Sample, &Sample),
) -> Result<Comparison, CompareError> {
    if model == Model::Kinematic {
        return Err(CompareError::Kinematic);
    }
    let dt = step_of(scenario, model);
    let mut kin = Runner::with_step(scenario, Model::Kinematic, dt)?;
    let mut other = Runner::with_step(scenario, model, dt)?;
    let mut squares = rmse::Squares::default();
    loop {
        let (a, b) = (kin.sample(), other.sample());
        on_sample(&a, &b);
        squares.add(&a, &b);
        let (more_k, more_o) = (kin.advance(), other.advance());
        if !(more_k && more_o) {
            break;
        }
    }
    let (rmse, rmse_body) = squares.rmse();
    Ok(Comparison {
        model,
        rmse,
        rmse_body,
        kinematic: kin.finish(),
        compared: other.finish(),
        samples: squares.count(),
        dt,
    })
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
