//! The model's commands: jacobian, ik, fk, run, help and version.

use serde_json::Value;

use super::{cli, fails, floats, ok};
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
        (
            &["exercise", "grade", "--help"],
            "Usage: omnimod-sim exercise grade [OPTIONS] <FILE>...",
        ),
    ] {
        let out = cli(args);
        assert!(out.status.success(), "{args:?}");
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(text.contains(usage), "{args:?}: {text}");
    }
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
fn run_compare_without_a_model_sets_the_contact_model_against_the_kinematic_one() {
    let v = ok(&["run", "--preset", "paper-2", "--compare"]);
    // The run itself stays kinematic; the comparison says which model it compared.
    assert_eq!(v["model"], "kinematic");
    assert_eq!(v["compare"]["model"], "contact");
    let rmse = &v["compare"]["rmse"];
    for field in ["x", "y", "theta", "vx", "vy", "omega"] {
        let r = rmse[field].as_f64().unwrap();
        assert!(r.is_finite() && r > 0.0, "{field}: {r}");
    }
    // The paper's two-module routine: tens of mm apart, as its section IV reports.
    assert!(rmse["y"].as_f64().unwrap() > 5.0 && rmse["y"].as_f64().unwrap() < 150.0);
    assert_eq!(v["compare"]["samples"], 20_001);
    assert_eq!(
        v,
        ok(&["run", "--preset", "paper-2", "--compare"]),
        "deterministic"
    );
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
        "omnimod-sim: error: --model: unknown model 'dynamic' (kinematic, contact or multibody)\n"
    );
}
