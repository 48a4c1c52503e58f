//! `omnimod-sim exercise list` and `omnimod-sim exercise check FILE_OR_ID --attempt FILE`:
//! grading a class's attempts in a script. A failed attempt is a verdict, not an error.

use omnimod_sim::exercise::{builtin, builtins, check};
use omnimod_sim::{Attempt, Exercise};
use serde_json::{Value, json};

use crate::args::shorten;
use crate::commands::read_capped;

pub const USAGE: &str =
    "usage: omnimod-sim exercise list | exercise check FILE_OR_ID --attempt FILE";

pub fn run(args: &[String]) -> Result<Value, String> {
    match args {
        [list] if list == "list" => Ok(list_json()),
        [check_word, target, rest @ ..] if check_word == "check" => {
            let needs = || format!("'exercise check' needs --attempt FILE; {USAGE}");
            let attempt_path: &str = match rest {
                [flag, path] if flag == "--attempt" => path,
                [flag] => flag.strip_prefix("--attempt=").ok_or_else(needs)?,
                _ => return Err(needs()),
            };
            let exercise = load_exercise(target)?;
            let text = read_capped(attempt_path, "--attempt")?;
            let attempt = Attempt::from_json(&text)
                .map_err(|e| format!("--attempt {}: {e}", shorten(attempt_path)))?;
            let verdict = check(&exercise, &attempt);
            Ok(json!({
                "exercise": exercise.id,
                "passed": verdict.passed,
                "stars": verdict.stars,
                "reasons": verdict.reasons,
                "end_pose": verdict.end_pose.map(omnimod_sim::Pose::to_array),
            }))
        }
        _ => Err(USAGE.to_owned()),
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
                        omnimod_sim::exercise::Goal::Reach(_) => "drive",
                        omnimod_sim::exercise::Goal::Question(_) => "question",
                    },
                })
            })
            .collect(),
    )
}

/// A built-in's id, or else a path to an exercise file.
fn load_exercise(target: &str) -> Result<Exercise, String> {
    if let Some(e) = builtin(target) {
        return Ok(e);
    }
    if !std::path::Path::new(target).exists() {
        return Err(format!(
            "'{}' is neither a built-in exercise (see `omnimod-sim exercise list`) nor a file",
            shorten(target)
        ));
    }
    let text = read_capped(target, "exercise")?;
    Exercise::from_json(&text).map_err(|e| format!("{}: {e}", shorten(target)))
}
