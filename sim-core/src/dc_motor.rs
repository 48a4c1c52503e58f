//! The prototype's gear motors and their L298N bridge: a permanent-magnet DC motor,
//! seen at the wheel through its gearbox, driven by a PWM duty.
//!
//! The data sheet gives two points of the torque-speed line at the rated voltage: the
//! no-load speed (30 rpm) and the stall torque (2 kg cm). A DC motor's line is
//! `torque = stall * (V / V_rated - speed / no_load)`, and its armature current is the
//! torque over the torque constant `k = V_rated / no_load` (an ideal gearbox: the line
//! fixes k and the resistance, and nothing else is needed to get power).
//!
//! The prototype's firmware drives the bridge open loop: the duty is the wanted speed
//! over the speed the motor reaches at full duty, so a loaded wheel turns slower than
//! told. `motor_gain` adds an optional proportional speed loop on top.

use crate::floor::ContactParams;

/// One wheel's motor and bridge, in the floor's units (rad/s, kg mm^2/s^2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DcMotor {
    /// No-load speed at the rated voltage (rad/s).
    pub no_load_speed: f64,
    /// Stall torque at the rated voltage (kg mm^2/s^2).
    pub stall_torque: f64,
    /// The voltage the data sheet's line is given at (V).
    pub rated_voltage: f64,
    /// The battery's voltage (V).
    pub battery_voltage: f64,
    /// What the bridge's transistors drop at full duty (V): the L298N's saturation voltages.
    pub bridge_drop: f64,
    /// Gain of the optional speed loop (0: open loop, the prototype's).
    pub speed_gain: f64,
}

/// Torque per newton metre in the floor's units (kg mm^2/s^2).
const NEWTON_METRE: f64 = 1e6;

impl DcMotor {
    /// The voltage across the motor at full duty (V, never below a millivolt).
    #[must_use]
    pub fn supply(&self) -> f64 {
        (self.battery_voltage - self.bridge_drop).max(1e-3)
    }

    /// The speed a free wheel reaches at full duty (rad/s).
    #[must_use]
    pub fn full_speed(&self) -> f64 {
        self.no_load_speed * self.supply() / self.rated_voltage
    }

    /// Torque lost per rad/s of speed (the back-EMF's slope of the line, kg mm^2/s per rad).
    #[must_use]
    pub fn damping(&self) -> f64 {
        self.stall_torque / self.no_load_speed
    }

    /// The PWM duty (-1 to 1) the firmware sets for `command` (rad/s) with the wheel at `speed`.
    #[must_use]
    pub fn duty(&self, command: f64, speed: f64) -> f64 {
        let wanted = command + self.speed_gain * (command - speed);
        (wanted / self.full_speed()).clamp(-1.0, 1.0)
    }

    /// Torque at the wheel (kg mm^2/s^2) at `duty` and `speed`.
    #[must_use]
    pub fn torque(&self, duty: f64, speed: f64) -> f64 {
        self.damping() * (duty * self.full_speed() - speed)
    }

    /// The torque the firmware's duty gives, as a line in the new speed `s'` for an
    /// implicit step: `stiffness * (set_point - s')`, equal to [`DcMotor::torque`] at the
    /// present `speed`. The stiffness is the loop's slope while the duty is inside its
    /// limits; at a limit the set point moves instead, so a step can never carry the wheel
    /// past what it was told (open loop, the slope is the motor's own and the line exact).
    #[must_use]
    pub fn linear(&self, command: f64, speed: f64) -> (f64, f64) {
        let k = self.damping() * (1.0 + self.speed_gain);
        let torque = self.torque(self.duty(command, speed), speed);
        (k, speed + torque / k)
    }

    /// Armature current (A) at `duty` and `speed`.
    #[must_use]
    pub fn current(&self, duty: f64, speed: f64) -> f64 {
        let k = self.rated_voltage / self.no_load_speed;
        self.torque(duty, speed) / NEWTON_METRE / k
    }

    /// Power the battery gives the bridge (W) at `duty` and `speed`. A braking motor
    /// pushes current back through the bridge's diodes; none of it is counted as recovered.
    #[must_use]
    pub fn battery_power(&self, duty: f64, speed: f64) -> f64 {
        (self.battery_voltage * duty * self.current(duty, speed)).max(0.0)
    }
}

impl ContactParams {
    /// Each wheel's motor and bridge.
    #[must_use]
    pub fn motor(&self) -> DcMotor {
        DcMotor {
            no_load_speed: self.no_load_speed(),
            stall_torque: self.stall_torque(),
            rated_voltage: self.motor_voltage,
            battery_voltage: self.battery_voltage,
            bridge_drop: self.bridge_drop,
            speed_gain: self.motor_gain,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn prototype() -> DcMotor {
        ContactParams::default().motor()
    }

    #[test]
    fn the_line_passes_through_the_data_sheets_two_points_at_the_rated_voltage() {
        let m = DcMotor {
            battery_voltage: 6.0,
            bridge_drop: 0.0,
            ..prototype()
        };
        let w0 = 30.0 * std::f64::consts::TAU / 60.0;
        assert!(
            (m.torque(1.0, 0.0) - 2.0 * 98_100.0).abs() < 1e-6,
            "stall: 2 kg cm"
        );
        assert!(m.torque(1.0, w0).abs() < 1e-6, "no load at 30 rpm");
        assert!(
            (m.torque(0.5, 0.0) - 98_100.0).abs() < 1e-6,
            "half duty, half torque"
        );
    }

    #[test]
    fn open_loop_duty_is_the_wanted_speed_over_the_full_speed_and_saturates() {
        let m = prototype();
        let full = m.full_speed();
        assert!((m.duty(full / 2.0, 0.0) - 0.5).abs() < 1e-12);
        assert!(
            (m.duty(full / 2.0, full) - 0.5).abs() < 1e-12,
            "open loop ignores speed"
        );
        assert!((m.duty(3.0 * full, 0.0) - 1.0).abs() < 1e-12);
        assert!((m.duty(-3.0 * full, 0.0) + 1.0).abs() < 1e-12);
    }

    #[test]
    fn a_loaded_open_loop_wheel_turns_slower_than_told_and_the_loop_closes_the_gap() {
        let open = prototype();
        let closed = DcMotor {
            speed_gain: 10.0,
            ..open
        };
        let load = 0.2 * open.stall_torque;
        let speed_under = |m: &DcMotor| {
            // Steady state: the linear torque equals the load.
            let (k, set) = m.linear(1.0, 1.0);
            set - load / k
        };
        let (so, sc) = (speed_under(&open), speed_under(&closed));
        assert!(so < 1.0 && sc < 1.0 && sc > so, "{so} {sc}");
    }

    #[test]
    fn power_is_voltage_times_current_and_a_stalled_motor_draws_the_most() {
        let m = prototype();
        let stall = m.battery_power(1.0, 0.0);
        let free = m.battery_power(1.0, m.full_speed());
        assert!(stall > 0.0 && free.abs() < 1e-9, "{stall} {free}");
        let i = m.current(1.0, 0.0);
        assert!((stall - m.battery_voltage * i).abs() < 1e-9);
        assert!(
            m.battery_power(0.0, 1.0) == 0.0,
            "braking is not counted as recovered"
        );
    }

    #[test]
    fn the_linear_form_matches_the_torque_on_both_sides_of_the_duty_limit() {
        let m = DcMotor {
            speed_gain: 2.0,
            ..prototype()
        };
        for (cmd, speed) in [(1.0, 0.9), (1.0, -3.0), (-2.0, 0.5), (50.0, 1.0)] {
            let (k, set) = m.linear(cmd, speed);
            let want = m.torque(m.duty(cmd, speed), speed);
            assert!((k * (set - speed) - want).abs() < 1e-6 * want.abs().max(1.0));
        }
    }

    #[test]
    fn an_implicit_step_through_a_stiff_speed_loop_never_overshoots_the_command() {
        let m = DcMotor {
            speed_gain: 50.0,
            ..prototype()
        };
        let (inertia, dt, command) = (1000.0, 0.005, 0.8 * m.full_speed());
        let mut speed: f64 = 0.0;
        for _ in 0..2000 {
            let (k, set) = m.linear(command, speed);
            let next = (inertia * speed + dt * k * set) / (inertia + dt * k);
            assert!(
                next >= speed - 1e-12 && next <= command + 1e-9,
                "{speed} -> {next}"
            );
            speed = next;
        }
        assert!(
            (speed - command).abs() < 1e-6 * command,
            "{speed} vs {command}"
        );
    }
}
