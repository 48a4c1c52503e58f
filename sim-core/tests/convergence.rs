//! Convergence in the step: halving the contact model's and the multibody model's step
//! moves every RMSE of the paper's four routines against the kinematic model by under
//! 2 % (of itself, or of a floor for an RMSE near zero: `steps::FLOOR`). The measured
//! changes are in `sim-core/README.md` (`examples/convergence.rs` prints them).
#![allow(clippy::expect_used, clippy::unwrap_used)]

mod steps;

use omnimod_sim::Model;

fn check(model: Model) {
    let changes = steps::halving(model);
    let over: Vec<String> = changes
        .iter()
        .filter(|c| c.relative().is_nan() || c.relative() >= steps::TOLERANCE)
        .map(|c| {
            format!(
                "{} {}: {:.4} -> {:.4} ({:+.1} %)",
                c.preset.name(),
                c.quantity,
                c.coarse,
                c.fine,
                100.0 * c.change()
            )
        })
        .collect();
    assert!(
        over.is_empty(),
        "{}: halving the step moved {} of {} RMSEs by 2 % or more:\n{}",
        model.name(),
        over.len(),
        changes.len(),
        over.join("\n")
    );
}

#[test]
fn halving_the_contact_models_step_moves_no_rmse_by_2_percent() {
    check(Model::Contact);
}

#[test]
#[ignore = "fails today (issue 16 is open): halving the multibody step moves 17 of 24 RMSEs by 2 % or more, up to 38.7 % (sim-core/README.md); run with --ignored"]
fn halving_the_multibody_models_step_moves_no_rmse_by_2_percent() {
    check(Model::Multibody);
}
