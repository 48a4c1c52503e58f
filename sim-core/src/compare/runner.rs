//! Running a scenario on the floor in any model: its routine drives module 0's robot,
//! its events dock and undock.

use crate::error::ModelError;
use crate::floor::{Floor, FloorError, FloorEvent, FloorParams, Model};
use crate::routine::Command;
use crate::routine::Segment;
use crate::run::{Sample, step_count};
use crate::scenario::{Action, Event, Scenario};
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
/// It keeps its own copy of the routine and the events, so it may outlive the scenario
/// (a comparison in the app advances over many frames).
#[derive(Debug)]
pub struct Runner {
    routine: Vec<Segment>,
    events: Vec<Event>,
    floor: Floor,
    dt: f64,
    segment: usize,
    step: usize,
    steps: usize,
    t0: f64,
    next_event: usize,
}

impl Runner {
    /// Runs at the model's step ([`step_of`]).
    pub fn new(scenario: &Scenario, model: Model) -> Result<Self, FloorError> {
        Self::with_step(scenario, model, step_of(scenario, model))
    }

    /// Runs at step `dt` whatever the model (the comparison runs the kinematic model at
    /// the compared model's step, so their samples pair up).
    pub fn with_step(scenario: &Scenario, model: Model, dt: f64) -> Result<Self, FloorError> {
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
            routine: scenario.routine.clone(),
            events: scenario.floor.events.clone(),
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
        if let Some(s) = self.routine.get(self.segment) {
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
            if self.segment >= self.routine.len() {
                return false;
            }
            self.t0 += self.routine[self.segment].duration;
            self.segment += 1;
            if self.segment >= self.routine.len() {
                return false;
            }
            self.start_segment();
        }
        let t = self.floor.time();
        while let Some(e) = self.events.get(self.next_event) {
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
        let duration = self.routine[self.segment].duration;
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
        self.routine[..self.segment]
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
            energy: self.floor.modules().iter().map(|m| m.energy).collect(),
        }
    }

    /// How far through the routine it is (0 to 1, by time).
    #[must_use]
    pub fn progress(&self) -> f64 {
        let total: f64 = self.routine.iter().map(|s| s.duration).sum();
        if total > 0.0 {
            (self.floor.time() / total).clamp(0.0, 1.0)
        } else {
            1.0
        }
    }

    /// Events that were never reached because the routine ended first.
    #[must_use]
    pub fn unreached_events(&self) -> usize {
        self.events.len() - self.next_event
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
    /// Energy each module on the floor drew from its battery (J, the floor's module
    /// order): zero throughout in the kinematic model, which has no motors.
    pub energy: Vec<f64>,
}

/// The step `model` runs `scenario` at (s): the scenario's `dt` for the kinematic model,
/// the contact and multibody models' own.
#[must_use]
pub fn step_of(scenario: &Scenario, model: Model) -> f64 {
    match model {
        Model::Kinematic => scenario.config.dt,
        Model::Contact => scenario.floor.contact.dt,
        Model::Multibody => scenario.floor.multibody.dt,
    }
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
