//! Moving the selected robot a frame at a time: the routine played piece by piece, or
//! the live drive input; both recorded for the plots and the scrubber. This is the one
//! place the app advances the simulation.

use omnimod_sim::floor::{FloorEvent, FloorEventKind, collide};
use omnimod_sim::{Motion, Twist};

use super::player::RunSample;
use super::track::MAX_DT;
use super::{AppState, Lasts, Notice, Playback, Tab};

/// Two bodies this far apart (mm) no longer touch: the bump's message goes.
const CONTACT_GONE_MM: f64 = 2.0;

impl AppState {
    /// Advances the simulation by a frame of `dt` seconds of real time, as [`Self::frame`],
    /// but only by what fits in the frame's share of time, judged from what the last
    /// frames cost (`pace.rs`): a model slower than real time then runs slower than real
    /// time (the status line says by how much) rather than freezing the app. `now`
    /// reads a wall clock in seconds (the platform's).
    pub fn frame_paced(&mut self, dt: f64, now: &dyn Fn() -> f64) {
        let allowed = self.pace.allow(dt, self.least_frame());
        let stepped = self.world.stepped();
        let start = now();
        self.frame(allowed);
        let wall = now() - start;
        // The history merges a drag's edits by real time, not simulated time.
        if allowed < dt && dt.is_finite() {
            self.clock += dt - allowed.max(0.0);
        }
        // A frame in which nothing was simulated (paused, at rest) costs nothing to learn from.
        if self.world.stepped() > stepped {
            self.pace.observe(dt, allowed, wall);
        }
    }

    /// How fast the simulation keeps up with real time.
    pub fn pace(&self) -> &super::pace::Pace {
        &self.pace
    }

    /// How much faster than real time the floor runs when the app keeps up: the playback
    /// speed while a routine plays, 1 while driving.
    pub fn time_scale(&self) -> f64 {
        match self.tab {
            Tab::Drive => 1.0,
            Tab::Routine | Tab::Exercises if self.exercises.is_checking() => self.check_speed(),
            Tab::Routine | Tab::Exercises => self.player.speed,
        }
    }

    /// The shortest frame that still takes one step of the model.
    fn least_frame(&self) -> f64 {
        self.world.model_step() / self.time_scale().max(1e-3)
    }

    /// The battery energy the selected robot has used in the recorded run (J), as the
    /// last sample has it: `None` in the kinematic model, which has no motors.
    pub fn energy_used(&self) -> Option<f64> {
        match self.recording.records().last() {
            Some(r) => r.energy,
            None => self.world.energy(self.world.selected).map(|_| 0.0),
        }
    }

    /// Advances the simulation by a frame of `dt` seconds: the drive input in the Drive
    /// tab, the routine in the others; the mechanism and auto-docks run either way.
    pub fn frame(&mut self, dt: f64) {
        if dt.is_finite() && dt > 0.0 {
            self.clock += dt;
        }
        let motion = match self.tab {
            Tab::Drive => {
                self.player.playing = false;
                let motion = self.drive_motion();
                match &motion {
                    Some(m) => self.live_step(m, dt),
                    None => self.idle_step(dt),
                }
                motion
            }
            Tab::Routine | Tab::Exercises => {
                let pieces = if self.exercises.is_checking() {
                    self.player.advance_at(dt, self.check_speed())
                } else {
                    self.player.advance(dt)
                };
                if pieces.is_empty() {
                    self.idle_step(dt);
                }
                let played = self.play_pieces(&pieces);
                played.or_else(|| self.routine_motion_now())
            }
        };
        if motion.as_ref().is_some_and(|m| m.twist != Twist::ZERO) {
            self.scrub = None;
        }
        self.motion = motion;
        self.forget_ended_contact();
        // The checked attempt has played (or was stopped): its verdict shows.
        if self.exercises.is_checking() && !self.player.playing {
            self.exercises.settle();
        }
    }

    /// What the drive input asks of the selected robot (`None` only if the model refuses it).
    pub fn drive_motion(&self) -> Option<Motion> {
        let robot = self.robot();
        let command = self.input.command(robot.wheels().len());
        robot.command(&command, &self.input.limit()).ok()
    }

    /// The routine's motion at the current time, for the arrows while paused.
    fn routine_motion_now(&self) -> Option<Motion> {
        let (_, command) = self.player.command_at(self.player.time)?;
        self.robot().command(command, &self.input.limit()).ok()
    }

    /// A playback button. In an exercise each run starts from the exercise's start, as
    /// the checker's does, even after a dock merged the robots.
    pub fn playback(&mut self, button: Playback) {
        if self.tab == Tab::Exercises && self.exercises.is_active() {
            let fresh = self.player.time <= 0.0 || self.player.finished();
            match button {
                Playback::Reset => {
                    self.start_exercise(true);
                    return;
                }
                Playback::Play | Playback::Step if fresh => {
                    self.start_exercise(true);
                }
                Playback::Play | Playback::Step | Playback::Pause => {}
            }
        }
        match button {
            Playback::Play => {
                if self.player.finished() {
                    self.reset_routine();
                }
                if self.player.time <= 0.0 {
                    self.player.start = self.world.selected().track.pose();
                    self.recording.clear();
                }
                self.player.playing = true;
                self.scrub = None;
            }
            Playback::Pause => self.player.playing = false,
            Playback::Step => {
                if self.player.time <= 0.0 {
                    self.player.start = self.world.selected().track.pose();
                }
                let pieces = self.player.step();
                self.play_pieces(&pieces);
            }
            Playback::Reset => self.reset_routine(),
        }
    }

    fn reset_routine(&mut self) {
        if let Some(loaded) = self.loaded.clone() {
            // The events may have docked or split robots: the whole floor goes back.
            let routine = std::mem::take(&mut self.player.routine);
            let speed = self.player.speed;
            let tab = self.tab;
            self.load(*loaded);
            self.player.routine = routine;
            self.player.speed = speed;
            self.tab = tab;
            return;
        }
        self.player.playing = false;
        self.player.time = 0.0;
        let start = self.player.start;
        self.world.place_selected(start);
        self.recording.clear();
        self.scrub = None;
    }

    /// Runs routine pieces (start time, length) on the selected robot; returns the last motion.
    pub(super) fn play_pieces(&mut self, pieces: &[(f64, f64)]) -> Option<Motion> {
        let limit = self.input.limit();
        self.world.set_enforce_limit(limit.enforce);
        let mut last = None;
        // The floor takes at most `MAX_DT` a step: a longer piece (a fast playback)
        // is cut so that the robot covers all of it.
        let pieces: Vec<(f64, f64)> = pieces
            .iter()
            .flat_map(|&(t0, dt)| {
                let n = (dt / MAX_DT).ceil().max(1.0) as usize;
                let each = dt / n as f64;
                (0..n).map(move |k| (t0 + k as f64 * each, each))
            })
            .collect();
        for &(t0, dt) in &pieces {
            let Some((_, command)) = self.player.command_at(t0) else {
                continue;
            };
            let command = command.clone();
            let motion = match self.robot().command(&command, &limit) {
                Ok(m) => m,
                Err(e) => {
                    self.player.playing = false;
                    self.tell(format!("the routine stopped at {t0:.2} s: {e}"), true);
                    return last;
                }
            };
            // Docking events run with the routine, as a scenario run and the checker run them.
            self.routine_events(t0, dt);
            let energy = self.world.energy(self.world.selected);
            let said = self.world.step(Some(&command), dt);
            self.tell_events(&said);
            self.record(t0 + dt, energy);
            last = Some(motion);
        }
        last
    }

    /// A frame of the live drive: the wheels get exactly what the drive panel shows.
    fn live_step(&mut self, motion: &Motion, dt: f64) {
        if dt <= 0.0 || !dt.is_finite() {
            return;
        }
        let command = omnimod_sim::Command::Wheels(motion.wheel_speeds.clone());
        let energy = self.world.energy(self.world.selected);
        let said = self.world.step(Some(&command), dt);
        self.tell_events(&said);
        let t = self.world.selected().track.time();
        self.record(t, energy);
    }

    /// A frame with nothing commanded: the mechanism and auto-docks still run.
    fn idle_step(&mut self, dt: f64) {
        if self.world.busy() {
            let said = self.world.step(None, dt);
            self.tell_events(&said);
        }
    }

    /// Records the selected robot at time `t`; `energy_before` is its battery energy
    /// before this step, where a new run's count starts.
    fn record(&mut self, t: f64, energy_before: Option<f64>) {
        let i = self.world.selected;
        let (twist, wheel_speeds) = self.world.live(i);
        let pose = self.world.selected().track.pose();
        // The recording starts afresh when it is empty or time runs back (`Recording::push`).
        if self.recording.records().last().is_none_or(|r| t < r.t) {
            self.energy_base = energy_before;
        }
        let energy = self
            .world
            .energy(i)
            .map(|e| e - self.energy_base.unwrap_or(0.0));
        self.recording.push(RunSample {
            t,
            pose,
            twist,
            wheel_speeds,
            energy,
        });
    }

    /// The mechanism's news goes to the notice line, naming modules as the robot panel
    /// does; the last word wins.
    fn tell_events(&mut self, happened: &[FloorEvent]) {
        if let Some(e) = happened.last() {
            let text = self.describe_event(e);
            let notice = Notice::new(text, !e.ok);
            self.notify(if e.kind == FloorEventKind::Bumped {
                notice.lasting(Lasts::Contact {
                    a: e.front,
                    b: e.rear,
                })
            } else {
                notice
            });
        }
    }

    /// A bump's message goes once the two bodies are apart again.
    fn forget_ended_contact(&mut self) {
        let Some(Notice {
            lasts: Lasts::Contact { a, b },
            ..
        }) = self.notice
        else {
            return;
        };
        let floor = self.world.floor();
        let apart = match (floor.footprint(a), floor.footprint(b)) {
            (Some(fa), Some(fb)) => {
                collide::separation(&fa, &fb).is_none_or(|s| s.distance > CONTACT_GONE_MM)
            }
            _ => true,
        };
        if apart {
            self.notice = None;
        }
    }

    fn describe_event(&self, e: &FloorEvent) -> String {
        let front = self.world.module_name(e.front);
        let rear = self.world.module_name(e.rear);
        let m = &e.message;
        match (e.kind, e.ok) {
            (FloorEventKind::Dock, true) => format!("Docking {rear} behind {front}: {m}."),
            (FloorEventKind::Dock, false) => format!("Cannot dock {rear} behind {front}: {m}."),
            (FloorEventKind::AutoDock, true) => format!("Auto-dock of {rear} behind {front}: {m}."),
            (FloorEventKind::AutoDock, false) => {
                format!("Auto-dock of {rear} behind {front} gave up: {m}.")
            }
            (FloorEventKind::Undock, true) => format!("Undocking after {front}: {m}."),
            (FloorEventKind::Undock, false) => format!("Cannot undock after {front}: {m}."),
            (FloorEventKind::Locked, _) => format!("Locked: {front} and {rear} are one robot now."),
            (FloorEventKind::Unlocked, _) => {
                format!("Unlocked: {front} and {rear}; the rear part backs away.")
            }
            (FloorEventKind::Separated, _) => {
                format!("Separated: {front} and {rear} are two robots now.")
            }
            (FloorEventKind::Command, _) => format!("The robot of {front} stopped: {m}."),
            (FloorEventKind::Bumped, _) => format!(
                "{front} bumped into {rear} and stopped: robots are solid. Back off, or steer round."
            ),
            // Walls are numbered from 1 here, as modules and robots are.
            (FloorEventKind::HitWall, _) => match e.wall {
                Some(w) => format!(
                    "{front} touched wall {} at ({:.0}, {:.0}) mm.",
                    w.wall + 1,
                    w.point.x,
                    w.point.y
                ),
                None => format!("{front} touched a wall."),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use omnimod_sim::{Command, Segment};

    use super::*;

    #[test]
    fn a_fast_playback_covered_only_part_of_each_frame() {
        let mut s = AppState::default();
        s.set_routine(vec![Segment {
            command: Command::Twist(Twist::new(100.0, 0.0, 0.0)),
            duration: 5.0,
        }]);
        s.set_tab(Tab::Routine);
        s.set_playback_speed(10.0);
        s.playback(Playback::Play);
        // A frame of 0.1 s at 10x is a second of routine: 100 mm at 100 mm/s.
        s.frame(0.1);
        let x = s.world().selected().track.pose().x;
        assert!((x - 100.0).abs() < 1e-6, "{x}");
    }

    #[test]
    fn a_routine_counted_the_energy_of_the_driving_before_it() {
        let mut s = AppState::default();
        s.set_physics(omnimod_sim::Model::Contact, *s.world().params());
        // A second of driving in the Drive tab uses energy...
        let mut input = s.input().clone();
        input.twist = Twist::new(80.0, 0.0, 0.0);
        s.set_input(input.clone());
        for _ in 0..10 {
            s.frame(0.1);
        }
        let driven = s.energy_used().unwrap_or_default();
        assert!(driven > 0.0, "{driven} J");
        input.twist = Twist::ZERO;
        s.set_input(input);
        // ...which the routine played from its start does not count.
        s.set_routine(vec![Segment {
            command: Command::Twist(Twist::new(0.0, 0.0, 0.3)),
            duration: 2.0,
        }]);
        s.set_tab(Tab::Routine);
        s.playback(Playback::Play);
        s.frame(0.1);
        let first = s.energy_used().unwrap_or_default();
        assert!(
            first > 0.0 && first < 0.5 * driven,
            "{first} J after {driven} J"
        );
        for _ in 0..5 {
            s.frame(0.1);
        }
        assert!(s.energy_used().unwrap_or_default() > first);
    }

    #[test]
    fn a_scenarios_wall_let_the_robot_through_unsaid() {
        let text = r#"{"version": 2, "chain": ["I"],
            "routine": [{"twist": {"vx": 60.0, "vy": 0.0, "omega": 0.0}, "duration": 6.0}],
            "walls": [{"x": 310.0, "y": 0.0, "theta": 1.5707963267948966, "length": 600.0, "width": 20.0}]}"#;
        let Ok(scenario) = omnimod_sim::Scenario::from_json(text) else {
            panic!("the scenario reads");
        };
        let mut s = AppState::default();
        s.load(scenario);
        assert_eq!(s.snapshot().walls.len(), 1, "the scene shows the wall");
        assert_eq!(s.scenario().floor.walls.len(), 1, "a link keeps the wall");
        s.set_tab(Tab::Routine);
        s.playback(Playback::Play);
        for _ in 0..70 {
            s.frame(0.1);
        }
        // The body's front face (64 mm ahead of the axle) stops at the wall's face at x = 300.
        let x = s.world().selected().track.pose().x;
        assert!((x - 236.0).abs() < 0.1, "stopped at {x}");
        assert_eq!(
            s.notice().map(|n| n.text.as_str()),
            Some("M1 touched wall 1 at (300, 0) mm.")
        );
        // A change of model rebuilds the floor: the wall stays.
        s.set_physics(omnimod_sim::Model::Contact, *s.world().params());
        assert_eq!(s.world().floor().walls().len(), 1);
    }
}
