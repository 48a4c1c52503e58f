//! One driven wheel: its hub on a motored axle, and the barrel rollers of a Swedish
//! wheel on their bearings (a fixed wheel has a tyre instead).
//!
//! In the hub's frame x is the axle (a positive wheel speed turns the hub about it) and
//! z is up at wheel angle 0. Roller `j` of `n` sits at wheel angle `2 pi j / n`, its axle
//! at `gamma` to the wheel's tangent there, so that under the hub it lies along the
//! kinematic model's roller axis (`Wheel::roller_axis`).

use glam::DVec3;
use rapier3d_f64::prelude::{
    ColliderBuilder, GenericJointBuilder, ImpulseJointHandle, JointAxesMask, JointAxis,
    MassProperties, MotorModel, Pose3, RigidBodyHandle, SharedShape, Vector,
};

use super::World;
use super::barrel::barrel;
use super::convert::{KG_M2, M, dir, frame, metres, pose};
use super::parts::Masses;
use super::placement::{Placement, about_x, groups};
use super::world::{GROUND, TREAD};
use crate::design::WheelSpec;
use crate::floor::FloorParams;

/// Half the width of a fixed wheel's tyre (mm).
const TYRE_HALF_WIDTH: f64 = 10.0;
/// How hard a dry-friction motor (a roller's bearing, a ball's rolling resistance)
/// resists slipping past its friction torque (N m s/rad): hard, so the friction is a
/// Coulomb torque, at most the motor's.
pub(super) const DRY_DAMPING: f64 = 1.0;

/// One roller on its hub.
#[derive(Clone, Copy, Debug)]
pub(super) struct Roller {
    pub(super) body: RigidBodyHandle,
    /// The roller's frame on the hub at spin angle 0: x along its axle.
    pub(super) local: Pose3,
    /// Its spin angle (rad) and rate (rad/s) relative to the hub, kept while it is off.
    pub(super) angle: f64,
    pub(super) rate: f64,
    /// Whether it is a body now (see `rollers`).
    pub(super) on: bool,
}

/// One driven wheel: its hub on the chassis, and its rollers (none on a fixed wheel).
#[derive(Clone, Debug)]
pub(super) struct Wheel {
    pub(super) hub: RigidBodyHandle,
    pub(super) joint: ImpulseJointHandle,
    /// The axle in the chassis frame: a positive wheel speed turns the hub about it.
    pub(super) axle: DVec3,
    pub(super) rollers: Vec<Roller>,
    /// How many of its rollers are bodies at once (see `rollers`).
    pub(super) active: usize,
}

/// A roller's radius at its middle on a wheel of `radius` (mm): the physics panel's, no
/// more than 60 % of the wheel's, so a design's small wheel keeps rollers in proportion.
fn roller_thickness(radius: f64, p: &FloorParams) -> f64 {
    p.rollers.radius.min(0.6 * radius)
}

impl World {
    /// Adds wheel `w` (`n` rollers, none for a fixed wheel) at `place` (mm, chassis
    /// frame), turned to (angle rad, speed rad/s), its colliders tagged `tagged`.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn add_wheel(
        &mut self,
        chassis: RigidBodyHandle,
        place: DVec3,
        w: &WheelSpec,
        (angle, speed): (f64, f64),
        n: u32,
        parts: &Masses,
        p: &FloorParams,
        tagged: u128,
        at: &Placement,
    ) -> Wheel {
        let (sb, cb) = w.beta().sin_cos();
        // A positive wheel speed drives the contact along (-sin beta, cos beta): the hub
        // turns about z x that direction.
        let axle = DVec3::new(-cb, -sb, 0.0);
        let hub_frame = frame(axle, DVec3::Z.cross(axle));
        let hub_pose = at.chassis * pose(place, hub_frame * about_x(angle));
        let radius = w.radius();
        let hub_mass = if n > 0 { parts.hub } else { parts.tyre };
        // The hub carries the rollers that are switched off (see `rollers`): their mass
        // on the ring of their axles.
        let active = p.multibody.rollers_on();
        let off = (n as usize).saturating_sub(active);
        let ring = off as f64 * parts.roller;
        let ring_radius = radius - roller_thickness(radius, p);
        let ring_inertia = ring * ring_radius * ring_radius * KG_M2;
        let across = hub_mass * radius * radius / 4.0 * KG_M2 + ring_inertia / 2.0;
        // The gear motor's inertia, seen at the wheel, turns with the hub.
        let spin = 2.0 * across + p.contact.wheel_inertia * KG_M2;
        let spin_axis = at.chassis.rotation * dir(axle);
        let hub = self.bodies.insert(
            at.body(hub_pose)
                .angvel(at.angvel() + spin_axis * speed)
                .additional_mass_properties(MassProperties::new(
                    Vector::ZERO,
                    hub_mass + ring,
                    Vector::new(spin, across, across),
                )),
        );
        // The motor: a velocity motor whose damping is the torque-speed line's slope (see
        // `motor`); each step sets its target from the duty.
        let axle_joint = GenericJointBuilder::new(JointAxesMask::LOCKED_REVOLUTE_AXES)
            .local_frame1(pose(place, hub_frame))
            .local_frame2(Pose3::IDENTITY)
            .contacts_enabled(false)
            .motor_model(JointAxis::AngX, MotorModel::ForceBased)
            .motor_velocity(JointAxis::AngX, 0.0, 0.0)
            .build();
        let joint = self.joints.insert(chassis, hub, axle_joint, true);
        let rollers = if n > 0 {
            self.add_rollers(hub, hub_pose, w, n, parts, p, tagged, at)
        } else {
            let tyre = ColliderBuilder::cylinder(TYRE_HALF_WIDTH * M, radius * M)
                // parry's cylinder stands on its y axis; the hub turns about x.
                .rotation(Vector::new(0.0, 0.0, -std::f64::consts::FRAC_PI_2))
                .density(0.0)
                .friction(p.contact.friction)
                .collision_groups(groups(TREAD, GROUND))
                .user_data(tagged);
            self.colliders
                .insert_with_parent(tyre, hub, &mut self.bodies);
            Vec::new()
        };
        let mut wheel = Wheel {
            hub,
            joint,
            axle,
            rollers,
            active,
        };
        self.seat_rollers(&mut wheel);
        wheel
    }

    /// The `n` rollers of Swedish wheel `w` on `hub`.
    #[allow(clippy::too_many_arguments)]
    fn add_rollers(
        &mut self,
        hub: RigidBodyHandle,
        hub_pose: Pose3,
        w: &WheelSpec,
        n: u32,
        parts: &Masses,
        p: &FloorParams,
        tagged: u128,
        at: &Placement,
    ) -> Vec<Roller> {
        let radius = w.radius();
        let thickness = roller_thickness(radius, p);
        let gamma = w.gamma();
        let Some(b) = barrel(radius, thickness, gamma, n) else {
            return Vec::new();
        };
        let points: Vec<_> = b.points.iter().map(|&q| metres(q)).collect();
        let Some(shape) = SharedShape::round_convex_hull(&points, b.border * M) else {
            return Vec::new();
        };
        let mr = parts.roller;
        let spin = 0.5 * mr * thickness * thickness * KG_M2;
        let tumble = mr * (3.0 * thickness * thickness + b.length * b.length) / 12.0 * KG_M2;
        let bearing = p.multibody.roller_bearing_friction * 1e-3;
        let (sg, cg) = gamma.sin_cos();
        let mut rollers = Vec::with_capacity(n as usize);
        for j in 0..n {
            let theta = std::f64::consts::TAU * f64::from(j) / f64::from(n);
            let (st, ct) = theta.sin_cos();
            // The roller's radius direction, the wheel's tangent there, and the roller's
            // axle at gamma to it.
            let radial = DVec3::new(0.0, st, -ct);
            let tangent = DVec3::new(0.0, ct, st);
            let axle = cg * tangent - sg * DVec3::X;
            let local = pose(b.axle_radius * radial, frame(axle, radial));
            let body =
                self.bodies
                    .insert(at.body(hub_pose * local).additional_mass_properties(
                        MassProperties::new(Vector::ZERO, mr, Vector::new(spin, tumble, tumble)),
                    ));
            self.colliders.insert_with_parent(
                ColliderBuilder::new(shape.clone())
                    .density(0.0)
                    .friction(p.contact.friction)
                    .collision_groups(groups(TREAD, GROUND))
                    .user_data(tagged),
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
                    .motor_velocity(JointAxis::AngX, 0.0, DRY_DAMPING)
                    .motor_max_force(JointAxis::AngX, bearing);
            }
            // Switched off with its roller (rapier disables a disabled body's joints).
            self.joints.insert(hub, body, joint.build(), true);
            rollers.push(Roller {
                body,
                local,
                angle: 0.0,
                rate: 0.0,
                on: true,
            });
        }
        rollers
    }
}
