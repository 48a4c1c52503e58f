//! How fast the contact model runs where the app runs: natively, and in the browser's
//! wasm, where a benchmark harness cannot go. The page measures it when its address
//! ends in `#bench-contact` (the browser test's `--bench-contact`), and BENCHMARKS.md
//! records the figures.

use omnimod_sim::{Chain, Command, Floor, FloorParams, Model, Pose, Twist};
use serde::Serialize;

/// The chains measured: a lone module, the paper's largest chain, and the most a chain may have.
pub const SIZES: [usize; 3] = [1, 4, 64];

#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ContactSpeed {
    pub modules: usize,
    pub steps: u64,
    pub seconds: f64,
    pub steps_per_s: f64,
    /// Simulated seconds per wall-clock second at the 1 ms step.
    pub realtime: f64,
}

/// Steps a chain of `modules` driving the paper's combined motion for about
/// `budget_s` seconds of wall time, read from `now` (seconds).
pub fn contact_speed(modules: usize, budget_s: f64, now: impl Fn() -> f64) -> Option<ContactSpeed> {
    let params = FloorParams::default();
    let dt = params.contact.dt;
    let mut floor = Floor::new(params, Model::Contact).ok()?;
    floor
        .add_robot(Chain::paper(modules).modules(), Pose::ORIGIN)
        .ok()?;
    floor
        .set_command(0, Command::Twist(Twist::new(60.0, 20.0, 0.2)))
        .ok()?;
    let start = now();
    let mut steps = 0u64;
    // Check the clock every 50 steps: reading it costs more than a step of a lone module.
    while now() - start < budget_s {
        for _ in 0..50 {
            floor.step(dt);
        }
        steps += 50;
    }
    let seconds = (now() - start).max(1e-9);
    let steps_per_s = steps as f64 / seconds;
    Some(ContactSpeed {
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
    fn a_measurement_counts_steps_within_its_budget() {
        let t0 = std::time::Instant::now();
        let Some(s) = contact_speed(4, 0.05, || t0.elapsed().as_secs_f64()) else {
            panic!("the default floor builds");
        };
        assert!(s.steps >= 50 && s.steps % 50 == 0);
        assert!(s.seconds >= 0.05);
        assert!((s.realtime - s.steps_per_s * 0.001).abs() < 1e-9);
    }
}
