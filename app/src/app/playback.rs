//! Moving the selected robot: a routine played piece by piece, or the live drive
//! input; both recorded for the plots and the scrubber.

use omnimod_sim::{Motion, Scenario};

use super::OmnimodApp;
use crate::player::Record;
use crate::routine_panel::RoutineAction;

impl OmnimodApp {
    pub(super) fn routine_action(&mut self, action: RoutineAction) {
        match action {
            RoutineAction::Play => {
                if self.player.finished() {
                    self.reset_routine();
                }
                if self.player.time <= 0.0 {
                    self.player.start = self.world.selected().motion.pose();
                    self.recording.clear();
                }
                self.player.playing = true;
                self.scrub = None;
            }
            RoutineAction::Pause => self.player.playing = false,
            RoutineAction::Step => {
                if self.player.time <= 0.0 {
                    self.player.start = self.world.selected().motion.pose();
                }
                let pieces = self.player.step();
                self.play_pieces(&pieces);
            }
            RoutineAction::Reset => self.reset_routine(),
            RoutineAction::LoadPreset(preset) => {
                self.load(Scenario::preset(preset, omnimod_sim::PAPER_SEGMENT_S));
                self.tell(
                    format!("Loaded the paper's routine {}.", preset.name()),
                    false,
                );
            }
        }
    }

    fn reset_routine(&mut self) {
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
        for &(t0, dt) in pieces {
            let Some((_, command)) = self.player.command_at(t0) else {
                continue;
            };
            let command = command.clone();
            let motion = match self.world.selected().robot.command(&command, &limit) {
                Ok(m) => m,
                Err(e) => {
                    self.player.playing = false;
                    self.tell(format!("the routine stopped at {t0:.2} s: {e}"), true);
                    return last;
                }
            };
            // An exercise's docking events run with the routine, as the checker runs them.
            self.exercise_events(t0, dt);
            let said = self.world.step(Some(&command), dt);
            self.tell_events(said);
            self.record(t0 + dt);
            last = Some(motion);
        }
        last
    }

    /// A frame of the live drive: the wheels get exactly what the drive panel shows.
    pub(super) fn live_step(&mut self, motion: &Motion, dt: f64) {
        if dt <= 0.0 || !dt.is_finite() {
            return;
        }
        let command = omnimod_sim::Command::Wheels(motion.wheel_speeds.clone());
        let said = self.world.step(Some(&command), dt);
        self.tell_events(said);
        let t = self.world.selected().motion.time();
        self.record(t);
    }

    /// A frame with nothing commanded: the mechanism and auto-docks still run.
    pub(super) fn idle_step(&mut self, dt: f64) {
        if self.world.busy() {
            let said = self.world.step(None, dt);
            self.tell_events(said);
        }
    }

    fn record(&mut self, t: f64) {
        let i = self.world.selected;
        let (twist, wheel_speeds) = self.world.live(i);
        let pose = self.world.selected().motion.pose();
        self.recording.push(Record {
            t,
            pose,
            twist,
            wheel_speeds,
        });
    }

    /// The mechanism's news goes to the notice line; the last word wins.
    fn tell_events(&mut self, said: Vec<(String, bool)>) {
        if let Some((text, ok)) = said.into_iter().last() {
            self.tell(text, !ok);
        }
    }
}
