//! The Exercises tab as a student uses it, through `egui_kittest`: answering a
//! question, showing a driving exercise's answer, a wrong answer's reason, the
//! progress surviving a save and a restart, a checked attempt played before its
//! verdict, and the task, answer and Check in view together.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use omnimod::app::OmnimodApp;
use omnimod::io::memory_storage::MemoryStorage;
use omnimod::state::Tab;
use omnimod::state::exercises::Feedback;
use omnimod_sim::exercise::{builtin, builtins, check};

mod support;
use support::student::{click, harness, type_into, type_name, wait_for_verdict};

fn type_answer(h: &mut Harness<'static, OmnimodApp>, text: &str) {
    type_into(h, "Your answer", text);
}

#[test]
fn a_student_answers_checks_shows_an_answer_and_keeps_progress() {
    let mut h = harness(None);
    click(&mut h, "Exercises");
    type_name(&mut h, "Ana");
    assert!(h.state().summary().contains("\"tab\":\"Exercises\""));
    assert!(h.query_by_label("Level 1").is_some());
    let most = 3 * builtins().len();
    assert!(
        h.query_by_label_contains(&format!("0 of {most} stars"))
            .is_some()
    );

    // A question: the rank of a lone module's J.
    click(&mut h, "Why a lone module cannot strafe");
    type_answer(&mut h, "2");
    click(&mut h, "Check");
    assert!(h.query_by_label("Passed: 3 stars").is_some());
    assert!(h.query_by_label_contains("Why it works:").is_some());
    assert!(
        h.query_by_label_contains(&format!("3 of {most} stars"))
            .is_some()
    );
    let summary = h.state().summary();
    assert!(
        summary.contains("\"id\":\"lone-rank\"") && summary.contains("\"passed\":true"),
        "{summary}"
    );

    // A driving exercise: the reference solution passes, but earns nothing.
    click(&mut h, "Drive a lone module");
    click(&mut h, "Show answer");
    assert_eq!(
        h.state().state().world().selected().robot.modules().len(),
        1
    );
    assert_eq!(
        h.state().state().scenario().routine.len(),
        2,
        "the solution is in the routine table"
    );
    click(&mut h, "Check");
    wait_for_verdict(&mut h);
    assert!(
        h.query_by_label("Passed, but the answer was shown: no stars")
            .is_some()
    );
    let record = h.state().state().exercises().progress.record("lone-drive");
    assert_eq!((record.attempts, record.stars), (1, 0));
    assert!(record.answer_shown && !record.solved);
    let summary = h.state().summary();
    assert!(
        summary.contains("\"id\":\"lone-drive\"")
            && summary.contains("\"stars\":0")
            && summary.contains("\"answer_shown\":true"),
        "{summary}"
    );

    // A wrong answer gets a reason in words, and a hint is one click away.
    click(&mut h, "The point Q");
    type_answer(&mut h, "10");
    click(&mut h, "Check");
    assert!(h.query_by_label("Not yet:").is_some());
    assert!(h.query_by_label_contains("Q is not at x = 10 mm").is_some());
    click(&mut h, "Show hint 1 of 2");
    assert!(h.query_by_label_contains("Hint 1 of 2:").is_some());

    // Saved and restarted: the progress is still there.
    let mut storage = MemoryStorage::default();
    eframe::App::save(h.state_mut(), &mut storage);
    let mut again = harness(Some(storage));
    assert_eq!(again.state().state().tab(), Tab::Exercises);
    let p = &again.state().state().exercises().progress;
    assert_eq!(p.record("lone-rank").stars, 3);
    assert_eq!(p.record("free-point").attempts, 1);
    assert!(p.record("lone-drive").answer_shown);
    again.run_steps(2);
    assert!(
        again
            .query_by_label_contains(&format!("3 of {most} stars"))
            .is_some()
    );
    assert_eq!(again.state().state().exercises().name(), "Ana");
}

#[test]
fn a_driving_exercise_is_started_built_and_checked_from_the_tab() {
    let mut h = harness(None);
    click(&mut h, "Exercises");
    type_name(&mut h, "Ana");
    click(&mut h, "Drive a lone module");
    click(&mut h, "Start");
    assert!(h.state().state().scenario().routine.is_empty());
    // A routine that only drives forward ends facing the wrong way.
    click(&mut h, "+ Twist segment");
    click(&mut h, "Check");
    wait_for_verdict(&mut h);
    assert!(h.query_by_label("Not yet:").is_some());
    assert!(h.query_by_label_contains("heading is 90 deg").is_some());
    // Play runs it in the scene, from the exercise's start.
    click(&mut h, "Play");
    h.run_steps(6);
    assert!(h.state().state().world().selected().track.pose().x > 10.0);
    click(&mut h, "Try again");
    assert_eq!(
        h.state().state().world().selected().track.pose(),
        omnimod_sim::Pose::ORIGIN
    );
    assert_eq!(
        h.state().state().scenario().routine.len(),
        1,
        "the routine stays"
    );
}

#[test]
fn a_teachers_link_opens_its_set_and_a_bad_one_changes_nothing() {
    let mut h = harness(None);
    // The teacher's side: the scene and its routine exported, as a link.
    click(&mut h, "File");
    click(&mut h, "Export as exercise…");
    // The menu closes; the window stays.
    h.key_press(egui::Key::Escape);
    h.run_steps(2);
    assert!(h.query_by_label("Export as exercise").is_some());
    click(&mut h, "Copy link");
    let notice = h.state().state().notice().expect("a notice").clone();
    assert!(
        !notice.error && notice.text.contains("Link copied"),
        "{notice:?}"
    );
    h.state_mut()
        .open_exercises_query("?exercises=order-matters,no-such-thing");
    h.run_steps(2);
    let notice = h.state().state().notice().expect("a notice").clone();
    assert!(
        notice.error && notice.text.contains("'no-such-thing'"),
        "{notice:?}"
    );
    assert!(h.query_by_label("Teacher's set").is_some());
    assert_eq!(h.state().state().exercises().teacher().len(), 1);
    // An exercise exported from the scene travels in a link.
    let exercise = h
        .state()
        .state()
        .export_exercise("Retrace the routine")
        .expect("the paper-2 routine exports");
    let link = omnimod::io::teacher::fragment(&exercise);
    h.state_mut().open_link(&link);
    h.run_steps(2);
    assert_eq!(h.state().state().exercises().teacher().len(), 2);
    assert!(
        h.query_by_label("Teacher's set: Retrace the routine")
            .is_some()
    );
    h.state_mut().open_link("#exercise=AAAA*");
    h.run_steps(2);
    assert!(h.state().state().notice().is_some_and(|n| n.error));
    assert_eq!(
        h.state().state().exercises().teacher().len(),
        2,
        "nothing was lost"
    );
    // A file as File > Open exercise reads it: a bad one is named, and nothing is lost.
    let bad = exercise.to_json().replace("\"level\": 1", "\"level\": 12");
    h.state_mut().open_exercise_text("lesson.json", &bad);
    h.run_steps(2);
    let notice = h.state().state().notice().expect("a notice").clone();
    assert!(
        notice.error && notice.text.contains("lesson.json: level"),
        "{notice:?}"
    );
    assert_eq!(
        h.state().state().exercises().teacher().len(),
        2,
        "nothing was lost"
    );
    h.state_mut().open_exercise_text(
        "lesson.json",
        &exercise.to_json().replace("retrace", "other"),
    );
    h.run_steps(2);
    assert_eq!(h.state().state().exercises().teacher().len(), 3);
}

fn pose(h: &Harness<'static, OmnimodApp>) -> omnimod_sim::Pose {
    h.state().state().world().selected().track.pose()
}

#[test]
fn check_showed_the_verdict_without_playing_the_attempt() {
    let mut h = harness(None);
    click(&mut h, "Exercises");
    type_name(&mut h, "Ana");
    click(&mut h, "Drive a lone module");
    click(&mut h, "Start");
    click(&mut h, "+ Twist segment");
    // Played once, the robot is away from the start before Check.
    click(&mut h, "Play");
    h.run_steps(12);
    assert!(pose(&h).x > 100.0, "{:?}", pose(&h));

    h.get_by_label("Check").click_accesskit();
    h.run_steps(2);
    // Back at the start, two frames in: the verdict waits while it plays.
    let first = pose(&h).x;
    assert!(first < 60.0, "{first}");
    assert!(
        h.query_by_label_contains("Checking: your attempt plays")
            .is_some()
    );
    assert!(h.query_by_label("Skip").is_some());
    assert!(h.query_by_label("Not yet:").is_none());
    h.run_steps(2);
    assert!(pose(&h).x > first, "it moves over frames");
    assert!(h.query_by_label("Not yet:").is_none());
    wait_for_verdict(&mut h);

    // The checker's verdict, for the same routine from the same start, in Ana's variant.
    let exercise = builtin("lone-drive")
        .expect("a built-in")
        .for_student("Ana")
        .expect("her variant");
    let routine = h.state().state().scenario().routine;
    let attempt = omnimod::state::exercises::attempt::attempt(&routine, &[], None);
    let want = check(&exercise, &attempt);
    assert!(!want.passed);
    assert!(matches!(
        h.state().state().exercises().feedback(),
        Some(Feedback::Checked { verdict, .. }) if *verdict == want
    ));
    assert!(h.query_by_label("Not yet:").is_some());
    for reason in &want.reasons {
        assert!(
            h.query_by_label(&format!("- {reason}")).is_some(),
            "{reason}"
        );
    }
    // Where the checker says it came to rest (the motors' limit slows the 100 mm/s segment).
    let end = want.end_pose.expect("a driving goal's end");
    assert!((pose(&h).x - end.x).abs() < 1.0, "it played to the end");

    // Skip: the verdict at once, the robot where the attempt ends.
    h.get_by_label("Check").click_accesskit();
    h.run_steps(2);
    click(&mut h, "Skip");
    assert!(h.query_by_label("Not yet:").is_some());
    assert!((pose(&h).x - end.x).abs() < 1.0);
    assert_eq!(
        h.state()
            .state()
            .exercises()
            .progress
            .record("lone-drive")
            .attempts,
        2
    );
}

#[test]
fn enter_in_the_answer_box_did_not_submit() {
    let mut h = harness(None);
    click(&mut h, "Exercises");
    type_name(&mut h, "Ana");
    click(&mut h, "Why a lone module cannot strafe");
    type_answer(&mut h, "2");
    assert!(h.query_by_label("Passed: 3 stars").is_none());
    h.key_press(egui::Key::Enter);
    h.run_steps(2);
    assert!(h.query_by_label("Passed: 3 stars").is_some());
}

#[test]
fn level_2_still_showed_the_level_1_exercise() {
    let mut h = harness(None);
    click(&mut h, "Exercises");
    type_name(&mut h, "Ana");
    click(&mut h, "Drive a lone module");
    assert!(h.query_by_label("Level 1: Drive a lone module").is_some());
    click(&mut h, "Level 2");
    assert!(h.query_by_label("Couple two modules and strafe").is_some());
    assert!(h.query_by_label_contains("Drive a lone module").is_none());
    assert!(h.query_by_label_contains("Level 1:").is_none());
    assert!(h.query_by_label_contains("Drive the lone module").is_none());
    click(&mut h, "Couple two modules and strafe");
    assert!(
        h.query_by_label("Level 2: Couple two modules and strafe")
            .is_some()
    );
}

/// The app at a laptop's 1366 x 768 and the default UI scale.
fn laptop() -> Harness<'static, OmnimodApp> {
    let mut h = Harness::builder()
        .with_size([1366.0, 768.0])
        .wgpu()
        .build_eframe(|_cc| OmnimodApp::from_storage(None, None));
    h.run_steps(3);
    h
}

fn in_view(h: &Harness<'static, OmnimodApp>, label: &str) -> bool {
    let rect = h.get_by_label(label).rect();
    rect.max.y <= 768.0 && rect.min.y >= 0.0
}

#[test]
fn check_sat_below_the_fold_at_1366_by_768() {
    let mut h = laptop();
    click(&mut h, "Exercises");
    type_name(&mut h, "Ana");
    click(&mut h, "Drive a lone module");
    click(&mut h, "Start");
    assert!(in_view(&h, "Check"), "{:?}", h.get_by_label("Check").rect());
    assert!(
        h.query_by_label_contains("Task: Drive the lone module")
            .is_some()
    );
    assert!(in_view(&h, "Start"));
    // A question: its answer box and Check together.
    click(&mut h, "Why a lone module cannot strafe");
    click(&mut h, "Start");
    assert!(in_view(&h, "Check"));
    let field = h.get_by_label("Your answer").rect();
    assert!(field.max.y <= 768.0, "{field:?}");
}

#[test]
fn the_presets_notice_stayed_in_the_exercise() {
    let mut h = laptop();
    click(&mut h, "Routine");
    click(&mut h, "paper-3");
    assert!(
        h.query_by_label_contains("Opened the paper's routine paper-3")
            .is_some()
    );
    click(&mut h, "Exercises");
    type_name(&mut h, "Ana");
    click(&mut h, "Drive a lone module");
    click(&mut h, "Start");
    assert!(
        h.query_by_label_contains("Opened the paper's routine")
            .is_none()
    );
}

#[test]
fn the_teachers_guide_opens_from_the_exercises_tab_and_covers_every_exercise() {
    let mut h = harness(None);
    click(&mut h, "Exercises");
    click(&mut h, "Teacher's guide");
    // A window takes a frame to size itself before it shows.
    h.run_steps(2);
    assert!(h.query_by_label("Teaching with Omnimod").is_some());
    let lesson = "A 45-minute lesson: why a modular robot can be holonomic";
    assert!(h.query_by_label(lesson).is_some());
    // A section opens under its heading.
    click(&mut h, "Grading hand-ins");
    assert!(
        h.query_by_label_contains("The grader never trusts the file")
            .is_some()
    );
    click(&mut h, "The exercises, one by one");
    for e in builtins() {
        let heading = format!("{}: {} (level {})", e.id, e.title, e.level);
        assert!(h.query_by_label(&heading).is_some(), "{heading}");
    }
}
