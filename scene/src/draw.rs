//! From a snapshot to instances and labels: every module, wheel, roller, caster,
//! wall, trail and arrow becomes one instance of a unit mesh, and every label a text at a
//! world point. The GPU then draws each mesh kind with one call, however many
//! modules there are, and all the labels with one more.

use bytemuck::{Pod, Zeroable};
use omnimod_sim::glam::{DQuat, DVec2, DVec3};

use crate::mesh::Kind;
use crate::paint::Paint;
use crate::snapshot::SceneSnapshot;
use crate::text::{Label, LabelKind};
use crate::theme::SceneTheme;

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct Instance {
    pub translation: [f32; 4],
    pub rotation: [f32; 4],
    pub scale: [f32; 4],
    /// Linear RGB; alpha is how unlit (1 for labels and markers).
    pub color: [f32; 4],
}

/// Instances grouped by mesh kind, positioned relative to a local origin, and the labels.
#[derive(Debug, Default)]
pub struct DrawList {
    pub by_kind: [Vec<Instance>; Kind::COUNT],
    /// In the order they were pushed; the layout sorts them by priority.
    pub labels: Vec<Label>,
}

impl DrawList {
    /// The number of mesh instances.
    pub fn len(&self) -> usize {
        self.by_kind.iter().map(Vec::len).sum()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

mod chassis;
mod docking;
mod floor;
mod frame;
mod goal;
mod overlays;
mod robot;
mod walls;
mod wheel;

use self::frame::Frame;

/// How far arrows reach: the distance covered in this many seconds.
pub const ARROW_SECONDS: f64 = 1.0;
/// Arrows stop growing at this length (mm), so a fast robot's arrows stay on screen.
const ARROW_MAX: f64 = 450.0;
pub(super) struct Builder<'a> {
    origin: DVec3,
    theme: &'a SceneTheme,
    /// The floor's unit vector towards the top of the view, for placing a label below a mark.
    up: DVec3,
    list: DrawList,
}

impl Builder<'_> {
    pub(super) fn push(
        &mut self,
        kind: Kind,
        at: DVec3,
        rotation: DQuat,
        scale: DVec3,
        paint: Paint,
    ) {
        let local = at - self.origin;
        // Markers are unlit; on a dark floor the theme lifts them (the parts keep their colours).
        let paint = if paint.is_unlit() {
            self.theme.mark(paint)
        } else {
            paint
        };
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
            color: paint.instance_color(),
        });
    }

    /// A box from `a` to `b` (a beam), `width` wide and `height` tall.
    pub(super) fn beam(&mut self, a: DVec3, b: DVec3, width: f64, height: f64, paint: Paint) {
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

    pub(super) fn arrow(&mut self, from: DVec3, vector: DVec3, radius: f64, paint: Paint) {
        let len = vector.length();
        if len.is_nan() || len <= 1.0 {
            return;
        }
        let dir = vector / len;
        let len = len.min(ARROW_MAX);
        let paint = self.theme.mark(paint);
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

    pub(super) fn dashed(&mut self, a: DVec3, b: DVec3, dash: f64, width: f64, paint: Paint) {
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

    /// A label centred on the screen point of the world point `at`.
    pub(super) fn label(
        &mut self,
        text: impl Into<String>,
        at: DVec3,
        kind: LabelKind,
        paint: Paint,
    ) {
        self.label_on(text, at, kind, paint, None);
    }

    /// A label with its own halo colour.
    pub(super) fn label_on(
        &mut self,
        text: impl Into<String>,
        at: DVec3,
        kind: LabelKind,
        paint: Paint,
        halo: Option<Paint>,
    ) {
        if at.is_finite() {
            self.list.labels.push(Label {
                text: text.into(),
                at,
                kind,
                paint,
                halo,
            });
        }
    }
}

/// Builds the instances for `snapshot` in the usual theme, relative to `origin` (world
/// mm); `right` is the view's right on the floor (a unit vector), so marks' labels go
/// below them on screen.
pub fn build(snapshot: &SceneSnapshot, origin: DVec3, right: DVec2) -> DrawList {
    build_themed(snapshot, origin, right, &SceneTheme::default())
}

/// As `build`, with the marks in `theme`'s colours.
pub fn build_themed(
    snapshot: &SceneSnapshot,
    origin: DVec3,
    right: DVec2,
    theme: &SceneTheme,
) -> DrawList {
    let right = if right.is_finite() && right.length() > 0.5 {
        right.normalize()
    } else {
        DVec2::X
    };
    let mut b = Builder {
        origin,
        theme,
        up: DVec3::new(-right.y, right.x, 0.0),
        list: DrawList::default(),
    };
    floor::labels(&mut b);
    for wall in &snapshot.walls {
        walls::draw(&mut b, wall);
    }
    for trail in &snapshot.trails {
        floor::trail(&mut b, trail, snapshot.time);
    }
    for zone in &snapshot.zones {
        docking::zone(&mut b, zone);
    }
    for guide in &snapshot.guides {
        docking::guide(&mut b, guide);
    }
    if let Some(goal) = &snapshot.goal {
        goal::draw(&mut b, goal, &snapshot.rollers);
    }
    for robot in &snapshot.robots {
        robot::draw(&mut b, robot, &snapshot.rollers, &snapshot.latch);
    }
    b.list
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body;
    use crate::paint::colors;
    use crate::snapshot::{RobotState, RobotView, ZoneView};
    use omnimod_sim::{Chain, ModuleType, Pose, Rollers, Twist, WheelPhases};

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
                latch_angles: &[],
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
    fn a_capture_zone_is_drawn_green_inside_and_amber_outside() {
        let zone = |inside| ZoneView {
            socket: DVec2::new(-66.0, 0.0),
            heading: 0.3,
            lateral: 6.0,
            gap: 12.0,
            inside,
        };
        let none = build(&SceneSnapshot::default(), DVec3::ZERO, DVec2::X).len();
        let colours = |inside| {
            let snap = SceneSnapshot {
                zones: vec![zone(inside)],
                ..SceneSnapshot::default()
            };
            let list = build(&snap, DVec3::ZERO, DVec2::X);
            assert!(
                list.len() > none + 10,
                "the zone adds its box, funnel and label"
            );
            list.by_kind
                .iter()
                .flatten()
                .map(|i| i.color)
                .collect::<Vec<_>>()
        };
        let green = colors::capture_inside().unlit();
        let amber = colors::capture_outside().unlit();
        let (inside, outside) = (colours(true), colours(false));
        let has = |list: &[[f32; 4]], p: Paint| {
            let want = p.instance_color();
            list.iter()
                .any(|c| c.iter().zip(&want).all(|(a, b)| (a - b).abs() < 1e-6))
        };
        assert!(has(&inside, green) && !has(&inside, amber));
        assert!(has(&outside, amber) && !has(&outside, green));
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
