//! Every built-in exercise: its reference solution passes, its plausible wrong attempts
//! fail with reasons, and files and attempts that are wrong are refused by name.
#![allow(clippy::expect_used, clippy::unwrap_used)]

use omnimod_sim::exercise::{BUILTIN, builtin, builtins, check};
use omnimod_sim::{Attempt, Exercise};

#[test]
fn every_builtin_parses_and_there_are_at_least_twelve_in_levels() {
    for (id, text) in BUILTIN {
        let e = Exercise::from_json(text).unwrap_or_else(|err| panic!("{id}: {err}"));
        assert_eq!(&e.id, id);
        assert!(!e.hints.is_empty(), "{id} has hints");
        assert!(!e.wrong.is_empty(), "{id} has a wrong attempt");
    }
    let all = builtins();
    assert!(all.len() >= 12, "{}", all.len());
    let levels: std::collections::BTreeSet<_> = all.iter().map(|e| e.level).collect();
    assert_eq!(levels.into_iter().collect::<Vec<_>>(), [1, 2, 3]);
}

#[test]
fn every_reference_solution_passes_and_every_wrong_attempt_fails_with_a_reason() {
    for e in builtins() {
        let v = check(&e, &e.solution);
        assert!(v.passed, "{}: the reference fails: {:?}", e.id, v.reasons);
        assert_eq!(v.stars, 3, "{}", e.id);
        assert!(v.reasons.is_empty());
        for (i, wrong) in e.wrong.iter().enumerate() {
            let v = check(&e, wrong);
            assert!(!v.passed, "{}: wrong attempt {i} passes", e.id);
            assert!(!v.reasons.is_empty(), "{}: no reason given", e.id);
            assert_eq!(v.stars, 0);
        }
    }
}

#[test]
fn a_reach_verdict_says_where_the_robot_ended() {
    let e = builtin("lone-drive").expect("built in");
    let v = check(&e, &e.wrong[0]);
    assert_eq!(
        v.reasons,
        ["heading is 90 deg right of the target's (at most 5 deg off)"]
    );
    let short = Attempt::from_json(
        r#"{"routine": [{"twist": {"vx": 100, "vy": 0, "omega": 0}, "duration": 3.59},
                        {"twist": {"vx": 0, "vy": 0, "omega": 0.5}, "duration": 3.14159}]}"#,
    )
    .unwrap();
    let v = check(&e, &short);
    assert_eq!(
        v.reasons,
        ["ended 41 mm from the target: at (359, 0) mm instead of (400, 0) mm (at most 20 mm off)"]
    );
}

#[test]
fn the_rules_of_an_exercise_are_enforced() {
    let e = builtin("motor-limit").expect("built in");
    let too_many = Attempt::from_json(&format!(
        r#"{{"routine": [{}]}}"#,
        [r#"{"twist": {"vx": 80, "vy": 0, "omega": 0}, "duration": 1.25}"#; 4].join(",")
    ))
    .unwrap();
    assert_eq!(
        check(&e, &too_many).reasons,
        ["the routine has 4 segments; this exercise allows 3"]
    );
    let docking =
        Attempt::from_json(r#"{"routine": [], "events": [{"at": 0, "undock": {"after": 0}}]}"#)
            .unwrap();
    assert_eq!(
        check(&e, &docking).reasons,
        ["this exercise allows no docking events"]
    );
    let v = check(&e, &e.wrong[0]);
    assert!(
        v.reasons
            .iter()
            .any(|r| r.contains("ran at 71% of its speed")),
        "{:?}",
        v.reasons
    );
    let late = check(&e, &e.wrong[1]);
    assert!(
        late.reasons
            .iter()
            .any(|r| r == "the routine lasts 6.0 s; at most 5 s"),
        "{:?}",
        late.reasons
    );
}

#[test]
fn a_refused_dock_is_among_the_reasons() {
    let e = builtin("dock-alignment").expect("built in");
    let v = check(&e, &e.wrong[0]);
    assert!(
        v.reasons
            .iter()
            .any(|r| r == "dock at 2.0 s was refused: heading differs by 10.0 deg; at most 5 deg"),
        "{:?}",
        v.reasons
    );
}

#[test]
fn fewer_stars_for_a_longer_solution() {
    let e = builtin("lone-drive").expect("built in");
    let mut long = e.solution.clone();
    let quarter = long.routine[1].clone();
    // The same turn in three pieces: right, but three segments instead of two.
    let mut piece = quarter.clone();
    piece["duration"] = serde_json::json!(std::f64::consts::PI / 3.0);
    long.routine = vec![long.routine[0].clone(), piece.clone(), piece.clone(), piece];
    let v = check(&e, &long);
    assert!(v.passed, "{:?}", v.reasons);
    assert_eq!(v.stars, 2);
}

#[test]
fn bad_exercise_files_and_attempts_are_refused_by_name() {
    let good = BUILTIN[0].1;
    let mut v: serde_json::Value = serde_json::from_str(good).unwrap();
    v["id"] = "Not An Id".into();
    assert_eq!(
        Exercise::from_json(&v.to_string()).unwrap_err().to_string(),
        "id: must be 1 to 64 characters of a-z, 0-9 and -"
    );
    let mut v: serde_json::Value = serde_json::from_str(good).unwrap();
    v["goal"]["reach"]["position"] = (-1.0).into();
    assert_eq!(
        Exercise::from_json(&v.to_string()).unwrap_err().to_string(),
        "goal.reach.position: must be more than 0 and at most 10000, got -1"
    );
    let mut v: serde_json::Value = serde_json::from_str(good).unwrap();
    v["version"] = 7.into();
    assert!(
        Exercise::from_json(&v.to_string())
            .unwrap_err()
            .to_string()
            .starts_with("version: this build reads version 1")
    );
    let mut v: serde_json::Value = serde_json::from_str(good).unwrap();
    v["start"]["chain"] = serde_json::json!([]);
    assert_eq!(
        Exercise::from_json(&v.to_string()).unwrap_err().to_string(),
        "start.chain: must have 1 to 64 modules, got 0"
    );
    assert!(
        Exercise::from_json("{")
            .unwrap_err()
            .to_string()
            .contains("EOF")
    );
    assert!(
        Attempt::from_json(r#"{"routine": 3}"#)
            .unwrap_err()
            .to_string()
            .starts_with("routine:")
    );
    let e = builtin("lone-drive").unwrap();
    let bad = Attempt::from_json(
        r#"{"routine": [{"twist": {"vx": 1e9, "vy": 0, "omega": 0}, "duration": 1}]}"#,
    )
    .unwrap();
    let v = check(&e, &bad);
    assert!(!v.passed);
    assert_eq!(
        v.reasons,
        [
            "the attempt cannot run: routine[0].twist.vx: must be between -10000 and 10000 mm/s, got 1000000000"
        ]
    );
    let q = builtin("lone-rank").unwrap();
    assert_eq!(
        check(&q, &Attempt::default()).reasons,
        ["no answer was given"]
    );
}

#[test]
fn an_exercise_round_trips_through_its_file() {
    for e in builtins() {
        assert_eq!(Exercise::from_json(&e.to_json()).expect("round trip"), e);
    }
}
