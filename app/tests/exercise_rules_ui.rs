//! What an exercise lets the student see and use, through `egui_kittest`: a panel it
//! hides stays hidden while it is picked, the student's name picks their variant, a
//! choice question is answered by clicking, and the routine table offers only the
//! segment modes allowed. The exercises are built here, so the built-ins may change.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use omnimod::app::OmnimodApp;
use omnimod::command::Command;
use omnimod::io::memory_storage::MemoryStorage;
use omnimod::state::chain_model::{ChainEdit, End};
use omnimod::state::exercises::events::EventKind;
use omnimod::state::world::WorldEdit;
use omnimod_sim::exercise::{Answer, Goal, Question, check, stars, variant_of};
use omnimod_sim::{Attempt, Exercise, ModuleType};

mod support;
use support::student::{click, harness, type_name};

/// Opens exercise files as a teacher's file would, the first one picked.
fn open(h: &mut Harness<'static, OmnimodApp>, files: &[&str]) {
    for text in files {
        h.state_mut().open_exercise_text("lesson.json", text);
    }
    h.run_steps(2);
}

fn exercise(text: &str) -> Exercise {
    Exercise::from_json(text).expect("a valid exercise")
}

/// A question whose answer the Jacobian panel's rank line would give away.
const RANK_HIDDEN: &str = r#"{
    "version": 1, "id": "rank-unseen", "level": 1, "title": "Rank, unseen",
    "concept": "J has one row per wheel.", "task": "What is the rank of J of a lone module I?",
    "start": {"chain": ["I"]}, "allowed": {"hide": ["mobility"]},
    "goal": {"question": {"rank": {"chain": ["I"]}}},
    "explanation": "Two wheels, two rows.", "solution": {"answer": 2}
}"#;

/// The same question with nothing hidden.
const RANK_SHOWN: &str = r#"{
    "version": 1, "id": "rank-seen", "level": 1, "title": "Rank, seen",
    "concept": "J has one row per wheel.", "task": "What is the rank of J of a lone module I?",
    "start": {"chain": ["I"]},
    "goal": {"question": {"rank": {"chain": ["I"]}}},
    "explanation": "Two wheels, two rows.", "solution": {"answer": 2}
}"#;

fn shows_rank(h: &Harness<'static, OmnimodApp>) -> bool {
    h.query_by_label_contains("rank J").is_some()
}

#[test]
fn a_hidden_panel_stays_hidden_while_its_exercise_is_picked() {
    let mut h = harness(None);
    assert!(shows_rank(&h));
    open(&mut h, &[RANK_SHOWN, RANK_HIDDEN]);
    let picked = h
        .state()
        .state()
        .exercises()
        .selected()
        .map(|e| e.id.clone());
    assert_eq!(picked.as_deref(), Some("rank-unseen"));
    assert!(!shows_rank(&h));
    assert!(
        h.query_by_label(
            "Hidden during this exercise: the Jacobian panel's rank, null spaces and mobility."
        )
        .is_some()
    );
    // J's entries stay.
    assert!(
        h.query_by_label("Wheel speeds (rad/s) = J · (vx, vy, ω):")
            .is_some()
    );
    // Started, the robot changed, and other tabs open: still hidden.
    click(&mut h, "Start");
    assert!(!shows_rank(&h));
    h.state_mut()
        .command(Command::Edit(WorldEdit::Chain(ChainEdit::Add(
            End::Rear,
            ModuleType::II.into(),
        ))));
    h.run_steps(2);
    assert_eq!(h.state().state().robot().modules().len(), 2);
    assert!(!shows_rank(&h));
    for tab in ["Drive", "Routine", "Exercises"] {
        click(&mut h, tab);
        assert!(!shows_rank(&h), "{tab}");
    }
    // Another exercise picked: it is back.
    click(&mut h, "Rank, seen");
    assert!(shows_rank(&h));
    click(&mut h, "Rank, unseen");
    assert!(!shows_rank(&h));
    // None picked (another level's page): back too.
    click(&mut h, "Level 1");
    assert!(h.state().state().exercises().selected().is_none());
    assert!(shows_rank(&h));
}

/// A driving exercise whose distance differs between students.
const VARIED: &str = r#"{
    "version": 1, "id": "drive-my-distance", "level": 1,
    "title": "Drive your distance", "concept": "Distance is speed times time.",
    "task": "Drive the lone module {dist} mm straight ahead.",
    "start": {"chain": ["I"]},
    "allowed": {"twist": true, "wheels": false, "max_segments": 2},
    "goal": {"reach": {"pose": {"x": {"param": "dist"}, "y": 0, "theta": 0},
             "position": 10, "heading_deg": 5}},
    "explanation": "x = vx t.",
    "solution": {"routine": [{"twist": {"vx": 50, "vy": 0, "omega": 0},
                 "duration": {"param": "dist", "scale": 0.02}}]},
    "params": {"dist": {"default": 200, "min": 100, "max": 400, "step": 10}}
}"#;

fn variant_shown(h: &Harness<'static, OmnimodApp>) -> Option<String> {
    h.query_by_label_contains("variant ").map(|n| {
        let n = n.accesskit_node();
        n.label().or_else(|| n.value()).unwrap_or_default()
    })
}

#[test]
fn the_students_name_picks_their_variant_and_its_numbers() {
    let mut h = harness(None);
    open(&mut h, &[VARIED]);
    h.check_accessibility();
    // No name yet: nothing starts, and the student is told why.
    assert!(
        h.query_by_label("Type your name above: each student gets their own numbers.")
            .is_some()
    );
    assert!(h.get_by_label("Start").accesskit_node().is_disabled());
    assert_eq!(variant_shown(&h), None);

    let written = exercise(VARIED);
    let ada = "Ada Lovelace";
    let n = variant_of(ada, "drive-my-distance");
    type_name(&mut h, ada);
    assert_eq!(variant_shown(&h), Some(format!("variant {n}")));
    let mine = written.for_student(ada).expect("Ada's variant");
    assert_ne!(
        mine.task, written.task,
        "Ada's numbers are not the default's"
    );
    assert!(h.query_by_label(&format!("Task: {}", mine.task)).is_some());
    assert!(
        h.query_by_label(&format!("Task: {}", written.task))
            .is_none()
    );
    assert!(h.query_by_label_contains("Type your name above").is_none());
    // Show answer gives Ada's own solution.
    click(&mut h, "Show answer");
    let solution = mine.scenario(&mine.solution).expect("her solution runs");
    assert_eq!(h.state().state().player().routine, solution.routine);

    // Someone else's name, then Ada's again: her variant comes back.
    type_name(&mut h, "Grace Hopper");
    let grace = variant_of("Grace Hopper", "drive-my-distance");
    assert_eq!(variant_shown(&h), Some(format!("variant {grace}")));
    type_name(&mut h, ada);
    assert_eq!(variant_shown(&h), Some(format!("variant {n}")));

    // The name is kept: after a restart the same name gives the same numbers.
    let mut storage = MemoryStorage::default();
    eframe::App::save(h.state_mut(), &mut storage);
    let mut again = harness(Some(storage));
    open(&mut again, &[VARIED]);
    assert_eq!(again.state().state().exercises().name(), ada);
    assert_eq!(variant_shown(&again), Some(format!("variant {n}")));
    assert!(
        again
            .query_by_label(&format!("Task: {}", mine.task))
            .is_some()
    );
}

/// A choice question: each wrong choice has its own feedback.
const CHOICE: &str = r#"{
    "version": 1, "id": "rows-of-j", "level": 1, "title": "Rows of J",
    "concept": "J has one row per wheel.", "task": "What is the rank of J of a lone module?",
    "start": {"chain": ["I"]},
    "goal": {"question": {"choice": {"choices": [
        {"text": "Three: one per body velocity", "feedback": "J has two rows, so its rank is at most 2."},
        {"text": "Two: one per wheel", "right": true, "feedback": "Yes: two wheels, two rows."},
        {"text": "One: the module only drives forward", "feedback": "It also turns: two independent motions."}
    ]}}},
    "explanation": "Two wheels, two independent rows.", "solution": {"answer": 2}
}"#;

#[test]
fn a_choice_question_is_answered_by_clicking_a_choice() {
    let mut h = harness(None);
    open(&mut h, &[CHOICE]);
    // A choice question has variants (each student's own order of the choices).
    type_name(&mut h, "Ada");
    h.check_accessibility();
    let e = exercise(CHOICE).for_student("Ada").expect("her variant");
    let Goal::Question(Question::Choice { choices }) = &e.goal else {
        unreachable!()
    };
    let number = |text: &str| {
        choices
            .iter()
            .position(|c| c.text == text)
            .expect("a choice") as f64
            + 1.0
    };
    let judged = |n: f64| {
        check(
            &e,
            &Attempt {
                answer: Some(Answer::Number(n)),
                ..Attempt::default()
            },
        )
    };
    click(&mut h, "Three: one per body velocity");
    click(&mut h, "Check");
    let wrong = judged(number("Three: one per body velocity"));
    assert!(!wrong.passed);
    assert!(h.query_by_label("Not yet:").is_some());
    for reason in &wrong.reasons {
        assert!(
            h.query_by_label(&format!("- {reason}")).is_some(),
            "{reason}"
        );
    }
    assert!(h.query_by_label_contains("J has two rows").is_some());

    click(&mut h, "Two: one per wheel");
    click(&mut h, "Check");
    let right = judged(number("Two: one per wheel"));
    assert!(right.passed);
    // The second try costs a star.
    let earned = stars(right.stars, 2, 0);
    assert_eq!(earned, 2);
    assert!(
        h.query_by_label(&format!("Passed: {earned} stars"))
            .is_some()
    );
    assert_eq!(
        h.state()
            .state()
            .exercises()
            .progress
            .record("rows-of-j")
            .stars,
        earned
    );
}

/// Wheel speeds only, at most two segments: anywhere on the floor will do.
const WHEELS_ONLY: &str = r#"{
    "version": 1, "id": "wheels-only", "level": 1, "title": "Wheels only",
    "concept": "Forward kinematics.", "task": "Drive with wheel speeds alone.",
    "start": {"chain": ["I"]},
    "allowed": {"twist": false, "wheels": true, "max_segments": 2},
    "goal": {"reach": {"pose": {"x": 0, "y": 0, "theta": 0}, "position": 10000, "heading_deg": 180}},
    "explanation": "The wheels alone drive it.",
    "solution": {"routine": [{"wheels": [1, 1], "duration": 2}]}
}"#;

#[test]
fn an_exercise_allowing_wheel_speeds_only_offers_no_twist() {
    let mut h = harness(None);
    open(&mut h, &[WHEELS_ONLY]);
    click(&mut h, "Start");
    assert!(h.query_by_label("+ Twist segment").is_none());
    click(&mut h, "+ Wheels segment");
    assert_eq!(h.state().state().player().routine.len(), 1);
    // The segment's row offers no twist mode to switch to.
    assert!(h.query_by_label("Twist").is_none());
    assert!(h.query_by_label("Wheels").is_some());
    // Two segments are the most: adding stops, and the student is told.
    click(&mut h, "+ Wheels segment");
    assert_eq!(h.state().state().player().routine.len(), 2);
    assert!(
        h.get_by_label("+ Wheels segment")
            .accesskit_node()
            .is_disabled()
    );
    assert!(
        h.query_by_label_contains("This exercise allows at most 2 segments")
            .is_some()
    );
    click(&mut h, "+ Wheels segment");
    assert_eq!(h.state().state().player().routine.len(), 2);
    h.check_accessibility();
}

/// Auto-dock allowed, coupling by hand not: the neighbour must be driven in by the mechanism.
const AUTO_DOCK_ONLY: &str = r#"{
    "version": 1, "id": "auto-only", "level": 1, "title": "Auto-dock only",
    "concept": "The mechanism lines the robots up.", "task": "Dock the two modules.",
    "start": {"chain": ["I"], "floor": {"robots": [{"chain": ["II"], "pose": {"x": -300, "y": 0, "theta": 0}}]}},
    "allowed": {"docking": false, "auto_dock": true, "max_segments": 2},
    "goal": {"reach": {"pose": {"x": 0, "y": 0, "theta": 0}, "position": 10000, "heading_deg": 180}},
    "explanation": "Auto-dock drives the rear robot in.",
    "solution": {"routine": [{"twist": {"vx": 0, "vy": 0, "omega": 0}, "duration": 1}],
                 "events": [{"at": 0, "auto_dock": {"front": 0, "rear": 1}}]}
}"#;

#[test]
fn the_docking_rows_offer_only_the_events_allowed() {
    let mut h = harness(None);
    open(&mut h, &[AUTO_DOCK_ONLY]);
    click(&mut h, "Start");
    click(&mut h, "+ Event");
    let rows = &h.state().state().exercises().events;
    assert_eq!(rows.len(), 1);
    assert_eq!(rows[0].kind, EventKind::AutoDock);
    h.check_accessibility();
    // The kinds offered: open the row's list.
    click(&mut h, "event 1 kind");
    assert!(h.query_by_label("auto-dock").is_some());
    assert!(h.query_by_label("dock").is_none());
    assert!(h.query_by_label("undock").is_none());
}
