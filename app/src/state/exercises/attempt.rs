//! The student's attempt as the checker reads it: the routine built in the app's
//! table, the docking events and the typed answer; and back, for "Show answer".

use omnimod_sim::exercise::Answer;
use omnimod_sim::{Attempt, Command, Exercise, ScenarioError, Segment};
use serde_json::{Value, json};

use super::events::EventRow;

/// A segment in a scenario file's form: `{"twist": {...}, "duration": s}` or
/// `{"wheels": [...], "duration": s}` (the app's own `Segment` serialises differently).
pub fn segment_json(segment: &Segment) -> Value {
    match &segment.command {
        Command::Twist(t) => json!({
            "twist": {"vx": t.vx, "vy": t.vy, "omega": t.omega},
            "duration": segment.duration,
        }),
        Command::Wheels(w) => json!({"wheels": w, "duration": segment.duration}),
    }
}

/// The attempt the checker simulates.
pub fn attempt(routine: &[Segment], events: &[EventRow], answer: Option<Answer>) -> Attempt {
    Attempt {
        routine: routine.iter().map(segment_json).collect(),
        events: events.iter().map(EventRow::to_json).collect(),
        answer,
    }
}

/// The reference solution's routine as the app's segments, and its events as rows.
pub fn solution(exercise: &Exercise) -> Result<(Vec<Segment>, Vec<EventRow>), ScenarioError> {
    let scenario = exercise.scenario(&exercise.solution)?;
    let events = exercise
        .solution
        .events
        .iter()
        .filter_map(EventRow::from_json)
        .collect();
    Ok((scenario.routine, events))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use omnimod_sim::exercise::{builtin, builtins, check};
    use omnimod_sim::{PAPER_SEGMENT_S, Preset, Twist};

    use super::*;

    #[test]
    fn the_apps_routine_becomes_the_files_segments() {
        let routine = vec![
            Segment {
                command: Command::Twist(Twist::new(100.0, -20.5, 0.25)),
                duration: 4.0,
            },
            Segment {
                command: Command::Wheels(vec![1.0, -1.0]),
                duration: 0.5,
            },
        ];
        let a = attempt(&routine, &[], None);
        assert_eq!(
            a.routine[0],
            json!({"twist": {"vx": 100.0, "vy": -20.5, "omega": 0.25}, "duration": 4.0})
        );
        assert_eq!(
            a.routine[1],
            json!({"wheels": [1.0, -1.0], "duration": 0.5})
        );
        // What the checker's scenario makes of it is the same routine.
        let lone = builtin("lone-drive").unwrap();
        assert_eq!(lone.scenario(&a).unwrap().routine, routine);
    }

    #[test]
    fn a_papers_routine_round_trips_through_an_attempt() {
        let routine = Preset::Paper2.routine(PAPER_SEGMENT_S);
        let order = builtin("order-matters").unwrap();
        let a = attempt(&routine, &[], None);
        assert_eq!(order.scenario(&a).unwrap().routine, routine);
    }

    #[test]
    fn every_solution_comes_back_as_segments_and_events_that_pass() {
        for e in builtins() {
            let (routine, events) = solution(&e).unwrap();
            assert_eq!(routine.len(), e.solution.routine.len(), "{}", e.id);
            assert_eq!(events.len(), e.solution.events.len(), "{}", e.id);
            if matches!(e.goal, omnimod_sim::exercise::Goal::Reach(_)) {
                let verdict = check(&e, &attempt(&routine, &events, None));
                assert!(verdict.passed, "{}: {:?}", e.id, verdict.reasons);
                assert_eq!(verdict.stars, 3, "{}", e.id);
            }
        }
    }
}
