//! A module as drawn from its design: chassis (its footprint, clear of the wheels), deck
//! and name, connectors at the design's connector positions, the docking latch with its
//! caster, the wheels in their planes (`wheel.rs`) and the design's castors.

use omnimod_sim::glam::{DQuat, DVec2, DVec3};
use omnimod_sim::{Latch, Rollers};

use super::chassis::Chassis;
use super::{Builder, Frame, wheel};
use crate::body;
use crate::mesh::Kind;
use crate::paint::{Paint, colors};
use crate::snapshot::{ModuleView, RobotView};
use crate::text::LabelKind;

pub(super) fn draw(b: &mut Builder<'_>, robot: &RobotView, rollers: &Rollers, latch: &Latch) {
    let f = Frame::new(robot.pose);
    for module in &robot.modules {
        // The chassis and what is fixed to it tilt about the axle; the wheels stay down.
        let pivot = DVec3::new(module.axle_x, 0.0, axle_height(module));
        draw_module(b, &f.tilted(pivot, &module.tilt), module, rollers, latch);
    }
    for w in &robot.wheels {
        // The paper's modules take the floor's roller count (the physics panel's slider).
        let paper = robot
            .modules
            .get(w.module)
            .is_some_and(|m| m.kind.paper().is_some());
        let count = if paper { rollers.count } else { w.rollers };
        wheel::draw(b, &f, w, count, rollers);
    }
    super::overlays::draw(b, &f, robot);
}

/// The height of module `m`'s axle: its driven wheels' mean radius (the paper's 27.3 mm).
fn axle_height(m: &ModuleView) -> f64 {
    let (sum, n) = m
        .design
        .driven()
        .fold((0.0, 0.0), |(s, n), w| (s + w.radius(), n + 1.0));
    if n > 0.0 { sum / n } else { body::AXLE_Z }
}

/// The chassis of module `m` as drawn.
pub(super) fn chassis(m: &ModuleView, rollers: &Rollers) -> Chassis {
    Chassis::of(&m.design, m.kind.paper().is_some(), rollers)
}

fn draw_module(b: &mut Builder<'_>, f: &Frame, m: &ModuleView, rollers: &Rollers, latch: &Latch) {
    let ax = m.axle_x;
    let colour = colors::module(m.kind.paper());
    let c = chassis(m, rollers);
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
    // Chassis, deck and the module's name on the deck.
    let (l, w) = (c.half.x * 2.0, c.half.y * 2.0);
    part(
        b,
        Kind::Box,
        DVec3::new(0.0, 0.0, (body::BOTTOM + body::TOP) / 2.0),
        id,
        DVec3::new(l, w, body::TOP - body::BOTTOM),
        colors::frame(),
    );
    part(
        b,
        Kind::Box,
        DVec3::new(0.0, 0.0, body::TOP + body::DECK / 2.0),
        id,
        DVec3::new(l - 2.0, w + 6.0, body::DECK),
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
    // Where a connector's face lies off the chassis, a spine carries it, above the wheels.
    for (face, end) in [(c.front, c.half.x), (c.rear, -c.half.x)] {
        if (face.abs() - end.abs()) > 0.5 {
            let z0 = body::CONNECTOR_Z - 8.0;
            part(
                b,
                Kind::Box,
                DVec3::new((face + end) / 2.0, 0.0, (z0 + body::TOP) / 2.0),
                id,
                DVec3::new((face - end).abs() + 2.0, 26.0, body::TOP - z0),
                colors::frame(),
            );
        }
    }
    // Male connector (front): a block and a lead-in cone.
    let front = c.front;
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
    let rear = c.rear;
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
    draw_latch(b, f, m, &c, latch, colour);
    draw_mounts(b, f, m, &c, rollers);
    for p in m.design.castors() {
        wheel::castor(b, f, ax, p, c.half);
    }
}

/// The latch arm at its servo angle: pivot under the rear of the chassis, caster ball at
/// its end, the pin it raises into the socket's locking holes and its servo on the deck.
fn draw_latch(
    b: &mut Builder<'_>,
    f: &Frame,
    m: &ModuleView,
    c: &Chassis,
    latch: &Latch,
    colour: Paint,
) {
    let ax = m.axle_x;
    let pivot_x = c.rear + body::LATCH_PIVOT_INSET;
    let pivot = DVec3::new(ax + pivot_x, 0.0, latch.pivot_height());
    let (back, dz) = latch.ball_offset(m.latch_angle);
    let ball = pivot + DVec3::new(-back, 0.0, dz);
    let along_y = DQuat::from_rotation_x(std::f64::consts::FRAC_PI_2);
    // Bracket from the chassis (or the spine behind it) down to the pivot, the pivot
    // shaft, the arm, the ball.
    let under = if pivot_x >= -c.half.x {
        body::BOTTOM
    } else {
        body::CONNECTOR_Z - 8.0
    };
    let top = DVec3::new(pivot.x, 0.0, under);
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
        ax + c.rear - 2.0,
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
    // The servo on the deck, above the pivot where the deck reaches.
    let servo_x = (pivot_x - 8.0).clamp(-c.half.x + 12.0, (c.half.x - 12.0).max(-c.half.x + 12.0));
    let servo = DVec3::new(
        ax + servo_x,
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

/// A motor along each driven wheel's axle where the wheel stands off the chassis (the
/// paper's sit against it), with a bracket up to the chassis's bottom.
fn draw_mounts(b: &mut Builder<'_>, f: &Frame, m: &ModuleView, c: &Chassis, rollers: &Rollers) {
    let paper = m.kind.paper().is_some();
    for w in m.design.driven() {
        let count = if paper { rollers.count } else { w.rollers() };
        let shape = wheel::Shape::of(w.kind(), w.gamma(), w.radius(), count, rollers);
        let beta = w.beta();
        let plane = wheel::WheelPlane::of(DVec2::new(-beta.sin(), beta.cos()));
        let centre = w.position();
        // The axle's way in, towards the chassis.
        let inward = if plane.axle().dot(centre) > 0.0 {
            -plane.axle()
        } else {
            plane.axle()
        };
        let face = centre + inward * (shape.width / 2.0);
        let Some(t) = ray_into_box(face, inward, c.half) else {
            continue;
        };
        if t <= body::WHEEL_GAP + 0.5 || t > 200.0 {
            continue;
        }
        let z = w.radius();
        let at = |p: DVec2, z: f64| f.point(DVec3::new(m.axle_x + p.x, p.y, z));
        let inner = face + inward * (t + 6.0);
        b.beam(at(face, z), at(inner, z), 14.0, 14.0, colors::dark());
        if z + 7.0 < body::BOTTOM {
            b.beam(
                at(inner - inward * 4.0, z),
                at(inner - inward * 4.0, body::BOTTOM),
                8.0,
                12.0,
                colors::frame(),
            );
        }
    }
}

/// How far from `p` along `d` (a unit vector) the ray enters the box of half sizes `h`
/// about the origin, if it does.
fn ray_into_box(p: DVec2, d: DVec2, h: DVec2) -> Option<f64> {
    let (mut near, mut far) = (0.0_f64, f64::INFINITY);
    for (o, v, e) in [(p.x, d.x, h.x), (p.y, d.y, h.y)] {
        if v.abs() < 1e-12 {
            if o.abs() > e {
                return None;
            }
            continue;
        }
        let (a, b) = ((-e - o) / v, (e - o) / v);
        near = near.max(a.min(b));
        far = far.min(a.max(b));
    }
    (near <= far).then_some(near)
}
