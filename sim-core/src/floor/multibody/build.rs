//! One module as rapier bodies: its chassis, its wheels (`wheel`), a design's castors,
//! and the latch arm with its caster ball.
//!
//! A module's bodies are placed from its state: the chassis at its pose, tilt and
//! heave, each hub at its wheel angle and speed, the latch arm at its servo angle, all
//! moving with the chassis. The chassis's frame is the module's, its origin the axle
//! midpoint at the height `ride` of the largest wheel's centre, so a level module at
//! rest has its origin straight above the pose the floor knows.

use glam::DVec3;
use rapier3d_f64::prelude::{
    ColliderBuilder, GenericJointBuilder, ImpulseJointHandle, JointAxesMask, JointAxis,
    MassProperties, MotorModel, Pose3, RigidBodyHandle, Rotation, Vector,
};

use super::World;
use super::convert::{KG_M2, M, dir, frame, metres, pose, yaw};
use super::parts::{CHASSIS_CLEARANCE, CHASSIS_HEIGHT, masses, roller_count};
use super::placement::{Placement, about_x, groups};
use super::wheel::Wheel;
use super::world::{CHASSIS, GROUND, TREAD, WALL};
use crate::design::{CASTOR_RADIUS, WheelSpec};
use crate::floor::{FloorParams, ModuleState};

/// The latch servo: stiffness (N m/rad) and damping (N m s/rad) of a hobby servo, a
/// position motor rapier takes implicitly: the caster's load bends it by a tenth of a
/// degree.
pub(super) const SERVO_STIFFNESS: f64 = 5.0;
pub(super) const SERVO_DAMPING: f64 = 0.02;

/// What a collider's user data says it is part of: its module in the high bits and the
/// part in the low: a driven wheel's index, the chassis, or a ball (the latch's caster
/// first, then a design's castors in order).
pub(super) const CHASSIS_PART: u64 = 999;
pub(super) const BALL_PART: u64 = 1000;

/// The module and part a collider's user data names.
pub(super) fn part_of(user_data: u128) -> (usize, u64) {
    ((user_data >> 64) as usize, user_data as u64)
}

pub(super) fn tag(module: usize, part: u64) -> u128 {
    ((module as u128) << 64) | u128::from(part)
}

/// A free ball on a ball joint: the latch's caster or a design's castor.
#[derive(Clone, Debug)]
pub(super) struct Ball {
    pub(super) joint: ImpulseJointHandle,
    /// Its radius (mm).
    pub(super) radius: f64,
}

/// Every body of one module.
#[derive(Clone, Debug)]
pub(super) struct ModuleBodies {
    pub(super) chassis: RigidBodyHandle,
    /// Height of the chassis frame's origin over a level floor at rest (mm).
    pub(super) ride: f64,
    pub(super) wheels: Vec<Wheel>,
    pub(super) arm_joint: ImpulseJointHandle,
    /// The latch's caster, then the design's castors.
    pub(super) balls: Vec<Ball>,
}

/// Principal inertia (kg m^2) of a solid box of `mass` (kg) and sides (mm).
fn box_inertia(mass: f64, l: f64, w: f64, h: f64) -> DVec3 {
    DVec3::new(w * w + h * h, l * l + h * h, l * l + w * w) * (mass / 12.0 * KG_M2)
}

impl World {
    /// Adds module `m`'s bodies, placed and moving as its state says.
    pub(super) fn add_module(
        &mut self,
        m: usize,
        s: &ModuleState,
        p: &FloorParams,
    ) -> ModuleBodies {
        let c = &p.contact;
        let paper = s.kind.paper().is_some();
        let count = |n: u32| roller_count(paper, n, p.rollers.count);
        let mass = if paper {
            c.module_mass
        } else {
            s.design.body.mass
        };
        let parts = masses(&s.design, mass, count, c, &p.latch);
        let ride = s
            .design
            .wheels
            .iter()
            .map(WheelSpec::radius)
            .fold(CASTOR_RADIUS, f64::max);
        let body = s.design.body;
        let rotation = yaw(s.pose.theta) * Rotation::from_rotation_y(s.pitch) * about_x(s.roll);
        let at = Placement {
            chassis: pose(DVec3::new(s.pose.x, s.pose.y, ride + s.heave), rotation),
            linvel: metres(s.velocity.truncate().extend(0.0)),
            angvel: Vector::new(0.0, 0.0, s.velocity.z),
        };
        let com = parts.chassis_com - DVec3::new(0.0, 0.0, ride);
        let inertia = box_inertia(parts.chassis, body.length, body.width, CHASSIS_HEIGHT);
        let chassis = self
            .bodies
            .insert(
                at.body(at.chassis)
                    .additional_mass_properties(MassProperties::new(
                        metres(com),
                        parts.chassis,
                        dir(inertia),
                    )),
            );
        let half = |v: f64| v * M / 2.0;
        self.colliders.insert_with_parent(
            ColliderBuilder::cuboid(half(body.length), half(body.width), half(CHASSIS_HEIGHT))
                .translation(metres(DVec3::new(
                    0.0,
                    0.0,
                    CHASSIS_CLEARANCE + CHASSIS_HEIGHT / 2.0 - ride,
                )))
                .density(0.0)
                .friction(c.friction)
                .collision_groups(groups(CHASSIS, GROUND | WALL | CHASSIS))
                .user_data(tag(m, CHASSIS_PART)),
            chassis,
            &mut self.bodies,
        );

        let latch = p.latch;
        let pivot = DVec3::new(latch.pivot_x, 0.0, latch.pivot_height() - ride);
        // The arm's frame: x along the chassis's y (its pivot axis), y up, z forward.
        let arm_frame = frame(DVec3::Y, DVec3::Z);
        let arm_pose = at.chassis * pose(pivot, arm_frame * about_x(s.latch));
        let length = latch.arm_length();
        let rest = latch.rest_angle;
        // The ball's centre in the arm's frame: rearward and down at the rest angle.
        let tip = DVec3::new(0.0, -length * rest.sin(), -length * rest.cos());
        let rod = parts.arm * length * length / 12.0 * KG_M2;
        let arm =
            self.bodies.insert(
                at.body(arm_pose)
                    .additional_mass_properties(MassProperties::new(
                        metres(tip / 2.0),
                        parts.arm,
                        dir(DVec3::splat(rod)),
                    )),
            );
        let servo = GenericJointBuilder::new(JointAxesMask::LOCKED_REVOLUTE_AXES)
            .local_frame1(pose(pivot, arm_frame))
            .local_frame2(Pose3::IDENTITY)
            .contacts_enabled(false)
            .motor_model(JointAxis::AngX, MotorModel::ForceBased)
            .motor_position(JointAxis::AngX, s.latch, SERVO_STIFFNESS, SERVO_DAMPING)
            .build();
        let arm_joint = self.joints.insert(chassis, arm, servo, true);
        let ball = |radius: f64, k: usize| (radius, parts.ball, tag(m, BALL_PART + k as u64));
        let mut balls = vec![self.add_ball(
            arm,
            arm_pose,
            tip,
            ball(latch.ball_radius, 0),
            c.friction,
            &at,
        )];

        let mut wheels = Vec::new();
        for w in &s.design.wheels {
            let place = w.position().extend(w.radius() - ride);
            if let WheelSpec::Castor { .. } = w {
                let tagged = ball(CASTOR_RADIUS, balls.len());
                balls.push(self.add_ball(chassis, at.chassis, place, tagged, c.friction, &at));
                continue;
            }
            let index = wheels.len();
            let (angle, speed) = (
                s.wheel_angle.get(index).copied().unwrap_or(0.0),
                s.wheel_speed.get(index).copied().unwrap_or(0.0),
            );
            let n = match w {
                WheelSpec::Swedish { rollers, .. } => count(*rollers),
                _ => 0,
            };
            let wheel = self.add_wheel(
                chassis,
                place,
                w,
                (angle, speed),
                n,
                &parts,
                p,
                tag(m, index as u64),
                &at,
            );
            wheels.push(wheel);
        }
        ModuleBodies {
            chassis,
            ride,
            wheels,
            arm_joint,
            balls,
        }
    }

    /// A free ball of (radius mm, mass kg, collider tag) on a ball joint at `at` (mm) in
    /// `parent`'s frame.
    fn add_ball(
        &mut self,
        parent: RigidBodyHandle,
        parent_pose: Pose3,
        at: DVec3,
        (radius, mass, tagged): (f64, f64, u128),
        friction: f64,
        placement: &Placement,
    ) -> Ball {
        let ball_pose = parent_pose * pose(at, Rotation::IDENTITY);
        let inertia = 0.4 * mass * radius * radius * KG_M2;
        let ball = self
            .bodies
            .insert(
                placement
                    .body(ball_pose)
                    .additional_mass_properties(MassProperties::new(
                        Vector::ZERO,
                        mass,
                        Vector::splat(inertia),
                    )),
            );
        self.colliders.insert_with_parent(
            ColliderBuilder::ball(radius * M)
                .density(0.0)
                .friction(friction)
                .collision_groups(groups(TREAD, GROUND))
                .user_data(tagged),
            ball,
            &mut self.bodies,
        );
        // Rolling resistance: each step sets these motors' torque from the ball's load.
        let mut joint = GenericJointBuilder::new(JointAxesMask::LOCKED_SPHERICAL_AXES)
            .local_anchor1(metres(at))
            .local_anchor2(Vector::ZERO)
            .contacts_enabled(false);
        for axis in [JointAxis::AngX, JointAxis::AngY, JointAxis::AngZ] {
            joint = joint
                .motor_model(axis, MotorModel::ForceBased)
                .motor_velocity(axis, 0.0, super::wheel::DRY_DAMPING)
                .motor_max_force(axis, 0.0);
        }
        let joint = self.joints.insert(parent, ball, joint.build(), true);
        Ball { joint, radius }
    }
}
