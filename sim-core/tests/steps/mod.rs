//! Halving a model's step on the paper's four routines, as their comparisons run them:
//! how much each RMSE against the kinematic model moves. Shared by
//! `tests/convergence.rs`, which holds the change under 2 %, and
//! `examples/convergence.rs`, which prints it for `sim-core/README.md`.
#![allow(dead_code, clippy::expect_used, clippy::unwrap_used)]

use omnimod_sim::{Model, PAPER_SEGMENT_S, Preset, Rmse, Scenario, compare};

/// The most a converged RMSE may move when the step is halved, as a share of itself.
pub const TOLERANCE: f64 = 0.02;

/// Below these an RMSE counts as near zero and its change is taken against them
/// instead (mm, rad, mm/s, mm/s, rad/s, in the order of [`Rmse::NAMES`]): a tenth of
/// the smallest error the paper reports for each quantity, rounded down.
pub const FLOOR: [f64; 6] = [0.5, 0.5, 0.002, 0.2, 0.3, 0.001];

/// One RMSE at the model's step and at half of it.
#[derive(Clone, Debug)]
pub struct Change {
    pub preset: Preset,
    pub quantity: &'static str,
    pub coarse: f64,
    pub fine: f64,
}

impl Change {
    /// The change, fine less coarse, as a share of the coarse RMSE, or of the floor
    /// where that is larger.
    pub fn change(&self) -> f64 {
        let i = Rmse::NAMES
            .iter()
            .position(|n| *n == self.quantity)
            .unwrap_or(0);
        (self.fine - self.coarse) / self.coarse.max(FLOOR[i])
    }

    /// The size of [`Change::change`].
    pub fn relative(&self) -> f64 {
        self.change().abs()
    }
}

/// `scenario` with `model`'s step scaled by `scale`.
fn scaled(mut s: Scenario, model: Model, scale: f64) -> Scenario {
    match model {
        Model::Multibody => s.floor.multibody.dt *= scale,
        _ => s.floor.contact.dt *= scale,
    }
    s
}

/// Every RMSE of the four routines, `model` against the kinematic one at its step and
/// at half its step.
pub fn halving(model: Model) -> Vec<Change> {
    let mut out = Vec::new();
    for preset in Preset::ALL {
        let s = preset.comparison_scenario(PAPER_SEGMENT_S, model);
        let rmse = |scale: f64| {
            compare(&scaled(s.clone(), model, scale), model, |_, _| {})
                .expect("compare")
                .rmse
        };
        let (coarse, fine) = (rmse(1.0), rmse(0.5));
        for name in Rmse::NAMES {
            out.push(Change {
                preset,
                quantity: name,
                coarse: coarse.by_name(name).unwrap_or(f64::NAN),
                fine: fine.by_name(name).unwrap_or(f64::NAN),
            });
        }
    }
    out
}
