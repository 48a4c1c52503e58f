//! The Exercises tab's effect on the floor and the routine: starting an exercise,
//! checking an attempt, showing the answer, a teacher's set, and the student's docking
//! events played with the routine as the checker plays them.

use omnimod_sim::exercise::Goal;
use omnimod_sim::{Attempt, Exercise};

use omnimod_sim::scenario::{Action, Event};

use super::exercises::events::{self, EventRow};
use super::exercises::export;
use super::world::WorldEdit;
use super::{AppState, ExerciseStep, Tab};

impl AppState {
    /// Adds exercises to the teacher's set and opens it in the Exercises tab.
    pub fn open_teacher_set(&mut self, set: Vec<Exercise>) {
        if set.is_empty() {
            return;
        }
        if let Some(why) = self.exercises.add_teacher(set) {
            self.tell(why, true);
        }
        self.tab = Tab::Exercises;
    }

    pub fn exercise_step(&mut self, step: ExerciseStep) {
        match step {
            ExerciseStep::Start => {
                if self.start_exercise(false) {
                    self.exercises.events.clear();
                    self.exercises.clear_feedback();
                }
            }
            ExerciseStep::TryAgain => {
                if self.start_exercise(true) {
                    self.exercises.clear_feedback();
                }
            }
            ExerciseStep::ShowAnswer => match self.exercises.show_answer() {
                Ok(Some(routine)) => {
                    if self.start_exercise(false) {
                        self.player.routine = routine;
                    }
                    self.tell(
                        "The reference solution is in: press Play to watch it.",
                        false,
                    );
                }
                Ok(None) => {}
                Err(why) => self.tell(why, true),
            },
            ExerciseStep::Check => {
                self.exercises.check(&self.player.routine);
            }
        }
    }

    /// Puts the picked exercise's start on the floor; the routine is kept or emptied.
    pub(super) fn start_exercise(&mut self, keep_routine: bool) -> bool {
        let Some(exercise) = self.exercises.selected() else {
            return false;
        };
        let scenario = match exercise.scenario(&Attempt::default()) {
            Ok(s) => s,
            Err(e) => {
                self.tell(format!("this exercise cannot start: {e}"), true);
                return false;
            }
        };
        let routine = std::mem::take(&mut self.player.routine);
        self.load(scenario);
        if keep_routine {
            self.player.routine = routine;
        }
        self.exercises.started();
        self.tab = Tab::Exercises;
        true
    }

    /// The student's docking events, where the open exercise allows them.
    pub(super) fn exercise_events(&self) -> Vec<Event> {
        let Some(e) = self.exercises.active() else {
            return Vec::new();
        };
        if !(e.allowed.docking && matches!(e.goal, Goal::Reach(_))) {
            return Vec::new();
        }
        self.exercises
            .events
            .iter()
            .map(EventRow::to_event)
            .collect()
    }

    /// The scenario's and the exercise's docking events due in the piece of routine from
    /// `t0` lasting `dt`, applied as a scenario run applies them; a refusal is told.
    pub(super) fn routine_events(&mut self, t0: f64, dt: f64) {
        let mut all = self.player.events.clone();
        all.extend(self.exercise_events());
        for event in events::due(&all, t0, dt) {
            let result = self
                .event_edit(&event.action)
                .and_then(|edit| self.world.apply(edit));
            if let Err(why) = result {
                self.tell(format!("{}: {why}", events::describe(&event)), true);
            }
        }
    }

    /// The world's edit for an event naming modules by number.
    fn event_edit(&self, action: &Action) -> Result<WorldEdit, String> {
        let robots = self.world.floor().robots();
        let robot_of = |m: usize| {
            robots
                .iter()
                .position(|r| r.modules().contains(&m))
                .ok_or_else(|| format!("there is no module {m}"))
        };
        Ok(match *action {
            Action::Dock { front, rear } => WorldEdit::Dock {
                front: robot_of(front)?,
                rear: robot_of(rear)?,
            },
            Action::AutoDock { front, rear } => WorldEdit::AutoDock {
                front: robot_of(front)?,
                rear: robot_of(rear)?,
            },
            Action::Undock { after } => {
                let robot = robot_of(after)?;
                let at = robots[robot]
                    .modules()
                    .iter()
                    .position(|&m| m == after)
                    .map_or(0, |k| k + 1);
                WorldEdit::Undock { robot, at }
            }
        })
    }

    /// The exercise the current scene and routine make, titled as the export window says.
    pub fn export_exercise(&self, title: &str) -> Result<Exercise, String> {
        export::exercise(&self.scenario(), title)
    }
}
