//! The checker: simulates an attempt with the floor, or computes a question's answer
//! from the model, and says in words what is wrong.

use serde::Serialize;
use serde_json::Value;

use super::{Answer, Attempt, Exercise, Goal, Question, Reach, invalid};
use crate::chain::{Chain, MAX_MODULES};
use crate::compare::{compare, run_floor};
use crate::kinematics::Kinematics;
use crate::motor::MotorLimit;
use crate::scenario::{Scenario, ScenarioError};
use crate::twist::Pose;

/// The checker's judgement of one attempt.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Verdict {
    /// Whether the attempt meets the goal.
    pub passed: bool,
    /// 0 when failed; 3 for a solution as short as the reference, 2 up to twice as long, else 1.
    pub stars: u8,
    /// What is wrong (or, when passed, empty), one sentence each.
    pub reasons: Vec<String>,
    /// Where the robot of module 0 ended, for a driving goal.
    pub end_pose: Option<Pose>,
}

fn fail(reasons: Vec<String>) -> Verdict {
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
            match judge(q, answer) {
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

fn check_reach(exercise: &Exercise, reach: &Reach, attempt: &Attempt) -> Verdict {
    let allowed = exercise.allowed;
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
    if !allowed.docking && !attempt.events.is_empty() {
        rules.push("this exercise allows no docking events".to_owned());
    }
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
    let start = scenario.start_pose.theta;
    let mut strayed = 0.0_f64;
    let mut modules = 0;
    let run = run_floor(&scenario, scenario.floor.model, |s, floor| {
        strayed = strayed.max((s.pose.theta - start).abs());
        modules = floor.robot_of(0).map_or(0, |r| r.modules().len());
    });
    let run = match run {
        Ok(r) => r,
        Err(e) => return fail(vec![format!("the attempt cannot run: {e}")]),
    };
    let end = run.end_pose;
    let miss = (end.position() - reach.pose.position()).length();
    if miss > reach.position {
        reasons.push(format!(
            "ended {miss:.0} mm from the target: at ({:.0}, {:.0}) mm instead of ({:.0}, {:.0}) mm (at most {} mm off)",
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
        && strayed.to_degrees() > keep
    {
        reasons.push(format!(
            "the heading changed by {:.0} deg on the way; it must stay within {keep} deg",
            strayed.to_degrees()
        ));
    }
    if let Some(want) = reach.modules
        && modules != want
    {
        reasons.push(format!(
            "the robot ended with {modules} module{}; it must be docked into {want}",
            if modules == 1 { "" } else { "s" }
        ));
    }
    let passed = reasons.is_empty();
    if !passed {
        for e in run.events.iter().filter(|e| !e.ok) {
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

fn wrap(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    (a + PI).rem_euclid(TAU) - PI
}

fn chain(types: &[crate::ModuleType]) -> Result<Chain, String> {
    Chain::with_types(types).map_err(|e| e.to_string())
}

fn number(answer: &Answer) -> Result<f64, String> {
    match answer {
        Answer::Number(v) if v.is_finite() => Ok(*v),
        Answer::Numbers(v) if v.len() == 1 && v[0].is_finite() => Ok(v[0]),
        _ => Err("the answer must be one number".to_owned()),
    }
}

fn numbers(answer: &Answer, n: usize) -> Result<Vec<f64>, String> {
    let v = match answer {
        Answer::Numbers(v) => v.clone(),
        Answer::Number(v) => vec![*v],
        Answer::Chain(_) => return Err(format!("the answer must be {n} numbers")),
    };
    if v.len() != n || v.iter().any(|x| !x.is_finite()) {
        return Err(format!("the answer must be {n} numbers, got {}", v.len()));
    }
    Ok(v)
}

const NO_LIMIT: MotorLimit = MotorLimit {
    max_rpm: 30.0,
    enforce: false,
};

/// Whether `answer` is right; if not, what is wrong with it.
fn judge(q: &Question, answer: &Answer) -> Result<(), String> {
    match q {
        Question::Rank { chain: types } => {
            let want = Kinematics::new(chain(types)?).mobility().rank;
            let got = number(answer)?;
            if (got - want as f64).abs() < 1e-9 {
                Ok(())
            } else {
                Err(format!(
                    "the rank is not {got}: count the independent rows of J"
                ))
            }
        }
        Question::FreePoint { module } => {
            let want = chain(&[*module])?
                .free_rotation_point()
                .map_or(0.0, |q| q.x);
            let got = number(answer)?;
            if (got - want).abs() <= 1.0 {
                Ok(())
            } else {
                Err(format!(
                    "Q is not at x = {got} mm: it is where the two rollers' axle lines cross"
                ))
            }
        }
        Question::WheelSpeeds {
            chain: types,
            twist,
            tolerance,
        } => {
            let kin = Kinematics::new(chain(types)?);
            let want = kin
                .inverse(*twist, &NO_LIMIT)
                .map_err(|e| e.to_string())?
                .wheel_speeds;
            let got = numbers(answer, want.len())?;
            let worst = got
                .iter()
                .zip(&want)
                .enumerate()
                .map(|(i, (g, w))| (i, (g - w).abs()))
                .max_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap_or((0, 0.0));
            if worst.1 <= *tolerance {
                Ok(())
            } else {
                Err(format!(
                    "wheel {} is {:.2} rad/s off; each must be within {tolerance}",
                    worst.0 + 1,
                    worst.1
                ))
            }
        }
        Question::FightingWheels { chain: types } => {
            let kin = Kinematics::new(chain(types)?);
            let got = numbers(answer, kin.chain().wheel_count())?;
            let size = got.iter().map(|v| v * v).sum::<f64>().sqrt();
            if size < 1.0 {
                return Err(format!(
                    "those speeds are {size:.2} rad/s in all: turn the wheels at least 1 rad/s"
                ));
            }
            let t = kin.forward(&got).map_err(|e| e.to_string())?.twist;
            let moves = (t.vx * t.vx + t.vy * t.vy).sqrt();
            if moves > 1.0 || t.omega.abs() > 0.01 {
                Err(format!(
                    "those speeds move the robot ({:.1} mm/s, {:.3} rad/s): find speeds in null(J^T)",
                    moves, t.omega
                ))
            } else {
                Ok(())
            }
        }
        Question::NotHolonomic { modules } => {
            let Answer::Chain(types) = answer else {
                return Err("the answer must be a chain of module types".to_owned());
            };
            if types.len() != *modules {
                return Err(format!("give {modules} modules, not {}", types.len()));
            }
            let m = Kinematics::new(chain(types)?).mobility();
            if m.holonomic() {
                Err("that chain is holonomic (rank 3): try another order".to_owned())
            } else {
                Ok(())
            }
        }
        Question::Icr {
            chain: types,
            point,
            tolerance,
        } => {
            let kin = Kinematics::new(chain(types)?);
            let v = numbers(answer, 3)?;
            let twist = crate::Twist::new(v[0], v[1], v[2]);
            if twist.omega.abs() < 0.05 {
                return Err("turn at least 0.05 rad/s, or the centre is at infinity".to_owned());
            }
            let (done, _) = kin.achieved(twist, &NO_LIMIT).map_err(|e| e.to_string())?;
            let Some(c) = done.rotation_centre() else {
                return Err("that twist does not turn the robot".to_owned());
            };
            let off = (c - glam::DVec2::from(*point)).length();
            if off <= *tolerance {
                Ok(())
            } else {
                Err(format!(
                    "the robot turns about ({:.0}, {:.0}) mm, {off:.0} mm from the point",
                    c.x, c.y
                ))
            }
        }
        Question::BacklashWorse {
            backlash_deg,
            modules,
        } => {
            let theta = |n: usize| -> Result<f64, String> {
                let mut s = Scenario::preset(crate::Preset::Paper4, crate::PAPER_SEGMENT_S);
                s.chain = Chain::paper(n);
                s.floor.contact.backlash = *backlash_deg;
                Ok(compare(&s, |_, _| {})
                    .map_err(|e| e.to_string())?
                    .rmse
                    .theta)
            };
            let (a, b) = (theta(modules[0])?, theta(modules[1])?);
            let worse = if a > b { modules[0] } else { modules[1] };
            let got = number(answer)?;
            if (got - worse as f64).abs() < 1e-9 {
                Ok(())
            } else {
                Err(format!(
                    "not {got}: the model gives {:.3} rad for {} modules and {:.3} rad for {}",
                    a, modules[0], b, modules[1]
                ))
            }
        }
        Question::Rmse {
            preset,
            quantity,
            tolerance,
        } => {
            let want = rmse_of(*preset, quantity)?;
            let got = number(answer)?;
            if (got - want).abs() <= tolerance * want.abs() {
                Ok(())
            } else {
                Err(format!(
                    "{got} is more than {:.0}% from the model's RMSE: run the comparison and read the table",
                    100.0 * tolerance
                ))
            }
        }
    }
}

fn rmse_of(preset: crate::Preset, quantity: &str) -> Result<f64, String> {
    let r = compare(&Scenario::preset(preset, crate::PAPER_SEGMENT_S), |_, _| {})
        .map_err(|e| e.to_string())?
        .rmse;
    r.by_name(quantity)
        .ok_or_else(|| format!("unknown quantity '{quantity}'"))
}

/// A goal's numbers must make sense before anyone is judged against them.
pub(super) fn validate_goal(e: &Exercise) -> Result<(), ScenarioError> {
    let positive = |field: &str, v: f64, max: f64| {
        if v.is_finite() && v > 0.0 && v <= max {
            Ok(())
        } else {
            Err(invalid(
                format!("goal.{field}"),
                format!("must be more than 0 and at most {max}, got {v}"),
            ))
        }
    };
    let types = |field: &str, t: &[crate::ModuleType]| {
        if t.is_empty() || t.len() > MAX_MODULES {
            Err(invalid(
                format!("goal.{field}"),
                format!("must have 1 to {MAX_MODULES} modules"),
            ))
        } else {
            Ok(())
        }
    };
    match &e.goal {
        Goal::Reach(r) => {
            if !r.pose.is_finite() || r.pose.position().length() > crate::limits::POSITION {
                return Err(invalid(
                    "goal.reach.pose",
                    "must be a finite pose on the floor",
                ));
            }
            positive("reach.position", r.position, 1e4)?;
            positive("reach.heading_deg", r.heading_deg, 360.0)?;
            if let Some(k) = r.keep_heading_deg {
                positive("reach.keep_heading_deg", k, 360.0)?;
            }
            if let Some(t) = r.time_limit {
                positive("reach.time_limit", t, crate::limits::ROUTINE_S)?;
            }
            if let Some(m) = r.modules
                && !(1..=MAX_MODULES).contains(&m)
            {
                return Err(invalid(
                    "goal.reach.modules",
                    format!("must be 1 to {MAX_MODULES}"),
                ));
            }
        }
        Goal::Question(q) => match q {
            Question::Rank { chain } | Question::FightingWheels { chain } => {
                types("question.chain", chain)?;
            }
            Question::FreePoint { .. } => {}
            Question::WheelSpeeds {
                chain,
                twist,
                tolerance,
            } => {
                types("question.chain", chain)?;
                positive("question.tolerance", *tolerance, 100.0)?;
                if !twist.is_finite() {
                    return Err(invalid("goal.question.twist", "must be finite"));
                }
            }
            Question::NotHolonomic { modules } => {
                if !(1..=MAX_MODULES).contains(modules) {
                    return Err(invalid(
                        "goal.question.modules",
                        format!("must be 1 to {MAX_MODULES}"),
                    ));
                }
            }
            Question::Icr {
                chain,
                point,
                tolerance,
            } => {
                types("question.chain", chain)?;
                positive("question.tolerance", *tolerance, 1e4)?;
                if !point.iter().all(|v| v.is_finite() && v.abs() < 1e6) {
                    return Err(invalid("goal.question.point", "must be finite"));
                }
            }
            Question::BacklashWorse {
                backlash_deg,
                modules,
            } => {
                if !(backlash_deg.is_finite() && (0.0..=10.0).contains(backlash_deg)) {
                    return Err(invalid("goal.question.backlash_deg", "must be 0 to 10 deg"));
                }
                if modules.iter().any(|m| !(2..=8).contains(m)) || modules[0] == modules[1] {
                    return Err(invalid(
                        "goal.question.modules",
                        "two different chains of 2 to 8 modules",
                    ));
                }
            }
            Question::Rmse {
                quantity,
                tolerance,
                ..
            } => {
                if !crate::Rmse::NAMES.contains(&quantity.as_str()) {
                    return Err(invalid(
                        "goal.question.quantity",
                        "one of x, y, theta, vx, vy, omega",
                    ));
                }
                positive("question.tolerance", *tolerance, 1.0)?;
            }
        },
    }
    Ok(())
}
