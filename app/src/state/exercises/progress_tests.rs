//! The progress record: counted, bounded, and read back.
#![allow(clippy::unwrap_used)]

use super::*;

#[test]
fn attempts_and_best_stars_are_counted() {
    let mut p = Progress::default();
    p.checked("lone-drive", false, 0);
    p.checked("lone-drive", true, 2);
    p.checked("lone-drive", true, 1);
    let r = p.record("lone-drive");
    assert_eq!((r.attempts, r.stars, r.solved), (3, 2, true));
    assert_eq!(p.record("never-tried"), ExerciseRecord::default());
    p.checked("lone-rank", true, 3);
    assert_eq!(p.stars(["lone-drive", "lone-rank", "free-point"]), 5);
    assert_eq!(p.solved(["lone-drive", "lone-rank", "free-point"]), 2);
}

#[test]
fn a_shown_answer_earns_no_stars_but_keeps_those_earned() {
    let mut p = Progress::default();
    p.answer_shown("lone-drive");
    let r = p.checked("lone-drive", true, 3);
    assert_eq!(
        (r.attempts, r.stars, r.solved, r.answer_shown),
        (1, 0, false, true)
    );
    p.checked("lone-rank", true, 3);
    p.answer_shown("lone-rank");
    p.checked("lone-rank", true, 3);
    assert_eq!(p.record("lone-rank").stars, 3);
}

#[test]
fn the_record_is_bounded() {
    let mut p = Progress::default();
    for i in 0..MAX_TRACKED + 50 {
        p.checked(&format!("custom-{i}"), true, 1);
        if i == 200 {
            // Used again, so it is not the oldest when room is made.
            p.checked("custom-0", true, 3);
        }
    }
    assert_eq!(p.len(), MAX_TRACKED);
    assert_eq!(p.record("custom-0").stars, 3);
    assert_eq!(
        p.record("custom-1"),
        ExerciseRecord::default(),
        "the oldest went"
    );
    assert_eq!(p.record(&format!("custom-{}", MAX_TRACKED + 49)).stars, 1);
    // An id longer than an exercise file allows is not tracked.
    let long = "x".repeat(MAX_ID + 1);
    p.checked(&long, true, 3);
    assert_eq!(p.record(&long), ExerciseRecord::default());
    assert_eq!(p.len(), MAX_TRACKED);
    // A full record is well under the size read back.
    let text = p.to_text();
    assert!(text.len() < MAX_RECORD_BYTES / 4, "{}", text.len());
    assert_eq!(Progress::read(&text), Ok(p));
    // A record with too many, or too long, is refused whole.
    let huge = format!(
        "{{\"version\":1,\"clock\":0,\"exercises\":{{\"a\":{}}}}}",
        " ".repeat(MAX_RECORD_BYTES)
    );
    assert!(Progress::read(&huge).is_err_and(|w| w.contains("bytes")));
    let mut many = BTreeMap::new();
    for i in 0..=MAX_TRACKED {
        many.insert(format!("e{i}"), ExerciseRecord::default());
    }
    let text = serde_json::to_string(&Stored {
        version: VERSION,
        name: String::new(),
        clock: 0,
        exercises: many,
        checks: BTreeMap::new(),
    })
    .unwrap_or_default();
    assert!(Progress::read(&text).is_err_and(|w| w.contains("at most")));
}

#[test]
fn the_name_is_kept_across_a_save_and_a_load() {
    let mut p = Progress::default();
    p.set_name("Ada Lovelace");
    p.checked("lone-drive", true, 2);
    let back = Progress::read(&p.to_text());
    assert_eq!(back.as_ref().map(Progress::name), Ok("Ada Lovelace"));
    assert_eq!(back, Ok(p.clone()));
    // A record from before names were asked still loads, with no name.
    let old = "{\"version\":1,\"clock\":1,\"exercises\":{\"lone-rank\":{\"attempts\":1,\"stars\":3,\"solved\":true,\"answer_shown\":false,\"touched\":1}}}";
    let old = Progress::read(old);
    assert_eq!(old.as_ref().map(Progress::name), Ok(""));
    assert_eq!(old.map(|p| p.record("lone-rank").stars), Ok(3));
    // A long name is cut, and a record with a longer one is refused.
    p.set_name(&"n".repeat(MAX_NAME + 9));
    assert_eq!(p.name().len(), MAX_NAME);
    let long = p
        .to_text()
        .replace(&"n".repeat(MAX_NAME), &"n".repeat(MAX_NAME + 1));
    assert!(Progress::read(&long).is_err_and(|w| w.contains("name")));
}

fn check_of(id: &str, routine_len: usize) -> Handed {
    use omnimod_sim::Attempt;
    Handed {
        id: id.to_owned(),
        seed: Some(3),
        attempt: Attempt {
            routine: vec![
                serde_json::json!({"twist": {"vx": 1, "vy": 0, "omega": 0}, "duration": 1});
                routine_len
            ],
            ..Attempt::default()
        },
        tries: 2,
        hints: 1,
        answer_shown: false,
        passed: true,
        stars: 1,
    }
}

#[test]
fn the_last_check_survives_a_save_and_a_load() {
    let mut p = Progress::default();
    p.set_name("Ana Lopez");
    p.checked("lone-drive", true, 1);
    assert!(p.keep_check(check_of("lone-drive", 2)));
    let back = Progress::read(&p.to_text()).unwrap();
    assert_eq!(
        back.last_check("lone-drive"),
        Some(&check_of("lone-drive", 2))
    );
    assert_eq!(back, p);
    // A record from before hand-ins loads with none kept, its progress whole.
    let old = "{\"version\":1,\"name\":\"Ana\",\"clock\":1,\"exercises\":{\"lone-rank\":{\"attempts\":1,\"stars\":3,\"solved\":true,\"answer_shown\":false,\"touched\":1}}}";
    let old = Progress::read(old).unwrap();
    assert_eq!(old.last_checks().count(), 0);
    assert_eq!(old.record("lone-rank").stars, 3);
    // A check of an exercise the record does not track is damage.
    let stray = p
        .to_text()
        .replace("\"checks\":{\"lone-drive\"", "\"checks\":{\"lone-rank\"");
    assert!(
        Progress::read(&stray).is_err_and(|w| w.contains("last check")),
        "{stray}"
    );
}

#[test]
fn kept_attempts_are_bounded_and_the_least_recently_used_go() {
    let mut p = Progress::default();
    // Too big for one exercise: not kept, and an older one of it goes too.
    p.checked("huge", true, 1);
    assert!(p.keep_check(check_of("huge", 1)));
    assert!(!p.keep_check(check_of("huge", 2000)));
    assert_eq!(p.last_check("huge"), None);
    // About 56 KiB each: the total keeps the most recent ones only.
    let each = 900;
    let size = attempt_bytes(&check_of("x", each));
    assert!(size < MAX_ATTEMPT_BYTES, "{size}");
    let n = MAX_ATTEMPTS_BYTES / size + 5;
    for i in 0..n {
        let id = format!("e{i}");
        p.checked(&id, true, 1);
        assert!(p.keep_check(check_of(&id, each)));
    }
    let kept: usize = p.last_checks().map(attempt_bytes).sum();
    assert!(kept <= MAX_ATTEMPTS_BYTES, "{kept}");
    assert_eq!(p.last_check("e0"), None, "the oldest went");
    assert!(p.last_check(&format!("e{}", n - 1)).is_some());
    let text = p.to_text();
    assert!(text.len() <= MAX_RECORD_BYTES, "{}", text.len());
    assert_eq!(Progress::read(&text), Ok(p.clone()));
    // An exercise dropped to make room takes its check with it.
    for i in 0..MAX_TRACKED {
        p.checked(&format!("other-{i}"), false, 0);
    }
    assert_eq!(p.last_checks().count(), 0);
}

#[test]
fn absorbed_progress_keeps_the_best_of_both() {
    let mut p = Progress::default();
    p.checked("lone-rank", true, 2);
    p.checked("lone-rank", true, 1);
    let other = ExerciseRecord {
        attempts: 1,
        stars: 3,
        solved: true,
        answer_shown: true,
        touched: 99,
    };
    p.absorb("lone-rank", other);
    p.absorb("lone-drive", ExerciseRecord { stars: 9, ..other });
    let r = p.record("lone-rank");
    assert_eq!(
        (r.attempts, r.stars, r.solved, r.answer_shown),
        (2, 3, true, true)
    );
    assert_eq!(p.record("lone-drive").stars, 3, "never more than 3");
}
