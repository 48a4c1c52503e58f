//! Which rollers are bodies: the few nearest the floor
//! (`MultibodyParams::active_rollers`, by default 3).
//!
//! Of a wheel's rollers only the one under the hub and its two neighbours can touch a
//! level floor (each covers 360/n deg of the wheel; the next ones out sit well clear of
//! it). The others are switched off in rapier: no body, no joint, no contact to solve,
//! their mass carried by the hub (`wheel` gives the hub the mass and ring inertia of the
//! rollers that are off at any time, a constant number). As the wheel turns, a roller
//! coming down is switched on where its hub puts it, spinning as it was when it left;
//! a roller going up is switched off and keeps its angle and spin. A 10-roller wheel
//! solves 3 rollers instead of 10, a 4-module chain 24 bodies instead of 80.

use rapier3d_f64::prelude::{Pose3, Rotation, Vector};

use super::World;
use super::wheel::Wheel;

/// Whether roller `j` of `n` is among the `on` nearest wheel angle `down` (rad, the
/// floor's direction in the hub's frame measured like the rollers' places); of two
/// as near, the lower-numbered.
pub(super) fn near_floor(j: usize, n: usize, down: f64, on: usize) -> bool {
    if n <= on {
        return true;
    }
    let span = std::f64::consts::TAU / n as f64;
    let nearest = (down / span).round().rem_euclid(n as f64) as usize;
    // Rollers by how many places they sit from the one under the hub; at an equal
    // count, the side `down` leans to first.
    let lean = (down / span - (down / span).round()) >= 0.0;
    let d = (j + n - nearest) % n;
    let (places, side) = if d <= n - d {
        (d, lean)
    } else {
        (n - d, !lean)
    };
    let rank = if places == 0 {
        0
    } else {
        2 * places - usize::from(side)
    };
    rank < on
}

impl World {
    /// Switches a wheel's rollers on and off for where the floor is now.
    pub(super) fn seat_rollers(&mut self, wheel: &mut Wheel) {
        let Some(hub) = self.bodies.get(wheel.hub) else {
            return;
        };
        let (hub_pose, hub_v, hub_w) = (*hub.position(), hub.linvel(), hub.angvel());
        let hub_com = hub.center_of_mass();
        // The floor's direction in the hub's frame, where roller j's radius direction
        // is (0, sin a, -cos a) at its wheel angle a.
        let d = hub_pose.rotation.inverse() * -Vector::Z;
        let down = d.y.atan2(-d.z);
        let n = wheel.rollers.len();
        for (j, roller) in wheel.rollers.iter_mut().enumerate() {
            let want = near_floor(j, n, down, wheel.active);
            if want == roller.on {
                continue;
            }
            roller.on = want;
            let Some(rb) = self.bodies.get_mut(roller.body) else {
                continue;
            };
            let seat = hub_pose * roller.local;
            if want {
                let place = seat * Pose3::from_rotation(Rotation::from_rotation_x(roller.angle));
                let axle = place.rotation * Vector::X;
                rb.set_position(place, true);
                rb.set_linvel(hub_v + hub_w.cross(place.translation - hub_com), true);
                rb.set_angvel(hub_w + axle * roller.rate, true);
                rb.set_enabled(true);
            } else {
                roller.angle = spin_angle(seat.rotation, *rb.rotation());
                roller.rate = (rb.angvel() - hub_w).dot(*rb.rotation() * Vector::X);
                rb.set_enabled(false);
            }
        }
    }

    /// [`World::seat_rollers`] for every wheel of every module.
    pub(super) fn seat_all_rollers(&mut self) {
        let mut modules = std::mem::take(&mut self.modules);
        for w in modules.iter_mut().flat_map(|m| m.wheels.iter_mut()) {
            self.seat_rollers(w);
        }
        self.modules = modules;
    }
}

/// The angle (rad) a body at `turned` is turned about its seat's x axis from `seat`.
pub(super) fn spin_angle(seat: Rotation, turned: Rotation) -> f64 {
    let rel = seat.inverse() * turned;
    let half = rel.x.clamp(-1.0, 1.0).asin();
    if rel.w < 0.0 { -2.0 * half } else { 2.0 * half }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_spin_angle_is_measured_about_the_seats_axle_either_way_round() {
        let seat = Rotation::from_rotation_z(0.7);
        for angle in [0.3, -1.2, 3.0] {
            let turned = seat * Rotation::from_rotation_x(angle);
            assert!((spin_angle(seat, turned) - angle).abs() < 1e-12, "{angle}");
        }
    }

    #[test]
    fn the_roller_under_the_hub_and_its_neighbours_are_on() {
        let span = std::f64::consts::TAU / 10.0;
        let on: Vec<usize> = (0..10).filter(|&j| near_floor(j, 10, 0.1, 3)).collect();
        assert_eq!(on, [0, 1, 9]);
        let on: Vec<usize> = (0..10)
            .filter(|&j| near_floor(j, 10, 4.6 * span, 3))
            .collect();
        assert_eq!(on, [4, 5, 6]);
        assert_eq!((0..10).filter(|&j| near_floor(j, 10, -7.0, 3)).count(), 3);
        assert!(
            (0..3).all(|j| near_floor(j, 3, 1.0, 3)),
            "three rollers: all on"
        );
    }

    #[test]
    fn any_number_of_the_nearest_rollers_can_be_on() {
        let span = std::f64::consts::TAU / 10.0;
        let nearest = |down: f64, on: usize| -> Vec<usize> {
            (0..10).filter(|&j| near_floor(j, 10, down, on)).collect()
        };
        assert_eq!(nearest(0.1, 1), [0]);
        // Leaning towards roller 1: it comes before roller 9.
        assert_eq!(nearest(0.2 * span, 2), [0, 1]);
        assert_eq!(nearest(-0.2 * span, 2), [0, 9]);
        assert_eq!(nearest(4.6 * span, 4), [3, 4, 5, 6]);
        assert_eq!(nearest(0.1, 10), (0..10).collect::<Vec<_>>());
        assert_eq!(nearest(0.1, 64), (0..10).collect::<Vec<_>>());
        for on in 1..=10 {
            assert_eq!(nearest(2.3, on).len(), on, "{on}");
        }
    }
}
