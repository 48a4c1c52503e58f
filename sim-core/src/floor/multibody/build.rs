//! One module as rapier bodies: its chassis, each driven wheel's hub on its axle, the
//! rollers of each Swedish wheel on theirs, a fixed wheel's tyre, a design's castors,
//! and the latch arm with its caster ball.
//!
//! A module's bodies are placed from its state: the chassis at its pose, tilt and
//! heave, each hub at its wheel angle, the latch arm at its servo angle, all moving
//! with the chassis. The chassis's frame is the module's, its origin the axle midpoint
//! at the height `ride` of the largest wheel's centre, so a level module at rest has its
//! origin straight above the pose the floor knows.

use glam::DVec3;
use rapier3d_f64::prelude::{
    ColliderBuilder, GenericJointBuilder, ImpulseJointHandle, InteractionGroups,
    InteractionTestMode, JointAxesMask, JointAxis, MassProperties, MotorModel, Pose3,
    RigidBodyBuilder, RigidBodyHandle, SharedShape,
};

use super::barrel::barrel;
use super::convert::{KG_M2, M, dir, frame, metres, pose};
use super::parts::{CHASSIS_CLEARANCE, CHASSIS_HEIGHT, Masses, masses, roller_count};
use super::rollers::{ON, Seat};
use super::world::{CHASSIS, GROUND, TREAD, WALL, World};
use crate::design::{CASTOR_RADIUS, WheelSpec};
use crate::floor::{FloorParams, ModuleState};

/// A roller's radius at its middle on a wheel of `radius` (mm): the physics panel's, no
/// more than 60 % of the wheel's, so a design's small wheel keeps rollers in proportion.
fn roller_thickness(radius: f64, p: &FloorParams) -> f64 {
    p.rollers.radius.min(0.6 * radius)
}

/// Half the width of a fixed wheel's tyre (mm).
const TYRE_HALF_WIDTH: f64 = 10.0;
/// The latch servo: stiffness (N m/rad) and damping (N m s/rad) of a hobby servo, an
/// implicit spring on the arm's pivot: the caster's load bends it by well under a degree.
pub(super) const SERVO_STIFFNESS: f64 = 5.0;
pub(super) const SERVO_DAMPING: f64 = 0.02;
/// How hard a roller's bearing resists slipping past its friction torque (N m s/rad):
/// hard, so the friction is a Coulomb torque, at most the bearing's.
const BEARING_DAMPING: f64 = 1.0;
/// Index of a revolute joint's turning axis (angular x) in rapier's six joint axes.
pub(super) const TURN_AXIS: usize = 3;

/// What a collider's user data says it is part of: its module in the high bits and the
/// part in the low: a driven wheel's index, or one of these.
pub(super) const CASTER_PART: u64 = 1000;
pub(super) const CASTOR_PART: u64 = 1001;
pub(super) const CHASSIS_PART: u64 = 1002;

/// The module and part a collider's user data names.
pub(super) fn part_of(user_data: u128) -> (usize, u64) {
    ((user_data >> 64) as usize, user_data as u64)
}

fn tag(module: usize, part: u64) -> u128 {
    ((module as u128) << 64) | u128::from(part)
}

/// One roller on its hub.
#[derive(Clone, Debug)]
pub(super) struct Roller {
    pub(super) body: RigidBodyHandle,
    pub(super) joint: ImpulseJointHandle,
}

/// One driven wheel: its hub on the chassis, and its rollers (none on a fixed wheel).
#[derive(Clone, Debug)]
pub(super) struct Wheel {
    pub(super) hub: RigidBodyHandle,
    pub(super) joint: ImpulseJointHandle,
    /// The axle in the chassis frame: a positive wheel speed turns the hub about it.
    pub(super) axle: DVec3,
    pub(super) rollers: Vec<Roller>,
    /// Each roller's place on the hub, and whether it is a body now (see `rollers`).
    pub(super) seats: Vec<Seat>,
}

/// Every body of one module.
#[derive(Clone, Debug)]
pub(super) struct ModuleBodies {
    pub(super) chassis: RigidBodyHandle,
    /// Height of the chassis frame's origin over a level floor at rest (mm).
    pub(super) ride: f64,
    pub(super) wheels: Vec<Wheel>,
    pub(super) arm_joint: ImpulseJointHandle,
    pub(super) ball: RigidBodyHandle,
    pub(super) masses: Masses,
}

fn groups(
    member: rapier3d_f64::prelude::Group,
    filter: rapier3d_f64::prelude::Group,
) -> InteractionGroups {
    InteractionGroups::new(member, filter, InteractionTestMode::And)
}

/// Principal inertia (kg m^2) of a solid box of `mass` (kg) and sides (mm).
fn box_inertia(mass: f64, l: f64, w: f64, h: f64) -> DVec3 {
    DVec3::new(w * w + h * h, l * l + h * h, l * l + w * w) * (mass / 12.0 * KG_M2)
}

/// The rotation of a frame turned by `angle` about its own x axis.
fn about_x(angle: f64) -> rapier3d_f64::prelude::Rotation {
    rapier3d_f64::prelude::Rotation::from_rotation_x(angle)
}

impl World {
    /// Adds module `m`'s bodies, placed and moving as its state says.
    pub(super) fn add_module(
        &mut self,
        m: usize,
        s: &ModuleState,
        p: &FloorParams,
    ) -> Option<ModuleBodies> {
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
        let rotation = super::convert::yaw(s.pose.theta)
            * rapier3d_f64::prelude::Rotation::from_rotation_y(s.pitch)
            * about_x(s.roll);
        let chassis_pose = pose(DVec3::new(s.pose.x, s.pose.y, ride + s.heave), rotation);
        let linvel = metres(s.velocity.truncate().extend(0.0));
        let angvel = rapier3d_f64::prelude::Vector::new(0.0, 0.0, s.velocity.z);
        let moving = |b: RigidBodyBuilder, at: Pose3| {
            let r = at.translation - chassis_pose.translation;
            b.pose(at)
                .linvel(linvel + angvel.cross(r))
                .angvel(angvel)
                .can_sleep(false)
        };
        let com = parts.chassis_com - DVec3::new(0.0, 0.0, ride);
        let chassis = self.bodies.insert(
            moving(RigidBodyBuilder::dynamic(), chassis_pose).additional_mass_properties(
                MassProperties::new(
                    metres(com),
                    parts.chassis,
                    dir(box_inertia(
                        parts.chassis,
                        body.length,
                        body.width,
                        CHASSIS_HEIGHT,
                    )),
                ),
            ),
        );
        self.colliders.insert_with_parent(
            ColliderBuilder::cuboid(
                body.length * M / 2.0,
                body.width * M / 2.0,
                CHASSIS_HEIGHT * M / 2.0,
            )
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

        let mut wheels = Vec::new();
        let mut driven = 0;
        for w in &s.design.wheels {
            let at = w.position().extend(w.radius() - ride);
            if let WheelSpec::Castor { .. } = w {
                self.add_ball(
                    m,
                    chassis,
                    chassis_pose,
                    at,
                    CASTOR_RADIUS,
                    parts.ball,
                    CASTOR_PART,
                    c.friction,
                    &moving,
                );
                continue;
            }
            let (sb, cb) = w.beta().sin_cos();
            // A positive wheel speed drives the contact along (-sin beta, cos beta): the
            // hub turns about z x that direction.
            let axle = DVec3::new(-cb, -sb, 0.0);
            let hub_frame = frame(axle, DVec3::Z.cross(axle));
            let angle = s.wheel_angle.get(driven).copied().unwrap_or(0.0);
            let hub_pose = chassis_pose * pose(at, hub_frame * about_x(angle));
            let (n, hub_mass) = match w {
                WheelSpec::Swedish { rollers, .. } => (count(*rollers), parts.hub),
                _ => (0, parts.tyre),
            };
            // The hub carries the rollers that are switched off (see `rollers`): their
            // mass on the ring of their axles.
            let off = n.saturating_sub(ON as u32);
            let ring = f64::from(off) * parts.roller;
            let ring_radius = w.radius() - roller_thickness(w.radius(), p);
            let ring_inertia = ring * ring_radius * ring_radius * KG_M2;
            let across = hub_mass * w.radius() * w.radius() / 4.0 * KG_M2 + ring_inertia / 2.0;
            let hub = self.bodies.insert(
                moving(RigidBodyBuilder::dynamic(), hub_pose).additional_mass_properties(
                    MassProperties::new(
                        rapier3d_f64::prelude::Vector::ZERO,
                        hub_mass + ring,
                        // The gear motor's inertia, seen at the wheel, turns with the hub.
                        rapier3d_f64::prelude::Vector::new(
                            2.0 * across + c.wheel_inertia * KG_M2,
                            across,
                            across,
                        ),
                    ),
                ),
            );
            // The motor: a velocity motor whose damping is the torque-speed line's slope
            // (see `motor`); each step sets its target from the duty.
            let axle_joint = GenericJointBuilder::new(JointAxesMask::LOCKED_REVOLUTE_AXES)
                .local_frame1(pose(at, hub_frame))
                .local_frame2(Pose3::IDENTITY)
                .contacts_enabled(false)
                .motor_model(JointAxis::AngX, MotorModel::ForceBased)
                .motor_velocity(JointAxis::AngX, 0.0, 0.0)
                .build();
            let joint = self.joints.insert(chassis, hub, axle_joint, true);
            let (rollers, seats) = if n > 0 {
                self.add_rollers(m, driven, hub, hub_pose, w, n, &parts, p, &moving)
            } else {
                let tyre = ColliderBuilder::cylinder(TYRE_HALF_WIDTH * M, w.radius() * M)
                    .rotation(rapier3d_f64::prelude::Vector::new(
                        0.0,
                        0.0,
                        -std::f64::consts::FRAC_PI_2,
                    ))
                    .density(0.0)
                    .friction(c.friction)
                    .collision_groups(groups(TREAD, GROUND))
                    .user_data(tag(m, driven as u64));
                self.colliders
                    .insert_with_parent(tyre, hub, &mut self.bodies);
                (Vec::new(), Vec::new())
            };
            let mut wheel = Wheel {
                hub,
                joint,
                axle,
                rollers,
                seats,
            };
            self.seat_rollers(&mut wheel);
            wheels.push(wheel);
            driven += 1;
        }

        let latch = p.latch;
        let pivot = DVec3::new(latch.pivot_x, 0.0, latch.pivot_height() - ride);
        // The arm's frame: x along the chassis's y (its pivot axis), y up, z forward.
        let arm_frame = frame(DVec3::Y, DVec3::Z);
        let arm_pose = chassis_pose * pose(pivot, arm_frame * about_x(s.latch));
        let length = latch.arm_length();
        let rest = latch.rest_angle;
        // The ball's centre in the arm's frame: rearward and down at the rest angle.
        let tip = DVec3::new(0.0, -length * rest.sin(), -length * rest.cos());
        let rod = parts.arm * length * length / 12.0 * KG_M2;
        let arm = self.bodies.insert(
            moving(RigidBodyBuilder::dynamic(), arm_pose).additional_mass_properties(
                MassProperties::new(metres(tip / 2.0), parts.arm, dir(DVec3::splat(rod))),
            ),
        );
        let servo = GenericJointBuilder::new(JointAxesMask::LOCKED_REVOLUTE_AXES)
            .local_frame1(pose(pivot, arm_frame))
            .local_frame2(Pose3::IDENTITY)
            .contacts_enabled(false)
            .motor_model(JointAxis::AngX, MotorModel::ForceBased)
            .motor_position(JointAxis::AngX, s.latch, SERVO_STIFFNESS, SERVO_DAMPING)
            .build();
        let arm_joint = self.joints.insert(chassis, arm, servo, true);
        let ball = self.add_ball(
            m,
            arm,
            arm_pose,
            tip,
            latch.ball_radius,
            parts.ball,
            CASTER_PART,
            c.friction,
            &moving,
        );
        let bodies = ModuleBodies {
            chassis,
            ride,
            wheels,
            arm_joint,
            ball,
            masses: parts,
        };
        Some(bodies)
    }

    /// A free ball of `radius` (mm) on a ball joint at `at` (mm) in `parent`'s frame.
    #[allow(clippy::too_many_arguments)]
    fn add_ball(
        &mut self,
        m: usize,
        parent: RigidBodyHandle,
        parent_pose: Pose3,
        at: DVec3,
        radius: f64,
        mass: f64,
        part: u64,
        friction: f64,
        moving: &impl Fn(RigidBodyBuilder, Pose3) -> RigidBodyBuilder,
    ) -> RigidBodyHandle {
        let ball_pose = parent_pose * pose(at, rapier3d_f64::prelude::Rotation::IDENTITY);
        let inertia = 0.4 * mass * radius * radius * KG_M2;
        let ball = self.bodies.insert(
            moving(RigidBodyBuilder::dynamic(), ball_pose).additional_mass_properties(
                MassProperties::new(
                    rapier3d_f64::prelude::Vector::ZERO,
                    mass,
                    rapier3d_f64::prelude::Vector::splat(inertia),
                ),
            ),
        );
        self.colliders.insert_with_parent(
            ColliderBuilder::ball(radius * M)
                .density(0.0)
                .friction(friction)
                .collision_groups(groups(TREAD, GROUND))
                .user_data(tag(m, part)),
            ball,
            &mut self.bodies,
        );
        let joint = GenericJointBuilder::new(JointAxesMask::LOCKED_SPHERICAL_AXES)
            .local_anchor1(metres(at))
            .local_anchor2(rapier3d_f64::prelude::Vector::ZERO)
            .contacts_enabled(false)
            .build();
        self.joints.insert(parent, ball, joint, true);
        ball
    }

    /// The `n` rollers of Swedish wheel `w` (driven wheel `index` of module `m`).
    #[allow(clippy::too_many_arguments)]
    fn add_rollers(
        &mut self,
        m: usize,
        index: usize,
        hub: RigidBodyHandle,
        hub_pose: Pose3,
        w: &WheelSpec,
        n: u32,
        parts: &Masses,
        p: &FloorParams,
        moving: &impl Fn(RigidBodyBuilder, Pose3) -> RigidBodyBuilder,
    ) -> (Vec<Roller>, Vec<Seat>) {
        let radius = w.radius();
        let thickness = roller_thickness(radius, p);
        let gamma = w.gamma();
        let Some(b) = barrel(radius, thickness, gamma, n) else {
            return (Vec::new(), Vec::new());
        };
        let points: Vec<_> = b.points.iter().map(|&q| metres(q)).collect();
        let Some(shape) = SharedShape::round_convex_hull(&points, b.border * M) else {
            return (Vec::new(), Vec::new());
        };
        let mut seats = Vec::with_capacity(n as usize);
        let mr = parts.roller;
        let spin = 0.5 * mr * thickness * thickness * KG_M2;
        let tumble = mr * (3.0 * thickness * thickness + b.length * b.length) / 12.0 * KG_M2;
        let bearing = p.multibody.roller_bearing_friction * 1e-3;
        let (sg, cg) = gamma.sin_cos();
        let mut rollers = Vec::with_capacity(n as usize);
        for j in 0..n {
            let theta = std::f64::consts::TAU * f64::from(j) / f64::from(n);
            let (st, ct) = theta.sin_cos();
            // In the hub's frame (x its axle, z up at wheel angle 0): the roller's radius
            // direction, the wheel's tangent there, and the roller's axle at gamma to it.
            let radial = DVec3::new(0.0, st, -ct);
            let tangent = DVec3::new(0.0, ct, st);
            let axle = cg * tangent - sg * DVec3::X;
            let local = pose(b.axle_radius * radial, frame(axle, radial));
            let body = self.bodies.insert(
                moving(RigidBodyBuilder::dynamic(), hub_pose * local).additional_mass_properties(
                    MassProperties::new(
                        rapier3d_f64::prelude::Vector::ZERO,
                        mr,
                        rapier3d_f64::prelude::Vector::new(spin, tumble, tumble),
                    ),
                ),
            );
            self.colliders.insert_with_parent(
                ColliderBuilder::new(shape.clone())
                    .density(0.0)
                    .friction(p.contact.friction)
                    .collision_groups(groups(TREAD, GROUND))
                    .user_data(tag(m, index as u64)),
                body,
                &mut self.bodies,
            );
            let mut joint = GenericJointBuilder::new(JointAxesMask::LOCKED_REVOLUTE_AXES)
                .local_frame1(local)
                .local_frame2(Pose3::IDENTITY)
                .contacts_enabled(false);
            if bearing > 0.0 {
                // Dry friction: a motor holding the roller still, at most the bearing's torque.
                joint = joint
                    .motor_model(JointAxis::AngX, MotorModel::ForceBased)
                    .motor_velocity(JointAxis::AngX, 0.0, BEARING_DAMPING)
                    .motor_max_force(JointAxis::AngX, bearing);
            }
            let joint = self.joints.insert(hub, body, joint.build(), true);
            rollers.push(Roller { body, joint });
            seats.push(Seat {
                local,
                angle: 0.0,
                rate: 0.0,
                on: true,
            });
        }
        (rollers, seats)
    }
}
