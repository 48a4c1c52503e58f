//! An exercise's target: a ghost of the robot at the goal pose, drawn as an outline
//! only so it is never taken for the real robot, a circle on the floor of the position
//! tolerance, and a wedge of the heading tolerance either side of the goal's heading.

use std::f64::consts::TAU;

use omnimod_sim::glam::{DVec2, DVec3};

use omnimod_sim::Rollers;

use super::wheel::WheelPlane;
use super::{Builder, Frame};
use crate::body;
use crate::paint::{Paint, colors};
use crate::snapshot::{GoalView, RobotView};
use crate::text::{LabelKind, texts};

/// The wedge's length (mm): long enough that a few degrees open visibly.
const WEDGE: f64 = 300.0;
/// Outline beams' width (mm).
const LINE: f64 = 3.0;
const Z: f64 = 2.4;

pub(super) fn draw(b: &mut Builder<'_>, goal: &GoalView, rollers: &Rollers) {
    let pose = goal.ghost.pose;
    if !pose.is_finite() {
        return;
    }
    let paint = colors::goal().unlit();
    let f = Frame::new(pose);
    let centre = pose.position();
    if let Some(r) = goal.position.filter(|r| r.is_finite() && *r > 0.0) {
        circle(b, centre, r, paint);
    }
    match goal.heading.filter(|h| h.is_finite() && *h >= 0.0) {
        Some(tolerance) => {
            ghost(b, &f, &goal.ghost, rollers, paint);
            wedge(b, centre, pose.theta, tolerance, paint);
        }
        // Any heading will do: a cross marks the position instead of a ghost.
        None => {
            for d in [DVec2::new(1.0, 1.0), DVec2::new(1.0, -1.0)] {
                let d = d.normalize() * 40.0;
                b.beam(
                    (centre - d).extend(Z),
                    (centre + d).extend(Z),
                    LINE,
                    1.0,
                    paint,
                );
            }
        }
    }
    let below = centre.extend(Z) - b.up * 190.0;
    b.label(texts::GOAL, below, LabelKind::Goal, paint);
}

/// A circle of beams on the floor.
fn circle(b: &mut Builder<'_>, centre: DVec2, r: f64, paint: Paint) {
    let segments = 48;
    let at = |i: i32| {
        (centre + DVec2::from_angle(TAU * f64::from(i) / f64::from(segments)) * r).extend(Z)
    };
    for i in 0..segments {
        b.beam(at(i), at(i + 1), LINE, 1.0, paint);
    }
}

/// The goal's heading (dashed), the two limits either side of it and the arc between them.
fn wedge(b: &mut Builder<'_>, centre: DVec2, heading: f64, tolerance: f64, paint: Paint) {
    let tolerance = tolerance.min(std::f64::consts::PI);
    let ray = |a: f64| (centre + DVec2::from_angle(a) * WEDGE).extend(Z);
    let c = centre.extend(Z);
    b.dashed(c, ray(heading), 12.0, LINE, paint);
    for side in [1.0, -1.0] {
        b.beam(c, ray(heading + side * tolerance), LINE, 1.0, paint);
    }
    // About one segment per 3 deg of arc.
    let n = ((2.0 * tolerance / 0.05).ceil() as i32).clamp(1, 120);
    let arc = |i: i32| ray(heading - tolerance + 2.0 * tolerance * f64::from(i) / f64::from(n));
    for i in 0..n {
        b.beam(arc(i), arc(i + 1), LINE, 1.0, paint);
    }
}

/// Each module's chassis as a wire box, its male connector, and each wheel's rim in
/// its plane.
fn ghost(b: &mut Builder<'_>, f: &Frame, robot: &RobotView, rollers: &Rollers, paint: Paint) {
    let (bottom, top) = (body::BOTTOM, body::TOP + body::DECK);
    for m in &robot.modules {
        let chassis = super::robot::chassis(m, rollers);
        let (l, w) = (chassis.half.x, chassis.half.y);
        let ax = m.axle_x;
        let corner = |x: f64, y: f64, z: f64| f.point(DVec3::new(ax + x, y, z));
        for z in [bottom, top] {
            let ring = [(l, w), (-l, w), (-l, -w), (l, -w), (l, w)];
            for pair in ring.windows(2) {
                let ((x0, y0), (x1, y1)) = (pair[0], pair[1]);
                b.beam(corner(x0, y0, z), corner(x1, y1, z), LINE, LINE, paint);
            }
        }
        for (x, y) in [(l, w), (-l, w), (-l, -w), (l, -w)] {
            b.beam(corner(x, y, bottom), corner(x, y, top), LINE, LINE, paint);
        }
        let nose = chassis.front + body::MALE_BLOCK + body::MALE_CONE;
        b.beam(
            corner(chassis.front.min(l), 0.0, body::CONNECTOR_Z),
            corner(nose, 0.0, body::CONNECTOR_Z),
            LINE * 2.0,
            LINE * 2.0,
            paint,
        );
    }
    for wheel in &robot.wheels {
        let segments = 16;
        let along = WheelPlane::of(wheel.drive).along();
        let rim = |i: i32| {
            let (s, c) = (TAU * f64::from(i) / f64::from(segments)).sin_cos();
            let p = wheel.position + along * (c * wheel.radius);
            f.point(DVec3::new(p.x, p.y, wheel.radius + s * wheel.radius))
        };
        for i in 0..segments {
            b.beam(rim(i), rim(i + 1), LINE, LINE, paint);
        }
    }
}

#[cfg(test)]
mod tests {
    use omnimod_sim::{Chain, ModuleType, Pose, Rollers, Twist, WheelPhases};

    use super::*;
    use crate::draw::build;
    use crate::mesh::Kind;
    use crate::snapshot::{RobotState, SceneSnapshot};

    fn goal(position: Option<f64>, heading: Option<f64>) -> GoalView {
        let Ok(chain) = Chain::with_types(&[ModuleType::I, ModuleType::II]) else {
            panic!("chain");
        };
        let ghost = RobotView::new(
            &RobotState {
                chain: &chain,
                pose: Pose::new(400.0, 200.0, 1.0),
                twist: Twist::ZERO,
                wheel_speeds: &[0.0; 4],
                over_limit: &[false; 4],
                phases: &WheelPhases::new(4),
                latch_angles: &[],
            },
            &Rollers::default(),
        );
        GoalView {
            ghost,
            position,
            heading,
        }
    }

    /// The goal-coloured beams of a scene with `goal`, and its labels' texts.
    fn drawn(goal: Option<GoalView>) -> (usize, Vec<String>) {
        let snapshot = SceneSnapshot {
            goal,
            ..SceneSnapshot::default()
        };
        let list = build(&snapshot, DVec3::ZERO, DVec2::X);
        let want = colors::goal().unlit().instance_color();
        let beams = list.by_kind[Kind::Box.index()]
            .iter()
            .filter(|i| i.color.iter().zip(&want).all(|(a, b)| (a - b).abs() < 1e-6))
            .count();
        (beams, list.labels.into_iter().map(|l| l.text).collect())
    }

    #[test]
    fn a_goal_draws_what_it_has_a_ghost_only_with_a_heading() {
        let (none, labels) = drawn(None);
        assert_eq!(none, 0);
        assert!(!labels.iter().any(|l| l == texts::GOAL));
        let (full, labels) = drawn(Some(goal(Some(20.0), Some(0.05))));
        assert!(labels.iter().any(|l| l == texts::GOAL));
        let (position, _) = drawn(Some(goal(Some(20.0), None)));
        let (heading, _) = drawn(Some(goal(None, Some(0.05))));
        // Two modules' wire boxes and connectors, four rims: the ghost.
        let ghost = 2 * (8 + 4 + 1) + 4 * 16;
        assert_eq!(position, 48 + 2, "the circle and a cross, no ghost");
        assert!(heading >= ghost + 3, "ghost and wedge: {heading}");
        assert_eq!(full, heading + 48, "the circle on top: {full}");
    }
}
