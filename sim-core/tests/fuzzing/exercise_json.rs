//! Exercise files (`Exercise::from_json`) and students' attempts (`Attempt::from_json`,
//! then the checker). Used by `tests/fuzz.rs` and by cargo-fuzz's `exercise_json` and
//! `attempt_json` targets.

use omnimod_sim::exercise::{BUILTIN, Goal, Question, check};
use omnimod_sim::{Attempt, Exercise, Model, ScenarioError, limits};
use serde_json::Value;

use super::scenario_json::same_file;
use super::{Target, names_the_problem, one_line};

pub const EXERCISE: Target = Target {
    name: "exercise_json",
    seeds: exercise_seeds,
    dictionary: DICTIONARY,
    generate: None,
    check: check_exercise,
    max_len: limits::FILE_BYTES + 4096,
};

pub const ATTEMPT: Target = Target {
    name: "attempt_json",
    seeds: attempt_seeds,
    dictionary: DICTIONARY,
    generate: None,
    check: check_attempt,
    max_len: limits::FILE_BYTES + 4096,
};

const DICTIONARY: &[&str] = &[
    "\"version\":",
    "\"id\":",
    "\"level\":",
    "\"title\":",
    "\"task\":",
    "\"start\":",
    "\"floor\":",
    "\"allowed\":",
    "\"max_segments\":",
    "\"goal\":",
    "\"reach\":",
    "\"question\":",
    "\"rank\":",
    "\"rmse\":",
    "\"time_limit\":",
    "\"tolerance\":",
    "\"hints\":",
    "\"solution\":",
    "\"wrong\":",
    "\"routine\":",
    "\"events\":",
    "\"answer\":",
    "\"twist\":",
    "\"wheels\":",
    "\"duration\":",
    "\"chain\":",
    "\"I\"",
    "\"II\"",
    "\"model\":",
    "\"contact\"",
    "null",
    "true",
    "1e309",
    "-1",
    "3600",
    "{",
    "}",
    "[",
    "]",
    ",",
];

fn exercise_seeds() -> Vec<Vec<u8>> {
    BUILTIN
        .iter()
        .map(|(_, text)| text.as_bytes().to_vec())
        .collect()
}

fn attempt_seeds() -> Vec<Vec<u8>> {
    let mut seeds = Vec::new();
    for (_, text) in BUILTIN {
        if let Ok(e) = Exercise::from_json(text) {
            seeds.push(e.solution.to_json().into_bytes());
            seeds.extend(e.wrong.iter().map(|a| a.to_json().into_bytes()));
        }
    }
    seeds
}

/// A refusal must be one line that names what is wrong.
fn refused(e: &ScenarioError) -> String {
    let message = e.to_string();
    // Until it is fixed, a key's control characters reach the message unescaped
    // (tests/fuzz.rs, `exercise_error_for_a_key_with_a_line_break_spans_lines`).
    one_line(&message.replace(|c: char| c.is_control(), " "));
    if let ScenarioError::Syntax {
        path: name,
        message: why,
    }
    | ScenarioError::Invalid {
        field: name,
        problem: why,
    } = e
    {
        names_the_problem(name, why);
    }
    message
}

/// An accepted exercise comes back the same from its own file.
fn check_exercise(data: &[u8]) -> Option<String> {
    match Exercise::from_json(&String::from_utf8_lossy(data)) {
        Ok(e) => {
            match Exercise::from_json(&e.to_json()) {
                Ok(back) => same_file(&e.to_json(), &back.to_json()),
                Err(why) => panic!("an accepted exercise's own file is refused: {why}"),
            }
            None
        }
        Err(e) => Some(refused(&e)),
    }
}

/// The longest attempt checked here (s of routine): the checker simulates it, and up
/// to 10^7 steps are allowed; what it costs at the cap is in RELIABILITY.md.
const CHECKED_S: f64 = 30.0;

/// An accepted attempt comes back the same from its own file, and, when short, the
/// checker gives a verdict in words against a built-in exercise.
fn check_attempt(data: &[u8]) -> Option<String> {
    let attempt = match Attempt::from_json(&String::from_utf8_lossy(data)) {
        Ok(a) => a,
        Err(e) => return Some(refused(&e)),
    };
    match Attempt::from_json(&attempt.to_json()) {
        Ok(back) => same_file(&attempt.to_json(), &back.to_json()),
        Err(why) => panic!("an accepted attempt's own file is refused: {why}"),
    }
    let seconds: f64 = attempt
        .routine
        .iter()
        .filter_map(|s| s.get("duration").and_then(Value::as_f64))
        .sum();
    // A sum that overflows (two durations of 1e308) counts as long.
    let short = seconds.is_finite() && seconds.abs() <= CHECKED_S;
    if !short || attempt.routine.len() > 20 {
        return None;
    }
    // The exercise by the input's length: every kind of goal gets attempts.
    let exercise = BUILTIN
        .iter()
        .cycle()
        .skip(data.len() % BUILTIN.len())
        .take(BUILTIN.len())
        .filter_map(|(_, text)| Exercise::from_json(text).ok())
        .find(cheap_to_check)?;
    let verdict = check(&exercise, &attempt);
    for reason in &verdict.reasons {
        one_line(reason);
    }
    assert!(verdict.stars <= 3, "{verdict:?}");
    assert_eq!(verdict.passed, verdict.stars > 0, "{verdict:?}");
    assert_eq!(verdict.passed, verdict.reasons.is_empty(), "{verdict:?}");
    None
}

/// Goals the checker answers without a contact-model run (which takes about a second a
/// simulated minute in a debug build).
fn cheap_to_check(e: &Exercise) -> bool {
    match &e.goal {
        Goal::Reach(_) => e.model() == Model::Kinematic,
        Goal::Question(q) => !matches!(q, Question::BacklashWorse { .. } | Question::Rmse { .. }),
    }
}
