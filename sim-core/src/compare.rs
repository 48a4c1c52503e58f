//! Running a scenario on the floor in either model, and comparing the two the way
//! the paper's section IV does: the RMSE of the pose and the twist over the routine.

use serde::Serialize;

use crate::error::ModelError;
use crate::floor::{Floor, FloorError, FloorEvent, FloorParams, Model};
use crate::routine::Command;
use crate::run::{Sample, step_count};
use crate::scenario::{Action, Scenario};
use crate::twist::{Pose, Twist};

/// The floor a scenario describes, with its walls, in `model`, before anything has moved.
pub fn floor_of(scenario: &Scenario, model: Model) -> Result<Floor, FloorError> {
    let params = FloorParams {
        geometry: scenario.chain.geometry(),
        contact: scenario.floor.contact,
        multibody: scenario.floor.multibody,
        docking: scenario.floor.docking,
        rollers: scenario.floor.rollers,
        latch: scenario.floor.latch,
        motor_limit: scenario.config.motor_limit,
        integrator: scenario.config.integrator,
    };
    let mut floor = Floor::new(params, model)?;
    floor.add_robot(scenario.chain.modules(), scenario.start_pose)?;
    for (chain, pose) in &scenario.floor.robots {
        floor.add_robot(chain.modules(), *pose)?;
    }
    for wall in &scenario.floor.walls {
        floor.add_wall(*wall)?;
    }
    Ok(floor)
}

/// Steps a scenario's floor through its routine: the routine drives the robot of
/// module 0, events are applied at the first step that starts at or after their time.
#[derive(Debug)]
pub struct Runner<'a> {
    scenario: &'a Scenario,
    floor: Floor,
    dt: f64,
    segment: usize,
    step: usize,
    steps: usize,
    t0: f64,
    next_event: usize,
}

impl<'a> Runner<'a> {
    /// Runs at the model's step: the scenario's `dt` for the kinematic model, the contact model's own.
    pub fn new(scenario: &'a Scenario, model: Model) -> Result<Self, FloorError> {
        let dt = match model {
            Model::Kinematic => scenario.config.dt,
            Model::Contact => scenario.floor.contact.dt,
            Model::Multibody => scenario.floor.multibody.dt,
        };
        Self::with_step(scenario, model, dt)
    }

    /// Runs at step `dt` whatever the model (the comparison runs both at the contact step).
    pub fn with_step(scenario: &'a Scenario, model: Model, dt: f64) -> Result<Self, FloorError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(ModelError::Step(dt).into());
        }
        let steps: f64 = scenario
            .routine
            .iter()
            .map(|s| step_count(s.duration, dt) as f64)
            .sum();
        if steps > crate::limits::STEPS {
            return Err(ModelError::TooManySteps { steps }.into());
        }
        let mut runner = Self {
            scenario,
            floor: floor_of(scenario, model)?,
            dt,
            segment: 0,
            step: 0,
            steps: 0,
            t0: 0.0,
            next_event: 0,
        };
        runner.start_segment();
        Ok(runner)
    }

    fn start_segment(&mut self) {
        if let Some(s) = self.scenario.routine.get(self.segment) {
            self.steps = step_count(s.duration, self.dt);
            self.step = 0;
            // Refused only when module 0 is not on the floor, which a floor always has.
            let _ = self.floor.set_command(0, s.command.clone());
        }
    }

    /// The floor as it stands after the steps taken so far.
    #[must_use]
    pub fn floor(&self) -> &Floor {
        &self.floor
    }

    /// The robot of module 0 now, as a sample.
    #[must_use]
    pub fn sample(&self) -> Sample {
        let (pose, twist) = self
            .floor
            .robot_state(0)
            .unwrap_or((Pose::ORIGIN, Twist::ZERO));
        let wheel_speeds = self
            .floor
            .robot_of(0)
            .map(|r| r.wheel_speeds().to_vec())
            .unwrap_or_default();
        Sample {
            t: self.floor.time(),
            pose,
            twist,
            wheel_speeds,
        }
    }

    /// Takes one step; false once the routine is over.
    pub fn advance(&mut self) -> bool {
        while self.step >= self.steps {
            if self.segment >= self.scenario.routine.len() {
                return false;
            }
            self.t0 += self.scenario.routine[self.segment].duration;
            self.segment += 1;
            if self.segment >= self.scenario.routine.len() {
                return false;
            }
            self.start_segment();
        }
        let t = self.floor.time();
        while let Some(e) = self.scenario.floor.events.get(self.next_event) {
            if e.at > t + 1e-9 {
                break;
            }
            // A refusal is recorded in the floor's events; the run goes on.
            let _ = match e.action {
                Action::Dock { front, rear } => self.floor.dock(front, rear),
                Action::Undock { after } => self.floor.undock(after),
                Action::AutoDock { front, rear } => self.floor.auto_dock(front, rear),
            };
            self.next_event += 1;
        }
        self.step += 1;
        let start = self.segment_start();
        let duration = self.scenario.routine[self.segment].duration;
        let end = if self.step == self.steps {
            start + duration
        } else {
            start + self.step as f64 * self.dt
        };
        self.floor.step(end - t);
        true
    }

    /// The step it runs at (s).
    #[must_use]
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Tells the robot of module 0 `command` from now on, past the routine's end: a
    /// check stops the wheels this way and lets the robot come to rest.
    pub fn command(&mut self, command: Command) {
        // Refused only when module 0 is not on the floor, which a floor always has.
        let _ = self.floor.set_command(0, command);
    }

    /// Steps the floor `dt` on, after the routine.
    pub fn step_by(&mut self, dt: f64) {
        self.floor.step(dt);
    }

    fn segment_start(&self) -> f64 {
        self.scenario.routine[..self.segment]
            .iter()
            .map(|s| s.duration)
            .sum()
    }

    /// What the run came to so far: where module 0's robot is, and the floor's events.
    #[must_use]
    pub fn finish(&self) -> FloorRun {
        FloorRun {
            end_pose: self.sample().pose,
            events: self.floor.events().to_vec(),
            unreached_events: self.unreached_events(),
        }
    }

    /// Events that were never reached because the routine ended first.
    #[must_use]
    pub fn unreached_events(&self) -> usize {
        self.scenario.floor.events.len() - self.next_event
    }
}

/// What a run of a scenario on the floor did.
#[derive(Clone, Debug, PartialEq)]
pub struct FloorRun {
    /// Where the robot of module 0 ended (mm, rad).
    pub end_pose: Pose,
    /// The floor's events, oldest first.
    pub events: Vec<FloorEvent>,
    /// Scenario events never applied because the routine ended first.
    pub unreached_events: usize,
}

/// Runs `scenario` in `model`, calling `on_sample` at t = 0 and after every step.
pub fn run_floor(
    scenario: &Scenario,
    model: Model,
    mut on_sample: impl FnMut(&Sample, &Floor),
) -> Result<FloorRun, FloorError> {
    let mut runner = Runner::new(scenario, model)?;
    on_sample(&runner.sample(), runner.floor());
    while runner.advance() {
        on_sample(&runner.sample(), runner.floor());
    }
    Ok(runner.finish())
}

/// Root-mean-square differences between two runs (mm, rad, mm/s, rad/s).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Rmse {
    /// Position x (mm).
    pub x: f64,
    /// Position y (mm).
    pub y: f64,
    /// Heading (rad).
    pub theta: f64,
    /// Forward speed, robot frame (mm/s).
    pub vx: f64,
    /// Sideways speed, robot frame (mm/s).
    pub vy: f64,
    /// Turn rate (rad/s).
    pub omega: f64,
}

impl Rmse {
    /// The quantities' names, as files and the CLI write them.
    pub const NAMES: [&'static str; 6] = ["x", "y", "theta", "vx", "vy", "omega"];

    /// The quantity called `name` (one of [`Rmse::NAMES`]).
    #[must_use]
    pub fn by_name(&self, name: &str) -> Option<f64> {
        let values = [self.x, self.y, self.theta, self.vx, self.vy, self.omega];
        Self::NAMES
            .iter()
            .position(|n| *n == name)
            .map(|i| values[i])
    }
}

/// The kinematic and the contact model run side by side.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// The RMSE of each quantity over the routine.
    pub rmse: Rmse,
    /// The kinematic model's run.
    pub kinematic: FloorRun,
    /// The contact model's run.
    pub contact: FloorRun,
    /// Pairs of samples compared (t = 0 and every step).
    pub samples: usize,
}

/// Runs both models at the contact model's step and compares them sample by sample.
/// `on_sample` sees each pair of samples (kinematic, contact), for plots.
pub fn compare(
    scenario: &Scenario,
    mut on_sample: impl FnMut(&Sample, &Sample),
) -> Result<Comparison, FloorError> {
    let dt = scenario.floor.contact.dt;
    let mut kin = Runner::with_step(scenario, Model::Kinematic, dt)?;
    let mut con = Runner::with_step(scenario, Model::Contact, dt)?;
    let mut sum = [0.0; 6];
    let mut n = 0usize;
    loop {
        let (a, b) = (kin.sample(), con.sample());
        on_sample(&a, &b);
        let d = [
            a.pose.x - b.pose.x,
            a.pose.y - b.pose.y,
            a.pose.theta - b.pose.theta,
            a.twist.vx - b.twist.vx,
            a.twist.vy - b.twist.vy,
            a.twist.omega - b.twist.omega,
        ];
        for (s, d) in sum.iter_mut().zip(d) {
            *s += d * d;
        }
        n += 1;
        let (more_k, more_c) = (kin.advance(), con.advance());
        if !(more_k && more_c) {
            break;
        }
    }
    let r = sum.map(|s| (s / n as f64).sqrt());
    Ok(Comparison {
        rmse: Rmse {
            x: r[0],
            y: r[1],
            theta: r[2],
            vx: r[3],
            vy: r[4],
            omega: r[5],
        },
        kinematic: kin.finish(),
        contact: con.finish(),
        samples: n,
    })
}
