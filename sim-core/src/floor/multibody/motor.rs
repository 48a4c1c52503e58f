//! Each wheel's motor as rapier sees it: the open-loop PWM drive of the prototype's
//! L298N, a torque-speed line.
//!
//! A DC motor at duty `u` gives `torque = D (u w_full - speed)` with `D = stall / no_load`:
//! exactly what a velocity motor of target `u w_full` and damping `D` applies, which rapier
//! solves implicitly with the rest of the step (stable at any step, no overshoot).

use crate::floor::params::ContactParams;

use super::convert::NM_PER_FLOOR;

/// One wheel's drive, from the torque-speed line of the robot's physics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Drive {
    /// No-load speed at full duty (rad/s).
    pub(super) full_speed: f64,
    /// Stall torque at full duty (N m).
    pub(super) stall: f64,
    /// Gain of the optional speed loop (0 open loop).
    pub(super) gain: f64,
}

impl Drive {
    pub(super) fn new(c: &ContactParams) -> Self {
        Self {
            full_speed: c.no_load_speed(),
            stall: c.stall_torque() * NM_PER_FLOOR,
            gain: 0.0,
        }
    }

    /// Torque lost per rad/s (N m s/rad): the back-EMF's slope.
    pub(super) fn damping(&self) -> f64 {
        self.stall / self.full_speed.max(f64::MIN_POSITIVE)
    }

    /// The PWM duty (-1 to 1) for `command` (rad/s) with the wheel at `speed`.
    pub(super) fn duty(&self, command: f64, speed: f64) -> f64 {
        let wanted = command + self.gain * (command - speed);
        (wanted / self.full_speed.max(f64::MIN_POSITIVE)).clamp(-1.0, 1.0)
    }

    /// Torque at the wheel (N m) at `duty` and `speed`.
    pub(super) fn torque(&self, duty: f64, speed: f64) -> f64 {
        self.damping() * (duty * self.full_speed - speed)
    }

    /// Power the battery gives (W): the supply voltage times the current, with the line's
    /// torque constant `V / no_load`, so `duty * full_speed * torque`. A braking motor's
    /// current goes back through the bridge's diodes and is not recovered.
    pub(super) fn battery_power(&self, duty: f64, speed: f64) -> f64 {
        (duty * self.full_speed * self.torque(duty, speed)).max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_line_stalls_at_the_stall_torque_and_spins_free_at_the_no_load_speed() {
        let d = Drive::new(&ContactParams::default());
        // 2 kg cm = 0.196 N m; 30 rpm = pi rad/s.
        assert!((d.torque(1.0, 0.0) - 0.1962).abs() < 1e-9);
        assert!(d.torque(1.0, std::f64::consts::PI).abs() < 1e-9);
        assert!((d.duty(0.5 * std::f64::consts::PI, 0.0) - 0.5).abs() < 1e-12);
        assert!((d.duty(100.0, 0.0) - 1.0).abs() < 1e-15, "saturates");
        // Free running draws nothing; a stalled motor draws its stall torque times full speed.
        assert!(d.battery_power(1.0, std::f64::consts::PI).abs() < 1e-12);
        assert!((d.battery_power(1.0, 0.0) - 0.1962 * std::f64::consts::PI).abs() < 1e-9);
        assert!(
            d.battery_power(0.0, 3.0).abs() < 1e-15,
            "braking is not counted as recovered"
        );
    }
}
