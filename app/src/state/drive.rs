//! What the student commands: a body twist or each wheel's speed, from sliders,
//! the keyboard (W/S forward and back, A/D left and right, Q/E turn) or the
//! on-screen joystick; and whether the motor limit is enforced.

use std::ops::RangeInclusive;

use omnimod_sim::{Command, MotorLimit, Twist};
use serde::{Deserialize, Serialize};

/// Twist slider ranges: 200 mm/s is past what 30 rpm wheels give, so the limit can be seen.
pub const TWIST_SPEED_RANGE: RangeInclusive<f64> = -200.0..=200.0;
pub const OMEGA_RANGE: RangeInclusive<f64> = -1.5..=1.5;

/// The app opens at rest: a robot that drives off before the student touches
/// anything teaches nothing and hides the controls' effect.
pub const DEFAULT_TWIST: Twist = Twist::ZERO;

/// Wheel sliders reach beyond the paper's 8.8 rad/s, so over-limit wheels can be tried.
pub const WHEEL_RANGE: RangeInclusive<f64> = -12.0..=12.0;
/// Keys drive at these speeds (mm/s, rad/s): brisk but inside the sliders.
const KEY_SPEED: f64 = 120.0;
const KEY_TURN: f64 = 0.6;
/// With Shift held the keys drive this much slower: fine enough to put a lone module's
/// male tip within the coupler's few millimetres of the socket's axis.
const FINE: f64 = 0.2;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum InputMode {
    #[default]
    Twist,
    Wheels,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DriveInput {
    pub mode: InputMode,
    pub twist: Twist,
    /// Wheel speeds (rad/s) in wheel mode, in the Jacobian's order.
    pub wheels: Vec<f64>,
    /// Scale every wheel down when one would pass 30 rpm, as real motors would.
    pub enforce_limit: bool,
    /// The keyboard is driving: letting go of every key stops the robot.
    #[serde(skip)]
    keys_active: bool,
}

impl Default for DriveInput {
    fn default() -> Self {
        Self {
            mode: InputMode::Twist,
            twist: DEFAULT_TWIST,
            wheels: Vec::new(),
            enforce_limit: false,
            keys_active: false,
        }
    }
}

impl DriveInput {
    pub fn limit(&self) -> MotorLimit {
        MotorLimit {
            enforce: self.enforce_limit,
            ..crate::state::chain_model::LIMIT
        }
    }

    /// The command for a chain with `wheel_count` wheels: one speed per wheel (missing
    /// ones at rest), each in the sliders' range.
    pub fn command(&self, wheel_count: usize) -> Command {
        match self.mode {
            InputMode::Twist => Command::Twist(clamp_twist(self.twist)),
            InputMode::Wheels => Command::Wheels(self.wheel_speeds(wheel_count)),
        }
    }

    /// The wheel mode's speeds for a chain with `wheel_count` wheels.
    pub fn wheel_speeds(&self, wheel_count: usize) -> Vec<f64> {
        let mut speeds = self.wheels.clone();
        speeds.resize(wheel_count, 0.0);
        for w in &mut speeds {
            *w = if w.is_finite() {
                w.clamp(*WHEEL_RANGE.start(), *WHEEL_RANGE.end())
            } else {
                0.0
            };
        }
        speeds
    }

    /// Applies the drive keys held this frame. Holding any of them drives the twist;
    /// letting go of all of them stops.
    pub fn keys(&mut self, held: KeysHeld) {
        let axis = |plus: bool, minus: bool| f64::from(i8::from(plus) - i8::from(minus));
        let any = held.forward
            || held.back
            || held.left
            || held.right
            || held.turn_left
            || held.turn_right;
        if any {
            self.mode = InputMode::Twist;
            let scale = if held.fine { FINE } else { 1.0 };
            self.twist = Twist::new(
                scale * KEY_SPEED * axis(held.forward, held.back),
                scale * KEY_SPEED * axis(held.left, held.right),
                scale * KEY_TURN * axis(held.turn_left, held.turn_right),
            );
            self.keys_active = true;
        } else if self.keys_active {
            self.twist = Twist::ZERO;
            self.keys_active = false;
        }
    }

    /// Whether the keyboard is driving (a key is held).
    pub fn driving_by_keys(&self) -> bool {
        self.keys_active
    }

    /// The joystick's deflection (-1 to 1 each: forward, left) sets the translation.
    pub fn joystick(&mut self, forward: f64, left: f64) {
        if !(forward.is_finite() && left.is_finite()) {
            return;
        }
        self.mode = InputMode::Twist;
        let max = *TWIST_SPEED_RANGE.end();
        self.twist.vx = (forward.clamp(-1.0, 1.0) * max).round();
        self.twist.vy = (left.clamp(-1.0, 1.0) * max).round();
        self.twist.omega = self
            .twist
            .omega
            .clamp(*OMEGA_RANGE.start(), *OMEGA_RANGE.end());
    }
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct KeysHeld {
    pub forward: bool,
    pub back: bool,
    pub left: bool,
    pub right: bool,
    pub turn_left: bool,
    pub turn_right: bool,
    /// Shift: drive slowly, for docking.
    pub fine: bool,
}

/// The twist brought into the sliders' ranges, with non-numbers set to zero.
pub fn clamp_twist(t: Twist) -> Twist {
    let clamp = |v: f64, range: &RangeInclusive<f64>| {
        if v.is_finite() {
            v.clamp(*range.start(), *range.end())
        } else {
            0.0
        }
    };
    Twist::new(
        clamp(t.vx, &TWIST_SPEED_RANGE),
        clamp(t.vy, &TWIST_SPEED_RANGE),
        clamp(t.omega, &OMEGA_RANGE),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn docking_a_lone_module_by_keyboard_was_nearly_impossible() {
        // One frame (0.1 s at most) of a key moved 12 mm or turned 3.4 deg, coarser than
        // the coupler's 6 mm; Shift makes a frame's nudge 2.4 mm or 0.7 deg.
        let mut input = DriveInput::default();
        input.keys(KeysHeld {
            forward: true,
            turn_left: true,
            fine: true,
            ..KeysHeld::default()
        });
        assert_eq!(
            input.twist,
            Twist::new(FINE * KEY_SPEED, 0.0, FINE * KEY_TURN)
        );
        assert!(input.twist.vx * 0.1 < 3.0 && input.twist.omega.to_degrees() * 0.1 < 1.0);
    }

    #[test]
    fn keys_drive_while_held_and_stop_when_released() {
        let mut input = DriveInput::default();
        input.keys(KeysHeld {
            forward: true,
            turn_right: true,
            ..KeysHeld::default()
        });
        assert_eq!(input.twist, Twist::new(KEY_SPEED, 0.0, -KEY_TURN));
        input.keys(KeysHeld::default());
        assert_eq!(input.twist, Twist::ZERO);
        // Without keys the sliders' twist is left alone.
        input.twist = Twist::new(5.0, 0.0, 0.0);
        input.keys(KeysHeld::default());
        assert_eq!(input.twist, Twist::new(5.0, 0.0, 0.0));
    }

    #[test]
    fn wheel_mode_fits_the_wheel_count_and_clamps_bad_values() {
        let input = DriveInput {
            mode: InputMode::Wheels,
            wheels: vec![f64::NAN, 1e9],
            ..DriveInput::default()
        };
        let Command::Wheels(w) = input.command(4) else {
            unreachable!("wheel mode commands wheels");
        };
        assert_eq!(w, vec![0.0, *WHEEL_RANGE.end(), 0.0, 0.0]);
    }

    #[test]
    fn the_joystick_sets_the_translation() {
        let mut input = DriveInput::default();
        input.joystick(1.0, -0.5);
        let max = *TWIST_SPEED_RANGE.end();
        assert_eq!(input.twist, Twist::new(max, -0.5 * max, input.twist.omega));
        input.joystick(f64::NAN, 0.0);
        assert_eq!(input.twist, Twist::new(max, -0.5 * max, input.twist.omega));
    }
}
