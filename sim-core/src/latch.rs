//! The latch arm: a servo turns it up to 53 deg; its pin locks two modules
//! together and the same motion lifts the module's spherical caster off the floor.

use serde::{Deserialize, Serialize};

/// The arm's geometry, in the module's side view (x forward, z up, mm).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Latch {
    /// Servo travel from unlocked (caster down) to locked (rad); the paper's 53 deg.
    pub travel: f64,
    /// How far the caster rises when the arm is locked (the paper's s, mm).
    pub lift: f64,
    /// Radius of the caster ball (mm).
    pub ball_radius: f64,
    /// Angle of the arm below the horizontal, pointing rearward, when unlocked (rad).
    pub rest_angle: f64,
    /// Where the arm's pivot sits along the module, from the axle (mm, forward positive).
    #[serde(default = "default_pivot_x")]
    pub pivot_x: f64,
}

fn default_pivot_x() -> f64 {
    Latch::default().pivot_x
}

impl Default for Latch {
    /// The paper gives the 53 deg travel, not s; 12 mm clears the floor with margin.
    fn default() -> Self {
        Self {
            travel: 53f64.to_radians(),
            lift: 12.0,
            ball_radius: 11.0,
            rest_angle: 80f64.to_radians(),
            pivot_x: -38.0,
        }
    }
}

impl Latch {
    /// Length of the arm that makes a full `travel` lift the ball by `lift`.
    #[must_use]
    pub fn arm_length(&self) -> f64 {
        let drop = self.rest_angle.sin() - (self.rest_angle - self.travel).sin();
        self.lift / drop
    }

    /// Height of the arm's pivot above the floor: the ball touches the floor at rest.
    #[must_use]
    pub fn pivot_height(&self) -> f64 {
        self.ball_radius + self.arm_length() * self.rest_angle.sin()
    }

    /// Ball centre relative to the pivot (rearward distance, height) at servo angle `angle`, clamped to its travel.
    #[must_use]
    pub fn ball_offset(&self, angle: f64) -> (f64, f64) {
        let a = self.rest_angle - angle.clamp(0.0, self.travel);
        let l = self.arm_length();
        (l * a.cos(), -l * a.sin())
    }

    /// Where the ball touches the floor along the module (mm from the axle, forward positive).
    #[must_use]
    pub fn caster_x(&self, angle: f64) -> f64 {
        self.pivot_x - self.ball_offset(angle).0
    }

    /// How far the ball is off the floor at servo angle `angle` (mm): 0 unlocked, `lift` locked.
    #[must_use]
    pub fn caster_lift(&self, angle: f64) -> f64 {
        self.pivot_height() + self.ball_offset(angle).1 - self.ball_radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_caster_touches_the_floor_unlocked_and_rises_by_s_locked() {
        let latch = Latch::default();
        assert!(latch.caster_lift(0.0).abs() < 1e-9);
        assert!((latch.caster_lift(latch.travel) - latch.lift).abs() < 1e-9);
        let half = latch.caster_lift(latch.travel / 2.0);
        assert!(half > 0.0 && half < latch.lift);
        assert!(
            (latch.caster_lift(10.0) - latch.lift).abs() < 1e-9,
            "clamped to the travel"
        );
    }
}
