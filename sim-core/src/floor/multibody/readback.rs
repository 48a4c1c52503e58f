//! What a step did, read back from rapier into each module's state: pose, twist, tilt
//! and heave from the chassis; wheel speeds from the hubs; the ground roller's spin;
//! each wheel's and the caster's load from the floor's contact impulses.

use glam::{DVec2, DVec3};
use rapier3d_f64::math::glamx::EulerRot;
use rapier3d_f64::prelude::RigidBody;

use super::World;
use super::build::{BALL_PART, ModuleBodies, part_of};
use super::convert::{floor_dir, mm};
use super::rollers::spin_angle;
use super::wheel::Wheel;
use crate::design::WheelKind;
use crate::floor::ModuleState;

/// Normal loads on the floor after a step (N): each module's driven wheels, and its
/// balls (the latch's caster first, then its castors).
#[derive(Clone, Debug, Default)]
pub(super) struct Loads {
    pub(super) wheels: Vec<Vec<f64>>,
    pub(super) balls: Vec<Vec<f64>>,
}

impl World {
    /// The floor's push on every tread (N), from the contact impulses of the last step
    /// (`dt`, s): rapier keeps the impulse of the whole step.
    pub(super) fn loads(&self, dt: f64) -> Loads {
        let mut loads = Loads {
            wheels: self
                .modules
                .iter()
                .map(|m| vec![0.0; m.wheels.len()])
                .collect(),
            balls: self
                .modules
                .iter()
                .map(|m| vec![0.0; m.balls.len()])
                .collect(),
        };
        for pair in self.narrow_phase.contact_pairs_with(self.ground) {
            let other = if pair.collider1 == self.ground {
                pair.collider2
            } else {
                pair.collider1
            };
            let Some(c) = self.colliders.get(other) else {
                continue;
            };
            let (m, part) = part_of(c.user_data);
            let force = pair.total_impulse().z.abs() / dt;
            let at = if part >= BALL_PART {
                loads
                    .balls
                    .get_mut(m)
                    .and_then(|b| b.get_mut((part - BALL_PART) as usize))
            } else {
                loads
                    .wheels
                    .get_mut(m)
                    .and_then(|w| w.get_mut(part as usize))
            };
            if let Some(l) = at {
                *l += force;
            }
        }
        loads
    }

    /// Writes module `m`'s state after a step of `dt` seconds; `false` if rapier gave
    /// something non-finite (the state is then left as it was).
    pub(super) fn read_module(
        &self,
        mb: &ModuleBodies,
        s: &mut ModuleState,
        loads: &Loads,
        m: usize,
        dt: f64,
    ) -> bool {
        let Some(chassis) = self.bodies.get(mb.chassis) else {
            return false;
        };
        let at = chassis.translation();
        let (yaw, pitch, roll) = chassis.rotation().to_euler(EulerRot::ZYX);
        let origin = mm(at);
        let v = mm(chassis.velocity_at_point(at));
        let omega = floor_dir(chassis.angvel());
        let state_ok = origin.is_finite() && v.is_finite() && omega.is_finite();
        if !(state_ok && yaw.is_finite() && pitch.is_finite() && roll.is_finite()) {
            return false;
        }
        let tau = std::f64::consts::TAU;
        let turn = yaw - s.pose.theta;
        s.pose.theta += turn - (turn / tau).round() * tau;
        s.pose.x = origin.x;
        s.pose.y = origin.y;
        s.velocity = DVec3::new(v.x, v.y, omega.z);
        s.pitch = pitch;
        s.roll = roll;
        s.heave = origin.z - mb.ride;
        let rot = DVec2::from_angle(s.pose.theta);
        let design = std::sync::Arc::clone(&s.design);
        for (w, (local, wheel)) in design.driven_wheels(0, 0.0).zip(&mb.wheels).enumerate() {
            let Some(hub) = self.bodies.get(wheel.hub) else {
                continue;
            };
            let axle = floor_dir(*chassis.rotation() * super::convert::dir(wheel.axle));
            let speed = (floor_dir(hub.angvel()) - omega).dot(axle);
            if speed.is_finite() {
                s.wheel_speed[w] = speed;
            }
            let rho = rot.rotate(local.position);
            let drive = rot.rotate(local.drive_direction());
            let point = s.velocity.truncate() + s.velocity.z * rho.perp();
            let slip = point - drive * (local.radius * s.wheel_speed[w]);
            s.axle_slip[w] = if local.kind == WheelKind::Fixed {
                slip.length()
            } else {
                slip.dot(rot.rotate(local.roller_axis()))
            };
            if let Some((angle, rate)) = self.ground_roller(hub, wheel) {
                s.roller_angle[w] = angle.rem_euclid(tau);
                s.roller_rate[w] = rate;
            } else {
                // A fixed wheel: its tyre has no rollers.
                s.roller_rate[w] = 0.0;
            }
            s.wheel_angle[w] = (s.wheel_angle[w] + dt * s.wheel_speed[w]).rem_euclid(tau);
            s.encoder[w] += dt * s.wheel_speed[w];
            s.wheel_load[w] = loads
                .wheels
                .get(m)
                .and_then(|l| l.get(w))
                .copied()
                .unwrap_or(0.0);
        }
        s.caster_load = loads
            .balls
            .get(m)
            .and_then(|b| b.first())
            .copied()
            .unwrap_or(0.0);
        true
    }

    /// The angle (rad) and spin rate (rad/s, about its axle) of the roller of `wheel` now
    /// lowest, the one on the floor.
    fn ground_roller(&self, hub: &RigidBody, wheel: &Wheel) -> Option<(f64, f64)> {
        let bodies = &self.bodies;
        let (roller, body) = wheel
            .rollers
            .iter()
            .filter_map(|r| Some((r, bodies.get(r.body).filter(|b| b.is_enabled())?)))
            .min_by(|a, b| a.1.translation().z.total_cmp(&b.1.translation().z))?;
        let angle = spin_angle(*hub.rotation() * roller.local.rotation, *body.rotation());
        let axle = *body.rotation() * rapier3d_f64::prelude::Vector::X;
        let rate = (body.angvel() - hub.angvel()).dot(axle);
        Some((angle, rate))
    }
}
