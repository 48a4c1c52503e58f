//! Every roller a body or only the three nearest the floor (the default,
//! `MultibodyParams::active_rollers`): the paper's second routine, as its comparison
//! runs it, gives the same RMSEs against the kinematic model within
//! [`TOLERANCE`]. The figures are in `sim-core/README.md`.
#![allow(clippy::expect_used, clippy::unwrap_used)]

use omnimod_sim::{Model, PAPER_SEGMENT_S, Preset, Rmse, compare};

/// How far the RMSEs with every roller a body may be from the default's, as a share of
/// the default's. Measured: at most 5.4 % (x). The model cannot be judged finer than
/// its own step: halving the step moves this routine's RMSEs by up to 39 %, and at
/// substeps four times shorter they still scatter by about 5 %. A tenth is under half
/// the step's own error and twice what was measured.
const TOLERANCE: f64 = 0.10;

fn rmse(active_rollers: f64) -> Rmse {
    let mut s = Preset::Paper2.comparison_scenario(PAPER_SEGMENT_S, Model::Multibody);
    s.floor.multibody.active_rollers = active_rollers;
    compare(&s, Model::Multibody, |_, _| {})
        .expect("compare")
        .rmse
}

#[test]
fn every_roller_a_body_gives_the_rmses_of_the_three_nearest_the_floor() {
    let (few, all) = (rmse(3.0), rmse(100.0));
    let off: Vec<String> = Rmse::NAMES
        .iter()
        .filter_map(|&name| {
            let (a, b) = (few.by_name(name)?, all.by_name(name)?);
            let change = (b - a) / a;
            (change.is_nan() || change.abs() > TOLERANCE)
                .then(|| format!("{name}: {a:.4} -> {b:.4} ({:+.1} %)", 100.0 * change))
        })
        .collect();
    assert!(off.is_empty(), "{}", off.join("\n"));
    assert_ne!(few, all, "the setting changes the model");
}
