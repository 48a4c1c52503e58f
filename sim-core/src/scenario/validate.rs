//! The file's rules: every value in its range, every count under its cap. Each check
//! names the field it refuses, with its path in the file ("routine[2].duration").

use super::raw::{RawRobot, RawScenario, RawSegment, RawWall};
use super::{MAX_EVENTS, OLDEST_VERSION, SCENARIO_VERSION, ScenarioError};
use crate::chain::{Chain, MAX_MODULES};
use crate::floor::collide::{rectangle, separation};
use crate::floor::params::{CASTER_LIFT, ROLLER_COUNT, ROLLER_RADIUS};
use crate::floor::{ContactParams, DockingParams, Model, MultibodyParams, ParamError, Wall};
use crate::geometry::Geometry;
use crate::latch::Latch;
use crate::limits;
use crate::roller::Rollers;
use crate::routine::Segment;
use crate::twist::Pose;

pub(super) fn invalid(field: impl Into<String>, problem: impl Into<String>) -> ScenarioError {
    ScenarioError::Invalid {
        field: field.into(),
        problem: problem.into(),
    }
}

fn param(section: &str, e: ParamError) -> ScenarioError {
    invalid(
        format!("{section}.{}", e.field),
        format!(
            "must be between {} and {} {}, got {}",
            e.lo,
            e.hi,
            e.unit,
            crate::text::quoted_number(e.value)
        ),
    )
}

pub(super) fn check_version(version: u32) -> Result<(), ScenarioError> {
    if (OLDEST_VERSION..=SCENARIO_VERSION).contains(&version) {
        return Ok(());
    }
    Err(invalid(
        "version",
        format!(
            "this build reads versions {OLDEST_VERSION} to {SCENARIO_VERSION}, the file is version {version}"
        ),
    ))
}

/// `v` within `[-max, max]`, or the message naming `field`.
pub(super) fn symmetric(field: &str, v: f64, max: f64, unit: &str) -> Result<(), ScenarioError> {
    check_range(field, v, -max, max, unit)
}

pub(super) fn check_range(
    field: &str,
    v: f64,
    lo: f64,
    hi: f64,
    unit: &str,
) -> Result<(), ScenarioError> {
    if !v.is_finite() {
        return Err(invalid(
            field,
            format!(
                "must be a finite number, got {}",
                crate::text::quoted_number(v)
            ),
        ));
    }
    if v < lo || v > hi {
        return Err(invalid(
            field,
            format!(
                "must be between {lo} and {hi} {unit}, got {}",
                crate::text::quoted_number(v)
            ),
        ));
    }
    Ok(())
}

/// The version, the main chain, its start and the run's settings.
pub(super) fn header(raw: &RawScenario) -> Result<(), ScenarioError> {
    check_version(raw.version)?;
    let n = raw.chain.len();
    if n == 0 || n > MAX_MODULES {
        return Err(invalid(
            "chain",
            format!("must have 1 to {MAX_MODULES} modules, got {n}"),
        ));
    }
    let g = raw.geometry;
    let (lo, hi) = (*Geometry::RANGE.start(), *Geometry::RANGE.end());
    for (field, v) in [
        ("geometry.r", g.r),
        ("geometry.w", g.w),
        ("geometry.p", g.p),
    ] {
        check_range(field, v, lo, hi, "mm")?;
    }
    let p = raw.start_pose;
    symmetric("start_pose.x", p.x, limits::POSITION, "mm")?;
    symmetric("start_pose.y", p.y, limits::POSITION, "mm")?;
    symmetric("start_pose.theta", p.theta, limits::HEADING, "rad")?;
    raw.motor_limit
        .check()
        .map_err(|e| invalid("motor_limit.max_rpm", e.to_string()))?;
    check_range("dt", raw.dt, limits::DT_MIN, limits::DT_MAX, "s")?;
    let count = raw.routine.len();
    if count > limits::SEGMENTS {
        return Err(invalid(
            "routine",
            format!("has {count} segments; at most {}", limits::SEGMENTS),
        ));
    }
    Ok(())
}

/// One segment's duration and command (`at` is its path, `wheels` the chain's count).
pub(super) fn segment(raw: &RawSegment, at: &str, wheels: usize) -> Result<(), ScenarioError> {
    let duration = format!("{at}.duration");
    check_range(&duration, raw.duration, 0.0, limits::SEGMENT_S, "s")?;
    if raw.duration == 0.0 {
        return Err(invalid(duration, "must be positive, got 0"));
    }
    match (&raw.twist, &raw.wheels) {
        (Some(t), None) => {
            symmetric(&format!("{at}.twist.vx"), t.vx, limits::SPEED, "mm/s")?;
            symmetric(&format!("{at}.twist.vy"), t.vy, limits::SPEED, "mm/s")?;
            symmetric(
                &format!("{at}.twist.omega"),
                t.omega,
                limits::TURN_RATE,
                "rad/s",
            )
        }
        (None, Some(w)) => {
            if w.len() != wheels {
                return Err(invalid(
                    format!("{at}.wheels"),
                    format!("the chain has {wheels} wheels, got {} speeds", w.len()),
                ));
            }
            for (j, v) in w.iter().enumerate() {
                symmetric(
                    &format!("{at}.wheels[{j}]"),
                    *v,
                    limits::WHEEL_SPEED,
                    "rad/s",
                )?;
            }
            Ok(())
        }
        (Some(_), Some(_)) => Err(invalid(at, "give either \"twist\" or \"wheels\", not both")),
        (None, None) => Err(invalid(at, "needs a \"twist\" or \"wheels\" command")),
    }
}

/// The routine's total time and step count; returns the total (s).
pub(super) fn routine(routine: &[Segment], dt: f64) -> Result<f64, ScenarioError> {
    let total: f64 = routine.iter().map(|s| s.duration).sum();
    if total > limits::ROUTINE_S {
        return Err(invalid(
            "routine",
            format!("lasts {total} s; at most {} s", limits::ROUTINE_S),
        ));
    }
    let steps: f64 = routine.iter().map(|s| (s.duration / dt).ceil()).sum();
    if steps > limits::STEPS {
        return Err(invalid(
            "dt",
            format!(
                "{dt} s steps over {total} s make {steps:.0} steps; at most {:.0}",
                limits::STEPS
            ),
        ));
    }
    Ok(total)
}

/// Another robot at path `at`, making `modules` modules on the floor with those before it.
pub(super) fn robot(raw: &RawRobot, at: &str, modules: usize) -> Result<(), ScenarioError> {
    if raw.chain.is_empty() || modules > MAX_MODULES {
        return Err(invalid(
            format!("{at}.chain"),
            format!(
                "the floor holds 1 to {MAX_MODULES} modules in all, this robot makes {modules}"
            ),
        ));
    }
    symmetric(&format!("{at}.pose.x"), raw.pose.x, limits::POSITION, "mm")?;
    symmetric(&format!("{at}.pose.y"), raw.pose.y, limits::POSITION, "mm")?;
    symmetric(
        &format!("{at}.pose.theta"),
        raw.pose.theta,
        limits::HEADING,
        "rad",
    )
}

/// How many events the file holds.
pub(super) fn event_count(count: usize) -> Result<(), ScenarioError> {
    if count > MAX_EVENTS {
        return Err(invalid(
            "events",
            format!("has {count} events; at most {MAX_EVENTS}"),
        ));
    }
    Ok(())
}

/// How many walls the file holds.
pub(super) fn wall_count(count: usize) -> Result<(), ScenarioError> {
    if count > limits::WALLS {
        return Err(invalid(
            "walls",
            format!("has {count} walls; at most {}", limits::WALLS),
        ));
    }
    Ok(())
}

/// A wall's centre, heading and size (`at` is its path).
pub(super) fn wall(raw: &RawWall, at: &str) -> Result<(), ScenarioError> {
    symmetric(&format!("{at}.x"), raw.x, limits::POSITION, "mm")?;
    symmetric(&format!("{at}.y"), raw.y, limits::POSITION, "mm")?;
    symmetric(&format!("{at}.theta"), raw.theta, limits::HEADING, "rad")?;
    for (name, v) in [("length", raw.length), ("width", raw.width)] {
        let field = format!("{at}.{name}");
        check_range(&field, v, 0.0, limits::WALL_SIZE, "mm")?;
        if v == 0.0 {
            return Err(invalid(field, "must be positive, got 0"));
        }
    }
    Ok(())
}

/// No wall overlaps a module's body where the robots start (`starts`: each robot's
/// chain and where its R starts, module 0's first), or the first step would be spent
/// inside it.
pub(super) fn walls_clear(walls: &[Wall], starts: &[(&Chain, Pose)]) -> Result<(), ScenarioError> {
    let mut bodies = Vec::new();
    for (chain, pose) in starts {
        for (k, d) in chain.designs().iter().enumerate() {
            let at = pose.transform_point(glam::DVec2::new(chain.axle_x(k), 0.0));
            bodies.push(rectangle(
                at,
                pose.theta,
                d.body.length / 2.0,
                d.body.width / 2.0,
            ));
        }
    }
    for (i, w) in walls.iter().enumerate() {
        let corners = w.corners();
        let hit = bodies
            .iter()
            .position(|b| separation(&corners, b).is_some_and(|s| s.distance < 0.0));
        if let Some(m) = hit {
            return Err(invalid(
                format!("walls[{i}]"),
                format!("overlaps module {m} at the start"),
            ));
        }
    }
    Ok(())
}

/// An event's time and the modules it names (`modules` on the floor).
pub(super) fn event_module(
    at: &str,
    field: &str,
    m: usize,
    modules: usize,
) -> Result<usize, ScenarioError> {
    if m < modules {
        Ok(m)
    } else {
        Err(invalid(
            format!("{at}.{field}"),
            format!("there are modules 0 to {}, got {m}", modules - 1),
        ))
    }
}

/// The physical parameters, and the contact model's step count over the routine (`total` s).
pub(super) fn physics(
    contact: &ContactParams,
    multibody: &MultibodyParams,
    docking: &DockingParams,
    rollers: &Rollers,
    latch: &Latch,
    model: Model,
    total: f64,
) -> Result<(), ScenarioError> {
    contact.validate().map_err(|e| param("contact", e))?;
    multibody.validate().map_err(|e| param("multibody", e))?;
    docking.validate().map_err(|e| param("docking", e))?;
    if !ROLLER_COUNT.contains(&rollers.count) {
        return Err(invalid(
            "rollers.count",
            format!(
                "must be {} to {} rollers per wheel, got {}",
                ROLLER_COUNT.start(),
                ROLLER_COUNT.end(),
                rollers.count
            ),
        ));
    }
    let (lo, hi) = (*ROLLER_RADIUS.start(), *ROLLER_RADIUS.end());
    check_range("rollers.radius", rollers.radius, lo, hi, "mm")?;
    let (lo, hi) = (*CASTER_LIFT.start(), *CASTER_LIFT.end());
    check_range("latch.lift", latch.lift, lo, hi, "mm")?;
    let l = *latch;
    let d = Latch::default();
    let shape = [
        (l.travel, d.travel),
        (l.ball_radius, d.ball_radius),
        (l.rest_angle, d.rest_angle),
        (l.pivot_x, d.pivot_x),
    ];
    if shape
        .iter()
        .any(|(a, b)| (a - b).abs() > 1e-12 || !a.is_finite())
    {
        return Err(invalid(
            "latch",
            "only the caster lift may be changed; the arm's travel and shape are the prototype's",
        ));
    }
    let (field, dt) = match model {
        Model::Kinematic => return Ok(()),
        Model::Contact => ("contact.dt", contact.dt),
        Model::Multibody => ("multibody.dt", multibody.dt),
    };
    let steps = total / dt;
    if steps > limits::STEPS {
        return Err(invalid(
            field,
            format!(
                "{dt} s steps over {total} s make {steps:.0} steps; at most {:.0}",
                limits::STEPS
            ),
        ));
    }
    Ok(())
}
