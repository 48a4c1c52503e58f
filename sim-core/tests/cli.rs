//! The `omnimod-sim` binary as a teacher's script uses it: JSON out, one-line errors.
#![allow(clippy::unwrap_used, clippy::float_cmp)]

use std::process::Command;

use serde_json::Value;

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

#[test]
fn jacobian_prints_every_field() {
    let v = ok(&["jacobian", "--chain", "I,II,II"]);
    assert_eq!(v["chain"], serde_json::json!(["I", "II", "II"]));
    assert_eq!(v["rows"].as_array().unwrap().len(), 6);
    assert!(
        v["rows"]
            .as_array()
            .unwrap()
            .iter()
            .all(|r| r.as_array().unwrap().len() == 3)
    );
    assert_eq!(v["rank"], 3);
    assert_eq!(v["holonomic"], true);
    assert_eq!(floats(&v["singular_values"]).len(), 3);
    assert_eq!(v["null_j"].as_array().unwrap().len(), 0);
    let null_jt = v["null_jt"].as_array().unwrap();
    assert_eq!(null_jt.len(), 3);
    assert!(null_jt.iter().all(|r| r.as_array().unwrap().len() == 6));
    // The first row is -1/r (-1, 1, w + x_1) with the defaults.
    let row = floats(&v["rows"][0]);
    assert!((row[2] + (66.0 + 132.0) / 27.3).abs() < 1e-12, "{row:?}");
}

#[test]
fn jacobian_finds_the_rank_2_order_and_the_lone_module() {
    let v = ok(&["jacobian", "--chain", "II,I"]);
    assert_eq!(v["rank"], 2);
    assert_eq!(v["holonomic"], false);
    let null = floats(&v["null_j"][0]);
    assert!(
        (null[2] - 1.0).abs() < 1e-9,
        "rotation on the spot: {null:?}"
    );
    let v = ok(&["jacobian", "--chain", "I"]);
    assert_eq!(v["rank"], 2);
    assert_eq!(v["null_jt"].as_array().unwrap().len(), 0);
    let close = |v: &Value, want: &[f64]| {
        let got = floats(v);
        assert!(
            got.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-9),
            "{got:?} vs {want:?}"
        );
    };
    close(&v["free_rotation_point"], &[66.0, 0.0]);
    close(&v["free_twist"], &[0.0, -66.0, 1.0]);
    let v = ok(&["jacobian", "--chain", "II"]);
    close(&v["free_rotation_point"], &[-66.0, 0.0]);
    assert!(ok(&["jacobian", "--chain", "I,II"])["free_twist"].is_null());
    // Changing the pitch breaks the II-I coincidence.
    assert_eq!(
        ok(&["jacobian", "--chain", "II,I", "--p", "140"])["rank"],
        3
    );
}

#[test]
fn geometry_flags_change_the_rows() {
    let v = ok(&["jacobian", "--chain", "I", "--r", "10", "--w", "50"]);
    let row = floats(&v["rows"][0]);
    assert!(
        (row[0] - 0.1).abs() < 1e-12 && (row[2] + 5.0).abs() < 1e-12,
        "{row:?}"
    );
}

#[test]
fn ik_scales_to_the_motor_limit() {
    let v = ok(&["ik", "--chain", "I,II", "--twist", "0,120,0"]);
    let limit = 30.0 * std::f64::consts::TAU / 60.0;
    let w = floats(&v["wheel_speeds"]);
    assert_eq!(w.len(), 4);
    let scale = v["saturation_scale"].as_f64().unwrap();
    assert!((scale - limit / (120.0 / 27.3)).abs() < 1e-12, "{scale}");
    assert!(w.iter().all(|s| (s.abs() - limit).abs() < 1e-12));
    let v = ok(&[
        "ik",
        "--chain",
        "I,II",
        "--twist",
        "0,120,0",
        "--max-rpm",
        "100",
    ]);
    assert_eq!(v["saturation_scale"], 1.0);
    assert!((floats(&v["wheel_speeds"])[0] + 120.0 / 27.3).abs() < 1e-12);
    // Negative numbers are values, not flags.
    let v = ok(&["ik", "--chain", "I", "--twist", "-10,0,0"]);
    assert!(floats(&v["wheel_speeds"])[0] < 0.0);
}

#[test]
fn fk_returns_twist_and_residual() {
    // Equal speeds on every wheel turn the chain on the spot: omega = -r / (w + p/2).
    let v = ok(&["fk", "--chain", "I,II", "--wheels", "1,1,1,1"]);
    let t = floats(&v["twist"]);
    assert!(t[0].abs() < 1e-12 && t[1].abs() < 1e-12, "{t:?}");
    assert!((t[2] + 27.3 / 132.0).abs() < 1e-12, "{t:?}");
    assert!(floats(&v["residual"]).iter().all(|r| r.abs() < 1e-12));
    // (1, -1, -1, 1) is in null(J^T): no rigid motion at all, the wheels only fight.
    let v = ok(&["fk", "--chain", "I,II", "--wheels", "1,-1,-1,1"]);
    assert!(floats(&v["twist"]).iter().all(|x| x.abs() < 1e-9), "{v}");
    let res = floats(&v["residual"]);
    assert!(
        res.iter()
            .zip([1.0, -1.0, -1.0, 1.0])
            .all(|(a, b)| (a - b).abs() < 1e-12),
        "{res:?}"
    );
}

#[test]
fn run_presets_and_integrators_agree() {
    let rk4 = ok(&["run", "--preset", "paper-3"]);
    let exact = ok(&[
        "run",
        "--preset",
        "paper-3",
        "--integrator",
        "exact",
        "--dt",
        "0.5",
    ]);
    let (a, b) = (
        rk4["segments"].as_array().unwrap(),
        exact["segments"].as_array().unwrap(),
    );
    assert_eq!(a.len(), 4);
    for (x, y) in a.iter().zip(b) {
        let (p, q) = (floats(&x["end_pose"]), floats(&y["end_pose"]));
        assert!((p[0] - q[0]).hypot(p[1] - q[1]) < 1e-6, "{p:?} vs {q:?}");
        assert_eq!(floats(&x["wheel_speeds"]).len(), 6);
    }
    let short = ok(&["run", "--preset", "paper-3", "--segment-s", "1"]);
    let theta = floats(&short["segments"][0]["end_pose"])[2];
    assert!((theta + 0.45).abs() < 1e-12);
    let limited = ok(&["run", "--preset", "paper-2", "--max-rpm", "30"]);
    assert!(limited["segments"][0]["saturation_scale"].as_f64().unwrap() < 1.0);
}

#[test]
fn run_reads_a_scenario_and_writes_csv() {
    let dir = std::env::temp_dir().join(format!("omnimod-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scenario = dir.join("s.json");
    std::fs::write(
        &scenario,
        omnimod_sim::Scenario::preset(omnimod_sim::Preset::Paper1, 2.0).to_json(),
    )
    .unwrap();
    let csv = dir.join("run.csv");
    let v = ok(&[
        "run",
        "--scenario",
        scenario.to_str().unwrap(),
        "--csv",
        csv.to_str().unwrap(),
        "--dt",
        "0.1",
    ]);
    assert_eq!(v["segments"].as_array().unwrap().len(), 4);
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t,x,y,theta,vx,vy,omega,wheel_1,wheel_2"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 81, "8 s at 0.1 s plus t = 0");
    assert!(rows.iter().all(|r| r.len() == 9));
    let last = rows.last().unwrap();
    assert!((last[0] - 8.0).abs() < 1e-12);
    let end = floats(&v["segments"][3]["end_pose"]);
    assert!((last[1] - end[0]).abs() < 1e-9 && (last[3] - end[2]).abs() < 1e-12);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_input_gets_one_line_and_exit_2() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["jacobian", "--chain", "I,III"],
            "unknown module type 'III'",
        ),
        (&["jacobian", "--chain", ""], "unknown module type ''"),
        (
            &["jacobian", "--chain", &["I"; 65].join(",")],
            "1 to 64 modules, got 65",
        ),
        (
            &["jacobian", "--chain", "I", "--r", "nan"],
            "--r: NaN is not a finite number",
        ),
        (
            &["jacobian", "--chain", "I", "--r", "1e400"],
            "not a finite number",
        ),
        (
            &["jacobian", "--chain", "I", "--w", "-5"],
            "geometry w must be between",
        ),
        (
            &["ik", "--chain", "I", "--twist", "1,2"],
            "--twist needs 3 numbers",
        ),
        (
            &["ik", "--chain", "I", "--twist", "1,x,3"],
            "--twist: 'x' is not a number",
        ),
        (
            &["ik", "--chain", "I", "--twist", "1,2,3", "--max-rpm", "0"],
            "--max-rpm: the motor limit must be a positive",
        ),
        (
            &["fk", "--chain", "I,II", "--wheels", "1,2,3"],
            "this chain has 4 wheels, got 3",
        ),
        (&["run", "--preset", "paper-5"], "unknown preset 'paper-5'"),
        (
            &["run", "--preset", "paper-1", "--dt", "0"],
            "dt: must be between",
        ),
        (
            &["run", "--preset", "paper-1", "--segment-s", "-2"],
            "--segment-s must be more than 0",
        ),
        (
            &["run", "--preset", "paper-1", "--integrator", "euler"],
            "unknown integrator 'euler'",
        ),
        (
            &["run", "--scenario", "/nonexistent/omnimod.json"],
            "--scenario /nonexistent/omnimod.json:",
        ),
        (
            &[
                "run",
                "--preset",
                "paper-1",
                "--csv",
                "/nonexistent/dir/out.csv",
            ],
            "--csv /nonexistent/dir/out.csv:",
        ),
        (
            &["jacobian", "--chain", "I\nX"],
            "unknown module type 'I\\nX'",
        ),
    ];
    for (args, expected) in cases {
        let err = fails(args);
        assert!(
            err.contains(expected),
            "{args:?}: expected {expected:?} in {err:?}"
        );
    }
}

#[test]
fn a_bad_command_line_gets_clap_s_reason_the_usage_and_exit_2() {
    let cases: &[(&[&str], &str, &str)] = &[
        (&[], "requires a subcommand", "omnimod-sim <COMMAND>"),
        (&["dance"], "'dance'", "omnimod-sim <COMMAND>"),
        (&["jacobian"], "--chain", "omnimod-sim jacobian"),
        (
            &["jacobian", "--chain", "I", "--twist", "1,2,3"],
            "'--twist'",
            "omnimod-sim jacobian",
        ),
        (
            &["jacobian", "--chain", "I", "--chain", "II"],
            "'--chain <TYPES>' cannot be used multiple times",
            "omnimod-sim jacobian",
        ),
        (
            &["ik", "--chain", "I", "--twist"],
            "'--twist",
            "omnimod-sim ik",
        ),
        (
            &["run"],
            "--scenario <FILE>|--preset <NAME>",
            "omnimod-sim run",
        ),
        (
            &["run", "--preset", "paper-1", "--scenario", "x.json"],
            "cannot be used with",
            "omnimod-sim run",
        ),
        (
            &["run", "--preset", "paper-1", "stray"],
            "unexpected argument 'stray'",
            "omnimod-sim run",
        ),
        (
            &["run", "--preset", "paper-4", "--compare=yes"],
            "'--compare'",
            "omnimod-sim run",
        ),
        (&["exercise", "grade"], "'grade'", "omnimod-sim exercise"),
        (
            &["exercise", "check", "motor-limit"],
            "--attempt <FILE>",
            "omnimod-sim exercise check",
        ),
        (
            &[
                "jacobian",
                "--chain",
                "I",
                &format!("--{}", "x".repeat(100_000)),
            ],
            "...",
            "omnimod-sim jacobian",
        ),
    ];
    for (args, culprit, usage) in cases {
        refused(args, culprit, usage);
    }
    // What clap echoes is escaped and shortened like every other error line.
    let long = format!("--{}\n", "x".repeat(100_000));
    let out = cli(&["jacobian", "--chain", "I", &long]);
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.lines().next().unwrap().len() < 300, "{}", &err[..300]);
}

#[test]
fn a_bad_scenario_file_names_the_field() {
    let dir = std::env::temp_dir().join(format!("omnimod-cli-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.json");
    std::fs::write(&path, r#"{"version": 1, "chain": ["I"], "routine": [{"twist": {"vx": 1, "vy": 0, "omega": 0}, "duration": -4}]}"#).unwrap();
    let err = fails(&["run", "--scenario", path.to_str().unwrap()]);
    assert!(
        err.contains("routine[0].duration: must be between 0 and 3600 s, got -4"),
        "{err}"
    );
    std::fs::write(&path, vec![b' '; omnimod_sim::limits::FILE_BYTES + 10]).unwrap();
    assert!(
        fails(&["run", "--scenario", path.to_str().unwrap()]).contains("more than 1048576 bytes")
    );
    std::fs::write(&path, [0xff, 0xfe, 0x00]).unwrap();
    fails(&["run", "--scenario", path.to_str().unwrap()]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn help_and_version() {
    let out = cli(&["help"]);
    assert!(out.status.success());
    assert!(
        String::from_utf8(out.stdout)
            .unwrap()
            .contains("omnimod-sim jacobian --chain")
    );
    let version = format!("omnimod-sim {}\n", env!("CARGO_PKG_VERSION"));
    for args in [
        &["--version"][..],
        &["run", "--version"],
        &["run", "--preset", "paper-1", "--version"],
        &["exercise", "check", "-V"],
    ] {
        let out = cli(args);
        assert!(out.status.success(), "{args:?}");
        assert_eq!(String::from_utf8(out.stdout).unwrap(), version, "{args:?}");
    }
    for (args, usage) in [
        (&["jacobian", "--help"][..], "Usage: omnimod-sim jacobian"),
        (&["ik", "--help"], "Usage: omnimod-sim ik"),
        (&["fk", "--help"], "Usage: omnimod-sim fk"),
        (&["run", "--help"], "Usage: omnimod-sim run"),
        (&["exercise", "--help"], "Usage: omnimod-sim exercise"),
        (
            &["exercise", "list", "--help"],
            "Usage: omnimod-sim exercise list",
        ),
        (
            &["help", "exercise", "check"],
            "Usage: omnimod-sim exercise check",
        ),
    ] {
        let out = cli(args);
        assert!(out.status.success(), "{args:?}");
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(text.contains(usage), "{args:?}: {text}");
    }
}

#[cfg(unix)]
#[test]
fn a_path_that_is_not_utf8_is_kept() {
    use std::ffi::OsStr;
    use std::os::unix::ffi::OsStrExt;
    let dir = std::env::temp_dir().join(format!("omnimod-cli-os-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(OsStr::from_bytes(b"s\xff.json"));
    std::fs::write(
        &path,
        omnimod_sim::Scenario::preset(omnimod_sim::Preset::Paper1, 1.0).to_json(),
    )
    .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_omnimod-sim"))
        .arg("run")
        .arg("--scenario")
        .arg(&path)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn flags_take_inline_values() {
    let a = ok(&["ik", "--chain=I,II", "--twist=-80,0,0.3", "--max-rpm=1000"]);
    let b = ok(&[
        "ik",
        "--chain",
        "I,II",
        "--twist",
        "-80,0,0.3",
        "--max-rpm",
        "1000",
    ]);
    assert_eq!(a, b);
}

#[test]
fn run_compare_prints_the_rmse_of_the_contact_model_against_the_kinematic_one() {
    let v = ok(&["run", "--preset", "paper-2", "--compare"]);
    assert_eq!(v["model"], "kinematic");
    let rmse = &v["compare"]["rmse"];
    for field in ["x", "y", "theta", "vx", "vy", "omega"] {
        let r = rmse[field].as_f64().unwrap();
        assert!(r.is_finite() && r > 0.0, "{field}: {r}");
    }
    // The paper's two-module routine: tens of mm apart, as its section IV reports.
    assert!(rmse["y"].as_f64().unwrap() > 5.0 && rmse["y"].as_f64().unwrap() < 150.0);
    assert_eq!(v["compare"]["samples"], 20_001);
}

#[test]
fn run_in_the_contact_model_reports_its_end_pose() {
    let k = ok(&["run", "--preset", "paper-4", "--model", "kinematic"]);
    let c = ok(&["run", "--preset", "paper-4", "--model", "contact"]);
    assert_eq!(c["model"], "contact");
    let (ke, ce) = (floats(&k["end_pose"]), floats(&c["end_pose"]));
    let gap = ((ke[0] - ce[0]).powi(2) + (ke[1] - ce[1]).powi(2)).sqrt();
    assert!(
        gap > 1.0 && gap < 300.0,
        "contact ends {gap} mm from kinematic"
    );
    assert_eq!(
        fails(&["run", "--preset", "paper-4", "--model", "dynamic"]),
        "omnimod-sim: error: --model: unknown model 'dynamic' (kinematic or contact)\n"
    );
}

#[test]
fn a_refused_dock_is_reported_in_the_json_not_as_a_crash() {
    let dir = std::env::temp_dir().join(format!("omnimod-dock-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("dock.json");
    std::fs::write(
        &path,
        r#"{"version": 2, "chain": ["II"], "start_pose": {"x": -300, "y": 0, "theta": 0.2},
            "robots": [{"chain": ["I"]}],
            "routine": [{"twist": {"vx": 0, "vy": 0, "omega": 0}, "duration": 1}],
            "events": [{"at": 0.5, "dock": {"front": 1, "rear": 0}}]}"#,
    )
    .unwrap();
    for model in ["kinematic", "contact"] {
        let v = ok(&[
            "run",
            "--scenario",
            path.to_str().unwrap(),
            "--model",
            model,
        ]);
        let e = &v["events"][0];
        assert_eq!(e["kind"], "dock");
        assert_eq!(e["ok"], false);
        assert_eq!(e["message"], "heading differs by 11.5 deg; at most 5 deg");
        assert_eq!(v["unreached_events"], 0);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn exercise_list_names_every_builtin_with_its_level() {
    let v = ok(&["exercise", "list"]);
    let list = v.as_array().unwrap();
    assert!(list.len() >= 12);
    assert!(
        list.iter()
            .any(|e| e["id"] == "parallel-park" && e["level"] == 1 && e["kind"] == "drive")
    );
    assert!(
        list.iter()
            .any(|e| e["id"] == "lone-rank" && e["kind"] == "question")
    );
}

#[test]
fn exercise_check_grades_a_class_of_attempts() {
    let dir = std::env::temp_dir().join(format!("omnimod-grade-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = dir.join("good.json");
    let bad = dir.join("bad.json");
    std::fs::write(
        &good,
        r#"{"routine": [{"twist": {"vx": 80, "vy": 0, "omega": 0}, "duration": 5}]}"#,
    )
    .unwrap();
    std::fs::write(
        &bad,
        r#"{"routine": [{"twist": {"vx": 120, "vy": 0, "omega": 0}, "duration": 3.334}]}"#,
    )
    .unwrap();
    let pass = ok(&[
        "exercise",
        "check",
        "motor-limit",
        "--attempt",
        good.to_str().unwrap(),
    ]);
    assert_eq!(pass["passed"], true);
    assert_eq!(pass["stars"], 3);
    let fail = ok(&[
        "exercise",
        "check",
        "motor-limit",
        "--attempt",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(fail["passed"], false);
    let reasons: Vec<&str> = fail["reasons"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r.as_str().unwrap())
        .collect();
    assert!(
        reasons[0].starts_with("ended 114 mm from the target"),
        "{reasons:?}"
    );
    // An exercise file given by path works as well as a built-in's id.
    let file = dir.join("ex.json");
    std::fs::write(
        &file,
        omnimod_sim::exercise::builtin("motor-limit")
            .unwrap()
            .to_json(),
    )
    .unwrap();
    let by_path = ok(&[
        "exercise",
        "check",
        file.to_str().unwrap(),
        "--attempt",
        good.to_str().unwrap(),
    ]);
    assert_eq!(by_path["passed"], true);
    std::fs::write(&bad, "{\"routine\": [").unwrap();
    assert!(
        fails(&[
            "exercise",
            "check",
            "motor-limit",
            "--attempt",
            bad.to_str().unwrap()
        ])
        .contains("--attempt")
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn run_csv_of_a_floor_run_carries_every_robot() {
    let dir = std::env::temp_dir().join(format!("omnimod-cli-floor-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scenario = dir.join("dock.json");
    // Module 1 (a lone II) waits 5 mm behind module 0 (a lone I); they dock at 0.5 s,
    // then the routine drives the docked pair forward 100 mm.
    std::fs::write(
        &scenario,
        r#"{"version": 2, "chain": ["I"],
            "robots": [{"chain": ["II"], "pose": {"x": -137, "y": 0, "theta": 0}}],
            "routine": [{"twist": {"vx": 0, "vy": 0, "omega": 0}, "duration": 2},
                        {"twist": {"vx": 50, "vy": 0, "omega": 0}, "duration": 2}],
            "events": [{"at": 0.5, "dock": {"front": 0, "rear": 1}}]}"#,
    )
    .unwrap();
    let csv_path = dir.join("floor.csv");
    let v = ok(&[
        "run",
        "--scenario",
        scenario.to_str().unwrap(),
        "--csv",
        csv_path.to_str().unwrap(),
    ]);
    assert!(
        v["events"]
            .as_array()
            .unwrap()
            .iter()
            .any(|e| e["kind"] == "locked"),
        "{v}"
    );
    let mut reader = csv::Reader::from_path(&csv_path).unwrap();
    let header: Vec<String> = reader
        .headers()
        .unwrap()
        .iter()
        .map(str::to_owned)
        .collect();
    assert_eq!(
        header,
        [
            "t", "robot", "modules", "x", "y", "theta", "vx", "vy", "omega", "wheel_1", "wheel_2",
            "wheel_3", "wheel_4"
        ]
    );
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    let locked = rows.iter().position(|r| &r[2] == "M1 M2").unwrap();
    // Before locking, both robots at every step: M1 (module 0) then M2, two wheels each.
    assert!(locked > 0 && locked % 2 == 0, "{locked}");
    for pair in rows[..locked].chunks(2) {
        assert_eq!(pair[0][0], pair[1][0], "one time per pair of rows");
        assert_eq!((&pair[0][1], &pair[0][2]), ("M1", "M1"));
        assert_eq!((&pair[1][1], &pair[1][2]), ("M2", "M2"));
        for r in pair {
            assert!(!r[10].is_empty() && r[11].is_empty() && r[12].is_empty());
        }
    }
    // After locking, one robot named by its front module, with all four wheels.
    let after = &rows[locked..];
    assert!(after.len() > 200, "{}", after.len());
    for r in after {
        assert_eq!((&r[1], &r[2]), ("M1", "M1 M2"));
        assert!((9..13).all(|i| r[i].parse::<f64>().is_ok()), "{r:?}");
    }
    let t: Vec<f64> = after.iter().map(|r| r[0].parse().unwrap()).collect();
    assert!(t.windows(2).all(|w| w[1] > w[0]), "one row per step");
    let x = |r: &csv::StringRecord| r[3].parse::<f64>().unwrap();
    let last = after.last().unwrap();
    assert!((t.last().unwrap() - 4.0).abs() < 1e-9);
    assert!(
        (x(last) - x(&after[0]) - 100.0).abs() < 1.0,
        "the pair drove {} mm",
        x(last) - x(&after[0])
    );
    assert!((x(last) - floats(&v["end_pose"])[0]).abs() < 1e-9);
    std::fs::remove_dir_all(&dir).unwrap();
}
