//! Robot frame to world for the drawn parts, with a module's chassis tilted on its
//! wheels when the multibody model gives it a pitch, roll or heave.

use omnimod_sim::Pose;
use omnimod_sim::glam::{DQuat, DVec2, DVec3};

use crate::snapshot::Tilt;

/// Robot frame to world, as 3D points and rotations; a module's chassis may be tilted
/// on its wheels first.
#[derive(Clone, Copy)]
pub(super) struct Frame {
    pose: Pose,
    /// The parts' rotation: the heading, then any tilt.
    pub(super) yaw: DQuat,
    tilt: Option<Tilted>,
}

/// A chassis turned about `pivot` (robot frame, mm) by `turn`, then lifted.
#[derive(Clone, Copy)]
struct Tilted {
    pivot: DVec3,
    turn: DQuat,
    lift: f64,
}

impl Frame {
    pub(super) fn new(pose: Pose) -> Self {
        Self {
            pose,
            yaw: DQuat::from_rotation_z(pose.theta),
            tilt: None,
        }
    }

    /// This frame with the chassis at `tilt` about `pivot` (robot frame): what is fixed
    /// to the chassis is drawn through it.
    pub(super) fn tilted(&self, pivot: DVec3, tilt: &Tilt) -> Self {
        if tilt.is_level() {
            return *self;
        }
        let turn = DQuat::from_rotation_y(tilt.pitch) * DQuat::from_rotation_x(tilt.roll);
        Self {
            yaw: self.yaw * turn,
            tilt: Some(Tilted {
                pivot,
                turn,
                lift: tilt.heave,
            }),
            ..*self
        }
    }

    pub(super) fn point(&self, p: DVec3) -> DVec3 {
        let p = match self.tilt {
            Some(t) => t.pivot + t.turn * (p - t.pivot) + DVec3::Z * t.lift,
            None => p,
        };
        self.pose.transform_point(p.truncate()).extend(p.z)
    }

    pub(super) fn vector(&self, v: DVec2) -> DVec3 {
        let (s, c) = self.pose.theta.sin_cos();
        DVec3::new(c * v.x - s * v.y, s * v.x + c * v.y, 0.0)
    }
}

#[cfg(test)]
mod tests {
    use omnimod_sim::glam::{DVec2, DVec3};
    use omnimod_sim::{Chain, ModuleType, Pose, Rollers, Twist, WheelPhases};

    use crate::body;
    use crate::draw::{DrawList, build};
    use crate::mesh::Kind;
    use crate::snapshot::{RobotState, RobotView, SceneSnapshot, Tilt};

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
    fn a_pitched_chassis_drops_its_nose_and_raises_its_tail_on_level_wheels() {
        let level = robot(&[ModuleType::I], Twist::ZERO);
        let pitch = 0.1;
        let tilted = level.clone().tilted(&[Tilt {
            pitch,
            roll: 0.0,
            heave: 3.0,
        }]);
        let draw = |r: &RobotView| build(&snapshot(vec![r.clone()]), DVec3::ZERO, DVec2::X);
        let (a, b) = (draw(&level), draw(&tilted));
        // The wheels and their rollers stay as they were.
        for kind in [Kind::Hub, Kind::Roller] {
            assert_eq!(a.by_kind[kind.index()], b.by_kind[kind.index()], "{kind:?}");
        }
        // The male connector's cone (the frontmost) goes down by about its reach times
        // sin(pitch), less the heave (and a little more for its height above
        // the axle); the female socket's lip (the rearmost box) goes up.
        let front = |l: &DrawList| {
            l.by_kind[Kind::Cone.index()]
                .iter()
                .max_by(|p, q| p.translation[0].total_cmp(&q.translation[0]))
                .map(|i| i.translation)
                .unwrap_or_default()
        };
        let rear = |l: &DrawList| {
            l.by_kind[Kind::Box.index()]
                .iter()
                .min_by(|p, q| p.translation[0].total_cmp(&q.translation[0]))
                .map(|i| i.translation)
                .unwrap_or_default()
        };
        let axle = f64::from(front(&a)[2]) - body::AXLE_Z;
        let reach = f64::from(front(&a)[0]);
        let drop = f64::from(front(&a)[2] - front(&b)[2]);
        let want = reach * pitch.sin() + axle * (1.0 - pitch.cos()) - 3.0;
        assert!((drop - want).abs() < 0.05, "dropped {drop} mm, not {want}");
        assert!(
            rear(&b)[2] > rear(&a)[2] + 5.0,
            "{:?} {:?}",
            rear(&a),
            rear(&b)
        );
    }

    #[test]
    fn a_rolled_chassis_lifts_its_left_side() {
        let level = robot(&[ModuleType::I], Twist::ZERO);
        let rolled = level.clone().tilted(&[Tilt {
            pitch: 0.0,
            roll: 0.1,
            heave: 0.0,
        }]);
        let cylinders = |r: RobotView| {
            build(&snapshot(vec![r]), DVec3::ZERO, DVec2::X).by_kind[Kind::Cylinder.index()].clone()
        };
        let (before, after) = (cylinders(level), cylinders(rolled));
        // The socket's two locking holes, 11 mm to either side of its middle, level.
        let hole = |side: f32| {
            let Some(k) = before
                .iter()
                .position(|i| (i.translation[1] - side * 11.0).abs() < 0.01)
            else {
                panic!("no locking hole at y = {}", side * 11.0);
            };
            after[k].translation[2]
        };
        let (left, right) = (hole(1.0), hole(-1.0));
        // 22 mm apart across: 22 sin(0.1) = 2.2 mm higher on the left.
        assert!((left - right - 2.2).abs() < 0.1, "{left} {right}");
    }
}
