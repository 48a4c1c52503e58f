//! From a snapshot to instances: every module, wheel, roller, caster, trail,
//! arrow and label becomes one instance of a unit mesh. The GPU then draws each
//! mesh kind with one call, however many modules there are.

use bytemuck::{Pod, Zeroable};
use omnimod_sim::glam::{DQuat, DVec2, DVec3};
use omnimod_sim::{Latch, Pose, Rollers, Side};

use super::body;
use super::glyphs;
use super::mesh::Kind;
use super::snapshot::{ModuleView, RobotView, SceneSnapshot, TrailKind, TrailView, WheelView};

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct Instance {
    pub translation: [f32; 4],
    pub rotation: [f32; 4],
    pub scale: [f32; 4],
    /// Linear RGB; alpha is how unlit (1 for labels and markers).
    pub color: [f32; 4],
}

/// Instances grouped by mesh kind, positioned relative to a local origin.
#[derive(Debug, Default)]
pub struct DrawList {
    pub by_kind: [Vec<Instance>; Kind::COUNT],
}

impl DrawList {
    pub fn len(&self) -> usize {
        self.by_kind.iter().map(Vec::len).sum()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// A colour: linear RGB from sRGB bytes, and whether light changes it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Paint {
    rgb: [f32; 3],
    unlit: f32,
}

impl Paint {
    pub fn srgb(r: u8, g: u8, b: u8) -> Self {
        Self {
            rgb: [r, g, b].map(|c| srgb_to_linear(f32::from(c) / 255.0)),
            unlit: 0.0,
        }
    }

    pub fn unlit(self) -> Self {
        Self { unlit: 1.0, ..self }
    }

    /// Mixes towards `other` by `t` (0 keeps self).
    pub fn mix(self, other: Self, t: f32) -> Self {
        let t = t.clamp(0.0, 1.0);
        Self {
            rgb: [0, 1, 2].map(|i| self.rgb[i] + (other.rgb[i] - self.rgb[i]) * t),
            unlit: self.unlit + (other.unlit - self.unlit) * t,
        }
    }

    pub fn linear(self) -> [f32; 3] {
        self.rgb
    }

    /// sRGB-encoded (0 to 1), as stored in the colour target.
    pub fn encoded(self) -> [f32; 3] {
        self.rgb.map(|c| {
            if c <= 0.003_130_8 {
                c * 12.92
            } else {
                1.055 * c.powf(1.0 / 2.4) - 0.055
            }
        })
    }
}

pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

pub mod colors {
    use super::Paint;
    use omnimod_sim::ModuleType;

    pub fn module(ty: ModuleType) -> Paint {
        match ty {
            ModuleType::I => Paint::srgb(70, 130, 200),
            ModuleType::II => Paint::srgb(225, 140, 45),
        }
    }
    pub fn floor() -> Paint {
        Paint::srgb(236, 236, 231)
    }
    pub fn frame() -> Paint {
        Paint::srgb(72, 76, 82)
    }
    pub fn dark() -> Paint {
        Paint::srgb(38, 40, 44)
    }
    pub fn metal() -> Paint {
        Paint::srgb(175, 178, 182)
    }
    pub fn roller() -> Paint {
        Paint::srgb(150, 154, 160)
    }
    pub fn hub() -> Paint {
        Paint::srgb(238, 196, 50)
    }
    pub fn over_limit() -> Paint {
        Paint::srgb(220, 50, 50)
    }
    pub fn label() -> Paint {
        Paint::srgb(250, 250, 250).unlit()
    }
    pub fn ink() -> Paint {
        Paint::srgb(70, 72, 78).unlit()
    }
    pub fn velocity() -> Paint {
        Paint::srgb(30, 60, 160)
    }
    pub fn wheel_velocity() -> Paint {
        Paint::srgb(25, 140, 70)
    }
    pub fn icr() -> Paint {
        Paint::srgb(200, 30, 60)
    }
    pub fn free() -> Paint {
        Paint::srgb(140, 60, 190)
    }
    pub fn reference_trail() -> Paint {
        Paint::srgb(40, 42, 48)
    }
}

/// How far arrows reach: the distance covered in this many seconds.
pub const ARROW_SECONDS: f64 = 1.0;
/// Arrows stop growing at this length (mm), so a fast robot's arrows stay on screen.
const ARROW_MAX: f64 = 450.0;
/// How far the oldest part of a trail fades towards the floor colour.
const TRAIL_FADE: f32 = 0.75;

struct Builder {
    origin: DVec3,
    /// Floor labels read along `right` with their tops towards `up`: facing the viewer.
    right: DVec3,
    up: DVec3,
    list: DrawList,
}

impl Builder {
    fn push(&mut self, kind: Kind, at: DVec3, rotation: DQuat, scale: DVec3, paint: Paint) {
        let local = at - self.origin;
        if !(local.is_finite() && rotation.is_finite() && scale.is_finite()) {
            return;
        }
        // A zero scale would divide the normal by zero in the shader.
        let scale = scale.abs().max(DVec3::splat(1e-3)).as_vec3();
        let l = local.as_vec3();
        let q = rotation.normalize().as_quat();
        self.list.by_kind[kind.index()].push(Instance {
            translation: [l.x, l.y, l.z, 1.0],
            rotation: [q.x, q.y, q.z, q.w],
            scale: [scale.x, scale.y, scale.z, 0.0],
            color: [paint.rgb[0], paint.rgb[1], paint.rgb[2], paint.unlit],
        });
    }

    /// A box from `a` to `b` (a beam), `width` wide and `height` tall.
    fn beam(&mut self, a: DVec3, b: DVec3, width: f64, height: f64, paint: Paint) {
        let d = b - a;
        let len = d.length();
        if len < 1e-6 {
            return;
        }
        let rotation = DQuat::from_rotation_arc(DVec3::X, d / len);
        self.push(
            Kind::Box,
            (a + b) / 2.0,
            rotation,
            DVec3::new(len, width, height),
            paint,
        );
    }

    fn arrow(&mut self, from: DVec3, vector: DVec3, radius: f64, paint: Paint) {
        let len = vector.length();
        if len.is_nan() || len <= 1.0 {
            return;
        }
        let dir = vector / len;
        let len = len.min(ARROW_MAX);
        let head = (len * 0.35).min(radius * 7.0);
        let shaft_end = from + dir * (len - head);
        self.beam(from, shaft_end, radius * 2.0, radius * 2.0, paint);
        let rotation = DQuat::from_rotation_arc(DVec3::Z, dir);
        self.push(
            Kind::Cone,
            shaft_end,
            rotation,
            DVec3::new(radius * 2.4, radius * 2.4, head),
            paint,
        );
    }

    fn dashed(&mut self, a: DVec3, b: DVec3, dash: f64, width: f64, paint: Paint) {
        let d = b - a;
        let len = d.length();
        if len.is_nan() || len <= 1e-6 {
            return;
        }
        // At most 200 dashes: a far point gets longer dashes, not more of them.
        let dash = dash.max(len / 400.0);
        let n = (len / (2.0 * dash)).ceil() as usize;
        for i in 0..n {
            let t0 = (2 * i) as f64 * dash / len;
            let t1 = (t0 + dash / len).min(1.0);
            self.beam(a + d * t0, a + d * t1, width, width * 0.5, paint);
        }
    }

    /// Text lying on a plane: `right` is the reading direction, `up` the glyphs' up, both unit vectors.
    fn text(&mut self, text: &str, at: DVec3, right: DVec3, up: DVec3, pixel: f64, paint: Paint) {
        let normal = right.cross(up);
        let rotation = DQuat::from_mat3(&omnimod_sim::glam::DMat3::from_cols(right, up, normal));
        for (x, y) in glyphs::pixels(text) {
            let p = at + right * (f64::from(x) * pixel) + up * (f64::from(y) * pixel);
            self.push(
                Kind::Box,
                p,
                rotation,
                DVec3::new(pixel * 0.92, pixel * 0.92, 0.6),
                paint,
            );
        }
    }

    /// Text centred on the floor point `at`, facing the viewer.
    fn label(&mut self, text: &str, at: DVec3, pixel: f64, paint: Paint) {
        let (right, up) = (self.right, self.up);
        self.centred_text(text, at, right, up, pixel, paint);
    }

    fn centred_text(
        &mut self,
        text: &str,
        at: DVec3,
        right: DVec3,
        up: DVec3,
        pixel: f64,
        paint: Paint,
    ) {
        let w = f64::from(glyphs::width(text)) * pixel;
        self.text(
            text,
            at - right * (w / 2.0) - up * (3.5 * pixel),
            right,
            up,
            pixel,
            paint,
        );
    }
}

/// Builds the instances for `snapshot`, relative to `origin` (world mm), with floor
/// labels reading along `right` (a unit floor vector, the view's right).
pub fn build(snapshot: &SceneSnapshot, origin: DVec3, right: DVec2) -> DrawList {
    let right = if right.is_finite() && right.length() > 0.5 {
        right.normalize()
    } else {
        DVec2::X
    };
    let mut b = Builder {
        origin,
        right: right.extend(0.0),
        up: DVec3::new(-right.y, right.x, 0.0),
        list: DrawList::default(),
    };
    floor_labels(&mut b);
    for trail in &snapshot.trails {
        draw_trail(&mut b, trail, snapshot.time);
    }
    for robot in &snapshot.robots {
        draw_robot(&mut b, robot, &snapshot.rollers, &snapshot.latch);
    }
    b.list
}

fn floor_labels(b: &mut Builder) {
    let ink = colors::ink();
    let z = 0.8;
    let (ox, oy) = (b.origin.x, b.origin.y);
    // Metre labels within 5 m of the view, on both axes where they cross it.
    for i in -5..=5 {
        let x = (ox / 1000.0).round() * 1000.0 + f64::from(i) * 1000.0;
        if x != 0.0 {
            let label = format!("{}m", (x / 1000.0) as i64);
            b.label(&label, DVec3::new(x + 60.0, -60.0, z), 6.0, ink);
        }
        let y = (oy / 1000.0).round() * 1000.0 + f64::from(i) * 1000.0;
        if y != 0.0 {
            let label = format!("{}m", (y / 1000.0) as i64);
            b.label(&label, DVec3::new(60.0, y + 60.0, z), 6.0, ink);
        }
    }
    b.label("x", DVec3::new(500.0, 60.0, z), 10.0, colors::icr().unlit());
    b.label(
        "y",
        DVec3::new(60.0, 500.0, z),
        10.0,
        colors::wheel_velocity().unlit(),
    );
}

fn draw_trail(b: &mut Builder, trail: &TrailView, now: f64) {
    let (paint, width, z) = match trail.kind {
        TrailKind::Reference => (colors::reference_trail(), 5.0, 1.4),
        TrailKind::Module(ty) => (colors::module(ty), 3.0, 1.0),
    };
    let paint = paint.unlit();
    let Some(&(t0, _)) = trail.points.first() else {
        return;
    };
    let span = (now - t0).max(1e-9);
    for w in trail.points.windows(2) {
        let (t, a) = w[0];
        let (_, c) = w[1];
        let age = ((now - t) / span) as f32;
        let faded = paint.mix(colors::floor().unlit(), age * TRAIL_FADE);
        b.beam(a.extend(z), c.extend(z), width, 0.8, faded);
    }
}

/// Robot frame to world, as 3D points and rotations.
#[derive(Clone, Copy)]
struct Frame {
    pose: Pose,
    yaw: DQuat,
}

impl Frame {
    fn new(pose: Pose) -> Self {
        Self {
            pose,
            yaw: DQuat::from_rotation_z(pose.theta),
        }
    }

    fn point(&self, p: DVec3) -> DVec3 {
        self.pose.transform_point(p.truncate()).extend(p.z)
    }

    fn vector(&self, v: DVec2) -> DVec3 {
        let (s, c) = self.pose.theta.sin_cos();
        DVec3::new(c * v.x - s * v.y, s * v.x + c * v.y, 0.0)
    }
}

fn draw_robot(b: &mut Builder, robot: &RobotView, rollers: &Rollers, latch: &Latch) {
    let f = Frame::new(robot.pose);
    for module in &robot.modules {
        draw_module(b, &f, module, latch);
    }
    for wheel in &robot.wheels {
        draw_wheel(b, &f, wheel, rollers);
    }
    draw_overlays(b, &f, robot);
}

fn draw_module(b: &mut Builder, f: &Frame, m: &ModuleView, latch: &Latch) {
    let ax = m.axle_x;
    let colour = colors::module(m.ty);
    let part =
        |b: &mut Builder, kind: Kind, centre: DVec3, rot: DQuat, size: DVec3, paint: Paint| {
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
    // Read from behind: left to right is -y, up is forward.
    b.centred_text(
        m.ty.name(),
        deck_top,
        f.vector(DVec2::NEG_Y),
        f.vector(DVec2::X),
        5.0,
        colors::label(),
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
fn draw_latch(b: &mut Builder, f: &Frame, m: &ModuleView, latch: &Latch, colour: Paint) {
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

fn draw_wheel(b: &mut Builder, f: &Frame, w: &WheelView, rollers: &Rollers) {
    let centre = DVec3::new(w.position.x, w.position.y, w.radius);
    // Spin about the body's +y axis: a positive speed rolls a left wheel forward and a right wheel backward.
    let spin = match w.side {
        Side::Left => w.phase,
        Side::Right => -w.phase,
    };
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

fn draw_overlays(b: &mut Builder, f: &Frame, robot: &RobotView) {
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
    if moving {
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
                b.label("ICR", below, 5.0, paint.unlit());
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
                b.label("ICR AT INFINITY", label_at, 5.0, paint.unlit());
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
        b.label("Q FREE", below, 5.0, paint.unlit());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::snapshot::{RobotState, RobotView};
    use omnimod_sim::{Chain, ModuleType, Twist, WheelPhases};

    fn robot(types: &[ModuleType], twist: Twist) -> RobotView {
        let Ok(chain) = Chain::with_types(types) else {
            panic!("chain");
        };
        let n = chain.wheel_count();
        let phases = WheelPhases::new(n);
        RobotView::new(
            &RobotState {
                chain: &chain,
                pose: Pose::default(),
                twist,
                wheel_speeds: &vec![0.0; n],
                over_limit: &vec![false; n],
                phases: &phases,
                latch_angle: 0.0,
            },
            &Rollers::default(),
        )
    }

    fn snapshot(robots: Vec<RobotView>) -> SceneSnapshot {
        SceneSnapshot {
            robots,
            ..SceneSnapshot::default()
        }
    }

    #[test]
    fn every_instance_is_finite() {
        let list = build(
            &snapshot(vec![robot(
                &[ModuleType::I, ModuleType::II],
                Twist::new(50.0, 20.0, 0.3),
            )]),
            DVec3::ZERO,
            DVec2::X,
        );
        for kind in &list.by_kind {
            for i in kind {
                let all = [i.translation, i.rotation, i.scale, i.color];
                assert!(all.iter().flatten().all(|v| v.is_finite()), "{i:?}");
                assert!(i.scale[..3].iter().all(|s| *s > 0.0));
            }
        }
    }

    #[test]
    fn instances_grow_with_modules_but_kinds_do_not() {
        let one = build(
            &snapshot(vec![robot(&[ModuleType::I], Twist::ZERO)]),
            DVec3::ZERO,
            DVec2::X,
        );
        let many = build(
            &snapshot(vec![robot(&[ModuleType::I; 16], Twist::ZERO)]),
            DVec3::ZERO,
            DVec2::X,
        );
        let hubs = |l: &DrawList| l.by_kind[Kind::Hub.index()].len();
        assert_eq!(hubs(&many), 16 * hubs(&one));
        assert_eq!(many.by_kind.len(), Kind::COUNT);
        let rollers = many.by_kind[Kind::Roller.index()].len();
        assert_eq!(rollers, 16 * 2 * Rollers::default().count as usize);
    }

    #[test]
    fn a_pure_translation_marks_the_centre_at_infinity_and_a_turn_marks_it_on_the_floor() {
        let spheres = |t: Twist| {
            build(
                &snapshot(vec![robot(&[ModuleType::I, ModuleType::II], t)]),
                DVec3::ZERO,
                DVec2::X,
            )
            .by_kind[Kind::Sphere.index()]
            .len()
        };
        // Casters are spheres too; the finite ICR adds its marker ball.
        let still = spheres(Twist::ZERO);
        assert_eq!(spheres(Twist::new(0.0, 100.0, 0.0)), still);
        assert_eq!(spheres(Twist::new(0.0, 0.0, 0.5)), still + 1);
    }

    #[test]
    fn far_away_robots_stay_precise_relative_to_the_origin() {
        let mut r = robot(&[ModuleType::I, ModuleType::II], Twist::ZERO);
        r.pose = Pose::new(9_000_123.0, -4_000_456.0, 0.0);
        let list = build(
            &snapshot(vec![r]),
            DVec3::new(9_000_000.0, -4_000_000.0, 0.0),
            DVec2::X,
        );
        let chassis = list.by_kind[Kind::Box.index()]
            .iter()
            .find(|i| (i.translation[2] - ((body::BOTTOM + body::TOP) / 2.0) as f32).abs() < 1e-3)
            .copied()
            .unwrap_or_default();
        assert!(
            (chassis.translation[0] - (123.0 + 66.0)).abs() < 0.01,
            "{chassis:?}"
        );
    }
}
