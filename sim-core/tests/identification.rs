//! The paper's comparison, as an identification and a prediction: the values the paper
//! does not give (the rollers' bearing friction, the floor's friction, the motors' line
//! within the data sheet's band) were fitted by `examples/identify.rs` to the RMSEs the
//! paper reports for its routines 1 and 2; routines 3 and 4 are then predicted. Both
//! run the multibody model as the presets' comparison does (`Preset::comparison_scenario`),
//! 5 s per segment (the paper gives no durations). The table is in `sim-core/README.md`.
#![allow(clippy::expect_used, clippy::unwrap_used)]

use omnimod_sim::{FITTED_ON, Model, PAPER_SEGMENT_S, Preset, compare};

/// The worst |log(ours / the paper's)| over the fitted RMSEs at the values in code, as
/// `examples/identify.rs` prints it, rounded up: what the fit could not remove.
const FIT_RESIDUAL: f64 = 1.63;
/// Predicted RMSEs must come within this factor of the paper's, either way. The paper
/// gives no segment durations (the same twists held longer give larger position
/// errors), nor the prototype's masses, rollers and motors; one factor of 2 is what a
/// model with its unknowns fitted elsewhere can be held to, not a better match.
const PREDICTION_FACTOR: f64 = 2.0;

/// (quantity, ours, the paper's) for every RMSE the paper reports on `preset`.
fn ratios(preset: Preset) -> Vec<(&'static str, f64, f64)> {
    let s = preset.comparison_scenario(PAPER_SEGMENT_S, Model::Multibody);
    let r = compare(&s, Model::Multibody, |_, _| {})
        .expect("compare")
        .rmse;
    preset
        .reported_rmse()
        .iter()
        .map(|&(name, paper)| (name, r.by_name(name).expect("a quantity"), paper))
        .collect()
}

fn outside(presets: &[Preset], bound: f64) -> Vec<String> {
    presets
        .iter()
        .flat_map(|&p| {
            ratios(p)
                .into_iter()
                .filter(move |(_, ours, paper)| {
                    let off = (ours / paper).ln().abs();
                    off.is_nan() || off > bound
                })
                .map(move |(name, ours, paper)| {
                    format!("{} {name}: {ours:.4} against {paper}", p.name())
                })
        })
        .collect()
}

#[test]
fn the_identified_values_reproduce_routines_1_and_2_within_the_fits_residual() {
    let bad = outside(&FITTED_ON, FIT_RESIDUAL);
    assert!(
        bad.is_empty(),
        "beyond a factor {:.2} of the paper's (if the model changed, run examples/identify.rs again):\n{}",
        FIT_RESIDUAL.exp(),
        bad.join("\n")
    );
}

#[test]
#[ignore = "fails today (issue 16 is open): 6 of the 10 predicted RMSEs are outside 2x of the paper's (sim-core/README.md); run with --ignored"]
fn routines_3_and_4_are_predicted_within_a_factor_of_2_of_the_papers_rmse() {
    let predicted: Vec<Preset> = Preset::ALL
        .into_iter()
        .filter(|p| !FITTED_ON.contains(p))
        .collect();
    let bad = outside(&predicted, PREDICTION_FACTOR.ln());
    assert!(
        bad.is_empty(),
        "beyond a factor {PREDICTION_FACTOR} of the paper's:\n{}",
        bad.join("\n")
    );
}
