//! The `omnimod-sim` binary as a teacher's script uses it: JSON out, one-line errors.
#![allow(clippy::unwrap_used, clippy::float_cmp)]

use std::process::Command;

use serde_json::Value;

mod commands;
mod errors;
mod files;
mod grade;
mod robots;
mod scorm;

fn cli(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_omnimod-sim"))
        .args(args)
        .output()
        .unwrap()
}

/// Runs a command that must succeed and returns its one JSON object.
fn ok(args: &[&str]) -> Value {
    let out = cli(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.lines().count(), 1, "one object on one line: {text}");
    serde_json::from_str(&text).unwrap()
}

/// Runs a command that must fail and returns its one-line error.
fn fails(args: &[&str]) -> String {
    let out = cli(args);
    assert_eq!(out.status.code(), Some(2), "{args:?} should exit 2");
    assert!(out.stdout.is_empty());
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "one line: {err}");
    assert!(err.starts_with("omnimod-sim: error: "), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    err
}

/// Runs a command line clap refuses (an unknown flag, a missing value): exit code 2,
/// one line with the reason naming `culprit`, then the usage line of the command.
fn refused(args: &[&str], culprit: &str, usage: &str) {
    let out = cli(args);
    assert_eq!(out.status.code(), Some(2), "{args:?} should exit 2");
    assert!(out.stdout.is_empty());
    let err = String::from_utf8(out.stderr).unwrap();
    let lines: Vec<&str> = err.lines().collect();
    assert!(lines.len() >= 2, "{args:?}: {err}");
    assert!(lines[0].starts_with("omnimod-sim: error: "), "{err}");
    assert!(
        lines[0].contains(culprit),
        "{args:?}: expected {culprit:?} in {:?}",
        lines[0]
    );
    assert!(
        lines[1].starts_with(&format!("Usage: {usage}")),
        "{args:?}: usage {usage:?} in {:?}",
        lines[1]
    );
    assert!(!err.contains("panicked"), "{err}");
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}
