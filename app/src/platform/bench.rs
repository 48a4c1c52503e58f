//! How fast the dynamic models run where the app runs: natively, and in the browser's
//! wasm, where a benchmark harness cannot go. The page measures them when its address
//! ends in `#bench-models` (the browser test's `--bench-models`), and BENCHMARKS.md
//! records the figures.

use omnimod_sim::{Chain, Command, Floor, FloorParams, Model, Pose, Twist};
use serde::Serialize;

/// The runs measured: the contact model with a lone module, the paper's largest chain and
/// the most a chain may have; the multibody model with a lone module and the 4-module
/// chain the real-time floor is set for.
pub const CASES: [(Model, usize); 5] = [
    (Model::Contact, 1),
    (Model::Contact, 4),
    (Model::Contact, 64),
    (Model::Multibody, 1),
    (Model::Multibody, 4),
];

#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ModelSpeed {
    pub model: &'static str,
    pub modules: usize,
    pub steps: u64,
    pub seconds: f64,
    pub steps_per_s: f64,
    /// Simulated seconds per wall-clock second at the model's own step.
    pub realtime: f64,
}

/// Steps a chain of `modules` in `model` driving the paper's combined motion for about
/// `budget_s` seconds of wall time, read from `now` (seconds).
pub fn model_speed(
    model: Model,
    modules: usize,
    budget_s: f64,
    now: impl Fn() -> f64,
) -> Option<ModelSpeed> {
    let params = FloorParams::default();
    let dt = match model {
        Model::Multibody => params.multibody.dt,
        _ => params.contact.dt,
    };
    let mut floor = Floor::new(params, model).ok()?;
    floor
        .add_robot(Chain::paper(modules).modules(), Pose::ORIGIN)
        .ok()?;
    floor
        .set_command(0, Command::Twist(Twist::new(60.0, 20.0, 0.2)))
        .ok()?;
    // The clock is read every `batch` steps: reading it costs more than a step of a lone
    // module in the contact model; a multibody step costs far more than reading it.
    let batch = if model == Model::Multibody { 5 } else { 50 };
    let start = now();
    let mut steps = 0u64;
    while now() - start < budget_s {
        for _ in 0..batch {
            floor.step(dt);
        }
        steps += batch;
    }
    let seconds = (now() - start).max(1e-9);
    let steps_per_s = steps as f64 / seconds;
    Some(ModelSpeed {
        model: model.name(),
        modules,
        steps,
        seconds,
        steps_per_s,
        realtime: steps_per_s * dt,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_measurement_counts_steps_within_its_budget_at_the_models_step() {
        let t0 = std::time::Instant::now();
        for (model, dt, batch) in [(Model::Contact, 0.001, 50), (Model::Multibody, 0.002, 5)] {
            let Some(s) = model_speed(model, 1, 0.05, || t0.elapsed().as_secs_f64()) else {
                panic!("the default floor builds");
            };
            assert_eq!(s.model, model.name());
            assert!(s.steps >= batch && s.steps % batch == 0, "{s:?}");
            assert!(s.seconds >= 0.05);
            assert!((s.realtime - s.steps_per_s * dt).abs() < 1e-9, "{s:?}");
        }
    }
}
