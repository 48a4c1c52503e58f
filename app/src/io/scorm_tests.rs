#![allow(clippy::unwrap_used)]

use super::*;

fn set(ids: &[&str]) -> Vec<String> {
    ids.iter().map(|&id| id.to_owned()).collect()
}

#[test]
fn the_score_is_the_stars_of_the_set_and_passed_needs_every_exercise() {
    let set = set(&["lone-rank", "lone-drive"]);
    let mut p = Progress::default();
    let r = report(&p, &set);
    assert_eq!((r.score, r.max, r.status), (0, 6, "incomplete"));
    p.checked("lone-rank", true, 3);
    // Stars outside the set do not count.
    p.checked("order-matters", true, 3);
    let r = report(&p, &set);
    assert_eq!((r.score, r.max, r.status), (3, 6, "incomplete"));
    p.checked("lone-drive", false, 0);
    assert_eq!(report(&p, &set).status, "incomplete", "tried is not solved");
    p.checked("lone-drive", true, 1);
    let r = report(&p, &set);
    assert_eq!((r.score, r.status), (4, "passed"));
    let values = r.values();
    assert!(values.contains(&("cmi.core.score.raw", "4".to_owned())));
    assert!(values.contains(&("cmi.core.score.max", "6".to_owned())));
    assert!(values.contains(&("cmi.core.score.min", "0".to_owned())));
    assert!(values.contains(&("cmi.core.lesson_status", "passed".to_owned())));
    assert_eq!(
        report(&p, &[]).status,
        "incomplete",
        "an empty set is never passed"
    );
}

#[test]
fn suspend_data_round_trips_the_sets_progress() {
    let set = set(&["lone-rank", "lone-drive", "free-point"]);
    let mut p = Progress::default();
    p.checked("lone-rank", false, 0);
    p.checked("lone-rank", true, 2);
    p.answer_shown("lone-drive");
    p.checked("order-matters", true, 3);
    let text = encode(&p, &set);
    assert_eq!(
        text,
        r#"{"v":1,"e":{"lone-drive":[0,0,2],"lone-rank":[2,2,1]}}"#
    );
    let mut back = Progress::default();
    assert_eq!(resume(&mut back, &text), Ok(2));
    for id in &set {
        let (a, b) = (p.record(id), back.record(id));
        assert_eq!(
            (a.attempts, a.stars, a.solved, a.answer_shown),
            (b.attempts, b.stars, b.solved, b.answer_shown),
            "{id}"
        );
    }
    assert_eq!(report(&back, &set).score, 2);
    // Resuming keeps what this browser already had, where it is better.
    let mut local = Progress::default();
    local.checked("free-point", true, 3);
    local.checked("lone-rank", true, 3);
    resume(&mut local, &text).unwrap();
    assert_eq!(local.stars(set.iter().map(String::as_str)), 6);
    assert_eq!(local.record("lone-rank").attempts, 2);
}

#[test]
fn suspend_data_stays_within_scorms_limit() {
    // The longest ids an exercise may have, each tried: far more than fits.
    let ids: Vec<String> = (0..200)
        .map(|i| format!("{i:03}{}", "x".repeat(MAX_ID - 3)))
        .collect();
    let mut p = Progress::default();
    for id in &ids {
        p.checked(id, true, 3);
    }
    let text = encode(&p, &ids);
    assert!(text.chars().count() <= MAX_SUSPEND, "{}", text.len());
    let kept = decode(&text).unwrap();
    assert!(kept.len() > 40, "as many as fit: {}", kept.len());
    // The first of the set are the ones kept.
    assert_eq!(kept[0].0, ids[0]);
    // A full built-in set fits whole.
    let builtins: Vec<String> = omnimod_sim::exercise::builtins()
        .into_iter()
        .map(|e| e.id)
        .collect();
    for id in &builtins {
        for _ in 0..3 {
            p.checked(id, true, 2);
        }
        p.answer_shown(id);
    }
    let text = encode(&p, &builtins);
    assert!(text.len() <= MAX_SUSPEND);
    assert_eq!(decode(&text).unwrap().len(), builtins.len());
}

#[test]
fn damaged_suspend_data_changes_nothing() {
    let mut p = Progress::default();
    p.checked("lone-rank", true, 1);
    let before = p.clone();
    for (text, says) in [
        ("not json", "not the app's"),
        (r#"{"v":2,"e":{}}"#, "version 2"),
        (r#"{"v":1,"e":{"lone-rank":[1,4,1]}}"#, "out of range"),
        (r#"{"v":1,"e":{"lone-rank":[1,3,8]}}"#, "out of range"),
        (r#"{"v":1,"e":{"":[1,3,1]}}"#, "out of range"),
        (r#"{"v":1,"e":{"a":[1,3]}}"#, "not the app's"),
    ] {
        let why = resume(&mut p, text).unwrap_err();
        assert!(why.contains(says), "{text}: {why}");
        assert_eq!(p, before, "{text}");
    }
    let long = format!(
        r#"{{"v":1,"e":{{}},"x":"{}"}}"#,
        " ".repeat(5 * MAX_SUSPEND)
    );
    assert!(resume(&mut p, &long).unwrap_err().contains("bytes"));
    assert_eq!(resume(&mut p, ""), Ok(0));
    assert_eq!(p, before);
}

#[test]
fn scorms_last_first_becomes_first_last() {
    assert_eq!(student_name("Lovelace, Ada"), "Ada Lovelace");
    assert_eq!(student_name("  Hopper ,Grace  "), "Grace Hopper");
    assert_eq!(student_name("Ada Lovelace"), "Ada Lovelace");
    assert_eq!(
        student_name("Curie, Marie, Skłodowska"),
        "Curie, Marie, Skłodowska"
    );
    assert_eq!(student_name("Plato,"), "Plato");
    assert_eq!(student_name(", Plato"), "Plato");
    assert_eq!(student_name(""), "");
}

#[test]
fn only_the_launch_pages_flag_asks_for_an_lms() {
    assert!(wanted("?exercises=lone-rank&scorm=1"));
    assert!(wanted("?scorm"));
    assert!(!wanted("?exercises=lone-rank"));
    assert!(!wanted("?scorm=0"));
    assert!(!wanted("?noscorm=1&xscorm"));
    assert!(!wanted(""));
}

#[test]
fn session_time_is_a_cmi_timespan() {
    assert_eq!(session_time(0.0), "0000:00:00.00");
    assert_eq!(session_time(3725.456), "0001:02:05.46");
    assert_eq!(session_time(-5.0), "0000:00:00.00");
    assert_eq!(session_time(1e12), "9999:59:59.99");
}
