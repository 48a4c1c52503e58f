//! Which rollers are bodies: the few nearest the floor.
//!
//! Of a wheel's rollers only the one under the hub and its two neighbours can touch a
//! level floor (each covers 360/n deg of the wheel; the next ones out sit well clear of
//! it). The others are switched off in rapier: no body, no joint, no contact to solve,
//! their mass carried by the hub (`build` gives the hub the mass and ring inertia of the
//! rollers that are off at any time, a constant number). As the wheel turns, a roller
//! coming down is switched on where its hub puts it, spinning as it was when it left;
//! a roller going up is switched off and keeps its angle and spin. A 10-roller wheel
//! solves 3 rollers instead of 10, a 4-module chain 24 bodies instead of 80.

use rapier3d_f64::prelude::{Pose3, RigidBodyHandle, Rotation, Vector};

use super::build::Wheel;
use super::world::World;

/// Rollers of a wheel that are bodies at once.
pub(super) const ON: usize = 3;

/// One roller's place on its hub and what it keeps while switched off.
#[derive(Clone, Copy, Debug)]
pub(super) struct Seat {
    /// The roller's frame on the hub at spin angle 0: x along its axle.
    pub(super) local: Pose3,
    /// Its spin angle (rad) and rate (rad/s) relative to the hub, kept while it is off.
    pub(super) angle: f64,
    pub(super) rate: f64,
    pub(super) on: bool,
}

/// Whether roller `j` of `n` is among the [`ON`] nearest wheel angle `down` (rad, the
/// floor's direction in the hub's frame measured like the rollers' places).
pub(super) fn near_floor(j: usize, n: usize, down: f64) -> bool {
    if n <= ON {
        return true;
    }
    let span = std::f64::consts::TAU / n as f64;
    let nearest = (down / span).round().rem_euclid(n as f64) as usize;
    let d = (j + n - nearest) % n;
    d.min(n - d) <= ON / 2
}

impl World {
    /// Switches each wheel's rollers on and off for where the floor is now.
    pub(super) fn seat_rollers(&mut self, wheel: &mut Wheel) {
        let Some(hub) = self.bodies.get(wheel.hub) else {
            return;
        };
        let (hub_pose, hub_v, hub_w) = (*hub.position(), hub.linvel(), hub.angvel());
        let hub_com = hub.center_of_mass();
        // The floor's direction in the hub's frame: radius direction (0, sin a, -cos a).
        let d = hub_pose.rotation.inverse() * -Vector::Z;
        let down = d.y.atan2(-d.z);
        let n = wheel.rollers.len();
        for j in 0..n {
            let want = near_floor(j, n, down);
            let (body, joint) = (wheel.rollers[j].body, wheel.rollers[j].joint);
            let seat = &mut wheel.seats[j];
            if want == seat.on {
                continue;
            }
            seat.on = want;
            let Some(rb) = self.bodies.get_mut(body) else {
                continue;
            };
            if want {
                let place = hub_pose
                    * seat.local
                    * Pose3::from_rotation(Rotation::from_rotation_x(seat.angle));
                let axle = place.rotation * Vector::X;
                rb.set_position(place, true);
                rb.set_linvel(hub_v + hub_w.cross(place.translation - hub_com), true);
                rb.set_angvel(hub_w + axle * seat.rate, true);
                rb.set_enabled(true);
            } else {
                let rel = (hub_pose * seat.local).inverse() * *rb.position();
                let half = rel.rotation.x.clamp(-1.0, 1.0).asin();
                seat.angle = if rel.rotation.w < 0.0 {
                    -2.0 * half
                } else {
                    2.0 * half
                };
                let axle = rb.rotation() * Vector::X;
                seat.rate = (rb.angvel() - hub_w).dot(axle);
                rb.set_enabled(false);
            }
            let _ = joint;
        }
    }

    /// [`World::seat_rollers`] for every wheel of every module.
    pub(super) fn seat_all_rollers(&mut self) {
        let mut modules = std::mem::take(&mut self.modules);
        for m in &mut modules {
            for w in &mut m.wheels {
                self.seat_rollers(w);
            }
        }
        self.modules = modules;
    }
}

/// Whether a body is a roller now switched off.
#[allow(dead_code)]
pub(super) fn is_off(world: &World, body: RigidBodyHandle) -> bool {
    world.bodies.get(body).is_some_and(|b| !b.is_enabled())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_roller_under_the_hub_and_its_neighbours_are_on() {
        let span = std::f64::consts::TAU / 10.0;
        let on: Vec<usize> = (0..10).filter(|&j| near_floor(j, 10, 0.1)).collect();
        assert_eq!(on, [0, 1, 9]);
        let on: Vec<usize> = (0..10).filter(|&j| near_floor(j, 10, 4.6 * span)).collect();
        assert_eq!(on, [4, 5, 6]);
        assert_eq!((0..10).filter(|&j| near_floor(j, 10, -7.0)).count(), ON);
        assert!(
            (0..3).all(|j| near_floor(j, 3, 1.0)),
            "three rollers: all on"
        );
    }
}
