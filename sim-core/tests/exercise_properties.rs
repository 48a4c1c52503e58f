//! Random attempts never pass an exercise whose goal they did not meet: each pass
//! the checker gives is re-judged here from the model directly.
#![allow(clippy::unwrap_used)]

use omnimod_sim::exercise::{Answer, Goal, Question, builtin, check};
use omnimod_sim::{Attempt, Chain, Kinematics, ModuleType, run_floor};
use proptest::prelude::*;
use serde_json::json;

fn segment() -> impl Strategy<Value = serde_json::Value> {
    (-120.0..120.0_f64, -120.0..120.0_f64, -1.5..1.5_f64, 0.1..6.0_f64).prop_map(|(vx, vy, w, d)| {
        json!({"twist": {"vx": vx.round(), "vy": vy.round(), "omega": (w * 10.0).round() / 10.0}, "duration": (d * 10.0).round() / 10.0})
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, .. ProptestConfig::default() })]

    #[test]
    fn a_random_routine_passes_only_where_the_robot_comes_to_rest_at_the_target(
        id in prop::sample::select(vec!["lone-drive", "parallel-park", "motor-limit", "fastest-way", "tight-slot"]),
        routine in prop::collection::vec(segment(), 1..4),
    ) {
        let e = builtin(id).unwrap();
        let attempt = Attempt { routine: routine.clone(), ..Attempt::default() };
        let v = check(&e, &attempt);
        if v.passed {
            let Goal::Reach(reach) = &e.goal else { unreachable!() };
            // The kinematic model stops at once: a second of standing still is rest.
            let mut still = routine.clone();
            still.push(json!({"twist": {"vx": 0, "vy": 0, "omega": 0}, "duration": 1}));
            let s = e.scenario(&Attempt { routine: still, ..Attempt::default() }).unwrap();
            let run = run_floor(&s, s.floor.model, |_, _| {}).unwrap();
            let miss = (run.end_pose.position() - reach.pose.position()).length();
            prop_assert!(miss <= reach.position, "{id}: passed {miss} mm off");
            prop_assert!(run.events.iter().all(|e| e.wall.is_none()), "{id}: passed touching a wall");
            prop_assert!(routine.len() <= e.allowed.max_segments);
        }
    }

    #[test]
    fn a_random_answer_passes_only_when_the_model_agrees(
        rank in prop::sample::select(vec![0.0, 1.0, 2.0, 3.0, 4.0, 1.5, 2.5, 1.999, 2.001]),
        pick in 1..5_u32,
        wheels in prop::collection::vec(-6.0..6.0_f64, 4),
    ) {
        let e = builtin("lone-rank").unwrap();
        let v = check(&e, &Attempt { answer: Some(Answer::Number(rank)), ..Attempt::default() });
        prop_assert_eq!(v.passed, (rank - 2.0_f64).abs() < 1e-12);
        let e = builtin("lone-underactuated").unwrap();
        let v = check(&e, &Attempt { answer: Some(Answer::Number(f64::from(pick))), ..Attempt::default() });
        let Goal::Question(Question::Choice { choices }) = &e.goal else { unreachable!() };
        prop_assert_eq!(v.passed, choices[pick as usize - 1].right);
        let e = builtin("spin-wheels").unwrap();
        let v = check(&e, &Attempt { answer: Some(Answer::Numbers(wheels.clone())), ..Attempt::default() });
        if v.passed {
            let Goal::Question(Question::WheelSpeeds { chain, twist, tolerance }) = &e.goal else { unreachable!() };
            let types: Vec<_> = chain.iter().map(|n| ModuleType::parse(n).unwrap()).collect();
            let want = Kinematics::new(Chain::with_types(&types).unwrap()).jacobian().apply(twist.to_vec());
            prop_assert!(want.iter().zip(&wheels).all(|(a, b)| (a - b).abs() <= *tolerance));
        }
        let e = builtin("fighting-wheels").unwrap();
        let v = check(&e, &Attempt { answer: Some(Answer::Numbers(wheels.clone())), ..Attempt::default() });
        if v.passed {
            let t = Kinematics::new(e.start_scenario().unwrap().chain).forward(&wheels).unwrap().twist;
            let size = wheels.iter().map(|w| w * w).sum::<f64>().sqrt();
            // Within 2 deg of null(J^T): the twist is at most sin(2 deg) of what the speeds could give.
            prop_assert!(t.vx.hypot(t.vy) <= 0.035 * size * 27.3 + 1e-9, "{:?}", t);
        }
    }
}
