//! Bad input: one line and exit code 2; a bad command line adds the usage.

use super::{cli, fails, ok, refused};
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
        (
            &["exercise", "grade"],
            "<FILE>...",
            "omnimod-sim exercise grade",
        ),
        (&["exercise", "mark"], "'mark'", "omnimod-sim exercise"),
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
    for model in ["kinematic", "contact", "multibody"] {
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
        // 0.2 rad is 11.46 deg; the multibody model's chassis settles on its wheels for
        // half a second first, a few hundredths of a degree either way.
        let message = e["message"].as_str().unwrap();
        let deg: f64 = message
            .strip_prefix("heading differs by ")
            .and_then(|m| m.strip_suffix(" deg; at most 5 deg"))
            .and_then(|d| d.parse().ok())
            .unwrap_or_else(|| panic!("{model}: {message}"));
        assert!((deg - 11.46).abs() < 0.15, "{model}: {message}");
        assert_eq!(v["unreached_events"], 0);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
