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
        self.world.selected_mut().motion.place(start);
        self.recording.clear();
        self.scrub = None;
    }

    /// Runs routine pieces (start time, length) on the selected robot; returns the last motion.
    pub(super) fn play_pieces(&mut self, pieces: &[(f64, f64)]) -> Option<Motion> {
        let limit = self.input.limit();
        let mut last = None;
        for &(t0, dt) in pieces {
            let Some((_, command)) = self.player.command_at(t0) else {
                continue;
            };
            let command = command.clone();
            let body = self.world.selected_mut();
            let motion = match body.robot.command(&command, &limit) {
                Ok(m) => m,
                Err(e) => {
                    self.player.playing = false;
                    self.tell(format!("the routine stopped at {t0:.2} s: {e}"), true);
                    return last;
                }
            };
            body.motion
                .step(body.robot.chain(), motion.twist, &motion.wheel_speeds, dt);
            let pose = body.motion.pose();
            self.recording.push(Record {
                t: t0 + dt,
                pose,
                twist: motion.twist,
                wheel_speeds: motion.wheel_speeds.clone(),
            });
            last = Some(motion);
        }
        last
    }

    pub(super) fn live_step(&mut self, motion: &Motion, dt: f64) {
        if dt <= 0.0 || !dt.is_finite() {
            return;
        }
        let body = self.world.selected_mut();
        body.motion
            .step(body.robot.chain(), motion.twist, &motion.wheel_speeds, dt);
        let (t, pose) = (body.motion.time(), body.motion.pose());
        self.recording.push(Record {
            t,
            pose,
            twist: motion.twist,
            wheel_speeds: motion.wheel_speeds.clone(),
        });
    }
}
