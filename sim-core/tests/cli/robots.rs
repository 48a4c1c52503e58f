//! `--robot FILE`: a robot of any wheels, its Jacobian derived by hand here, the kind of
//! robot it is, a bad file's one line, and `ik`, `fk` and `run` with the same file.

use std::f64::consts::FRAC_PI_2;

use serde_json::{Value, json};

use super::{Dir, cli, fails, floats, kinematic_rows, ok};

/// The row of J for a Swedish wheel (a fixed wheel's is the same at gamma = 0) from
/// its polar coordinates (l, alpha), as the paper writes it:
/// `-1/(r cos gamma) [sin(beta+gamma), -cos(beta+gamma), -l cos(beta+gamma-alpha)]`.
fn polar_row(x: f64, y: f64, beta: f64, gamma: f64, r: f64) -> [f64; 3] {
    let (l, alpha) = (x.hypot(y), y.atan2(x));
    let a = beta + gamma;
    let k = -1.0 / (r * gamma.cos());
    [k * a.sin(), -k * a.cos(), -k * l * (a - alpha).cos()]
}

fn rows_of(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().unwrap().iter().map(floats).collect()
}

fn assert_rows(got: &[Vec<f64>], want: &[[f64; 3]], tol: f64) {
    assert_eq!(got.len(), want.len(), "{got:?}");
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert_eq!(g.len(), 3);
        for c in 0..3 {
            assert!(
                (g[c] - w[c]).abs() < tol,
                "row {i} column {c}: {} vs {} ({g:?} vs {w:?})",
                g[c],
                w[c]
            );
        }
    }
}

fn assert_close(got: &[f64], want: &[f64], tol: f64) {
    assert_eq!(got.len(), want.len(), "{got:?} vs {want:?}");
    assert!(
        got.iter().zip(want).all(|(a, b)| (a - b).abs() < tol),
        "{got:?} vs {want:?}"
    );
}

fn swedish(x: f64, y: f64, beta: f64, gamma: f64, radius: f64) -> Value {
    json!({"kind": "swedish", "x": x, "y": y, "beta": beta, "gamma": gamma, "radius": radius})
}

fn robot_file(wheels: &[Value]) -> String {
    json!({"version": 1, "wheels": wheels}).to_string()
}

/// Three omni wheels 120 deg apart on a circle of `L` mm, each driving along its tangent.
const L: f64 = 100.0;
const R3: f64 = 25.0;
const OMNI_ANGLES: [f64; 3] = [30.0, 150.0, 270.0];

fn omni_3() -> String {
    let wheels: Vec<Value> = OMNI_ANGLES
        .iter()
        .map(|a| {
            let a = a.to_radians();
            swedish(L * a.cos(), L * a.sin(), a, 0.0, R3)
        })
        .collect();
    robot_file(&wheels)
}

/// A rectangle of four 60 deg Mecanum wheels, `A` mm from the centre forward and back,
/// `B` mm to each side, rollers mirrored as modules I (front) and II (rear) have them.
const A: f64 = 90.0;
const B: f64 = 70.0;
const R4: f64 = 30.0;

fn mecanum_corners() -> [(f64, f64, f64, f64); 4] {
    let g = 60.0_f64.to_radians();
    [
        (A, B, -FRAC_PI_2, -g),
        (A, -B, FRAC_PI_2, g),
        (-A, B, -FRAC_PI_2, g),
        (-A, -B, FRAC_PI_2, -g),
    ]
}

fn mecanum_60() -> String {
    let wheels: Vec<Value> = mecanum_corners()
        .iter()
        .map(|&(x, y, b, g)| swedish(x, y, b, g, R4))
        .collect();
    robot_file(&wheels)
}

/// Two fixed wheels on one axle, `D` mm each side of R, and a castor behind.
const D: f64 = 80.0;
const RD: f64 = 30.0;

fn differential() -> String {
    robot_file(&[
        json!({"kind": "fixed", "x": 0.0, "y": D, "beta": -FRAC_PI_2, "radius": RD}),
        json!({"kind": "fixed", "x": 0.0, "y": -D, "beta": FRAC_PI_2, "radius": RD}),
        json!({"kind": "castor", "x": -100.0, "y": 0.0}),
    ])
}

#[test]
fn an_omni_three_wheel_robot_has_the_hand_derived_jacobian_and_is_holonomic() {
    let dir = Dir::new("omni3");
    let v = ok(&["jacobian", "--robot", &dir.file("omni3.json", &omni_3())]);
    // beta = alpha, gamma = 0: row_i = -1/r [sin alpha_i, -cos alpha_i, -L].
    let want: Vec<[f64; 3]> = OMNI_ANGLES
        .iter()
        .map(|a| {
            let a = a.to_radians();
            [-a.sin() / R3, a.cos() / R3, L / R3]
        })
        .collect();
    let rows = rows_of(&v["rows"]);
    assert_rows(&rows, &want, 1e-9);
    let polar: Vec<[f64; 3]> = OMNI_ANGLES
        .iter()
        .map(|a| {
            let a = a.to_radians();
            polar_row(L * a.cos(), L * a.sin(), a, 0.0, R3)
        })
        .collect();
    assert_rows(&rows, &polar, 1e-9);
    // J^T J = diag(3/2, 3/2, 3 L^2) / r^2: the columns are orthogonal.
    assert_close(
        &floats(&v["singular_values"]),
        &[
            3.0_f64.sqrt() * L / R3,
            1.5_f64.sqrt() / R3,
            1.5_f64.sqrt() / R3,
        ],
        1e-9,
    );
    assert_eq!(v["rank"], 3);
    assert_eq!(v["holonomic"], true);
    assert_eq!(v["kind"], "holonomic");
    assert_eq!(v["degree_of_mobility"], 3);
    assert_eq!(v["sliding_rows"], json!([]));
    assert_eq!(v["closure"], json!([]));
    assert_eq!(v["null_j"], json!([]));
    assert_eq!(v["null_jt"], json!([]));
    assert_eq!(v["chain"], json!(["robot"]));
}

#[test]
fn a_60_degree_mecanum_rectangle_has_the_hand_derived_jacobian_and_is_holonomic() {
    let dir = Dir::new("mecanum");
    let v = ok(&["jacobian", "--robot", &dir.file("m60.json", &mecanum_60())]);
    // A left wheel (beta = -90 deg) has row (1/r) [1, tan g, x tan g - y], a right one
    // (beta = 90 deg) the negative: with t = tan 60 deg every wheel's omega entry is
    // -(A t + B)/r, and its vy entry -t/r in front, t/r behind.
    let t = 3.0_f64.sqrt();
    let w = -(A * t + B) / R4;
    let want = [
        [1.0 / R4, -t / R4, w],
        [-1.0 / R4, -t / R4, w],
        [1.0 / R4, t / R4, w],
        [-1.0 / R4, t / R4, w],
    ];
    let rows = rows_of(&v["rows"]);
    assert_rows(&rows, &want, 1e-9);
    let polar: Vec<[f64; 3]> = mecanum_corners()
        .iter()
        .map(|&(x, y, b, g)| polar_row(x, y, b, g, R4))
        .collect();
    assert_rows(&rows, &polar, 1e-9);
    // Orthogonal columns of lengths 2/r, 2t/r and 2(A t + B)/r.
    assert_close(
        &floats(&v["singular_values"]),
        &[2.0 * (A * t + B) / R4, 2.0 * t / R4, 2.0 / R4],
        1e-9,
    );
    assert_eq!(v["rank"], 3);
    assert_eq!(v["holonomic"], true);
    assert_eq!(v["kind"], "holonomic");
    assert_eq!(v["degree_of_mobility"], 3);
    assert_eq!(v["closure"], json!([]));
    // Four wheels, three twists: the wheels can fight along (1, -1, -1, 1) / 2.
    let null_jt = rows_of(&v["null_jt"]);
    assert_eq!(null_jt.len(), 1);
    let n = &null_jt[0];
    let sign = n[0].signum();
    assert_close(
        &n.iter().map(|x| x * sign).collect::<Vec<_>>(),
        &[0.5, -0.5, -0.5, 0.5],
        1e-9,
    );
}

#[test]
fn a_differential_drive_is_nonholonomic_with_mobility_2_and_its_castor_has_no_row() {
    let dir = Dir::new("diff");
    let v = ok(&[
        "jacobian",
        "--robot",
        &dir.file("diff.json", &differential()),
    ]);
    // gamma = 0 at beta = -90 deg (left, y = D) and 90 deg (right, y = -D).
    let rows = rows_of(&v["rows"]);
    assert_rows(
        &rows,
        &[[1.0 / RD, 0.0, -D / RD], [-1.0 / RD, 0.0, -D / RD]],
        1e-9,
    );
    assert_rows(
        &rows,
        &[
            polar_row(0.0, D, -FRAC_PI_2, 0.0, RD),
            polar_row(0.0, -D, FRAC_PI_2, 0.0, RD),
        ],
        1e-9,
    );
    // Sliding rows [cos beta, sin beta, x sin beta - y cos beta]: both say vy = 0.
    assert_rows(
        &rows_of(&v["sliding_rows"]),
        &[[0.0, -1.0, 0.0], [0.0, 1.0, 0.0]],
        1e-9,
    );
    assert_close(
        &floats(&v["singular_values"]),
        &[2.0_f64.sqrt() * D / RD, 2.0_f64.sqrt() / RD, 0.0],
        1e-9,
    );
    assert_eq!(v["rank"], 2);
    assert_eq!(v["degree_of_mobility"], 2);
    assert_eq!(v["holonomic"], false);
    assert_eq!(v["kind"], "nonholonomic");
    assert!(v["kind_explanation"].as_str().unwrap().contains("sliding"));
    // The sliding rows already fix the motion: the kinematic model adds nothing.
    assert_eq!(v["closure"], json!([]));
    let null = rows_of(&v["null_j"]);
    assert_eq!(null.len(), 1);
    assert_close(&null[0], &[0.0, 1.0, 0.0], 1e-9);
}

#[test]
fn jacobian_chain_takes_gallery_designs_and_prints_the_kind_and_the_closure() {
    let v = ok(&["jacobian", "--chain", "I,omni-x"]);
    assert_eq!(v["chain"], json!(["I", "omni-x"]));
    assert_eq!(v["kind"], "holonomic");
    assert_eq!(v["closure"], json!([]));
    let v = ok(&["jacobian", "--chain", "omni,omni"]);
    assert_eq!(v["rank"], 2);
    assert_eq!(v["kind"], "underactuated");
    assert_eq!(v["degree_of_mobility"], 3);
    assert_eq!(v["sliding_rows"], json!([]));
    // The paper's lone module: no lateral slip at R.
    let v = ok(&["jacobian", "--chain", "I"]);
    assert_eq!(v["kind"], "underactuated");
    assert_eq!(
        v["closure"],
        json!([{"name": "no_lateral_slip", "row": [0.0, 1.0, 0.0],
                "equation": "vy = 0 (no lateral slip at R)"}])
    );
    let v = ok(&["jacobian", "--chain", "differential"]);
    assert_eq!(v["kind"], "nonholonomic");
    assert_eq!(v["degree_of_mobility"], 2);
    // The gallery's designs take the geometry flags as the paper's modules do.
    let v = ok(&["jacobian", "--chain", "omni-3", "--r", "20"]);
    assert_eq!(v["kind"], "holonomic");
    assert!(
        floats(&v["rows"][0])
            .iter()
            .any(|x| (x.abs() - 1.0 / 20.0).abs() < 1e-9)
    );
}

#[test]
fn ik_and_fk_with_a_robot_file_round_trip() {
    let dir = Dir::new("ikfk");
    for (name, text) in [("omni3.json", omni_3()), ("m60.json", mecanum_60())] {
        let robot = dir.file(name, &text);
        let ik = ok(&[
            "ik",
            "--robot",
            &robot,
            "--twist",
            "30,-20,0.2",
            "--max-rpm",
            "1000",
        ]);
        assert_eq!(ik["saturation_scale"], 1.0);
        let wheels: Vec<String> = floats(&ik["wheel_speeds"])
            .iter()
            .map(f64::to_string)
            .collect();
        let fk = ok(&["fk", "--robot", &robot, "--wheels", &wheels.join(",")]);
        assert_close(&floats(&fk["twist"]), &[30.0, -20.0, 0.2], 1e-9);
        assert!(floats(&fk["residual"]).iter().all(|r| r.abs() < 1e-9));
    }
    // A differential drive goes forward and turns, but a strafe turns no wheel.
    let robot = dir.file("diff.json", &differential());
    let ik = ok(&[
        "ik",
        "--robot",
        &robot,
        "--twist",
        "50,0,0.3",
        "--max-rpm",
        "1000",
    ]);
    let w = floats(&ik["wheel_speeds"]);
    assert_close(&w, &[(50.0 - D * 0.3) / RD, (-50.0 - D * 0.3) / RD], 1e-9);
    let wheels: Vec<String> = w.iter().map(f64::to_string).collect();
    let fk = ok(&["fk", "--robot", &robot, "--wheels", &wheels.join(",")]);
    assert_close(&floats(&fk["twist"]), &[50.0, 0.0, 0.3], 1e-9);
    let ik = ok(&["ik", "--robot", &robot, "--twist", "0,50,0"]);
    assert!(floats(&ik["wheel_speeds"]).iter().all(|w| w.abs() < 1e-12));
    // One speed per driven wheel: the castor has none.
    let err = fails(&["fk", "--robot", &robot, "--wheels", "1,2,3"]);
    assert!(err.contains("2 wheels, got 3"), "{err}");
}

#[test]
fn run_with_a_robot_file_drives_it_through_the_presets_twists() {
    let dir = Dir::new("run");
    let omni = dir.file("omni3.json", &omni_3());
    let diff = dir.file("diff.json", &differential());
    let csv = dir.path("run.csv");
    let v = ok(&[
        "run",
        "--preset",
        "paper-2",
        "--robot",
        &omni,
        "--csv",
        csv.to_str().unwrap(),
        "--dt",
        "0.1",
    ]);
    assert_eq!(v["segments"].as_array().unwrap().len(), 4);
    assert_eq!(floats(&v["segments"][0]["wheel_speeds"]).len(), 3);
    // A holonomic robot follows every twist, as the paper's holonomic pair does.
    let paper = ok(&["run", "--preset", "paper-2", "--dt", "0.1"]);
    assert_close(&floats(&v["end_pose"]), &floats(&paper["end_pose"]), 1e-6);
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t,x,y,theta,vx,vy,omega,energy_j,wheel_1,wheel_2,wheel_3"
    );
    assert_eq!(lines.count(), 201, "20 s at 0.1 s plus t = 0");
    // The differential drive cannot strafe: it never moves sideways in its own frame.
    let csv = dir.path("diff.csv");
    ok(&[
        "run",
        "--preset",
        "paper-2",
        "--robot",
        &diff,
        "--csv",
        csv.to_str().unwrap(),
        "--dt",
        "0.1",
    ]);
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows = kinematic_rows(&text);
    assert!(rows.iter().all(|r| r.len() == 9 && r[5].abs() < 1e-9));
    assert!(rows.iter().any(|r| r[4].abs() > 1.0), "it drives forward");
    // In the contact model the floor's CSV has a column for each of its wheels.
    let csv = dir.path("contact.csv");
    let v = ok(&[
        "run",
        "--preset",
        "paper-1",
        "--segment-s",
        "1",
        "--robot",
        &omni,
        "--model",
        "contact",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(v["model"], "contact");
    let end = floats(&v["end_pose"]);
    assert!(end[0].hypot(end[1]) > 10.0, "{end:?}");
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(
        text.starts_with(
            "t,robot,modules,x,y,theta,vx,vy,omega,energy_j,wheel_1,wheel_2,wheel_3\n"
        ),
        "{}",
        &text[..80]
    );
}

#[test]
fn a_robot_file_does_not_combine_with_a_scenario_or_the_geometry_flags() {
    let dir = Dir::new("combine");
    let omni = dir.file("omni3.json", &omni_3());
    let scenario = dir.file(
        "s.json",
        &omnimod_sim::Scenario::preset(omnimod_sim::Preset::Paper1, 1.0).to_json(),
    );
    let err = fails(&["run", "--scenario", &scenario, "--robot", &omni]);
    assert!(err.contains("--robot") && err.contains("scenario"), "{err}");
    for args in [
        &["jacobian", "--robot", &omni, "--r", "20"][..],
        &["run", "--preset", "paper-1", "--robot", &omni, "--w", "50"],
    ] {
        let err = fails(args);
        assert!(err.contains("a robot file gives its own lengths"), "{err}");
    }
    super::refused(
        &["jacobian", "--chain", "I", "--robot", &omni],
        "cannot be used with",
        "omnimod-sim jacobian",
    );
    super::refused(&["ik", "--twist", "1,0,0"], "--robot", "omnimod-sim ik");
}

#[test]
fn a_bad_robot_file_gets_one_line_naming_the_field() {
    let dir = Dir::new("bad");
    let fixed = |x: f64| json!({"kind": "fixed", "x": x, "y": 50, "beta": 0, "radius": 20});
    let good = fixed(0.0);
    let cases: Vec<(String, &str)> = vec![
        (
            robot_file(&[good.clone(), swedish(0.0, -50.0, 0.0, FRAC_PI_2, 20.0)]),
            "wheels[1].gamma: must lie strictly between -90 and 90 deg",
        ),
        (
            robot_file(&[good.clone(), swedish(0.0, -50.0, 0.0, -FRAC_PI_2, 20.0)]),
            "wheels[1].gamma: must lie strictly between -90 and 90 deg",
        ),
        (
            robot_file(&[swedish(0.0, 50.0, 0.0, 0.3, 0.0)]),
            "wheels[0].radius: must be between 1 and 5000 mm, got 0",
        ),
        (
            robot_file(&[good.clone(), swedish(0.0, -50.0, 0.0, 0.3, -5.0)]),
            "wheels[1].radius: must be between 1 and 5000 mm, got -5",
        ),
        (
            robot_file(&[json!({"kind": "castor", "x": 0, "y": 0})]),
            "wheels: no driven wheel",
        ),
        (
            robot_file(&[good.clone(), json!({"kind": "tank", "x": 0, "y": 0})]),
            "wheels[1].kind: unknown variant `tank`",
        ),
        (
            r#"{"version": 1, "wheels": [{"kind": "fixed", "x": NaN, "y": 50, "beta": 0, "radius": 20}]}"#.to_owned(),
            "wheels[0].x: expected value",
        ),
        (
            r#"{"version": 1, "wheels": [{"kind": "fixed", "x": 0, "y": 50, "beta": 1e400, "radius": 20}]}"#.to_owned(),
            "wheels[0].beta: number out of range",
        ),
        (
            robot_file(&[good.clone(), fixed(1e300)]),
            "wheels[1].x: must be a finite number of mm within 2000 mm of the origin, got 1e300",
        ),
        (
            robot_file(&[good.clone(), fixed(10.0), fixed(0.0)]),
            "wheels[0] and wheels[2] touch the floor at one point",
        ),
        (
            json!({"version": 2, "wheels": [good.clone()]}).to_string(),
            "version: this build reads robot files of version 1, got 2",
        ),
        (
            json!({"wheels": [good.clone()]}).to_string(),
            "file: missing field `version`",
        ),
        (
            json!({"version": 1}).to_string(),
            "file: missing field `wheels`",
        ),
        (
            robot_file(&[json!({"kind": "fixed", "x": 0, "y": 50, "beta": 0})]),
            "wheels[0]: missing field `radius`",
        ),
        (
            robot_file(&[json!({"kind": "fixed", "x": 0, "y": 50, "beta": 0, "radius": 20, "colour": "red"})]),
            "wheels[0]: unknown field `colour`",
        ),
        (
            json!({"version": 1, "wheels": [good.clone()], "mass": 2}).to_string(),
            "mass: unknown field `mass`",
        ),
        (
            robot_file(&[json!({"kind": "fixed", "x": "0", "y": 50, "beta": 0, "radius": 20})]),
            "wheels[0].x: invalid type: string \"0\", expected f64",
        ),
        (
            robot_file(&[good.clone(), json!({"kind": "swedish", "x": 0, "y": -50, "beta": 0, "gamma": 0, "radius": 20, "rollers": -3})]),
            "wheels[1].rollers: invalid value: integer `-3`, expected u32",
        ),
        (
            robot_file(&[good.clone(), json!({"kind": "swedish", "x": 0, "y": -50, "beta": 0, "gamma": 0, "radius": 20, "rollers": 2})]),
            "wheels[1].rollers: must be 3 to 24 rollers, got 2",
        ),
        (robot_file(&[]), "wheels: a module has 1 to 8 wheels, got 0"),
        (
            robot_file(&[good.clone(), swedish(0.0, -50.0, 0.0, 90.0, 20.0)]),
            "wheels[1].gamma: must lie strictly between -90 and 90 deg (in rad",
        ),
        (String::new(), "file: EOF while parsing a value"),
        ("not json".to_owned(), "file: must be a JSON object"),
        ("[1, 2]".to_owned(), "file: must be a JSON object"),
        (r#"{"version": 1, "wheels": ["#.to_owned(), "wheels: EOF while parsing a list"),
        (
            format!("{} x", robot_file(std::slice::from_ref(&good))),
            "file: trailing characters",
        ),
        (
            " ".repeat(omnimod_sim::limits::FILE_BYTES + 10),
            "file: has more than 1048576 bytes",
        ),
    ];
    for (i, (text, expected)) in cases.iter().enumerate() {
        let path = dir.file(&format!("bad{i}.json"), text);
        for command in [
            &["jacobian", "--robot", &path][..],
            &["ik", "--robot", &path, "--twist", "1,0,0"],
            &["run", "--preset", "paper-1", "--robot", &path],
        ] {
            let err = fails(command);
            // The path is quoted as every path is, cut short if long.
            assert!(
                err.starts_with("omnimod-sim: error: --robot /")
                    && err.contains(&format!(": {expected}")),
                "case {i}: {expected:?} in {err:?}"
            );
            assert!(err.len() < 300, "case {i}: {} bytes: {err}", err.len());
        }
    }
    let path = dir.file("latin1.json", "");
    std::fs::write(&path, [0xff, 0xfe, 0x00]).unwrap();
    assert!(fails(&["jacobian", "--robot", &path]).contains("UTF-8"));
    let missing = dir.path("missing.json");
    let err = fails(&["jacobian", "--robot", missing.to_str().unwrap()]);
    assert!(err.starts_with("omnimod-sim: error: --robot /"), "{err}");
}

#[test]
fn help_shows_a_robot_file() {
    for command in ["jacobian", "ik", "fk", "run"] {
        let out = cli(&[command, "--help"]);
        assert!(out.status.success());
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(text.contains("--robot <FILE>"), "{text}");
        assert!(
            text.contains(r#"{"kind": "castor", "x": -80, "y": 0}"#),
            "{text}"
        );
    }
    let out = cli(&["--help"]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("omnimod-sim jacobian --robot robot.json"),
        "{text}"
    );
    assert!(text.contains(r#""kind": "swedish""#), "{text}");
}
