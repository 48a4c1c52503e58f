//! "Export as exercise": the current scene and routine become an exercise whose
//! goal is to reach where the routine ends, with the routine as its solution.

use omnimod_sim::exercise::{Allowed, EXERCISE_VERSION, Goal, REST_SPEED, Reach, Start, check};
use omnimod_sim::{Attempt, Exercise, Pose, Scenario, limits, run_floor};
use serde_json::Value;

use super::attempt;

/// How close the student must come to the routine's end: generous enough for a
/// routine rebuilt by hand, tight enough that another path does not pass.
pub const POSITION_MM: f64 = 20.0;
pub const HEADING_DEG: f64 = 5.0;
pub const TASK: &str = "Drive the robot to where this routine ends";

/// The exercise `scenario` makes, titled `title`; or one line saying why it cannot be made.
pub fn exercise(scenario: &Scenario, title: &str) -> Result<Exercise, String> {
    let title = title.trim();
    if title.is_empty() {
        return Err("give the exercise a title".to_owned());
    }
    if scenario.routine.is_empty() {
        return Err("the routine is empty: add segments in the Routine tab first".to_owned());
    }
    let run = run_floor(scenario, scenario.floor.model, |_, _| {})
        .map_err(|e| format!("the routine cannot run: {e}"))?;
    // The checker judges where the robot comes to rest, which in the contact model
    // is a little past where the routine ends: the target is that rest pose.
    let first = written(scenario, title, run.end_pose)?;
    match check(&first, &first.solution).end_pose {
        Some(rest)
            if (rest.position() - run.end_pose.position()).length() > 1e-6
                || (rest.theta - run.end_pose.theta).abs() > 1e-9 =>
        {
            written(scenario, title, rest)
        }
        _ => Ok(first),
    }
}

/// The exercise of `scenario`'s start and routine, with the target `end`.
fn written(scenario: &Scenario, title: &str, end: Pose) -> Result<Exercise, String> {
    let n = scenario.routine.len();
    let solution = Attempt {
        routine: scenario.routine.iter().map(attempt::segment_json).collect(),
        ..Attempt::default()
    };
    let start = Start {
        chain: scenario
            .chain
            .modules()
            .iter()
            .map(|m| m.name().to_owned())
            .collect(),
        pose: scenario.start_pose,
        floor: floor_of(scenario)?,
    };
    let allowed = Allowed {
        max_segments: (2 * n).clamp(10, limits::SEGMENTS),
        ..Allowed::default()
    };
    let goal = Goal::Reach(Reach {
        pose: end,
        position: POSITION_MM,
        heading_deg: HEADING_DEG,
        keep_heading_deg: None,
        time_limit: None,
        modules: None,
        rest_speed: REST_SPEED,
    });
    let exercise = serde_json::json!({
        "version": EXERCISE_VERSION,
        "id": id_of(title),
        "level": 1,
        "title": title,
        "concept": "Plan a routine: predict where a sequence of twists and wheel speeds takes the robot.",
        "task": format!(
            "{TASK}: within {POSITION_MM} mm and {HEADING_DEG} deg of the target pose (x = {:.0} mm, y = {:.0} mm, heading {:.0} deg).",
            end.x,
            end.y,
            end.theta.to_degrees()
        ),
        "start": start,
        "allowed": allowed,
        "goal": goal,
        "explanation": format!(
            "The routine this exercise was made from has {n} segment{} and lasts {:.1} s.",
            if n == 1 { "" } else { "s" },
            scenario.duration()
        ),
        "solution": solution,
    });
    // Through the file's own reader: what is exported is exactly what will load.
    Exercise::from_json(&exercise.to_string()).map_err(|e| format!("cannot export: {e}"))
}

/// The scenario's fields an exercise keeps in `start.floor`: all but those the exercise sets.
fn floor_of(scenario: &Scenario) -> Result<Value, String> {
    let mut v: Value = serde_json::from_str(&scenario.to_json())
        .map_err(|e| format!("cannot export the scene: {e}"))?;
    let Some(map) = v.as_object_mut() else {
        return Err("cannot export the scene".to_owned());
    };
    for key in ["version", "chain", "start_pose", "routine", "events"] {
        map.remove(key);
    }
    Ok(v)
}

/// A file name and link id from the title: "Drive to the door!" is "drive-to-the-door".
pub fn id_of(title: &str) -> String {
    let mut id = String::new();
    for c in title.chars() {
        if c.is_ascii_alphanumeric() {
            id.push(c.to_ascii_lowercase());
        } else if !id.is_empty() && !id.ends_with('-') {
            id.push('-');
        }
        if id.len() >= 60 {
            break;
        }
    }
    let id = id.trim_end_matches('-');
    if id.is_empty() {
        "my-exercise".to_owned()
    } else {
        id.to_owned()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use omnimod_sim::exercise::check;
    use omnimod_sim::{PAPER_SEGMENT_S, Preset};

    use super::*;

    #[test]
    fn the_paper_2_scene_exports_as_an_exercise_its_solution_passes() {
        let scenario = Scenario::preset(Preset::Paper2, PAPER_SEGMENT_S);
        let e = exercise(&scenario, "  Retrace paper-2  ").unwrap();
        assert_eq!(e.id, "retrace-paper-2");
        assert_eq!(e.title, "Retrace paper-2");
        assert!(e.task.starts_with(TASK), "{}", e.task);
        assert!(e.hints.is_empty());
        // The start is the scene the scenario had, with no routine.
        let start = e.scenario(&Attempt::default()).unwrap();
        assert_eq!(start.chain, scenario.chain);
        assert_eq!(start.floor.contact, scenario.floor.contact);
        assert!(start.routine.is_empty());
        // Its own solution passes with 3 stars; doing nothing does not.
        let v = check(&e, &e.solution);
        assert!(v.passed && v.stars == 3, "{v:?}");
        let v = check(&e, &Attempt::default());
        assert!(!v.passed && !v.reasons.is_empty(), "{v:?}");
        // And it round-trips through its file.
        assert_eq!(Exercise::from_json(&e.to_json()).unwrap(), e);
    }

    #[test]
    fn other_robots_and_the_model_go_along() {
        let mut scenario = Scenario::preset(Preset::Paper1, PAPER_SEGMENT_S);
        scenario
            .floor
            .robots
            .push((omnimod_sim::Chain::paper(2), Pose::new(0.0, -600.0, 0.0)));
        scenario.floor.model = omnimod_sim::Model::Contact;
        scenario.routine.truncate(1);
        let e = exercise(&scenario, "Two robots").unwrap();
        let start = e.scenario(&Attempt::default()).unwrap();
        assert_eq!(start.floor.robots, scenario.floor.robots);
        assert_eq!(start.floor.model, omnimod_sim::Model::Contact);
        assert!(check(&e, &e.solution).passed);
        // The target is where the contact model's robot comes to rest, not where the
        // routine stops commanding it.
        let Goal::Reach(reach) = &e.goal else {
            panic!("a driving goal")
        };
        let rest = check(&e, &e.solution).end_pose.unwrap();
        assert!((rest.position() - reach.pose.position()).length() < 1e-6);
    }

    #[test]
    fn an_empty_routine_or_title_is_refused() {
        let mut scenario = Scenario::preset(Preset::Paper2, PAPER_SEGMENT_S);
        assert!(exercise(&scenario, " ").unwrap_err().contains("title"));
        scenario.routine.clear();
        assert!(
            exercise(&scenario, "x")
                .unwrap_err()
                .contains("routine is empty")
        );
    }

    #[test]
    fn ids_are_short_and_plain() {
        assert_eq!(id_of("Drive to the door!"), "drive-to-the-door");
        assert_eq!(id_of("  --  "), "my-exercise");
        assert_eq!(id_of("Ünïcode only ☃"), "n-code-only");
        assert!(id_of(&"ab ".repeat(100)).len() <= 64);
    }
}
