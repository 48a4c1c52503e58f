//! What each step sets on the joints before rapier steps: every wheel's motor, every
//! latch servo, and the balls' rolling resistance.

use rapier3d_f64::prelude::JointAxis;

use super::World;
use super::build::{ModuleBodies, SERVO_DAMPING, SERVO_STIFFNESS};
use super::convert::NM_PER_FLOOR;
use crate::dc_motor::DcMotor;

impl World {
    /// Turns a module's latch servo towards `latch` (rad).
    pub(super) fn turn_servo(&mut self, mb: &ModuleBodies, latch: f64) {
        if let Some(j) = self.joints.get_mut(mb.arm_joint, false) {
            j.data
                .set_motor_position(JointAxis::AngX, latch, SERVO_STIFFNESS, SERVO_DAMPING);
        }
    }

    /// Sets each wheel's motor from its command (rad/s) and its speed now: rapier's
    /// velocity motor is the motor's torque line in the new speed (`DcMotor::linear`),
    /// solved implicitly with the rest of the step, so no step overshoots.
    pub(super) fn drive_wheels(
        &mut self,
        mb: &ModuleBodies,
        commands: &[f64],
        speeds: &[f64],
        motor: &DcMotor,
    ) {
        for (wheel, (&command, &speed)) in mb.wheels.iter().zip(commands.iter().zip(speeds)) {
            let (stiffness, set_point) = motor.linear(command, speed);
            if let Some(j) = self.joints.get_mut(wheel.joint, false) {
                j.data
                    .set_motor_velocity(JointAxis::AngX, set_point, stiffness * NM_PER_FLOOR);
            }
        }
    }

    /// Resists each ball's rolling with a dry torque of `resistance` times its load
    /// (`loads`, N, the last step's) times its radius: a rolling-resistance coefficient.
    pub(super) fn resist_rolling(&mut self, mb: &ModuleBodies, loads: &[f64], resistance: f64) {
        for (ball, &load) in mb.balls.iter().zip(loads) {
            let torque = resistance * load * ball.radius * 1e-3;
            if let Some(j) = self.joints.get_mut(ball.joint, false) {
                for axis in [JointAxis::AngX, JointAxis::AngY, JointAxis::AngZ] {
                    j.data.set_motor_max_force(axis, torque);
                }
            }
        }
    }
}
