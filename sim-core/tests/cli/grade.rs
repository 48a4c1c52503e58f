//! `exercise grade`: a teacher grades a class's hand-in files. Every attempt is
//! re-simulated against the student's own variant; claims that do not hold are flagged.

use std::path::{Path, PathBuf};

use omnimod_sim::exercise::{HAND_IN_KIND, HAND_IN_VERSION, VARIANTS, variant_of};
use serde_json::{Value, json};

use super::{cli, fails, ok};

/// A fresh folder for one test's files.
fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("omnimod-grade-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `student`'s answer key of `exercise` (a built-in's id or a file), as the CLI prints it.
fn solution(exercise: &str, student: &str) -> Value {
    ok(&["exercise", "solution", exercise, "--student", student])
}

/// One exercise of a hand-in, claiming a pass with `stars`.
fn handed(id: &str, attempt: &Value, tries: u32, hints: u32, stars: u8) -> Value {
    json!({"id": id, "attempt": attempt, "tries": tries, "hints": hints, "passed": true, "stars": stars})
}

/// Writes `student`'s hand-in of `exercises` to `dir/file` and returns its path.
fn hand_in(dir: &Path, file: &str, student: &str, exercises: &[Value]) -> String {
    let path = dir.join(file);
    let text = json!({
        "version": HAND_IN_VERSION,
        "kind": HAND_IN_KIND,
        "student": student,
        "app_version": "0.1.0",
        "exercises": exercises,
    });
    std::fs::write(&path, text.to_string()).unwrap();
    path.to_str().unwrap().to_owned()
}

fn grade(args: &[&str]) -> Value {
    let mut all = vec!["exercise", "grade"];
    all.extend_from_slice(args);
    ok(&all)
}

/// The first student's grade of exercise `id`.
fn of<'a>(v: &'a Value, id: &str) -> &'a Value {
    v["students"][0]["exercises"]
        .as_array()
        .unwrap()
        .iter()
        .find(|g| g["id"] == id)
        .unwrap()
}

fn reasons(g: &Value) -> Vec<&str> {
    g["reasons"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r.as_str().unwrap())
        .collect()
}

#[test]
fn a_class_of_honest_hand_ins_grades_as_passed_with_the_stars_earned() {
    let dir = folder("class");
    let class = ["Ana Lopez", "Bruno", "Chen Wei"];
    let files: Vec<String> = class
        .iter()
        .enumerate()
        .map(|(i, name)| {
            let exercises = vec![
                // 3 stars on the first try; a second try costs one; a hint costs one.
                handed("slippery-floor", &solution("slippery-floor", name), 2, 0, 2),
                handed("lone-drive", &solution("lone-drive", name), 1, 0, 3),
                handed("lone-rank", &solution("lone-rank", name), 1, 1, 2),
            ];
            hand_in(&dir, &format!("{i}.json"), name, &exercises)
        })
        .collect();
    let args: Vec<&str> = files.iter().map(String::as_str).collect();
    let v = grade(&args);
    let students = v["students"].as_array().unwrap();
    assert_eq!(students.len(), 3);
    for ((s, name), file) in students.iter().zip(class).zip(&files) {
        assert_eq!((&s["student"], &s["file"]), (&json!(name), &json!(file)));
        for g in s["exercises"].as_array().unwrap() {
            assert_eq!(g["passed"], true, "{name}: {g}");
            assert_eq!(g["tampered"], false, "{name}: {g}");
            assert_eq!(g["stars"], g["claimed_stars"], "{name}: {g}");
            assert!(reasons(g).is_empty(), "{name}: {g}");
        }
        assert_eq!(s["total_stars"], 7);
    }
    // The summary lists the built-ins in teaching order, whatever order the files use.
    assert_eq!(
        v["exercises"],
        json!([
            {"id": "lone-drive", "attempted": 3, "passed": 3},
            {"id": "lone-rank", "attempted": 3, "passed": 3},
            {"id": "slippery-floor", "attempted": 3, "passed": 3},
        ])
    );
    assert_eq!(v["errors"], json!([]));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_edited_claim_is_flagged_tampered_with_a_reason() {
    let dir = folder("claims");
    let ana = "Ana";
    let wrong = json!({"routine": [{"twist": {"vx": 0, "vy": 0, "omega": 0}, "duration": 1}]});
    let file = hand_in(
        &dir,
        "ana.json",
        ana,
        &[
            // Third try: it earns 1 star, the file says 3.
            handed("lone-drive", &solution("lone-drive", ana), 3, 0, 3),
            // The robot never moves, yet the file says it passed.
            handed("motor-limit", &wrong, 1, 0, 3),
            // An honest fail is not tampering.
            json!({"id": "parallel-park", "attempt": wrong, "tries": 4, "hints": 2, "passed": false, "stars": 0}),
        ],
    );
    let v = grade(&[&file]);
    let raised = of(&v, "lone-drive");
    assert_eq!(
        (raised["passed"].as_bool(), raised["stars"].as_u64()),
        (Some(true), Some(1))
    );
    assert_eq!(raised["tampered"], true);
    assert_eq!(
        reasons(raised),
        ["the file claims 3 stars; a pass on try 3 with 0 hints earns 1"]
    );
    let faked = of(&v, "motor-limit");
    assert_eq!(
        (faked["passed"].as_bool(), faked["stars"].as_u64()),
        (Some(false), Some(0))
    );
    assert_eq!(
        (
            faked["claimed_passed"].as_bool(),
            faked["tampered"].as_bool()
        ),
        (Some(true), Some(true))
    );
    let why = reasons(faked);
    assert!(why[0].starts_with("came to rest"), "{why:?}");
    assert_eq!(
        why.last().unwrap(),
        &"the file claims a pass, the re-simulation fails"
    );
    let failed = of(&v, "parallel-park");
    assert_eq!(
        (failed["passed"].as_bool(), failed["tampered"].as_bool()),
        (Some(false), Some(false))
    );
    assert_eq!(v["students"][0]["total_stars"], 1);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_attempt_copied_from_another_student_fails_or_is_flagged() {
    let dir = folder("copied");
    let bruno = solution("lone-drive", "Bruno");
    assert_ne!(
        bruno,
        solution("lone-drive", "Ana"),
        "their variants differ"
    );
    let mut claiming_bruno_s_seed = handed("lone-drive", &bruno, 1, 0, 3);
    claiming_bruno_s_seed["seed"] = json!(variant_of("Bruno", "lone-drive"));
    let with_seed = hand_in(&dir, "seed.json", "Ana", &[claiming_bruno_s_seed]);
    let without = hand_in(
        &dir,
        "plain.json",
        "Ana",
        &[handed("lone-drive", &bruno, 1, 0, 3)],
    );
    for file in [with_seed, without] {
        let v = grade(&[&file]);
        let g = of(&v, "lone-drive");
        assert_eq!(
            (g["passed"].as_bool(), g["stars"].as_u64()),
            (Some(false), Some(0)),
            "{file}: {g}"
        );
        assert_eq!(g["tampered"], true, "{file}: {g}");
        assert!(
            reasons(g).contains(&"the file claims a pass, the re-simulation fails"),
            "{file}: {g}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_seed_that_is_not_the_students_is_flagged() {
    let dir = folder("seed");
    let theirs = variant_of("Ana", "lone-drive");
    let other = theirs % VARIANTS + 1;
    let mut own = handed("lone-drive", &solution("lone-drive", "Ana"), 1, 0, 3);
    own["seed"] = json!(theirs);
    let mut foreign = own.clone();
    foreign["seed"] = json!(other);
    let right = hand_in(&dir, "right.json", "Ana", &[own]);
    let wrong = hand_in(&dir, "wrong.json", "Ana", &[foreign]);
    let g = grade(&[&right]);
    assert_eq!(of(&g, "lone-drive")["tampered"], false, "{g}");
    let v = grade(&[&wrong]);
    let g = of(&v, "lone-drive");
    // Graded against her own variant, which her attempt does pass: only the seed is wrong.
    assert_eq!(
        (g["passed"].as_bool(), g["tampered"].as_bool()),
        (Some(true), Some(true))
    );
    assert_eq!(
        reasons(g),
        [format!(
            "the attempt is for variant {other}, but Ana's is variant {theirs}"
        )]
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_broken_hand_in_is_reported_and_the_rest_still_graded() {
    let dir = folder("broken");
    let good = hand_in(
        &dir,
        "good.json",
        "Ana",
        &[handed("lone-rank", &solution("lone-rank", "Ana"), 1, 0, 3)],
    );
    let bad_json = dir.join("cut.json");
    std::fs::write(&bad_json, r#"{"version": 1, "kind": "#).unwrap();
    let exercise = dir.join("exercise.json");
    std::fs::write(
        &exercise,
        omnimod_sim::exercise::builtin("lone-rank")
            .unwrap()
            .to_json(),
    )
    .unwrap();
    let wrong_kind = dir.join("kind.json");
    std::fs::write(
        &wrong_kind,
        json!({"version": 1, "kind": "omnimod-scenario", "student": "Bruno", "app_version": "0.1.0", "exercises": []}).to_string(),
    )
    .unwrap();
    let missing = dir.join("missing.json");
    let broken: Vec<&str> = [&bad_json, &exercise, &wrong_kind, &missing]
        .map(|p| p.to_str().unwrap())
        .to_vec();
    let mut args = vec![good.as_str()];
    args.extend(&broken);
    let v = grade(&args);
    assert_eq!(v["students"].as_array().unwrap().len(), 1);
    assert_eq!(of(&v, "lone-rank")["passed"], true);
    let errors = v["errors"].as_array().unwrap();
    let files: Vec<&str> = errors.iter().map(|e| e["file"].as_str().unwrap()).collect();
    assert_eq!(files, broken, "each named by its path as given, in order");
    let messages: Vec<&str> = errors
        .iter()
        .map(|e| e["error"].as_str().unwrap())
        .collect();
    assert!(
        messages[0].starts_with("kind: EOF while parsing"),
        "{messages:?}"
    );
    assert!(messages[1].contains(": unknown field `"), "{messages:?}");
    assert_eq!(
        messages[2],
        r#"kind: must be "omnimod-hand-in", got "omnimod-scenario""#
    );
    assert!(messages[3].starts_with("cannot be read: "), "{messages:?}");
    assert!(messages.iter().all(|m| !m.contains('\n')));
    // Nothing to grade: exit 2, every file's reason on the one error line.
    let mut all = vec!["exercise", "grade"];
    all.extend(&broken);
    let err = fails(&all);
    assert!(
        err.starts_with("omnimod-sim: error: no hand-in could be graded: "),
        "{err}"
    );
    for (file, message) in broken.iter().zip(&messages) {
        let name = Path::new(file).file_name().unwrap().to_str().unwrap();
        assert!(
            err.contains(name) && err.contains(&message[..12]),
            "{name}: {err}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn csv_writes_a_row_per_student_and_exercise_that_parses_back() {
    let dir = folder("csv");
    let files: Vec<String> = ["Ana", "Bruno"]
        .iter()
        .map(|name| {
            let wrong =
                json!({"routine": [{"twist": {"vx": 10, "vy": 0, "omega": 0}, "duration": 1}]});
            let exercises = vec![
                handed("lone-drive", &solution("lone-drive", name), 1, 0, 3),
                handed("motor-limit", &wrong, 1, 0, 3),
            ];
            hand_in(&dir, &format!("{name}.json"), name, &exercises)
        })
        .collect();
    let csv_path = dir.join("grades.csv");
    let csv_arg = csv_path.to_str().unwrap();
    let with_csv = grade(&[&files[0], &files[1], "--csv", csv_arg]);
    assert_eq!(
        with_csv,
        grade(&[&files[0], &files[1]]),
        "the same JSON either way"
    );
    let mut reader = csv::Reader::from_path(&csv_path).unwrap();
    assert_eq!(
        reader.headers().unwrap(),
        vec![
            "student",
            "file",
            "exercise",
            "passed",
            "stars",
            "claimed_passed",
            "claimed_stars",
            "tampered",
            "reasons"
        ]
    );
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 4, "two students, two exercises each");
    let json_rows = with_csv["students"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|s| {
            s["exercises"]
                .as_array()
                .unwrap()
                .iter()
                .map(move |g| (s, g))
        });
    for (row, (s, g)) in rows.iter().zip(json_rows) {
        let want = [
            s["student"].as_str().unwrap().to_owned(),
            s["file"].as_str().unwrap().to_owned(),
            g["id"].as_str().unwrap().to_owned(),
            g["passed"].to_string(),
            g["stars"].to_string(),
            g["claimed_passed"].to_string(),
            g["claimed_stars"].to_string(),
            g["tampered"].to_string(),
            reasons(g).join("; "),
        ];
        assert_eq!(row.iter().collect::<Vec<_>>(), want, "{row:?}");
    }
    // A failed attempt's reasons hold commas: they stay in one cell.
    assert_eq!(&rows[1][2], "motor-limit");
    assert!(
        rows[1][8].contains(", ") && rows[1][8].contains("; the file claims a pass"),
        "{:?}",
        &rows[1][8]
    );
    let bad = dir.join("no-such-folder").join("grades.csv");
    let err = fails(&[
        "exercise",
        "grade",
        &files[0],
        "--csv",
        bad.to_str().unwrap(),
    ]);
    assert!(err.contains("--csv "), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_teachers_exercise_given_with_exercise_is_graded() {
    let dir = folder("teacher");
    let mut written: Value = serde_json::from_str(
        &omnimod_sim::exercise::builtin("motor-limit")
            .unwrap()
            .to_json(),
    )
    .unwrap();
    written["id"] = json!("our-motor-limit");
    let exercise = dir.join("ours.json");
    std::fs::write(&exercise, written.to_string()).unwrap();
    let exercise_arg = exercise.to_str().unwrap();
    let file = hand_in(
        &dir,
        "ana.json",
        "Ana",
        &[
            handed("our-motor-limit", &solution(exercise_arg, "Ana"), 1, 0, 3),
            handed("lone-rank", &solution("lone-rank", "Ana"), 1, 0, 3),
        ],
    );
    let v = grade(&[&file, "--exercise", exercise_arg]);
    let g = of(&v, "our-motor-limit");
    assert_eq!(
        (g["passed"].as_bool(), g["tampered"].as_bool()),
        (Some(true), Some(false)),
        "{g}"
    );
    // The teacher's exercise comes after the built-ins.
    let ids: Vec<&str> = v["exercises"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["id"].as_str().unwrap())
        .collect();
    assert_eq!(ids, ["lone-rank", "our-motor-limit"]);
    // Without its file, it is not known: failed, saying so.
    let v = grade(&[&file]);
    let g = of(&v, "our-motor-limit");
    assert_eq!(g["passed"], false);
    assert_eq!(reasons(g)[0], "no exercise is called 'our-motor-limit'");
    // A bad exercise file is the command's error, naming it.
    let broken = dir.join("broken.json");
    std::fs::write(&broken, "{\"version\": 1, \"id\": ").unwrap();
    let err = fails(&[
        "exercise",
        "grade",
        &file,
        "--exercise",
        broken.to_str().unwrap(),
    ]);
    assert!(
        err.contains("--exercise ") && err.contains("broken.json"),
        "{err}"
    );
    let twice = fails(&[
        "exercise",
        "grade",
        &file,
        "--exercise",
        exercise_arg,
        "--exercise",
        exercise_arg,
    ]);
    assert!(
        twice.contains("is also called 'our-motor-limit'"),
        "{twice}"
    );
    let out = cli(&[
        "exercise",
        "grade",
        &file,
        "--exercise",
        dir.join("none.json").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    std::fs::remove_dir_all(&dir).unwrap();
}
