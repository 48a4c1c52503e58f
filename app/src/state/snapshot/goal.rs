//! The picked exercise's target for the scene: a ghost of the robot it asks for at the
//! goal pose, with the checker's tolerances on position and heading.

use omnimod_scene::snapshot::{GoalView, RobotState, RobotView};
use omnimod_sim::exercise::{Goal, Reach};
use omnimod_sim::glam::DVec2;
use omnimod_sim::{Attempt, Chain, Exercise, ModuleKind, Pose, Rollers, Twist, WheelPhases};

use crate::state::{AppState, Tab};

/// A heading tolerance this wide lets any heading pass (the checker wraps to +-180 deg).
const ANY_HEADING_DEG: f64 = 180.0;

impl AppState {
    /// The exercise whose target the scene shows: the one whose start is on the floor,
    /// or, while the Exercises tab is open, the one picked there.
    fn goal_exercise(&self) -> Option<&Exercise> {
        self.exercises
            .active()
            .or_else(|| (self.tab == Tab::Exercises).then(|| self.exercises.selected())?)
    }

    pub(super) fn goal_view(&self, rollers: &Rollers) -> Option<GoalView> {
        goal_view(self.goal_exercise()?, rollers)
    }
}

/// The target of a driving exercise; `None` for a question.
pub fn goal_view(exercise: &Exercise, rollers: &Rollers) -> Option<GoalView> {
    let Goal::Reach(reach) = &exercise.goal else {
        return None;
    };
    let chain = goal_chain(exercise, reach)?;
    let n = chain.wheel_count();
    let ghost = RobotView::new(
        &RobotState {
            chain: &chain,
            pose: reach.pose,
            twist: Twist::ZERO,
            wheel_speeds: &vec![0.0; n],
            over_limit: &vec![false; n],
            phases: &WheelPhases::new(n),
            latch_angles: &[],
        },
        rollers,
    );
    Some(GoalView {
        ghost,
        position: Some(reach.position),
        heading: (reach.heading_deg < ANY_HEADING_DEG).then(|| reach.heading_deg.to_radians()),
    })
}

/// The chain the robot of module 0 must end as: its start chain or, where the goal asks
/// for more modules (docked), that chain with the nearest robots of the start, front to
/// rear along the goal's heading, as docking behind or in front of it would join them.
fn goal_chain(exercise: &Exercise, reach: &Reach) -> Option<Chain> {
    let scenario = exercise.scenario(&Attempt::default()).ok()?;
    let main = scenario.chain;
    let want = reach.modules.unwrap_or(main.len());
    if want <= main.len() {
        return Some(main);
    }
    let start = scenario.start_pose.position();
    let mut others: Vec<&(Chain, Pose)> = scenario.floor.robots.iter().collect();
    others.sort_by(|a, b| {
        let d = |p: &Pose| (p.position() - start).length();
        d(&a.1).total_cmp(&d(&b.1))
    });
    let mut parts = vec![(&main, scenario.start_pose)];
    let mut count = main.len();
    for (chain, pose) in others {
        if count >= want {
            break;
        }
        parts.push((chain, *pose));
        count += chain.len();
    }
    let along = DVec2::from_angle(reach.pose.theta);
    parts.sort_by(|a, b| {
        along
            .dot(b.1.position())
            .total_cmp(&along.dot(a.1.position()))
    });
    let types: Vec<ModuleKind> = parts
        .iter()
        .flat_map(|(c, _)| c.modules().iter().cloned())
        .collect();
    Chain::new(types, main.geometry()).ok()
}

#[cfg(test)]
mod tests {
    use super::*;
    use omnimod_sim::ModuleType::{I, II};

    fn target(id: &str) -> GoalView {
        let Some(exercise) = omnimod_sim::exercise::builtin(id) else {
            panic!("no built-in {id}");
        };
        let Some(goal) = goal_view(&exercise, &Rollers::default()) else {
            panic!("{id} has no target");
        };
        goal
    }

    #[test]
    fn the_target_of_a_docking_exercise_is_the_docked_pair() {
        let lone = target("lone-drive");
        assert_eq!(lone.ghost.modules.len(), 1);
        assert!((lone.ghost.pose.theta - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
        assert_eq!(lone.position, Some(20.0));
        let heading = lone.heading.unwrap_or_default();
        assert!((heading - 5f64.to_radians()).abs() < 1e-12);
        // A lone II docks behind the I in front of it: the ghost is I then II.
        for id in ["dock-alignment", "couple-and-strafe"] {
            let types: Vec<_> = target(id)
                .ghost
                .modules
                .iter()
                .map(|m| m.kind.clone())
                .collect();
            assert_eq!(types, [I, II], "{id}");
        }
        let Some(question) = omnimod_sim::exercise::builtin("lone-rank") else {
            panic!("no lone-rank");
        };
        assert!(goal_view(&question, &Rollers::default()).is_none());
    }
}
