//! From the file's raw form to a [`Scenario`] (checking every value on the way, in the
//! file's order, so the first problem is the one named) and back.

use super::designs;
use super::raw::{After, Pair, RawEvent, RawRobot, RawScenario, RawSegment, RawWall};
use super::validate::{self, check_range, invalid};
use super::{Action, Event, FloorSetup, SCENARIO_VERSION, Scenario, ScenarioError};
use crate::chain::Chain;
use crate::floor::Wall;
use crate::limits;
use crate::routine::{Command, Segment};
use crate::run::RunConfig;

impl RawScenario {
    /// The scenario this file describes, or the first field it gets wrong.
    pub(super) fn into_scenario(mut self) -> Result<Scenario, ScenarioError> {
        validate::header(&self)?;
        designs::check(&self.designs)?;
        let g = self.geometry;
        let chain = designs::chain(&self.chain, &self.designs, g, "chain")?;
        let wheels = chain.wheel_count();
        let routine = self
            .routine
            .into_iter()
            .enumerate()
            .map(|(i, s)| s.into_segment(&format!("routine[{i}]"), wheels))
            .collect::<Result<Vec<_>, _>>()?;
        let total = validate::routine(&routine, self.dt)?;
        let mut modules = chain.len();
        let mut robots = Vec::with_capacity(self.robots.len());
        for (i, r) in self.robots.into_iter().enumerate() {
            let at = format!("robots[{i}]");
            modules += r.chain.len();
            validate::robot(&r, &at, modules)?;
            let c = designs::chain(&r.chain, &self.designs, g, &format!("{at}.chain"))?;
            robots.push((c, r.pose));
        }
        validate::event_count(self.events.len())?;
        let mut events = std::mem::take(&mut self.events)
            .into_iter()
            .enumerate()
            .map(|(i, e)| e.into_event(&format!("events[{i}]"), modules))
            .collect::<Result<Vec<_>, _>>()?;
        events.sort_by(|a, b| a.at.total_cmp(&b.at));
        validate::wall_count(self.walls.len())?;
        let walls = std::mem::take(&mut self.walls)
            .into_iter()
            .enumerate()
            .map(|(i, w)| w.into_wall(&format!("walls[{i}]")))
            .collect::<Result<Vec<_>, _>>()?;
        let starts: Vec<(&Chain, crate::twist::Pose)> = std::iter::once((&chain, self.start_pose))
            .chain(robots.iter().map(|(c, p)| (c, *p)))
            .collect();
        validate::walls_clear(&walls, &starts)?;
        validate::physics(
            &self.contact,
            &self.multibody,
            &self.docking,
            &self.rollers,
            &self.latch,
            self.model,
            total,
        )?;
        Ok(Scenario {
            chain,
            start_pose: self.start_pose,
            routine,
            config: RunConfig {
                dt: self.dt,
                integrator: self.integrator,
                motor_limit: self.motor_limit,
            },
            floor: FloorSetup {
                robots,
                events,
                walls,
                model: self.model,
                contact: self.contact,
                multibody: self.multibody,
                docking: self.docking,
                rollers: self.rollers,
                latch: self.latch,
            },
        })
    }
}

impl RawSegment {
    fn into_segment(self, at: &str, wheels: usize) -> Result<Segment, ScenarioError> {
        validate::segment(&self, at, wheels)?;
        let command = match (self.twist, self.wheels) {
            (Some(t), _) => Command::Twist(t),
            (None, Some(w)) => Command::Wheels(w),
            (None, None) => return Err(invalid(at, "needs a \"twist\" or \"wheels\" command")),
        };
        Ok(Segment {
            command,
            duration: self.duration,
        })
    }

    fn from_segment(s: &Segment) -> Self {
        let (twist, wheels) = match &s.command {
            Command::Twist(t) => (Some(*t), None),
            Command::Wheels(w) => (None, Some(w.clone())),
        };
        Self {
            twist,
            wheels,
            duration: s.duration,
        }
    }
}

impl RawWall {
    fn into_wall(self, at: &str) -> Result<Wall, ScenarioError> {
        validate::wall(&self, at)?;
        Ok(Wall {
            centre: glam::DVec2::new(self.x, self.y),
            theta: self.theta,
            length: self.length,
            width: self.width,
        })
    }

    fn from_wall(w: &Wall) -> Self {
        Self {
            x: w.centre.x,
            y: w.centre.y,
            theta: w.theta,
            length: w.length,
            width: w.width,
        }
    }
}

impl RawEvent {
    fn into_event(self, at: &str, modules: usize) -> Result<Event, ScenarioError> {
        check_range(&format!("{at}.at"), self.at, 0.0, limits::ROUTINE_S, "s")?;
        let module = |field: &str, m: usize| validate::event_module(at, field, m, modules);
        let action = match (self.dock, self.undock, self.auto_dock) {
            (Some(p), None, None) => Action::Dock {
                front: module("dock.front", p.front)?,
                rear: module("dock.rear", p.rear)?,
            },
            (None, Some(u), None) => Action::Undock {
                after: module("undock.after", u.after)?,
            },
            (None, None, Some(p)) => Action::AutoDock {
                front: module("auto_dock.front", p.front)?,
                rear: module("auto_dock.rear", p.rear)?,
            },
            _ => {
                return Err(invalid(
                    at,
                    "needs exactly one of \"dock\", \"undock\" or \"auto_dock\"",
                ));
            }
        };
        Ok(Event {
            at: self.at,
            action,
        })
    }

    fn from_event(e: &Event) -> Self {
        let mut raw = Self {
            at: e.at,
            dock: None,
            undock: None,
            auto_dock: None,
        };
        match e.action {
            Action::Dock { front, rear } => raw.dock = Some(Pair { front, rear }),
            Action::Undock { after } => raw.undock = Some(After { after }),
            Action::AutoDock { front, rear } => raw.auto_dock = Some(Pair { front, rear }),
        }
        raw
    }
}

impl Scenario {
    /// The scenario in the file's raw form.
    pub(super) fn to_raw(&self) -> RawScenario {
        RawScenario {
            version: SCENARIO_VERSION,
            chain: designs::names(&self.chain),
            designs: designs::used(
                std::iter::once(&self.chain).chain(self.floor.robots.iter().map(|(c, _)| c)),
            ),
            geometry: self.chain.geometry(),
            start_pose: self.start_pose,
            routine: self.routine.iter().map(RawSegment::from_segment).collect(),
            motor_limit: self.config.motor_limit,
            dt: self.config.dt,
            integrator: self.config.integrator,
            robots: self
                .floor
                .robots
                .iter()
                .map(|(c, p)| RawRobot {
                    chain: designs::names(c),
                    pose: *p,
                })
                .collect(),
            events: self.floor.events.iter().map(RawEvent::from_event).collect(),
            walls: self.floor.walls.iter().map(RawWall::from_wall).collect(),
            model: self.floor.model,
            contact: self.floor.contact,
            multibody: self.floor.multibody,
            docking: self.floor.docking,
            rollers: self.floor.rollers,
            latch: self.floor.latch,
        }
    }
}
