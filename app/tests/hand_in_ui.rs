//! Hand-ins through `egui_kittest`: a student solves exercises, presses Hand in, and
//! the file saved grades as passed when simulated again; a teacher opens three
//! hand-ins (one good, one with an edited claim, one broken) in the grading window,
//! sees the students, the flag, the broken file's error and the pass rate, and
//! clicks a cell to watch that attempt.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

use std::collections::VecDeque;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use omnimod::app::OmnimodApp;
use omnimod::io::files::{Answer, Answers, Ask, Dialog};
use omnimod::state::exercises::{answer, attempt};
use omnimod_sim::exercise::{HAND_IN_KIND, HAND_IN_VERSION, HandIn, Handed, builtin, check, stars};
use omnimod_sim::{Attempt, Exercise};

mod support;
use support::student::{click, type_into, type_name, wait_for_verdict};

/// Answers each dialog with the next paths: an open or a save takes the first.
#[derive(Debug)]
struct Scripted(Arc<Mutex<VecDeque<Vec<PathBuf>>>>);

impl Scripted {
    fn next(&self) -> Vec<PathBuf> {
        self.0
            .lock()
            .expect("the answers")
            .pop_front()
            .expect("a scripted answer for every dialog")
    }
}

impl Dialog for Scripted {
    fn available(&self) -> bool {
        true
    }

    fn ask(&mut self, _ask: Ask) -> Answer {
        let first = self.next().into_iter().next();
        Box::pin(std::future::ready(first))
    }

    fn ask_many(&mut self, _ask: Ask) -> Answers {
        Box::pin(std::future::ready(self.next()))
    }
}

/// The app as it starts fresh, its file dialogs answered with `answers`.
fn harness(answers: Vec<Vec<PathBuf>>) -> Harness<'static, OmnimodApp> {
    let dialog = Scripted(Arc::new(Mutex::new(answers.into())));
    let mut harness = Harness::builder()
        .with_size([1280.0, 1000.0])
        .wgpu()
        .build_eframe(move |_cc| {
            let mut app = OmnimodApp::from_storage(None, None);
            app.use_file_dialog(Box::new(dialog));
            app
        });
    harness.run_steps(3);
    harness
}

fn notice(h: &Harness<'static, OmnimodApp>) -> String {
    h.state()
        .state()
        .notice()
        .map(|n| n.text.clone())
        .unwrap_or_default()
}

/// `id` as `student` gets it.
fn variant(id: &str, student: &str) -> Exercise {
    builtin(id)
        .expect("a built-in")
        .for_student(student)
        .expect("the student's variant")
}

#[test]
fn a_student_hands_in_what_they_solved_and_it_grades_as_passed() {
    let dir = tempfile::tempdir().expect("a scratch folder");
    let saved = dir.path().join("ana-lopez-hand-in.json");
    let mut h = harness(vec![vec![saved.clone()]]);
    click(&mut h, "Exercises");
    type_name(&mut h, "Ana Lopez");

    // A question, answered by typing her variant's answer.
    let rank = variant("lone-rank", "Ana Lopez");
    let right = answer::format(rank.solution.answer.as_ref().expect("an answer"));
    click(&mut h, &rank.title);
    type_into(&mut h, "Your answer", &right);
    click(&mut h, "Check");
    assert!(h.query_by_label("Passed: 3 stars").is_some());

    // A driving exercise, with the answer shown: it passes, for no stars.
    click(&mut h, "Drive a lone module");
    click(&mut h, "Show answer");
    click(&mut h, "Check");
    wait_for_verdict(&mut h);
    assert!(
        h.query_by_label("Passed, but the answer was shown: no stars")
            .is_some()
    );

    h.check_accessibility();
    click(&mut h, "Hand in…");
    h.run_steps(2);
    assert_eq!(
        notice(&h),
        "Handed in 2 exercises as ana-lopez-hand-in.json."
    );
    let text = std::fs::read_to_string(&saved).expect("the hand-in was written");
    let hand_in = HandIn::from_json(&text).expect("a hand-in file");
    assert_eq!(hand_in.student, "Ana Lopez");
    assert_eq!(hand_in.app_version, env!("CARGO_PKG_VERSION"));
    let graded = hand_in.grade(builtin);
    assert_eq!(graded.len(), 2);
    for g in &graded {
        assert!(g.passed && !g.tampered, "{g:?}");
    }
    let stars_of = |id: &str| graded.iter().find(|g| g.id == id).map(|g| g.stars);
    assert_eq!(stars_of("lone-rank"), Some(3));
    assert_eq!(stars_of("lone-drive"), Some(0), "the answer was shown");
}

/// A hand-in of one exercise: its attempt, and what the file claims of it.
fn handed(id: &str, student: &str, attempt: Attempt, passed: bool, stars: u8) -> Handed {
    Handed {
        id: id.to_owned(),
        seed: Some(variant(id, student).variant),
        attempt,
        tries: 1,
        hints: 0,
        answer_shown: false,
        passed,
        stars,
    }
}

fn hand_in(student: &str, exercises: Vec<Handed>) -> String {
    HandIn {
        version: HAND_IN_VERSION,
        kind: HAND_IN_KIND.to_owned(),
        student: student.to_owned(),
        set: None,
        app_version: "test".to_owned(),
        exercises,
    }
    .to_json()
}

/// The reference solution of `id` for `student`, as an attempt, and its stars.
fn solved(id: &str, student: &str) -> (Attempt, u8) {
    let e = variant(id, student);
    let (routine, events) = attempt::solution(&e).expect("a solution");
    let a = attempt::attempt(&routine, &events, None);
    let earned = stars(check(&e, &a).stars, 1, 0);
    (a, earned)
}

#[test]
fn the_teacher_grades_three_hand_ins_and_watches_an_attempt() {
    let dir = tempfile::tempdir().expect("a scratch folder");
    let ana = "Ana Lopez";
    let (drive, drive_stars) = solved("lone-drive", ana);
    let good = hand_in(
        ana,
        vec![handed("lone-drive", ana, drive.clone(), true, drive_stars)],
    );
    // Bo drove nowhere, and edited the file to claim a pass.
    let bo = "Bo Chen";
    let edited = hand_in(
        bo,
        vec![handed("lone-drive", bo, Attempt::default(), true, 3)],
    );
    let files = [
        ("ana-lopez-hand-in.json", good.as_str()),
        ("bo-chen-hand-in.json", edited.as_str()),
        ("cy-hand-in.json", "{\"version\": 1, \"kind\": "),
    ];
    let paths: Vec<PathBuf> = files
        .iter()
        .map(|(name, text)| {
            let path = dir.path().join(name);
            std::fs::write(&path, text).expect("a hand-in file");
            path
        })
        .collect();
    let mut h = harness(vec![paths]);
    click(&mut h, "Exercises");
    click(&mut h, "Grade hand-ins…");
    // A window's first frame only measures it.
    h.run_steps(2);
    assert!(h.query_by_label("No hand-ins graded yet.").is_some());
    click(&mut h, "Open hand-ins…");
    h.run_steps(2);
    assert!(
        notice(&h).starts_with("Graded 2 hand-ins; 1 file could not be read"),
        "{}",
        notice(&h)
    );
    h.check_accessibility();

    // The students, the flag with why, the broken file's error, the pass rate.
    assert!(h.query_by_label(ana).is_some());
    assert!(h.query_by_label(bo).is_some());
    let flagged = h
        .query_by_label_contains("tampered: ")
        .map(|n| support::text_of(&n))
        .expect("the edited hand-in is flagged");
    assert!(flagged.contains("the file claims a pass"), "{flagged}");
    assert_eq!(
        h.query_all_by_label_contains("tampered: ").count(),
        1,
        "only Bo's"
    );
    assert!(
        h.query_by_label_contains("cy-hand-in.json: ").is_some(),
        "the broken file is listed with its error"
    );
    assert!(
        h.query_by_label("lone-drive: passed by 1 of 2 (50%)")
            .is_some()
    );
    assert!(
        h.query_by_label(&format!("{ana}, lone-drive: {drive_stars} stars, passed"))
            .is_some()
    );
    assert!(
        h.query_by_label(&format!("{bo}, lone-drive: 0 stars, not passed"))
            .is_some()
    );

    // A click on Ana's cell: her attempt on the floor, playing.
    click(
        &mut h,
        &format!("{ana}, lone-drive: {drive_stars} stars, passed"),
    );
    let state = h.state().state();
    let start = variant("lone-drive", ana)
        .scenario(&drive)
        .expect("her attempt's scenario");
    assert_eq!(state.scenario().routine, start.routine);
    assert_eq!(state.robot().modules().len(), 1);
    assert!(state.player().playing);
    assert!(h.query_by_label(bo).is_some(), "the window stays open");
}

/// A small class: four students, three exercises, one copied attempt. The table's
/// pass rates are the re-simulation's, and the picture goes into the teacher's guide
/// (`target/layout_ui/grading-table.png`).
#[test]
fn a_class_grading_table_shows_each_exercises_pass_rate_from_the_re_simulation() {
    let dir = tempfile::tempdir().expect("a scratch folder");
    let class = ["Ana Lopez", "Bruno Diaz", "Carla Mendez", "Diego Ruiz"];
    let ids = ["lone-drive", "lone-rank", "couple-and-strafe"];
    let mut paths = Vec::new();
    let mut texts = Vec::new();
    for (k, student) in class.iter().enumerate() {
        let mut exercises = Vec::new();
        for (j, id) in ids.iter().enumerate() {
            // Everyone solves lone-drive; every other student lone-rank; only the
            // first couple-and-strafe, and the last copies the first's attempt at it.
            let attempt = match (j, k) {
                (1, k) if k % 2 == 1 => Attempt::default(),
                (1, _) => Attempt {
                    answer: Some(omnimod_sim::exercise::Answer::Number(2.0)),
                    ..Attempt::default()
                },
                (2, 3) => solved(id, class[0]).0,
                (2, k) if k > 0 => continue,
                _ => solved(id, student).0,
            };
            // What the student's own app showed for it; the copier also edited the
            // file to claim the pass his copy earned for Ana.
            let verdict = check(&variant(id, student), &attempt);
            let (passed, shown) = match (j, k) {
                (2, 3) => (true, 3),
                _ => (verdict.passed, stars(verdict.stars, 1, 0)),
            };
            exercises.push(handed(id, student, attempt, passed, shown));
        }
        let text = hand_in(student, exercises);
        let path = dir.path().join(format!("student-{k}.json"));
        std::fs::write(&path, &text).expect("a hand-in file");
        paths.push(path);
        texts.push(text);
    }
    let mut h = harness(vec![paths]);
    click(&mut h, "Exercises");
    click(&mut h, "Grade hand-ins…");
    h.run_steps(2);
    click(&mut h, "Open hand-ins…");
    h.run_steps(3);
    for id in ids {
        let graded: Vec<_> = texts
            .iter()
            .map(|t| HandIn::from_json(t).expect("a hand-in").grade(builtin))
            .collect();
        let passed = graded
            .iter()
            .filter(|g| g.iter().any(|e| e.id == id && e.passed))
            .count();
        let shown = format!(
            "{id}: passed by {passed} of {} ({}%)",
            class.len(),
            100 * passed / class.len()
        );
        assert!(h.query_by_label(&shown).is_some(), "{shown}");
    }
    assert_eq!(
        h.query_all_by_label_contains("tampered: ").count(),
        1,
        "only the copied and edited attempt"
    );
    support::keep_png(&mut h, "grading-table");
}
