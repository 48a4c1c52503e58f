//! `omnimod-sim exercise list`, `check FILE_OR_ID --attempt FILE [--student NAME]`,
//! `solution`, `show`, `grade` (in `grade_cmd`) and `scorm` (a set packaged for an
//! LMS): grading a class's attempts in a script, each against the student's own
//! variant. A failed attempt is a verdict, not an error.

use std::path::Path;

use omnimod_sim::exercise::{Goal, Question, builtin, builtins, check};
use omnimod_sim::files::read_capped;
use omnimod_sim::{Attempt, Exercise};
use serde_json::{Value, json};

use crate::args::shown;
use crate::cli::ExerciseCmd;

/// Runs an `exercise` subcommand.
pub fn run(command: &ExerciseCmd) -> Result<Value, String> {
    match command {
        ExerciseCmd::List => Ok(list_json()),
        ExerciseCmd::Scorm {
            set,
            app,
            out,
            title,
        } => crate::scorm::run(set, app, out, title.as_deref()),
        ExerciseCmd::Check {
            exercise,
            attempt,
            student,
        } => {
            let exercise = variant(&load_exercise(exercise)?, student.as_deref())?;
            let text =
                read_capped(attempt).map_err(|e| format!("--attempt {}: {e}", shown(attempt)))?;
            let answer = Attempt::from_json(&text)
                .map_err(|e| format!("--attempt {}: {e}", shown(attempt)))?;
            let verdict = check(&exercise, &answer);
            Ok(json!({
                "exercise": exercise.id,
                "variant": exercise.variant,
                "passed": verdict.passed,
                "stars": verdict.stars,
                "reasons": verdict.reasons,
                "end_pose": verdict.end_pose.map(omnimod_sim::Pose::to_array),
            }))
        }
        ExerciseCmd::Solution { exercise, student } => {
            let exercise = variant(&load_exercise(exercise)?, student.as_deref())?;
            serde_json::to_value(&exercise.solution).map_err(|e| e.to_string())
        }
        ExerciseCmd::Grade(flags) => crate::grade_cmd::grade(flags),
        ExerciseCmd::Show { exercise, student } => {
            let e = variant(&load_exercise(exercise)?, student.as_deref())?;
            Ok(json!({
                "id": e.id,
                "variant": e.variant,
                "level": e.level,
                "title": e.title,
                "concept": e.concept,
                "task": e.task,
                "choices": choices(&e),
                "rules": e.rules(),
                "hints": e.hints,
            }))
        }
    }
}

/// A choice question's choices, numbered as the answer gives them.
fn choices(e: &Exercise) -> Value {
    match &e.goal {
        Goal::Question(Question::Choice { choices }) => choices
            .iter()
            .enumerate()
            .map(|(i, c)| json!({"number": i + 1, "text": c.text}))
            .collect(),
        _ => Value::Null,
    }
}

/// The student's variant, or the exercise as written.
fn variant(e: &Exercise, student: Option<&str>) -> Result<Exercise, String> {
    match student {
        Some(name) => e
            .for_student(name)
            .map_err(|err| format!("{}: variant for '{name}': {err}", e.id)),
        None => Ok(e.clone()),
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
                    "variants": e.has_variants(),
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
