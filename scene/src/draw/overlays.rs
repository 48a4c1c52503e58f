//! What a lesson needs on top of the robot: velocity arrows, the instantaneous
//! centre of rotation (or a marker that it is at infinity), a lone module's free rotation.

use omnimod_sim::glam::{DQuat, DVec2, DVec3};

use super::{ARROW_SECONDS, Builder, Frame};
use crate::body;
use crate::mesh::Kind;
use crate::paint::colors;
use crate::snapshot::RobotView;
use crate::text::{LabelKind, texts};

pub(super) fn draw(b: &mut Builder<'_>, f: &Frame, robot: &RobotView) {
    let r = f.point(DVec3::new(0.0, 0.0, 0.0));
    let twist = robot.twist;
    let v_world = f.vector(DVec2::new(twist.vx, twist.vy));
    let top = body::TOP + body::DECK + body::SERVO + 12.0;
    // Body velocity, above the robot.
    b.arrow(
        r + DVec3::Z * top,
        v_world * ARROW_SECONDS,
        4.0,
        colors::velocity(),
    );
    // Each wheel centre's velocity over the floor.
    for w in &robot.wheels {
        let paint = if w.over_limit {
            colors::over_limit()
        } else {
            colors::wheel_velocity()
        };
        let at = f.point(DVec3::new(w.position.x, w.position.y, 3.0));
        b.arrow(at, f.vector(w.ground_velocity) * ARROW_SECONDS, 2.5, paint);
    }
    // The instantaneous centre of rotation.
    let moving = v_world.length() > 0.5 || twist.omega.abs() > 1e-3;
    if moving && robot.show_icr {
        match twist.rotation_centre().filter(|_| twist.omega.abs() > 1e-4) {
            Some(c) => {
                let icr = f.point(c.extend(0.0));
                let paint = colors::icr();
                b.push(
                    Kind::Cylinder,
                    icr + DVec3::Z * 1.5,
                    DQuat::IDENTITY,
                    DVec3::new(22.0, 22.0, 3.0),
                    paint,
                );
                b.push(
                    Kind::Cylinder,
                    icr + DVec3::Z * 60.0,
                    DQuat::IDENTITY,
                    DVec3::new(3.0, 3.0, 120.0),
                    paint,
                );
                b.push(
                    Kind::Sphere,
                    icr + DVec3::Z * 124.0,
                    DQuat::IDENTITY,
                    DVec3::splat(8.0),
                    paint,
                );
                b.dashed(
                    icr + DVec3::Z * 2.0,
                    r + DVec3::Z * 2.0,
                    14.0,
                    3.0,
                    paint.unlit(),
                );
                let below = icr - b.up * 45.0 + DVec3::Z;
                b.label(texts::ICR, below, LabelKind::Icr, paint.unlit());
            }
            None => {
                // Pure translation: the centre is at infinity, along the line through R across the motion.
                let across = DVec3::new(-v_world.y, v_world.x, 0.0).normalize_or_zero();
                let paint = colors::icr();
                let reach = 700.0;
                b.dashed(
                    r + DVec3::Z * 2.0 - across * reach,
                    r + DVec3::Z * 2.0 + across * reach,
                    14.0,
                    3.0,
                    paint.unlit(),
                );
                for s in [1.0, -1.0] {
                    b.arrow(
                        r + DVec3::Z * 2.0 + across * (s * reach),
                        across * (s * 60.0),
                        3.0,
                        paint,
                    );
                }
                let along = v_world.normalize_or_zero();
                let label_at = r + across * (reach * 0.55) - along * 60.0 + DVec3::Z;
                b.label(
                    texts::ICR_AT_INFINITY,
                    label_at,
                    LabelKind::Icr,
                    paint.unlit(),
                );
            }
        }
    }
    // A lone module's free motion: a rotation about Q.
    if let Some(q) = robot.free_rotation {
        let qw = f.point(q.extend(0.0));
        let paint = colors::free();
        b.push(
            Kind::Cylinder,
            qw + DVec3::Z * 45.0,
            DQuat::IDENTITY,
            DVec3::new(3.0, 3.0, 90.0),
            paint,
        );
        b.push(
            Kind::Sphere,
            qw + DVec3::Z * 94.0,
            DQuat::IDENTITY,
            DVec3::splat(7.0),
            paint,
        );
        let radius = (r - qw).truncate().length().max(20.0);
        let segments = 48;
        for i in (0..segments).step_by(2) {
            let a0 = std::f64::consts::TAU * f64::from(i) / f64::from(segments);
            let a1 = std::f64::consts::TAU * f64::from(i + 1) / f64::from(segments);
            let p = |a: f64| qw + DVec3::new(a.cos(), a.sin(), 0.0) * radius + DVec3::Z * 2.5;
            b.beam(p(a0), p(a1), 3.0, 1.5, paint.unlit());
        }
        let below = qw - b.up * (radius + 70.0) + DVec3::Z;
        b.label(texts::Q_FREE, below, LabelKind::Free, paint.unlit());
    }
}
