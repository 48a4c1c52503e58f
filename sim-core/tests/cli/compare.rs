//! `run --compare`: any model against the kinematic one, velocities in the world frame
//! beside the robot frame's, the segment lengths it assumed, and each run's energy.

use serde_json::Value;

use super::{Dir, fails, floats, ok};

fn number(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// A two-module chain starting at `theta` that drives 2 s straight ahead at 100 mm/s.
fn forward_from(theta: f64) -> String {
    format!(
        r#"{{"version": 2, "chain": ["I", "II"], "start_pose": {{"x": 0, "y": 0, "theta": {theta}}},
            "routine": [{{"twist": {{"vx": 100, "vy": 0, "omega": 0}}, "duration": 2}}]}}"#
    )
}

#[test]
fn the_compare_object_names_its_model_frame_and_segment_assumption() {
    let v = ok(&[
        "run",
        "--preset",
        "paper-2",
        "--model",
        "contact",
        "--compare",
    ]);
    assert_eq!(v["model"], "contact");
    let c = &v["compare"];
    let mut keys: Vec<&str> = c.as_object().unwrap().keys().map(String::as_str).collect();
    keys.sort_unstable();
    assert_eq!(
        keys,
        [
            "dt",
            "energy",
            "kinematic_end_pose",
            "model",
            "model_end_pose",
            "rmse",
            "rmse_body",
            "samples",
            "segment_note",
            "segment_seconds",
            "segment_seconds_assumed",
            "velocity_frame",
        ]
    );
    assert_eq!(c["model"], "contact");
    assert_eq!(c["velocity_frame"], "world");
    for field in ["x", "y", "theta", "vx", "vy", "omega"] {
        let r = number(&c["rmse"][field]);
        assert!(r.is_finite() && r > 0.0, "{field}: {r}");
    }
    assert_eq!(c["rmse_body"].as_object().unwrap().len(), 2);
    for field in ["vx", "vy"] {
        assert!(number(&c["rmse_body"][field]) > 0.0, "{field}");
    }
    // The paper gives no segment durations: the preset's 5 s are ours, and it says so.
    assert_eq!(c["segment_seconds"], 5.0);
    assert_eq!(c["segment_seconds_assumed"], true);
    let note = c["segment_note"].as_str().unwrap();
    assert!(note.contains("assumption"), "{note}");
    assert_eq!(c["dt"], 0.001);
    assert_eq!(c["samples"], 20_001);
    // Both end poses are where their runs ended: the contact one is the run's own.
    assert_eq!(floats(&c["model_end_pose"]), floats(&v["end_pose"]));
    let kin = ok(&["run", "--preset", "paper-2"]);
    let (a, b) = (floats(&c["kinematic_end_pose"]), floats(&kin["end_pose"]));
    assert!((a[0] - b[0]).hypot(a[1] - b[1]) < 1e-6, "{a:?} vs {b:?}");
}

#[test]
fn a_chosen_segment_length_is_not_an_assumption_and_changes_the_comparison() {
    let v = ok(&[
        "run",
        "--preset",
        "paper-2",
        "--model",
        "contact",
        "--compare",
        "--segment-s",
        "3",
    ]);
    let c = &v["compare"];
    assert_eq!(c["segment_seconds"], 3.0);
    assert_eq!(c["segment_seconds_assumed"], false);
    assert_eq!(c["samples"], 12_001);
    let five = ok(&[
        "run",
        "--preset",
        "paper-2",
        "--model",
        "contact",
        "--compare",
    ]);
    assert_ne!(c["rmse"], five["compare"]["rmse"]);
    // A scenario file's lengths are its own.
    let dir = Dir::new("compare-file");
    let file = dir.file("forward.json", &forward_from(0.0));
    let v = ok(&[
        "run",
        "--scenario",
        &file,
        "--model",
        "contact",
        "--compare",
    ]);
    assert_eq!(v["compare"]["segment_seconds"], 2.0);
    assert_eq!(v["compare"]["segment_seconds_assumed"], false);
}

#[test]
fn a_robot_turned_90_degrees_moving_forward_errs_in_world_vy_as_in_body_vx() {
    let dir = Dir::new("compare-turned");
    let rmse = |theta: f64| {
        let file = dir.file("forward.json", &forward_from(theta));
        let v = ok(&[
            "run",
            "--scenario",
            &file,
            "--model",
            "contact",
            "--compare",
        ]);
        let c = &v["compare"];
        let world = [number(&c["rmse"]["vx"]), number(&c["rmse"]["vy"])];
        let body = [number(&c["rmse_body"]["vx"]), number(&c["rmse_body"]["vy"])];
        (world, body)
    };
    // The contact model's motors take time to reach speed: the error is forward, in R.
    let (world, body) = rmse(0.0);
    assert!(body[0] > 1.0 && body[1] < 1e-6, "{body:?}");
    assert!(
        (world[0] - body[0]).abs() < 1e-9 && world[1] < 1e-6,
        "{world:?}"
    );
    // Turned to face +Y_I, the same forward error is along Y_I in the world frame.
    let (turned, turned_body) = rmse(std::f64::consts::FRAC_PI_2);
    assert!((turned_body[0] - body[0]).abs() < 1e-6, "{turned_body:?}");
    assert!((turned[1] - body[0]).abs() < 1e-6, "{turned:?} vs {body:?}");
    assert!(turned[0] < 1e-6, "{turned:?}");
}

#[test]
fn the_multibody_model_compares_at_its_own_step() {
    let v = ok(&[
        "run",
        "--preset",
        "paper-2",
        "--segment-s",
        "1",
        "--model",
        "multibody",
        "--compare",
    ]);
    assert_eq!(v["model"], "multibody");
    let c = &v["compare"];
    assert_eq!(c["model"], "multibody");
    assert_eq!(c["velocity_frame"], "world");
    for field in ["x", "y", "theta", "vx", "vy", "omega"] {
        assert!(number(&c["rmse"][field]).is_finite(), "{field}");
    }
    assert_eq!(floats(&c["model_end_pose"]), floats(&v["end_pose"]));
    assert_eq!(floats(&c["energy"]["modules_j"]).len(), 2);
    // Each model's step from the scenario file: the comparison pairs samples at it.
    let dir = Dir::new("compare-steps");
    let file = dir.file(
        "steps.json",
        r#"{"version": 2, "chain": ["I", "II"],
            "contact": {"dt": 0.0005}, "multibody": {"dt": 0.002},
            "routine": [{"twist": {"vx": 0, "vy": 120, "omega": 0}, "duration": 2}]}"#,
    );
    for (model, dt, samples) in [("multibody", 0.002, 1001), ("contact", 0.0005, 4001)] {
        let v = ok(&["run", "--scenario", &file, "--model", model, "--compare"]);
        assert_eq!(v["compare"]["model"], model);
        assert_eq!(v["compare"]["dt"], dt, "{model}");
        assert_eq!(v["compare"]["samples"], samples, "{model}");
    }
}

#[test]
fn every_run_says_the_battery_energy_it_used_and_the_kinematic_model_none() {
    let kin = ok(&["run", "--preset", "paper-3", "--segment-s", "1"]);
    assert!(kin["energy"].is_null(), "no motors: {}", kin["energy"]);
    for model in ["contact", "multibody"] {
        let v = ok(&[
            "run",
            "--preset",
            "paper-3",
            "--segment-s",
            "1",
            "--model",
            model,
        ]);
        let modules = floats(&v["energy"]["modules_j"]);
        assert_eq!(modules.len(), 3, "{model}");
        assert!(
            modules.iter().all(|e| e.is_finite() && *e >= 0.0),
            "{model}"
        );
        let total = number(&v["energy"]["total_j"]);
        assert!(
            (total - modules.iter().sum::<f64>()).abs() < 1e-9,
            "{model}"
        );
    }
    // The kinematic model on the floor (a wall makes it a floor run) has no motors either.
    let dir = Dir::new("compare-energy");
    let file = dir.file(
        "wall.json",
        r#"{"version": 2, "chain": ["I"], "walls": [{"x": 900, "y": 0, "length": 20, "width": 20}],
            "routine": [{"twist": {"vx": 50, "vy": 0, "omega": 0}, "duration": 1}]}"#,
    );
    assert!(ok(&["run", "--scenario", &file])["energy"].is_null());
}

#[test]
fn the_csv_of_a_contact_or_multibody_run_carries_the_energy_used() {
    let dir = Dir::new("compare-csv");
    for model in ["contact", "multibody"] {
        let path = dir.path(&format!("{model}.csv"));
        ok(&[
            "run",
            "--preset",
            "paper-1",
            "--segment-s",
            "1",
            "--model",
            model,
            "--csv",
            path.to_str().unwrap(),
        ]);
        let mut reader = csv::Reader::from_path(&path).unwrap();
        let at = reader
            .headers()
            .unwrap()
            .iter()
            .position(|h| h == "energy_j")
            .unwrap();
        let energy: Vec<f64> = reader
            .records()
            .map(|r| r.unwrap()[at].parse().unwrap())
            .collect();
        // Four 1 s segments at the model's own step, and t = 0.
        let dt = match model {
            "contact" => omnimod_sim::ContactParams::default().dt,
            _ => omnimod_sim::MultibodyParams::default().dt,
        };
        assert_eq!(energy.len(), (4.0 / dt).round() as usize + 1, "{model}");
        // Drawn from the battery, never given back: it only grows.
        assert!(energy.windows(2).all(|w| w[1] >= w[0]), "{model}");
    }
}

#[test]
fn bad_comparisons_get_a_clear_line_and_exit_2() {
    let compare = [
        "run",
        "--preset",
        "paper-2",
        "--model",
        "multibody",
        "--compare",
    ];
    for (value, says) in [
        (
            "0",
            "--segment-s must be more than 0 and at most 3600 s, got 0",
        ),
        ("NaN", "--segment-s: NaN is not a finite number"),
        (
            "1e300",
            "--segment-s must be more than 0 and at most 3600 s, got 1e300",
        ),
        ("inf", "--segment-s: inf is not a finite number"),
        ("-1", "--segment-s must be more than 0"),
    ] {
        let mut args = compare.to_vec();
        args.extend(["--segment-s", value]);
        let err = fails(&args);
        assert!(err.contains(says), "{value}: {err}");
    }
    assert_eq!(
        fails(&[
            "run",
            "--preset",
            "paper-2",
            "--model",
            "steam",
            "--compare"
        ]),
        "omnimod-sim: error: --model: unknown model 'steam' (kinematic, contact or multibody)\n"
    );
    let err = fails(&[
        "run",
        "--preset",
        "paper-2",
        "--model",
        "kinematic",
        "--compare",
    ]);
    assert!(
        err.contains("give --model contact or --model multibody"),
        "{err}"
    );
    // Refused before anything is written.
    let dir = Dir::new("compare-bad");
    let csv = dir.path("never.csv");
    fails(&[
        "run",
        "--preset",
        "paper-2",
        "--model",
        "kinematic",
        "--compare",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert!(!csv.exists());
}
