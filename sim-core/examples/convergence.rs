//! Prints how much halving each model's step moves the RMSEs of the paper's four
//! routines against the kinematic model, as the Markdown table of `sim-core/README.md`:
//!
//!     cargo run --release -p omnimod-sim --example convergence
//!
//! `tests/convergence.rs` holds every change under 2 %.

#![allow(clippy::print_stdout)]

#[path = "../tests/steps/mod.rs"]
mod steps;

use omnimod_sim::{Model, Preset, Rmse};

fn main() {
    for model in [Model::Contact, Model::Multibody] {
        let changes = steps::halving(model);
        let dt = Preset::Paper1
            .comparison_scenario(omnimod_sim::PAPER_SEGMENT_S, model)
            .floor;
        let dt = if model == Model::Multibody {
            dt.multibody.dt
        } else {
            dt.contact.dt
        };
        println!(
            "{} model, {} ms to {} ms: change of each RMSE in %, fine less coarse (of the floor where the RMSE is below it)",
            model.name(),
            dt * 1e3,
            dt * 5e2
        );
        println!();
        println!("| routine | {} |", Rmse::NAMES.join(" | "));
        println!("| --- |{}", " --- |".repeat(Rmse::NAMES.len()));
        for preset in Preset::ALL {
            let row: Vec<String> = changes
                .iter()
                .filter(|c| c.preset == preset)
                .map(|c| format!("{:+.2}", 100.0 * c.change()))
                .collect();
            println!("| {} | {} |", preset.name(), row.join(" | "));
        }
        let worst = changes
            .iter()
            .map(steps::Change::relative)
            .fold(0.0, f64::max);
        println!();
        println!("Largest change: {:.2} %.", 100.0 * worst);
        println!();
    }
}
