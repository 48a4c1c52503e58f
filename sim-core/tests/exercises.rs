//! Every built-in exercise: its reference solution passes for every student's
//! variant, its plausible wrong attempts fail with reasons, and the ways a student
//! could get the stars without the thinking are closed, each by a test named after it.
#![allow(clippy::expect_used, clippy::unwrap_used)]

use omnimod_sim::exercise::{
    BUILTIN, Goal, Question, VARIANTS, builtin, builtins, check, variant_of,
};
use omnimod_sim::{Attempt, Exercise};

/// Twenty names of a class, as students type them.
pub const CLASS: [&str; 20] = [
    "Ana Lopez",
    "Bruno",
    "carla m.",
    "Diego Hernández",
    "Elena",
    "Fer",
    "Gabriel Ruiz",
    "Hugo",
    "Isabel Torres",
    "Jorge",
    "Karla",
    "Luis Ángel",
    "María José",
    "Nico",
    "Olga",
    "Pablo",
    "Quique",
    "Rosa",
    "Sofía Peña",
    "Tomás",
];

#[test]
fn there_are_at_least_28_builtins_in_three_levels_each_with_hints_and_two_wrong_attempts() {
    for (id, text) in BUILTIN {
        let e = Exercise::from_json(text).unwrap_or_else(|err| panic!("{id}: {err}"));
        assert_eq!(&e.id, id);
        assert!(!e.hints.is_empty(), "{id} has hints");
        assert!(
            e.wrong.len() >= 2,
            "{id} has {} wrong attempts",
            e.wrong.len()
        );
    }
    let all = builtins();
    assert!(all.len() >= 28, "{}", all.len());
    let levels: std::collections::BTreeSet<_> = all.iter().map(|e| e.level).collect();
    assert_eq!(levels.into_iter().collect::<Vec<_>>(), [1, 2, 3]);
    // Only where the concept has one answer for everyone is there no variant.
    let fixed: Vec<&str> = all
        .iter()
        .filter(|e| !e.has_variants())
        .map(|e| e.id.as_str())
        .collect();
    assert_eq!(fixed, ["order-matters"]);
}

#[test]
fn every_reference_passes_for_twenty_students_and_every_wrong_attempt_fails_with_a_reason() {
    for written in builtins() {
        let mut seen = std::collections::BTreeSet::new();
        for name in CLASS.iter().copied().chain([""]) {
            let e = written
                .for_student(name)
                .unwrap_or_else(|err| panic!("{} for {name}: {err}", written.id));
            seen.insert(e.variant);
            let v = check(&e, &e.solution);
            assert!(
                v.passed,
                "{} for {name} (variant {}): the reference fails: {:?}",
                e.id, e.variant, v.reasons
            );
            assert_eq!(v.stars, 3, "{}", e.id);
            for (i, wrong) in e.wrong.iter().enumerate() {
                let v = check(&e, wrong);
                assert!(!v.passed, "{} for {name}: wrong attempt {i} passes", e.id);
                assert!(!v.reasons.is_empty(), "{}: no reason given", e.id);
                assert_eq!(v.stars, 0);
            }
        }
        if written.has_variants() {
            assert!(
                seen.len() >= 10,
                "{}: only {} variants among 21 students",
                written.id,
                seen.len()
            );
        }
    }
}

#[test]
fn the_same_name_always_gets_the_same_variant_whatever_its_case_and_spacing() {
    let e = builtin("lone-drive").unwrap();
    let a = e.for_student("Ana Lopez").unwrap();
    let b = e.for_student("  ana   LOPEZ ").unwrap();
    assert_eq!(a.variant, b.variant);
    assert_eq!(a.task, b.task);
    assert!((1..=VARIANTS).contains(&a.variant));
    assert_eq!(a.variant, variant_of("Ana Lopez", "lone-drive"));
    assert_eq!(e.for_student("").unwrap().variant, 0);
    // Two students' numbers differ, and one's routine does not pass the other's check.
    let (x, y) = CLASS
        .iter()
        .map(|n| e.for_student(n).unwrap())
        .fold((None, None), |(x, y), v| match (&x, &y) {
            (None, _) => (Some(v), y),
            (Some(first), None) if first.task != v.task => (x, Some(v)),
            _ => (x, y),
        });
    let (x, y) = (
        x.unwrap(),
        y.expect("two different tasks in a class of twenty"),
    );
    assert!(!check(&y, &x.solution).passed || !check(&x, &y.solution).passed);
}

#[test]
fn one_answer_key_fitted_the_class_but_a_choice_question_lists_its_choices_in_each_students_order()
{
    let e = builtin("lone-underactuated").unwrap();
    let orders: std::collections::BTreeSet<Vec<String>> = CLASS
        .iter()
        .map(|n| match e.for_student(n).unwrap().goal {
            Goal::Question(Question::Choice { choices }) => {
                choices.into_iter().map(|c| c.text).collect()
            }
            _ => unreachable!(),
        })
        .collect();
    assert!(orders.len() >= 5, "{}", orders.len());
    // "The answer is 1" passes for some students and fails for others.
    let one = Attempt::from_json(r#"{"answer": 1}"#).unwrap();
    let passes = CLASS
        .iter()
        .filter(|n| check(&e.for_student(n).unwrap(), &one).passed)
        .count();
    assert!(passes > 0 && passes < CLASS.len(), "{passes}");
}

#[test]
fn a_lone_module_drove_at_10_m_s_and_earned_three_stars() {
    let e = builtin("lone-drive").unwrap();
    let fast = Attempt::from_json(
        r#"{"routine": [{"twist": {"vx": 10000, "vy": 0, "omega": 0}, "duration": 0.04},
                        {"twist": {"vx": 0, "vy": 0, "omega": 15.7}, "duration": 0.1}]}"#,
    )
    .unwrap();
    let v = check(&e, &fast);
    assert!(!v.passed);
    assert!(
        v.reasons
            .iter()
            .any(|r| r.contains("asks more than the 30 rpm motors can turn")),
        "{:?}",
        v.reasons
    );
    assert!(
        e.rules()[0].starts_with("Motors turn at most 30 rpm (3.14 rad/s at the wheel: 86 mm/s"),
        "{:?}",
        e.rules()
    );
}

#[test]
fn docking_alignment_passed_with_one_idle_segment_and_an_auto_dock() {
    let e = builtin("dock-alignment").unwrap();
    let lazy = Attempt::from_json(
        r#"{"routine": [{"twist": {"vx": 0, "vy": 0, "omega": 0}, "duration": 6}],
            "events": [{"at": 0, "auto_dock": {"front": 1, "rear": 0}}]}"#,
    )
    .unwrap();
    let v = check(&e, &lazy);
    assert_eq!(
        v.reasons,
        ["this exercise allows no auto-dock: line the robots up with your routine"]
    );
    assert!(v.end_pose.is_none(), "refused before it ran");
}

#[test]
fn the_slippery_floor_was_judged_while_the_robot_still_slid() {
    let e = builtin("slippery-floor").unwrap();
    // A fast strafe cut short: where the routine ends the robot is still moving.
    let cut = Attempt::from_json(
        r#"{"routine": [{"twist": {"vx": 0, "vy": 85, "omega": 0}, "duration": 2}]}"#,
    )
    .unwrap();
    let scenario = e.scenario(&cut).unwrap();
    let moving = omnimod_sim::run_floor(&scenario, scenario.floor.model, |_, _| {}).unwrap();
    let v = check(&e, &cut);
    let rest = v.end_pose.unwrap();
    assert!(
        rest.y > moving.end_pose.y + 1.0,
        "judged at {} while the routine ended at {}",
        rest.y,
        moving.end_pose.y
    );
    assert!(
        e.rules()
            .iter()
            .any(|r| r.contains("judged once the robot has come to rest"))
    );
}

#[test]
fn a_vector_ten_percent_off_null_jt_passed() {
    let e = builtin("fighting-wheels").unwrap();
    let off = Attempt::from_json(r#"{"answer": [-0.9, 1.1, 0.9, -1.1]}"#).unwrap();
    let v = check(&e, &off);
    assert!(!v.passed);
    assert!(
        v.reasons[0].contains("deg from null(J^T) (at most 2 deg)"),
        "{:?}",
        v.reasons
    );
    // Any scale and sign of the right direction passes.
    for answer in ["[-3, 3, 3, -3]", "[0.5, -0.5, -0.5, 0.5]"] {
        let a = Attempt::from_json(&format!(r#"{{"answer": {answer}}}"#)).unwrap();
        assert!(check(&e, &a).passed, "{answer}");
    }
}

#[test]
fn a_10000_s_idle_attempt_was_simulated_before_it_was_refused() {
    for id in ["slippery-floor", "lone-drive", "couple-and-strafe"] {
        let e = builtin(id).unwrap();
        let idle = Attempt::from_json(
            r#"{"routine": [{"twist": {"vx": 0, "vy": 0, "omega": 0}, "duration": 10000}]}"#,
        )
        .unwrap();
        let v = check(&e, &idle);
        assert!(!v.passed);
        assert!(v.end_pose.is_none(), "{id}: refused before it ran");
        assert_eq!(
            v.reasons,
            [format!(
                "the routine lasts 10000 s; this exercise simulates at most {:.0} s",
                e.time_limit()
            )]
        );
    }
}

#[test]
fn a_rank_is_a_whole_number_and_a_hint_never_gives_the_answer_away() {
    let e = builtin("lone-rank").unwrap();
    let half = Attempt::from_json(r#"{"answer": 2.5}"#).unwrap();
    assert_eq!(
        check(&e, &half).reasons,
        ["a rank is a whole number, not 2.5"]
    );
    for e in builtins() {
        for name in ["", CLASS[0], CLASS[7]] {
            let e = e.for_student(name).unwrap();
            let Some(omnimod_sim::exercise::Answer::Number(n)) = e.solution.answer else {
                continue;
            };
            if matches!(e.goal, Goal::Question(Question::Choice { .. })) {
                continue;
            }
            let shown = omnimod_sim::text::short_number(n);
            for h in &e.hints {
                assert!(
                    !h.split(|c: char| !c.is_ascii_digit() && c != '.' && c != '-')
                        .any(|w| w == shown),
                    "{}: hint gives {shown} away: {h}",
                    e.id
                );
            }
        }
    }
}

#[test]
fn each_exercise_states_what_it_hides_and_what_the_student_may_use() {
    let e = builtin("lone-rank").unwrap();
    assert_eq!(e.allowed.hide, [omnimod_sim::exercise::Panel::Mobility]);
    assert!(e.rules().iter().any(|r| r == "Hidden while this exercise is open: the Jacobian panel's rank, null spaces and mobility."), "{:?}", e.rules());
    assert!(
        e.rules()
            .iter()
            .any(|r| r.starts_with("Stars: 3 stars on the first try without hints"))
    );
    let d = builtin("dock-alignment").unwrap();
    assert!(
        d.rules()
            .iter()
            .any(|r| r == "Couple and uncouple events are allowed; auto-dock is not."),
        "{:?}",
        d.rules()
    );
}

#[test]
fn a_reach_verdict_says_where_the_robot_came_to_rest() {
    let e = builtin("lone-drive").unwrap();
    let v = check(&e, &e.wrong[0]);
    assert_eq!(
        v.reasons,
        ["heading is 90 deg right of the target's (at most 5 deg off)"]
    );
    let short = Attempt::from_json(
        r#"{"routine": [{"twist": {"vx": 80, "vy": 0, "omega": 0}, "duration": 4.5},
                        {"twist": {"vx": 0, "vy": 0, "omega": 0.5}, "duration": 3.14159}]}"#,
    )
    .unwrap();
    let v = check(&e, &short);
    assert_eq!(
        v.reasons,
        [
            "came to rest 40 mm from the target: at (360, 0) mm instead of (400, 0) mm (at most 20 mm off)"
        ]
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
            .any(|r| r.contains("ran at 54% of its speed")),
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
    assert_eq!(omnimod_sim::exercise::stars(v.stars, 2, 0), 1);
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
            "the attempt cannot run: routine[0].twist.vx: must be between -10000 and 10000 mm/s, got 1e9"
        ]
    );
    let q = builtin("lone-rank").unwrap();
    assert_eq!(
        check(&q, &Attempt::default()).reasons,
        ["no answer was given"]
    );
}

#[test]
fn an_exercise_round_trips_through_its_file_variants_and_all() {
    for e in builtins() {
        let back = Exercise::from_json(&e.to_json()).expect("round trip");
        assert_eq!(back, e);
        let name = CLASS[3];
        assert_eq!(
            back.for_student(name).unwrap(),
            e.for_student(name).unwrap(),
            "{}",
            e.id
        );
    }
}

#[test]
fn a_parameter_used_but_not_declared_or_a_bad_range_is_refused_by_name() {
    let mut v: serde_json::Value = serde_json::from_str(BUILTIN[0].1).unwrap();
    v["goal"]["reach"]["position"] = serde_json::json!({"param": "nope"});
    assert_eq!(
        Exercise::from_json(&v.to_string()).unwrap_err().to_string(),
        "params: 'nope' is used but not declared"
    );
    let mut v: serde_json::Value = serde_json::from_str(BUILTIN[0].1).unwrap();
    v["params"]["dx"]["step"] = serde_json::json!(0);
    assert!(
        Exercise::from_json(&v.to_string())
            .unwrap_err()
            .to_string()
            .starts_with("params.dx: a range needs")
    );
}

#[test]
fn the_teachers_guide_covers_every_builtin() {
    let guide =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/teaching/exercises.md");
    let text = std::fs::read_to_string(&guide).expect("docs/teaching/exercises.md");
    for e in builtins() {
        let heading = format!("## `{}`: {} (level {})", e.id, e.title, e.level);
        assert!(
            text.contains(&heading),
            "the guide has no section {heading}"
        );
        let section = text
            .split(&heading)
            .nth(1)
            .unwrap_or_default()
            .split("\n## ")
            .next()
            .unwrap_or_default();
        for part in [
            "**Learning goal:**",
            "**Already known:**",
            "**Misconception targeted:**",
            "**Variants:**",
            "**Answer key:**",
        ] {
            assert!(section.contains(part), "{}: no {part}", e.id);
        }
    }
}

// The exercises on module designs (issue 15): their judges, one by one.

/// The verdict's reasons for `answer` (JSON) in exercise `e`.
fn reasons(e: &Exercise, answer: &str) -> Vec<String> {
    let a = Attempt::from_json(&format!(r#"{{"answer": {answer}}}"#)).unwrap();
    check(e, &a).reasons
}

/// The reasons for an answer no JSON file can carry (NaN, an empty chain).
fn reasons_of(e: &Exercise, answer: omnimod_sim::exercise::Answer) -> Vec<String> {
    check(
        e,
        &Attempt {
            answer: Some(answer),
            ..Attempt::default()
        },
    )
    .reasons
}

/// A question exercise with `question` as its goal and `answer` as its solution.
fn question(chain: &str, question: &str, answer: &str) -> Result<Exercise, String> {
    Exercise::from_json(&format!(
        r#"{{"version": 1, "id": "t", "level": 1, "title": "t", "concept": "t", "task": "t",
            "start": {{"chain": {chain}}}, "goal": {{"question": {question}}},
            "explanation": "t", "solution": {{"answer": {answer}}}}}"#
    ))
    .map_err(|e| e.to_string())
}

/// The paper's module `ty` at geometry `g` with its rollers at +-`gamma_deg`.
fn rollers_at(
    ty: omnimod_sim::ModuleType,
    g: &omnimod_sim::Geometry,
    gamma_deg: f64,
) -> omnimod_sim::Design {
    let mut d = omnimod_sim::design::gallery_design(ty.name(), g).unwrap();
    let (l, r) = ty.roller_angles();
    for (w, sign) in d.wheels.iter_mut().zip([l.signum(), r.signum()]) {
        if let omnimod_sim::WheelSpec::Swedish { gamma, .. } = w {
            *gamma = sign * gamma_deg.to_radians();
        }
    }
    d.name = format!("{ty} rollers");
    d
}

#[test]
fn ii_i_with_rollers_at_gamma_loses_rank_where_tan_gamma_is_2w_over_p_and_the_judge_agrees() {
    use omnimod_sim::ModuleType::{I, II};
    for (p, w) in [
        (132.0, 66.0),
        (110.0, 66.0),
        (200.0, 66.0),
        (60.0, 90.0),
        (300.0, 40.0),
        (150.0, 50.0),
    ] {
        let g = omnimod_sim::Geometry { r: 27.3, w, p };
        let closed: f64 = (2.0 * w / p).atan().to_degrees();
        let rank = |gamma: f64| {
            let c =
                omnimod_sim::Chain::new([rollers_at(II, &g, gamma), rollers_at(I, &g, gamma)], g)
                    .unwrap();
            omnimod_sim::Kinematics::new(c).mobility().rank
        };
        // The model, built by hand here, loses rank at the closed form and only there.
        assert_eq!(rank(closed), 2, "p = {p}, w = {w}: {closed} deg");
        for off in [-1.0, -0.1, 0.1, 1.0] {
            assert_eq!(
                rank(closed + off),
                3,
                "p = {p}, w = {w}: {} deg",
                closed + off
            );
        }
        // I in front of II never does.
        let c = omnimod_sim::Chain::new([rollers_at(I, &g, closed), rollers_at(II, &g, closed)], g)
            .unwrap();
        assert_eq!(omnimod_sim::Kinematics::new(c).mobility().rank, 3);
        // The judge's search finds the same angle.
        let q =
            format!(r#"{{"singular_roller_angle": {{"chain": ["II", "I"], "p": {p}, "w": {w}}}}}"#);
        let e = question(r#"["II", "I"]"#, &q, &format!("{closed:.4}")).unwrap();
        assert!(check(&e, &e.solution).passed, "p = {p}, w = {w}");
        for wrong in [closed - 0.6, closed + 0.6] {
            assert!(
                !reasons(&e, &format!("{wrong}")).is_empty(),
                "p = {p}, w = {w}: {wrong}"
            );
        }
    }
    // A chain that never loses rank is no question.
    let q = r#"{"singular_roller_angle": {"chain": ["I", "II"], "p": 132, "w": 66}}"#;
    assert_eq!(
        question(r#"["I", "II"]"#, q, "45").unwrap_err(),
        "goal.question.chain: this chain keeps rank 3 at every roller angle between 0 and 90 deg"
    );
}

#[test]
fn the_singular_roller_angle_differs_between_students_and_each_misconception_is_named() {
    let written = builtin("singular-roller").unwrap();
    let mut answers = std::collections::BTreeSet::new();
    for k in 0..=VARIANTS {
        let e = written.variant(k).unwrap();
        let Goal::Question(Question::SingularRollerAngle { p, w, .. }) = e.goal else {
            unreachable!()
        };
        let closed = (2.0 * w / p).atan().to_degrees();
        answers.insert((closed * 100.0).round() as i64);
        assert!(reasons(&e, &format!("{closed}")).is_empty(), "variant {k}");
        let r = reasons(&e, "45");
        assert!(r[0].contains("only because the paper has p = 2w"), "{r:?}");
        let r = reasons(&e, &format!("{}", 90.0 - closed));
        assert!(r[0].contains("is the complement of the angle"), "{r:?}");
        let r = reasons(&e, "0");
        assert!(
            r[0].starts_with("at 0 deg the rollers make omni wheels"),
            "{r:?}"
        );
        for far in ["90", "1e300", "-1e300"] {
            let r = reasons(&e, far);
            assert!(r[0].contains("between 0 and 90 deg"), "{far}: {r:?}");
        }
        let r = reasons(&e, "-30");
        assert!(r[0].contains("rollers sit at +gamma and -gamma"), "{r:?}");
        let r = reasons(&e, "20");
        assert!(r[0].contains("the chain has rank 3"), "{r:?}");
    }
    assert!(answers.len() >= 10, "{answers:?}");
    use omnimod_sim::exercise::Answer;
    for bad in [
        Answer::Number(f64::NAN),
        Answer::Number(f64::INFINITY),
        Answer::Numbers(vec![]),
        Answer::Numbers(vec![45.0, 45.0]),
        Answer::Chain(vec!["II".into(), "I".into()]),
    ] {
        assert_eq!(reasons_of(&written, bad), ["the answer must be one number"]);
    }
}

#[test]
fn a_holonomic_robot_of_omni_wheels_needs_coupled_two_wheel_omni_modules() {
    let written = builtin("omni-holonomic").unwrap();
    let mut keys = std::collections::BTreeSet::new();
    for k in 0..=VARIANTS {
        let e = written.variant(k).unwrap();
        let Goal::Question(Question::OmniHolonomic {
            modules: n,
            plain,
            offered,
        }) = e.goal.clone()
        else {
            unreachable!()
        };
        let plain = plain.unwrap();
        let working = if offered.iter().any(|o| o == "omni-x") {
            "omni-x"
        } else {
            "omni-side"
        };
        let other = if working == "omni-x" {
            "omni-side"
        } else {
            "omni-x"
        };
        keys.insert(format!("{:?}", e.solution.answer));
        let chain = |names: &[&str]| serde_json::to_string(names).unwrap();
        fn with(rest: &str, n: usize, plain: usize) -> Vec<&str> {
            let mut c = vec![rest; n - plain];
            c.extend(vec!["omni"; plain]);
            c
        }
        let with_plain = |rest| with(rest, n, plain);
        // omni-3 is holonomic alone: not what the exercise asks.
        let r = reasons(&e, r#"["omni-3"]"#);
        assert!(r[0].starts_with("omni-3 is holonomic on its own"), "{r:?}");
        let r = reasons(&e, r#"["omni-x"]"#);
        assert!(r[0].starts_with("one module is not a coupling"), "{r:?}");
        // All omni, or omni with the wider axle: every wheel drives along x.
        for rest in ["omni", "omni-wide"] {
            let r = reasons(&e, &chain(&with_plain(rest)));
            assert_eq!(
                r,
                [format!(
                    "all {} wheels drive along x: nothing drives vy, J's vy column is zero and its rank is 2",
                    2 * n
                )]
            );
        }
        if working == "omni-side" {
            let r = reasons(&e, &chain(&vec!["omni-side"; n]));
            assert!(
                r[0].starts_with(&format!(
                    "all {} wheels drive along y: nothing drives vx",
                    2 * n
                )),
                "{r:?}"
            );
        }
        // Mecanum modules, of the paper's or the gallery's.
        let mut mecanum = vec!["mecanum-30"; n];
        mecanum[0] = "II";
        let r = reasons(&e, &chain(&mecanum));
        assert_eq!(
            r,
            [
                "II's rollers are at 45 deg: those are Mecanum wheels, not omni wheels (rollers at 0 deg)"
            ]
        );
        let r = reasons(&e, &chain(&vec!["mecanum-30"; n]));
        assert!(
            r[0].starts_with("mecanum-30's rollers are at -30 deg: those are Mecanum wheels"),
            "{r:?}"
        );
        let mut fixed = with_plain(working);
        fixed[0] = "differential";
        let r = reasons(&e, &chain(&fixed));
        assert!(r[0].starts_with("differential has fixed wheels"), "{r:?}");
        let mut three = with_plain(working);
        three[0] = "omni-3";
        let r = reasons(&e, &chain(&three));
        assert!(r[0].starts_with("omni-3 has 3 driven wheels"), "{r:?}");
        // A classmate's chain with a design this variant does not offer.
        let r = reasons(&e, &chain(&with_plain(other)));
        assert_eq!(
            r,
            [format!(
                "{other} is not offered in this exercise: use {}",
                offered.join(", ")
            )]
        );
        // Holonomic, but not the variant's count of omni modules.
        let mut none = vec![working; n];
        none[n - 1] = "omni-wide";
        let r = reasons(&e, &chain(&none));
        assert_eq!(
            r,
            [format!(
                "use exactly {plain} of the omni module (omni wheels on the axle), not 0"
            )]
        );
        // The right count in any order, any case, a decoy or not among the others.
        let upper = working.to_uppercase();
        let mut right = with(&upper, n, plain);
        right.rotate_left(1);
        assert!(
            reasons(&e, &chain(&right)).is_empty(),
            "variant {k}: {right:?}"
        );
        if n - plain >= 2 {
            let mut mixed = with_plain(working);
            mixed[0] = "omni-wide";
            assert!(
                reasons(&e, &chain(&mixed)).is_empty(),
                "variant {k}: {mixed:?}"
            );
        }
        let r = reasons(&e, &chain(&vec!["omni-x"; n + 1]));
        assert_eq!(r, [format!("give {n} modules, not {}", n + 1)]);
    }
    assert!(keys.len() >= 10, "{}", keys.len());
    // Names that name nothing, however long, and answers that are no chain.
    let r = reasons(&written, r#"["omni-x", "omni-y"]"#);
    assert!(
        r[0].starts_with("no module is called 'omni-y': use I, II, omni-wide, omni-side or a design of the gallery (omni, omni-x,"),
        "{r:?}"
    );
    let long = format!(r#"["omni-x", "{}"]"#, "z".repeat(10_000));
    assert!(reasons(&written, &long)[0].len() < 300);
    use omnimod_sim::exercise::Answer;
    for bad in [
        Answer::Number(2.0),
        Answer::Numbers(vec![]),
        Answer::Number(f64::NAN),
    ] {
        assert_eq!(
            reasons_of(&written, bad),
            ["the answer must be a chain of module names, front first"]
        );
    }
    let r = reasons_of(&written, Answer::Chain(vec![]));
    assert_eq!(r, ["give 2 modules, not 0"]);
    let r = reasons_of(&written, Answer::Chain(vec!["omni-x".into(); 100_000]));
    assert_eq!(r, ["give 2 modules, not 100000"]);
    // Without a required count or a menu, any holonomic coupling of two-wheel omni modules passes.
    let e = question(
        r#"["omni", "omni"]"#,
        r#"{"omni_holonomic": {"modules": 2}}"#,
        r#"["omni-x", "omni-x"]"#,
    )
    .unwrap();
    assert!(check(&e, &e.solution).passed);
    assert!(!reasons(&e, r#"["omni-3"]"#).is_empty());
    assert_eq!(
        question(
            r#"["omni"]"#,
            r#"{"omni_holonomic": {"modules": 1}}"#,
            r#"["omni-3"]"#
        )
        .unwrap_err(),
        "goal.question.modules: must be 2 to 8: the point is coupling modules"
    );
}

#[test]
fn a_fixed_wheels_sliding_rows_set_the_degree_of_mobility_and_each_miscount_is_named() {
    // The model's answer, chain by chain: the fixed wheels' sliding rows with the closure.
    for (chain, want) in [
        (r#"["differential"]"#, 2),
        (r#"["differential", "differential"]"#, 1),
        (r#"["differential", "I"]"#, 2),
        (r#"["I"]"#, 2),
        (r#"["II"]"#, 2),
        (r#"["I", "II"]"#, 3),
        (r#"["omni-x", "omni"]"#, 3),
        (r#"["omni-3"]"#, 3),
        // Omni wheels all driving along x leave vy to the closure, vy = 0.
        (r#"["omni", "omni"]"#, 2),
    ] {
        let q = format!(r#"{{"mobility": {{"chain": {chain}}}}}"#);
        let e = question(chain, &q, &want.to_string()).unwrap();
        assert!(
            check(&e, &e.solution).passed,
            "{chain}: {:?}",
            check(&e, &e.solution).reasons
        );
        let kin = omnimod_sim::Kinematics::new(e.start_scenario().unwrap().chain);
        if kin.closure().is_empty() {
            assert_eq!(kin.mobility().degree_of_mobility(), want, "{chain}");
        }
    }
    let e = builtin("differential-mobility").unwrap();
    assert_eq!(e.start.chain, ["differential"]);
    assert_eq!(
        reasons(&e, "1"),
        [
            "1 counts 2 sliding rows, but not all of them are independent: the two fixed wheels on one axle forbid the same sideways motion; take the rank of the rows from 3"
        ]
    );
    assert!(reasons(&e, "3")[0].starts_with("not 3: a fixed wheel cannot slip along its axle"));
    assert!(reasons(&e, "-1")[0].contains("a degree of mobility is 0 to 3"));
    assert!(reasons(&e, "1e300")[0].contains("a degree of mobility is 0 to 3"));
    assert_eq!(
        reasons(&e, "2.5"),
        ["a degree of mobility is a whole number, not 2.5"]
    );
    assert_eq!(
        reasons_of(&e, omnimod_sim::exercise::Answer::Number(f64::NAN)),
        ["the answer must be one number"]
    );
    // Two differential modules: rank J is 2, the degree of mobility 1.
    let two = (1..=VARIANTS)
        .map(|k| e.variant(k).unwrap())
        .find(|v| v.start.chain == ["differential", "differential"])
        .unwrap();
    assert!(reasons(&two, "1").is_empty());
    assert!(reasons(&two, "2")[0].starts_with("2 is the rank of J"));
    // The castor's design comes from the exercise's own floor.
    let castor = (1..=VARIANTS)
        .map(|k| e.variant(k).unwrap())
        .find(|v| v.start.chain == ["differential-castor"])
        .unwrap();
    assert!(reasons(&castor, "2").is_empty());
}

#[test]
fn a_question_names_designs_as_a_scenario_does_and_a_wrong_name_is_refused_by_its_field() {
    let e = question(
        r#"["omni", "omni"]"#,
        r#"{"rank": {"chain": ["omni", "omni"]}}"#,
        "2",
    )
    .unwrap();
    assert!(check(&e, &e.solution).passed);
    assert_eq!(
        question(r#"["I"]"#, r#"{"rank": {"chain": ["I", "omni-z"]}}"#, "2").unwrap_err(),
        "goal.question.chain[1]: no module is called 'omni-z': use I, II or a design of the gallery (omni, omni-x, mecanum-30, mecanum-60, differential, omni-3)"
    );
    // The paper's files still read: a chain of I and II is a chain of names.
    let e = builtin("spin-wheels").unwrap();
    let Goal::Question(Question::WheelSpeeds { chain, .. }) = &e.goal else {
        unreachable!()
    };
    assert!(chain.iter().all(|m| m == "I" || m == "II"), "{chain:?}");
}

#[test]
fn omni_wheels_that_drive_no_sideways_motion_did_not_answer_the_order_question() {
    let e = builtin("order-matters").unwrap();
    assert_eq!(
        reasons(&e, r#"["omni", "omni"]"#),
        ["this question is about the order of the paper's modules: write I or II for each"]
    );
    assert!(reasons(&e, r#"["II", "I"]"#).is_empty());
}

#[test]
fn a_conventional_wheel_cannot_strafe_and_each_wrong_reason_gets_its_misconception() {
    let e = builtin("no-strafe").unwrap();
    let Goal::Question(Question::Choice { choices }) = &e.goal else {
        unreachable!()
    };
    for (i, c) in choices.iter().enumerate() {
        let r = reasons(&e, &(i + 1).to_string());
        if c.right {
            assert!(r.is_empty());
        } else {
            assert_eq!(r, std::slice::from_ref(&c.feedback));
        }
    }
    let weak = choices
        .iter()
        .position(|c| c.text.contains("too weak"))
        .unwrap();
    assert!(reasons(&e, &(weak + 1).to_string())[0].contains("whatever the motors' torque"));
}

/// A teacher's exercise on the multibody model: the pair strafes 400 mm on the
/// prototype's open-loop motors. The kinematic duration falls short there (the loaded
/// wheels turn slower than told), which a kinematic run would not show.
const MULTIBODY_STRAFE: &str = r#"{
  "version": 1,
  "id": "multibody-strafe",
  "level": 3,
  "title": "Strafe on open-loop motors",
  "concept": "In the multibody model each wheel's motor is driven open loop: loaded, it turns slower than told.",
  "task": "Strafe the pair 400 mm to its left in the multibody model and bring it to rest there, within 15 mm.",
  "start": {"chain": ["I", "II"], "floor": {"model": "multibody"}},
  "allowed": {"max_segments": 4},
  "goal": {"reach": {"pose": {"x": 0, "y": 400, "theta": 0}, "position": 15, "heading_deg": 5}},
  "hints": ["Try the kinematic duration and measure how far it falls short."],
  "explanation": "The open-loop motors fall short by a steady fraction: scale the duration by it.",
  "solution": {"routine": [{"twist": {"vx": 0, "vy": 60, "omega": 0}, "duration": 7.2}]},
  "wrong": [{"routine": [{"twist": {"vx": 0, "vy": 60, "omega": 0}, "duration": 6.6667}]}]
}"#;

#[test]
fn an_exercise_may_choose_the_multibody_model_and_its_attempts_are_judged_in_it() {
    let e = Exercise::from_json(MULTIBODY_STRAFE).unwrap();
    assert_eq!(e.model(), omnimod_sim::Model::Multibody);
    let right = check(&e, &e.solution);
    assert!(right.passed, "{:?} at {:?}", right.reasons, right.end_pose);
    // The kinematic duration: exact in the kinematic model, short in the multibody one.
    let naive = &e.wrong[0];
    let v = check(&e, naive);
    assert!(
        !v.passed,
        "the kinematic duration passed at {:?}",
        v.end_pose
    );
    let short = 400.0 - v.end_pose.unwrap().y;
    assert!(short > 15.0, "{short} mm short");
    let scenario = e.scenario(naive).unwrap();
    let kinematic =
        omnimod_sim::run_floor(&scenario, omnimod_sim::Model::Kinematic, |_, _| {}).unwrap();
    assert!(
        (kinematic.end_pose.y - 400.0).abs() < 1.0,
        "the kinematic model reaches {}",
        kinematic.end_pose.y
    );
}
