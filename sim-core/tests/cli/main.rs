//! The `omnimod-sim` binary as a teacher's script uses it: JSON out, one-line errors.
#![allow(clippy::unwrap_used, clippy::float_cmp)]

use std::path::PathBuf;
use std::process::Command;

use serde_json::Value;

mod commands;
mod compare;
mod errors;
mod files;
mod grade;
mod robots;
mod scorm;

/// A folder of its own for each test, so that tests running at once do not share
/// files; removed when the test ends.
struct Dir(PathBuf);

impl Dir {
    fn new(name: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("omnimod-cli-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        Self(dir)
    }

    /// Writes `text` to `name` in the folder and returns its path as an argument.
    fn file(&self, name: &str, text: &str) -> String {
        let path = self.0.join(name);
        std::fs::write(&path, text).unwrap();
        path.to_str().unwrap().to_owned()
    }

    fn path(&self, name: &str) -> PathBuf {
        self.0.join(name)
    }
}

impl Drop for Dir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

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

/// A plain kinematic CSV's rows as numbers, checking its `energy_j` column (the 8th)
/// is empty: the kinematic model has no motors to draw energy.
fn kinematic_rows(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .skip(1)
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            assert_eq!(cells[7], "", "no energy in the kinematic model: {l}");
            cells
                .iter()
                .enumerate()
                .filter(|(i, _)| *i != 7)
                .map(|(_, x)| x.parse().unwrap())
                .collect()
        })
        .collect()
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}
