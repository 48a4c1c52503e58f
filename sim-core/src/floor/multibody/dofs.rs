//! The joints each step sets: the wheels' motors and the latch servos.
//!
//! The latch arm and the caster ball (and a design's castors) hang from the chassis in
//! reduced coordinates (a rapier multibody rooted at the chassis): a light arm on a
//! heavy chassis then never drifts off its pivot, and the servo is an implicit spring on
//! the arm's one coordinate. rapier gives every free angle of a multibody a damping by
//! default; none is wanted here but the servo's. The hubs and rollers are bodies on
//! impulse joints: an articulation's cost grows with the square of its coordinates, and
//! a module's 20 rollers made it ten times the cost of the rest of the step.

use rapier3d_f64::prelude::JointAxis;

use super::build::{ModuleBodies, SERVO_DAMPING, SERVO_STIFFNESS};
use super::motor::Drive;
use super::world::World;

impl World {
    /// Turns the latch servo of a module towards `latch` (rad).
    pub(super) fn turn_servo(&mut self, mb: &ModuleBodies, latch: f64) {
        if let Some(j) = self.joints.get_mut(mb.arm_joint, false) {
            j.data
                .set_motor_position(JointAxis::AngX, latch, SERVO_STIFFNESS, SERVO_DAMPING);
        }
    }

    /// Sets each wheel's motor to duty `duties`: a velocity motor at the speed the duty
    /// gives a free wheel, with the line's slope as its damping.
    pub(super) fn drive_wheels(&mut self, mb: &ModuleBodies, duties: &[f64], drive: &Drive) {
        for (wheel, &duty) in mb.wheels.iter().zip(duties) {
            if let Some(j) = self.joints.get_mut(wheel.joint, false) {
                j.data.set_motor_velocity(
                    JointAxis::AngX,
                    duty * drive.full_speed,
                    drive.damping(),
                );
            }
        }
    }
}
