//! Running a routine: the kinematic model integrated segment by segment.

use crate::error::ModelError;
use crate::integrate::Integrator;
use crate::kinematics::Kinematics;
use crate::motor::{MotorLimit, Saturation};
use crate::routine::{Command, Segment};
use crate::twist::{Pose, Twist};

/// How a routine is run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunConfig {
    /// Fixed step (s); a segment's last step is shortened to end exactly on time.
    pub dt: f64,
    /// How poses advance over a step.
    pub integrator: Integrator,
    /// The wheels' speed limit and whether it is enforced.
    pub motor_limit: MotorLimit,
}

impl Default for RunConfig {
    fn default() -> Self {
        Self {
            dt: 0.01,
            integrator: Integrator::Rk4,
            motor_limit: MotorLimit {
                enforce: false,
                ..MotorLimit::default()
            },
        }
    }
}

/// The state after one step, for plots and CSV.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Time since the start (s).
    pub t: f64,
    /// Pose of R (mm, rad).
    pub pose: Pose,
    /// The body twist performed during the step that ended here (robot frame).
    pub twist: Twist,
    /// Wheel speeds during the step that ended here (rad/s, the Jacobian's order).
    pub wheel_speeds: Vec<f64>,
}

/// What one segment did: where it ended, and the motion it held.
#[derive(Clone, Debug, PartialEq)]
pub struct SegmentReport {
    /// Where the segment ended (mm, rad).
    pub end_pose: Pose,
    /// The motion the segment held.
    pub motion: Motion,
}

/// The constant motion a segment's command produces.
#[derive(Clone, Debug, PartialEq)]
pub struct Motion {
    /// The twist the wheels produce (the commanded one, unless saturated or unrealisable).
    pub twist: Twist,
    /// Wheel speeds after the motor limit (rad/s, the Jacobian's order).
    pub wheel_speeds: Vec<f64>,
    /// Wheel speeds no rigid motion produces (zero unless a wheel command makes the wheels fight).
    pub residual: Vec<f64>,
    /// What the motor limit did to the command.
    pub saturation: Saturation,
}

impl Kinematics {
    /// What a command makes this chain do: wheel speeds after the motor limit and the body twist.
    pub fn motion(&self, command: &Command, limit: &MotorLimit) -> Result<Motion, ModelError> {
        let (wheel_speeds, saturation) = match command {
            Command::Twist(t) => {
                let c = self.inverse(*t, limit)?;
                (c.wheel_speeds, c.saturation)
            }
            Command::Wheels(w) => {
                let mut w = w.clone();
                if w.len() != self.chain().wheel_count() {
                    return Err(ModelError::WheelCount {
                        expected: self.chain().wheel_count(),
                        got: w.len(),
                    });
                }
                limit.check()?;
                let s = limit.apply(&mut w);
                (w, s)
            }
        };
        let fk = self.forward(&wheel_speeds)?;
        Ok(Motion {
            twist: fk.twist,
            wheel_speeds,
            residual: fk.residual,
            saturation,
        })
    }

    /// Runs `routine` from `start`, calling `on_sample` at t = 0 and after every step.
    /// Memory does not grow with the run's length: samples go to the callback. A run
    /// of more than `scenario::limits::STEPS` steps is refused before it starts.
    pub fn run(
        &self,
        start: Pose,
        routine: &[Segment],
        config: &RunConfig,
        mut on_sample: impl FnMut(&Sample),
    ) -> Result<Vec<SegmentReport>, ModelError> {
        if !(config.dt.is_finite() && config.dt > 0.0) {
            return Err(ModelError::Step(config.dt));
        }
        let mut steps = 0.0;
        for segment in routine {
            if !(segment.duration.is_finite() && segment.duration > 0.0) {
                return Err(ModelError::Duration(segment.duration));
            }
            steps += (segment.duration / config.dt).ceil();
        }
        if steps > crate::limits::STEPS {
            return Err(ModelError::TooManySteps { steps });
        }
        let mut pose = start;
        let mut t = 0.0;
        let mut reports = Vec::with_capacity(routine.len());
        let mut sample = Sample {
            t,
            pose,
            twist: Twist::ZERO,
            wheel_speeds: vec![0.0; self.chain().wheel_count()],
        };
        on_sample(&sample);
        for segment in routine {
            let motion = self.motion(&segment.command, &config.motor_limit)?;
            let steps = step_count(segment.duration, config.dt);
            let t0 = t;
            for i in 1..=steps {
                // Times from the segment start, not accumulated, so rounding does not drift.
                let t_next = if i == steps {
                    t0 + segment.duration
                } else {
                    t0 + i as f64 * config.dt
                };
                pose = config.integrator.step(pose, motion.twist, t_next - t);
                t = t_next;
                sample.t = t;
                sample.pose = pose;
                sample.twist = motion.twist;
                sample.wheel_speeds.clone_from(&motion.wheel_speeds);
                on_sample(&sample);
            }
            reports.push(SegmentReport {
                end_pose: pose,
                motion,
            });
        }
        Ok(reports)
    }
}

/// Steps of at most `dt` that cover `duration`; a remainder under a millionth of a
/// step is rounding, not a step of its own.
#[must_use]
pub fn step_count(duration: f64, dt: f64) -> usize {
    if duration <= 0.0 {
        return 0;
    }
    let n = duration / dt;
    let whole = n.floor();
    let steps = if n - whole < 1e-6 { whole } else { whole + 1.0 };
    steps.max(1.0) as usize
}

#[cfg(test)]
mod tests {
    use super::step_count;

    #[test]
    fn steps_cover_the_duration_without_a_sliver() {
        assert_eq!(step_count(5.0, 0.01), 500);
        assert_eq!(step_count(5.005, 0.01), 501);
        assert_eq!(
            step_count(0.1 + 0.2, 0.1),
            3,
            "0.30000000000000004 is 3 steps, not 4"
        );
        assert_eq!(step_count(0.001, 0.01), 1);
        assert_eq!(step_count(0.0, 0.01), 0);
    }
}
