//! Commands that read and write files: scenarios, CSV, exercises and attempts.

use std::process::Command;

use super::{fails, floats, kinematic_rows, ok};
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
    assert_eq!(
        text.lines().next().unwrap(),
        "t,x,y,theta,vx,vy,omega,energy_j,wheel_1,wheel_2"
    );
    let rows = kinematic_rows(&text);
    assert_eq!(rows.len(), 81, "8 s at 0.1 s plus t = 0");
    assert!(rows.iter().all(|r| r.len() == 9));
    let last = rows.last().unwrap();
    assert!((last[0] - 8.0).abs() < 1e-12);
    let end = floats(&v["segments"][3]["end_pose"]);
    assert!((last[1] - end[0]).abs() < 1e-9 && (last[3] - end[2]).abs() < 1e-12);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_teacher_prints_each_students_answer_key_and_checks_against_their_variant() {
    let dir = std::env::temp_dir().join(format!("omnimod-key-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let key = ok(&[
        "exercise",
        "solution",
        "lone-drive",
        "--student",
        "Ana Lopez",
    ]);
    let file = dir.join("ana.json");
    std::fs::write(&file, key.to_string()).unwrap();
    let ana = ok(&[
        "exercise",
        "check",
        "lone-drive",
        "--attempt",
        file.to_str().unwrap(),
        "--student",
        "Ana Lopez",
    ]);
    assert_eq!(ana["passed"], true, "{ana}");
    assert_eq!(
        ana["variant"],
        omnimod_sim::exercise::variant_of("Ana Lopez", "lone-drive")
    );
    // Ana's routine is not Bruno's answer, nor the exercise as written.
    let others = [
        ok(&[
            "exercise",
            "check",
            "lone-drive",
            "--attempt",
            file.to_str().unwrap(),
            "--student",
            "Bruno",
        ]),
        ok(&[
            "exercise",
            "check",
            "lone-drive",
            "--attempt",
            file.to_str().unwrap(),
        ]),
    ];
    assert!(others.iter().any(|v| v["passed"] == false), "{others:?}");
    let shown = ok(&["exercise", "show", "lone-drive", "--student", "Ana Lopez"]);
    let written = ok(&["exercise", "show", "lone-drive"]);
    assert_eq!(written["variant"], 0);
    assert_ne!(shown["task"], written["task"]);
    assert!(
        shown["rules"]
            .as_array()
            .unwrap()
            .iter()
            .any(|r| r.as_str().unwrap().starts_with("Stars: "))
    );
    std::fs::remove_dir_all(&dir).unwrap();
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
        r#"{"routine": [{"twist": {"vx": 160, "vy": 0, "omega": 0}, "duration": 2.5}]}"#,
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
        reasons[0].starts_with("came to rest 186 mm from the target"),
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
            "t", "robot", "modules", "x", "y", "theta", "vx", "vy", "omega", "energy_j", "wheel_1",
            "wheel_2", "wheel_3", "wheel_4"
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
            // The kinematic model draws no energy: the column stays empty.
            assert!(r[9].is_empty());
            assert!(!r[11].is_empty() && r[12].is_empty() && r[13].is_empty());
        }
    }
    // After locking, one robot named by its front module, with all four wheels.
    let after = &rows[locked..];
    assert!(after.len() > 200, "{}", after.len());
    for r in after {
        assert_eq!((&r[1], &r[2]), ("M1", "M1 M2"));
        assert!((10..14).all(|i| r[i].parse::<f64>().is_ok()), "{r:?}");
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
