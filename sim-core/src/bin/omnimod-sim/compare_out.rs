//! `run --compare`: a model against the kinematic one as JSON, with the frame its
//! velocities are in and the segment lengths it assumed; and a run's battery energy.

use omnimod_sim::{Model, Scenario, segment_note, segment_seconds};
use serde_json::{Value, json};

use crate::cli::RunArgs;

/// The model `--compare` sets against the kinematic one: the run's, or the contact
/// model when the run is kinematic because no `--model` chose otherwise.
pub fn compared_model(flags: &RunArgs, model: Model) -> Result<Model, String> {
    match model {
        Model::Kinematic if flags.model.is_some() => Err(
            "--compare sets a model against the kinematic one: give --model contact or --model multibody".to_owned(),
        ),
        Model::Kinematic => Ok(Model::Contact),
        other => Ok(other),
    }
}

/// The `compare` object: `model` and the kinematic model over the routine, at `model`'s step.
pub fn compare(flags: &RunArgs, scenario: &Scenario, model: Model) -> Result<Value, String> {
    let c = omnimod_sim::compare(scenario, model, |_, _| {}).map_err(|e| e.to_string())?;
    let seconds = segment_seconds(scenario);
    // A preset's lengths are ours unless --segment-s chose them; a file's are its own.
    let assumed = flags.preset.is_some() && flags.segment_s.is_none();
    Ok(json!({
        "model": model.name(),
        "velocity_frame": "world",
        "rmse": c.rmse,
        "rmse_body": c.rmse_body,
        "samples": c.samples,
        "dt": c.dt,
        "segment_seconds": seconds,
        "segment_seconds_assumed": assumed,
        "segment_note": segment_note(seconds, assumed),
        "kinematic_end_pose": c.kinematic.end_pose.to_array(),
        "model_end_pose": c.compared.end_pose.to_array(),
        "energy": energy(model, &c.compared.energy),
    }))
}

/// The battery energy a run in `model` used (J), per module on the floor and in all;
/// `null` in the kinematic model, which has no motors to draw it.
pub fn energy(model: Model, modules: &[f64]) -> Value {
    if model == Model::Kinematic {
        return Value::Null;
    }
    json!({
        "total_j": modules.iter().sum::<f64>(),
        "modules_j": modules,
    })
}
