//! The checker: simulates an attempt with the floor, or computes a question's answer
//! from the model, and says in words what is wrong.
//!
//! A driving goal is judged with the robot at rest: after the routine the wheels are
//! told to stop and the floor runs on until the robot has been still for
//! `REST_HOLD_S`, so a robot still sliding at the end is judged where it stops.

use serde::Serialize;
use serde_json::Value;

use super::{Attempt, Exercise, Goal, Reach};
use crate::compare::Runner;
use crate::kinematics::Kinematics;
use crate::routine::Command;
use crate::scenario::Scenario;
use crate::twist::Pose;

/// The robot must stay at rest this long after the routine before it is judged (s).
pub const REST_HOLD_S: f64 = 0.5;
/// The longest the floor runs on after the routine waiting for the robot to rest (s).
pub const SETTLE_S: f64 = 10.0;
/// Points this far from R (mm) count in the robot's speed at rest: a turn of
/// 0.02 rad/s moves them 2 mm/s.
const REST_ARM_MM: f64 = 100.0;

/// The checker's judgement of one attempt.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Verdict {
    /// Whether the attempt meets the goal.
    pub passed: bool,
    /// 0 when failed; for a pass on the first try without hints, 3 for a solution
    /// as short as the reference, 2 up to twice as long, else 1 (see `stars`).
    pub stars: u8,
    /// What is wrong (or, when passed, empty), one sentence each.
    pub reasons: Vec<String>,
    /// Where the robot of module 0 came to rest, for a driving goal.
    pub end_pose: Option<Pose>,
}

pub(super) fn fail(reasons: Vec<String>) -> Verdict {
    Verdict {
        passed: false,
        stars: 0,
        reasons,
        end_pose: None,
    }
}

/// Checks `attempt` against `exercise`. Never panics; a malformed attempt fails with the reason.
#[must_use]
pub fn check(exercise: &Exercise, attempt: &Attempt) -> Verdict {
    match &exercise.goal {
        Goal::Reach(reach) => check_reach(exercise, reach, attempt),
        Goal::Question(q) => {
            let Some(answer) = &attempt.answer else {
                return fail(vec!["no answer was given".to_owned()]);
            };
            match super::judge::judge(exercise, q, answer) {
                Ok(()) => Verdict {
                    passed: true,
                    stars: 3,
                    reasons: Vec::new(),
                    end_pose: None,
                },
                Err(why) => fail(vec![why]),
            }
        }
    }
}

fn uses(segment: &Value, key: &str) -> bool {
    segment.get(key).is_some()
}

fn event_kind(event: &Value) -> Option<&str> {
    ["dock", "undock", "auto_dock"]
        .into_iter()
        .find(|k| event.get(*k).is_some())
}

/// What the attempt uses that the exercise does not allow, one sentence each.
fn broken_rules(exercise: &Exercise, attempt: &Attempt) -> Vec<String> {
    let allowed = &exercise.allowed;
    let mut rules = Vec::new();
    if attempt.routine.len() > allowed.max_segments {
        rules.push(format!(
            "the routine has {} segments; this exercise allows {}",
            attempt.routine.len(),
            allowed.max_segments
        ));
    }
    if !allowed.twist && attempt.routine.iter().any(|s| uses(s, "twist")) {
        rules.push("this exercise allows wheel-speed segments only, not twists".to_owned());
    }
    if !allowed.wheels && attempt.routine.iter().any(|s| uses(s, "wheels")) {
        rules.push("this exercise allows twist segments only, not wheel speeds".to_owned());
    }
    let kinds: Vec<&str> = attempt.events.iter().filter_map(event_kind).collect();
    let docking = kinds.iter().any(|k| *k != "auto_dock");
    let auto = kinds.contains(&"auto_dock");
    if !allowed.docking && !allowed.auto_dock && !attempt.events.is_empty() {
        rules.push("this exercise allows no docking events".to_owned());
    } else {
        if docking && !allowed.docking {
            rules.push("this exercise allows no couple or uncouple events".to_owned());
        }
        if auto && !allowed.auto_dock {
            rules.push(
                "this exercise allows no auto-dock: line the robots up with your routine"
                    .to_owned(),
            );
        }
    }
    let duration: f64 = attempt
        .routine
        .iter()
        .filter_map(|s| s.get("duration")?.as_f64())
        .sum();
    let limit = exercise.time_limit();
    if !duration.is_finite() || duration > limit + 1e-9 {
        rules.push(format!(
            "the routine lasts {} s; this exercise simulates at most {limit:.0} s",
            crate::text::short_number(duration)
        ));
    }
    rules
}

fn check_reach(exercise: &Exercise, reach: &Reach, attempt: &Attempt) -> Verdict {
    let rules = broken_rules(exercise, attempt);
    if !rules.is_empty() {
        return fail(rules);
    }
    let scenario = match exercise.scenario(attempt) {
        Ok(s) => s,
        Err(e) => return fail(vec![format!("the attempt cannot run: {e}")]),
    };
    let mut reasons = Vec::new();
    if let Some(limit) = reach.time_limit
        && scenario.duration() > limit + 1e-9
    {
        reasons.push(format!(
            "the routine lasts {:.1} s; at most {limit} s",
            scenario.duration()
        ));
    }
    let outcome = match simulate(&scenario, reach.rest_speed) {
        Ok(o) => o,
        Err(e) => return fail(vec![format!("the attempt cannot run: {e}")]),
    };
    let end = outcome.end;
    if let Some(moving) = outcome.still_moving {
        reasons.push(format!(
            "the robot was still moving at {moving:.0} mm/s {SETTLE_S:.0} s after the routine ended; it must come to rest"
        ));
    }
    let miss = (end.position() - reach.pose.position()).length();
    if miss > reach.position {
        reasons.push(format!(
            "came to rest {miss:.0} mm from the target: at ({:.0}, {:.0}) mm instead of ({:.0}, {:.0}) mm (at most {} mm off)",
            end.x, end.y, reach.pose.x, reach.pose.y, reach.position
        ));
    }
    let heading = wrap(end.theta - reach.pose.theta).to_degrees();
    if heading.abs() > reach.heading_deg {
        reasons.push(format!(
            "heading is {:.0} deg {} the target's (at most {} deg off)",
            heading.abs(),
            if heading > 0.0 { "left of" } else { "right of" },
            reach.heading_deg
        ));
    }
    if let Some(keep) = reach.keep_heading_deg
        && outcome.strayed.to_degrees() > keep
    {
        reasons.push(format!(
            "the heading changed by {:.0} deg on the way; it must stay within {keep} deg",
            outcome.strayed.to_degrees()
        ));
    }
    if let Some(want) = reach.modules
        && outcome.modules != want
    {
        reasons.push(format!(
            "the robot ended with {} module{}; it must be docked into {want}",
            outcome.modules,
            if outcome.modules == 1 { "" } else { "s" }
        ));
    }
    for hit in &outcome.walls {
        reasons.push(hit.clone());
    }
    let passed = reasons.is_empty();
    if !passed {
        for e in outcome.events.iter().filter(|e| !e.ok) {
            reasons.push(format!(
                "{} at {:.1} s was refused: {}",
                e.kind, e.t, e.message
            ));
        }
        reasons.extend(saturation(&scenario));
    }
    let ours = attempt.routine.len().max(1);
    let reference = exercise.solution.routine.len().max(1);
    Verdict {
        passed,
        stars: match passed {
            false => 0,
            true if ours <= reference => 3,
            true if ours <= 2 * reference => 2,
            true => 1,
        },
        reasons,
        end_pose: Some(end),
    }
}

/// What a run came to once the robot rested.
struct Outcome {
    end: Pose,
    /// How far the heading strayed from the start's at most (rad).
    strayed: f64,
    /// The modules of module 0's robot at the end.
    modules: usize,
    /// Its speed when the floor gave up waiting for rest (mm/s), if it never rested.
    still_moving: Option<f64>,
    /// Each touch of a wall, as a sentence.
    walls: Vec<String>,
    events: Vec<crate::floor::FloorEvent>,
}

/// Runs the routine, then stops the wheels and runs on until the robot rests.
fn simulate(scenario: &Scenario, rest_speed: f64) -> Result<Outcome, crate::floor::FloorError> {
    let start = scenario.start_pose.theta;
    let mut strayed = 0.0_f64;
    let mut runner = Runner::new(scenario, scenario.floor.model)?;
    while runner.advance() {
        strayed = strayed.max((runner.sample().pose.theta - start).abs());
    }
    let wheels = runner
        .floor()
        .robot_of(0)
        .map_or(0, |r| r.wheel_speeds().len());
    let dt = runner.dt();
    let stop = Command::Wheels(vec![0.0; wheels]);
    runner.command(stop);
    let mut resting = 0.0;
    let mut waited = 0.0;
    let mut speed = f64::INFINITY;
    while waited < SETTLE_S + 1e-9 {
        let twist = runner.sample().twist;
        speed = twist.vx.hypot(twist.vy) + twist.omega.abs() * REST_ARM_MM;
        if speed <= rest_speed {
            resting += dt;
            if resting >= REST_HOLD_S - 1e-9 {
                break;
            }
        } else {
            resting = 0.0;
        }
        runner.step_by(dt);
        strayed = strayed.max((runner.sample().pose.theta - start).abs());
        waited += dt;
    }
    let floor = runner.floor();
    let walls = floor
        .events()
        .iter()
        .filter(|e| e.kind == crate::floor::FloorEventKind::HitWall)
        .filter_map(|e| {
            let touch = e.wall?;
            Some(format!(
                "the robot touched wall {} at ({:.0}, {:.0}) mm, {:.1} s in",
                touch.wall + 1,
                touch.point.x,
                touch.point.y,
                e.t
            ))
        })
        .collect();
    Ok(Outcome {
        end: runner.sample().pose,
        strayed,
        modules: floor.robot_of(0).map_or(0, |r| r.modules().len()),
        still_moving: (resting < REST_HOLD_S - 1e-9).then_some(speed),
        walls,
        events: floor.events().to_vec(),
    })
}

/// The motor limit's say in a failed attempt: which segments it slowed down.
fn saturation(s: &Scenario) -> Vec<String> {
    let kin = Kinematics::new(s.chain.clone());
    s.routine
        .iter()
        .enumerate()
        .filter_map(|(i, seg)| {
            let m = kin.motion(&seg.command, &s.config.motor_limit).ok()?;
            (m.saturation.scale < 1.0).then(|| {
                format!(
                    "segment {} asks more than the {} rpm motors can turn: it ran at {:.0}% of its speed",
                    i + 1,
                    s.config.motor_limit.max_rpm,
                    100.0 * m.saturation.scale
                )
            })
        })
        .collect()
}

pub(super) fn wrap(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    (a + PI).rem_euclid(TAU) - PI
}
