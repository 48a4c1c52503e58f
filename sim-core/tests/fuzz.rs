//! Bounded fuzzing of this crate's parsers of outside data: scenario files, exercise
//! files, students' attempts and the `omnimod-sim` command line. Every input must get an answer (a value that passes
//! the file's checks, or a one-line error naming the problem) and none may panic.
//! The cases are deterministic (`fuzzing::seed`); `OMNIMOD_FUZZ_CASES` and
//! `OMNIMOD_FUZZ_SEED` run more or others. Counts and timings: RELIABILITY.md.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

mod fuzzing;

// The command line's parser is private to the binary; the test compiles its source.
#[path = "../src/bin/omnimod-sim/args.rs"]
mod args;
#[path = "../src/bin/omnimod-sim/cli.rs"]
mod cli;
#[path = "../src/bin/omnimod-sim/commands.rs"]
mod commands;
#[path = "../src/bin/omnimod-sim/compare_out.rs"]
mod compare_out;
#[path = "../src/bin/omnimod-sim/csv_out.rs"]
mod csv_out;

use fuzzing::{Target, exercise_json, one_line, scenario_json};
use omnimod_sim::{Geometry, Scenario};

fuzzing::fuzz_tests! {
    seed: 0x0b5e_55ed;
    scenario_json_structured: scenario_json::TARGET, Structured, 50_000;
    scenario_json_raw_bytes: scenario_json::TARGET, Raw, 50_000;
    exercise_json_raw_bytes: exercise_json::EXERCISE, Raw, 20_000;
    attempt_json_raw_bytes: exercise_json::ATTEMPT, Raw, 20_000;
    cli_arguments: CLI, Raw, 20_000;
}

/// `omnimod-sim`'s arguments, NUL-separated (a byte no real argument holds).
const CLI: Target = Target {
    name: "omnimod_sim_cli",
    seeds: cli_seeds,
    dictionary: &[
        "\0",
        "jacobian",
        "ik",
        "fk",
        "run",
        "--chain",
        "--twist",
        "--wheels",
        "--max-rpm",
        "--preset",
        "--segment-s",
        "--dt",
        "--integrator",
        "--r",
        "--w",
        "--p",
        "=",
        ",",
        "I",
        "II",
        "paper-1",
        "paper-4",
        "rk4",
        "exact",
        "NaN",
        "inf",
        "-0",
        "1e309",
        "0x10",
        " ",
        "--model",
        "kinematic",
        "contact",
        "multibody",
        "--compare",
    ],
    generate: None,
    check: check_cli,
    max_len: 1 << 18,
};

fn cli_seeds() -> Vec<Vec<u8>> {
    let lines: [&[&str]; 5] = [
        &["jacobian", "--chain", "I,II,II"],
        &[
            "ik",
            "--chain",
            "I,II",
            "--twist",
            "0,120,0",
            "--max-rpm",
            "100",
        ],
        &["fk", "--chain=I,II", "--wheels", "1,-1,-1,1", "--r", "30"],
        &[
            "run",
            "--preset",
            "paper-2",
            "--segment-s",
            "2",
            "--dt",
            "0.01",
            "--integrator",
            "exact",
        ],
        &[
            "run",
            "--preset",
            "paper-4",
            "--max-rpm",
            "30",
            "--w",
            "70",
            "--compare",
        ],
    ];
    lines
        .iter()
        .map(|args| args.join("\0").into_bytes())
        .collect()
}

/// The longest error line the command line prints (it shortens what it echoes).
const CLI_MESSAGE_MAX: usize = 300;

fn check_cli(data: &[u8]) -> Option<String> {
    use clap::Parser as _;
    let text = String::from_utf8_lossy(data);
    let argv: Vec<std::ffi::OsString> = if text.is_empty() {
        Vec::new()
    } else {
        text.split('\0').map(Into::into).collect()
    };
    let refused = |message: String| {
        one_line(&message);
        assert!(
            message.len() <= CLI_MESSAGE_MAX,
            "a {}-byte error line",
            message.len()
        );
        Some(message)
    };
    let program = std::iter::once(std::ffi::OsString::from("omnimod-sim"));
    let parsed = match cli::Cli::try_parse_from(program.chain(argv.iter().cloned())) {
        Ok(parsed) => parsed,
        // Help and version are answers, not refusals.
        Err(e) if !e.use_stderr() => return None,
        Err(e) => {
            let (usage, _) = cli::usage(&argv);
            one_line(&usage);
            assert!(usage.starts_with("Usage: omnimod-sim"), "{usage}");
            return refused(cli::reason(&e));
        }
    };
    match &parsed.command {
        // `run` reads and writes files and may integrate 10^7 steps: its parsing is
        // fuzzed below, running it is tests/cli.rs's job.
        cli::Cmd::Run(flags) => {
            let answers = [
                args::geometry(&flags.geometry, Geometry::default()).map(|_| ()),
                args::optional_number("segment-s", flags.segment_s.as_deref()).map(|_| ()),
                args::optional_number("dt", flags.dt.as_deref()).map(|_| ()),
                args::max_rpm(flags.max_rpm.as_deref()).map(|_| ()),
                flags
                    .model
                    .as_deref()
                    .map_or(Ok(()), |m| args::model(m).map(|_| ())),
            ];
            answers.into_iter().find_map(Result::err).and_then(refused)
        }
        // Reads files: tests/cli.rs runs it.
        cli::Cmd::Exercise(_) => None,
        command => match commands::run_command(command) {
            Ok(value) => {
                assert!(value.is_object(), "{value}");
                assert!(!value.to_string().contains('\n'));
                None
            }
            Err(message) => refused(message),
        },
    }
}

/// Regression for a finding of this fuzzer (see RELIABILITY.md): a refusal quotes
/// the offending text whole, so a file with a 200 000-character module type gets a
/// 200 000-character "one line" (and an unknown key of that length, twice that).
#[test]
fn scenario_error_echoes_unbounded_text() {
    let long = "x".repeat(200_000);
    for text in [
        format!(r#"{{"version":1,"chain":["{long}"]}}"#),
        format!(r#"{{"version":1,"chain":["I"],"{long}":1}}"#),
        format!(r#"{{"version":1,"chain":["I"],"integrator":"{long}"}}"#),
    ] {
        let message = Scenario::from_json(&text)
            .expect_err("an unknown module type")
            .to_string();
        assert!(
            message.len() <= 500,
            "a {}-character message: {}...",
            message.len(),
            &message[..80]
        );
    }
}

/// Regression for a finding of this fuzzer: an unknown key that is empty or blank is
/// the path of its own message, so the message starts with ": " and names no field
/// (in scenario, exercise and attempt files alike).
#[test]
fn scenario_error_for_an_empty_key_names_no_field() {
    for key in ["", "   "] {
        let text = format!(r#"{{"{key}": 1, "version": 1, "chain": ["I"]}}"#);
        let message = Scenario::from_json(&text)
            .expect_err("an unknown key")
            .to_string();
        assert!(!message.trim_start().starts_with(':'), "{message}");
        let attempt = format!(r#"{{"{key}": 1}}"#);
        let message = omnimod_sim::Attempt::from_json(&attempt)
            .expect_err("an unknown key")
            .to_string();
        assert!(!message.trim_start().starts_with(':'), "{message}");
    }
}

/// Regression for a finding of this fuzzer: `serde_json`'s default float parsing is not
/// correctly rounded, so a number that `to_json` writes exactly (shortest round-trip
/// digits) reads back one ulp off; a saved or shared scenario is then not the one saved.
#[test]
fn scenario_round_trip_moves_a_float() {
    let speed: f64 = "-3.7045345345345346".parse().expect("a number");
    let mut scenario = Scenario::preset(omnimod_sim::Preset::Paper2, 5.0);
    scenario.routine[0].command = omnimod_sim::Command::Wheels(vec![speed, 0.0, 0.0, 0.0]);
    let back = Scenario::from_json(&scenario.to_json()).expect("its own file");
    assert_eq!(back, scenario);
}

/// Regression for a finding of this fuzzer: serde reads a struct from a JSON array
/// too, so `[2, ["I"]]` is a scenario (its fields by position), a shape no one
/// documents or writes, and one that changes meaning if the fields are reordered.
#[test]
fn scenario_as_a_json_array_is_accepted() {
    assert!(Scenario::from_json(r#"[2, ["I"]]"#).is_err());
}

/// Regression for a finding of this fuzzer: exercise and attempt files report a bad
/// key's path as it is, so a key holding a line break (`"v\rsion"`) makes an error of
/// two lines; scenario files escape it.
#[test]
fn exercise_error_for_a_key_with_a_line_break_spans_lines() {
    let exercise = omnimod_sim::Exercise::from_json(r#"{"v\rsion": 1}"#)
        .expect_err("an unknown key")
        .to_string();
    let attempt = omnimod_sim::Attempt::from_json(r#"{"ans \r": 1}"#)
        .expect_err("an unknown key")
        .to_string();
    for message in [exercise, attempt] {
        assert!(!message.contains(['\n', '\r']), "{message:?}");
    }
}
