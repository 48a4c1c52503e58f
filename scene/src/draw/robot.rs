//! A module as drawn: chassis, deck and type label, connectors, the latch arm
//! with its caster, and the Mecanum wheels with their rollers.

use omnimod_sim::glam::{DQuat, DVec3};
use omnimod_sim::{Latch, Rollers};

use super::{Builder, Frame};
use crate::body;
use crate::mesh::Kind;
use crate::paint::{Paint, colors};
use crate::snapshot::{ModuleView, RobotView, WheelView};
use crate::text::LabelKind;

pub(super) fn draw(b: &mut Builder<'_>, robot: &RobotView, rollers: &Rollers, latch: &Latch) {
    let f = Frame::new(robot.pose);
    for module in &robot.modules {
        draw_module(b, &f, module, latch);
    }
    for wheel in &robot.wheels {
        draw_wheel(b, &f, wheel, rollers);
    }
    super::overlays::draw(b, &f, robot);
}

fn draw_module(b: &mut Builder<'_>, f: &Frame, m: &ModuleView, latch: &Latch) {
    let ax = m.axle_x;
    let colour = colors::module(m.kind.paper());
    let part =
        |b: &mut Builder<'_>, kind: Kind, centre: DVec3, rot: DQuat, size: DVec3, paint: Paint| {
            b.push(
                kind,
                f.point(centre + DVec3::X * ax),
                f.yaw * rot,
                size,
                paint,
            );
        };
    let id = DQuat::IDENTITY;
    let along_x = DQuat::from_rotation_y(std::f64::consts::FRAC_PI_2);
    // Chassis, deck and the type label on the deck.
    let l = body::HALF_LENGTH * 2.0;
    part(
        b,
        Kind::Box,
        DVec3::new(0.0, 0.0, (body::BOTTOM + body::TOP) / 2.0),
        id,
        DVec3::new(l, body::HALF_WIDTH * 2.0, body::TOP - body::BOTTOM),
        colors::frame(),
    );
    part(
        b,
        Kind::Box,
        DVec3::new(0.0, 0.0, body::TOP + body::DECK / 2.0),
        id,
        DVec3::new(l - 2.0, body::HALF_WIDTH * 2.0 + 6.0, body::DECK),
        colour,
    );
    let deck_top = f.point(DVec3::new(ax + 8.0, 0.0, body::TOP + body::DECK + 0.4));
    b.label_on(
        m.kind.name(),
        deck_top,
        LabelKind::Module,
        colors::label(),
        Some(colors::frame()),
    );
    // Male connector (front): a block and a lead-in cone.
    let front = body::HALF_LENGTH;
    part(
        b,
        Kind::Box,
        DVec3::new(front + body::MALE_BLOCK / 2.0, 0.0, body::CONNECTOR_Z),
        id,
        DVec3::new(body::MALE_BLOCK, 26.0, 18.0),
        colors::metal(),
    );
    part(
        b,
        Kind::Cone,
        DVec3::new(front + body::MALE_BLOCK, 0.0, body::CONNECTOR_Z),
        along_x,
        DVec3::new(8.0, 8.0, body::MALE_CONE),
        colors::metal(),
    );
    // Female connector (rear): a socket with its opening and the two locking holes.
    let rear = -body::HALF_LENGTH;
    part(
        b,
        Kind::Box,
        DVec3::new(rear - body::FEMALE_LIP / 2.0, 0.0, body::CONNECTOR_Z),
        id,
        DVec3::new(body::FEMALE_LIP, 34.0, 26.0),
        colors::metal(),
    );
    part(
        b,
        Kind::Box,
        DVec3::new(rear - body::FEMALE_LIP - 0.2, 0.0, body::CONNECTOR_Z),
        id,
        DVec3::new(0.6, 18.0, 18.0),
        colors::dark().unlit(),
    );
    for side in [1.0, -1.0] {
        part(
            b,
            Kind::Cylinder,
            DVec3::new(rear - 2.0, side * 11.0, body::CONNECTOR_Z + 13.2),
            id,
            DVec3::new(2.5, 2.5, 1.0),
            colors::dark().unlit(),
        );
    }
    draw_latch(b, f, m, latch, colour);
}

/// The latch arm at its servo angle: pivot under the rear of the chassis, caster ball at its end.
fn draw_latch(b: &mut Builder<'_>, f: &Frame, m: &ModuleView, latch: &Latch, colour: Paint) {
    let ax = m.axle_x;
    let pivot = DVec3::new(ax + body::LATCH_PIVOT_X, 0.0, latch.pivot_height());
    let (back, dz) = latch.ball_offset(m.latch_angle);
    let ball = pivot + DVec3::new(-back, 0.0, dz);
    let along_y = DQuat::from_rotation_x(std::f64::consts::FRAC_PI_2);
    // Bracket from the chassis down to the pivot, the pivot shaft, the arm, the ball.
    let top = DVec3::new(pivot.x, 0.0, body::BOTTOM);
    b.beam(f.point(top), f.point(pivot), 10.0, 14.0, colors::frame());
    b.push(
        Kind::Cylinder,
        f.point(pivot),
        f.yaw * along_y,
        DVec3::new(4.0, 4.0, 22.0),
        colors::metal(),
    );
    b.beam(f.point(pivot), f.point(ball), 6.0, 5.0, colour);
    b.push(
        Kind::Sphere,
        f.point(ball),
        f.yaw,
        DVec3::splat(latch.ball_radius),
        colors::metal(),
    );
    // The pin rises with the arm towards the locking holes; it shows how far the latch is.
    let engaged = (m.latch_angle / latch.travel).clamp(0.0, 1.0);
    let pin = DVec3::new(
        ax - body::HALF_LENGTH - 2.0,
        0.0,
        body::CONNECTOR_Z + 6.0 + 8.0 * engaged,
    );
    b.push(
        Kind::Cylinder,
        f.point(pin),
        f.yaw,
        DVec3::new(1.8, 1.8, 10.0),
        colors::hub(),
    );
    // The servo on the deck.
    let servo = DVec3::new(
        ax + body::LATCH_PIVOT_X - 8.0,
        0.0,
        body::TOP + body::DECK + body::SERVO / 2.0,
    );
    b.push(
        Kind::Box,
        f.point(servo),
        f.yaw,
        DVec3::new(22.0, 14.0, body::SERVO),
        colors::dark(),
    );
}

fn draw_wheel(b: &mut Builder<'_>, f: &Frame, w: &WheelView, rollers: &Rollers) {
    let centre = DVec3::new(w.position.x, w.position.y, w.radius);
    // Spin about the body's +y axis: a positive speed rolls a left wheel forward and a right wheel backward.
    // The wheel is drawn with its axle along y: a wheel driving towards -x turns backwards.
    let spin = if w.drive.x >= 0.0 { w.phase } else { -w.phase };
    let wheel_rot = f.yaw * DQuat::from_rotation_y(spin);
    let along_y = DQuat::from_rotation_x(std::f64::consts::FRAC_PI_2);
    let hub_paint = if w.over_limit {
        colors::over_limit()
    } else {
        colors::hub()
    };
    let half = body::WHEEL_WIDTH / 2.0;
    b.push(
        Kind::Hub,
        f.point(centre),
        wheel_rot * along_y,
        DVec3::new(w.radius * 0.5, w.radius * 0.5, body::WHEEL_WIDTH - 6.0),
        hub_paint,
    );
    for side in [1.0, -1.0] {
        b.push(
            Kind::Hub,
            f.point(centre + DVec3::Y * (side * (half - 1.0))),
            wheel_rot * along_y,
            DVec3::new(w.radius * 0.72, w.radius * 0.72, 2.0),
            colors::metal(),
        );
    }
    // Rollers: around the wheel, each with its axle where the ground roller's would be,
    // turned with the wheel, and spun about its own axle by the roller phase.
    let rho = rollers.radius.min(w.radius * 0.45);
    let axle = DVec3::new(w.roller_axis.x, w.roller_axis.y, 0.0);
    let align = DQuat::from_rotation_arc(DVec3::X, axle);
    let own_spin = DQuat::from_rotation_x(w.roller_phase);
    // Long enough to span most of the wheel's width at the rollers' 45 deg.
    let length = (body::WHEEL_WIDTH - 12.0) / axle.y.abs().max(0.5);
    let n = rollers.count.clamp(3, 32);
    for j in 0..n {
        let around = DQuat::from_rotation_y(std::f64::consts::TAU * f64::from(j) / f64::from(n));
        let local = around * DVec3::new(0.0, 0.0, -(w.radius - rho));
        let at = f.point(centre) + wheel_rot * local;
        let rot = wheel_rot * around * align * own_spin;
        b.push(
            Kind::Roller,
            at,
            rot,
            DVec3::new(length, rho, rho),
            colors::roller(),
        );
    }
}
