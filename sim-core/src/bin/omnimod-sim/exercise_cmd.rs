//! `omnimod-sim exercise list` and `omnimod-sim exercise check FILE_OR_ID --attempt FILE`:
//! grading a class's attempts in a script. A failed attempt is a verdict, not an error.

use std::path::Path;

use omnimod_sim::exercise::{Goal, builtin, builtins, check};
use omnimod_sim::files::read_capped;
use omnimod_sim::{Attempt, Exercise};
use serde_json::{Value, json};

use crate::args::shown;
use crate::cli::ExerciseCmd;

/// Runs an `exercise` subcommand.
pub fn run(command: &ExerciseCmd) -> Result<Value, String> {
    match command {
        ExerciseCmd::List => Ok(list_json()),
        ExerciseCmd::Check { exercise, attempt } => {
            let exercise = load_exercise(exercise)?;
            let text =
                read_capped(attempt).map_err(|e| format!("--attempt {}: {e}", shown(attempt)))?;
            let answer = Attempt::from_json(&text)
                .map_err(|e| format!("--attempt {}: {e}", shown(attempt)))?;
            let verdict = check(&exercise, &answer);
            Ok(json!({
                "exercise": exercise.id,
                "passed": verdict.passed,
                "stars": verdict.stars,
                "reasons": verdict.reasons,
                "end_pose": verdict.end_pose.map(omnimod_sim::Pose::to_array),
            }))
        }
    }
}

fn list_json() -> Value {
    Value::Array(
        builtins()
            .iter()
            .map(|e| {
                json!({
                    "id": e.id,
                    "level": e.level,
                    "title": e.title,
                    "concept": e.concept,
                    "kind": match e.goal {
                        Goal::Reach(_) => "drive",
                        Goal::Question(_) => "question",
                    },
                })
            })
            .collect(),
    )
}

/// A built-in's id, or else a path to an exercise file.
fn load_exercise(target: &Path) -> Result<Exercise, String> {
    if let Some(e) = target.to_str().and_then(builtin) {
        return Ok(e);
    }
    if !target.exists() {
        return Err(format!(
            "'{}' is neither a built-in exercise (see `omnimod-sim exercise list`) nor a file",
            shown(target)
        ));
    }
    let text = read_capped(target).map_err(|e| format!("exercise {}: {e}", shown(target)))?;
    Exercise::from_json(&text).map_err(|e| format!("{}: {e}", shown(target)))
}
