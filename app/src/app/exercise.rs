//! The Exercises tab's actions on the floor and the routine, docking events played
//! with the routine, teacher's sets, and the "Export as exercise" window.

use omnimod_sim::exercise::Goal;
use omnimod_sim::{Attempt, Exercise};

use super::{OmnimodApp, Tab};
use crate::exercises::events::{self, EventKind, EventRow};
use crate::exercises::{Action, Exercises, export, teacher};
use crate::routine_panel::RoutineAction;
use crate::world::WorldEdit;

impl OmnimodApp {
    pub fn exercises(&self) -> &Exercises {
        &self.exercises
    }

    pub fn exercises_mut(&mut self) -> &mut Exercises {
        &mut self.exercises
    }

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

    /// The page's query: `?exercises=id1,id2` opens those built-ins as the teacher's set;
    /// unknown ids are named, the rest still open.
    pub fn open_exercises_query(&mut self, query: &str) {
        let Some(named) = teacher::from_query(query) else {
            return;
        };
        let message = named.message();
        let count = named.exercises.len();
        self.open_teacher_set(named.exercises);
        match message {
            Some(m) => self.tell(m, true),
            None if count > 0 => self.tell(
                format!(
                    "Opened the teacher's set of {count} exercise{}.",
                    if count == 1 { "" } else { "s" }
                ),
                false,
            ),
            None => self.tell("the link names no exercises", true),
        }
    }

    /// Opens an exercise file's text (from a file or a link); a bad one changes nothing and says why.
    pub fn open_exercise_text(&mut self, name: &str, text: &str) {
        match Exercise::from_json(text) {
            Ok(e) => {
                let title = e.title.clone();
                self.open_teacher_set(vec![e]);
                self.tell(
                    format!("Opened the exercise \"{title}\" from {name}."),
                    false,
                );
            }
            Err(e) => self.tell(format!("{name}: {e}; nothing was loaded"), true),
        }
    }

    pub(super) fn exercise_action(&mut self, action: Action) {
        match action {
            Action::Start => {
                if self.start_exercise(false) {
                    self.exercises.events.clear();
                    self.exercises.clear_feedback();
                }
            }
            Action::TryAgain => {
                if self.start_exercise(true) {
                    self.exercises.clear_feedback();
                }
            }
            Action::ShowAnswer => match self.exercises.show_answer() {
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
            Action::Check => {
                self.exercises.check(&self.player.routine);
            }
            Action::Routine(r) => {
                // Each run starts from the exercise's start, as the checker's does,
                // even after a dock merged the robots.
                let fresh = self.player.time <= 0.0 || self.player.finished();
                match r {
                    RoutineAction::Reset => {
                        self.start_exercise(true);
                    }
                    RoutineAction::Play | RoutineAction::Step if fresh => {
                        self.start_exercise(true);
                        self.routine_action(r);
                    }
                    other => self.routine_action(other),
                }
            }
        }
    }

    /// Puts the picked exercise's start on the floor; the routine is kept or emptied.
    fn start_exercise(&mut self, keep_routine: bool) -> bool {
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

    /// The student's docking events due in the piece of routine from `t0` lasting `dt`.
    pub(super) fn exercise_events(&mut self, t0: f64, dt: f64) {
        let Some(e) = self.exercises.active() else {
            return;
        };
        if !(e.allowed.docking && matches!(e.goal, Goal::Reach(_))) {
            return;
        }
        for row in events::due(&self.exercises.events, t0, dt) {
            let result = self
                .event_edit(&row)
                .and_then(|edit| self.world.apply(edit));
            if let Err(why) = result {
                self.tell(format!("{}: {why}", row.describe()), true);
            }
        }
    }

    /// The world's edit for an event naming modules by number.
    fn event_edit(&self, row: &EventRow) -> Result<WorldEdit, String> {
        let robots = self.world.floor().robots();
        let robot_of = |m: usize| {
            robots
                .iter()
                .position(|r| r.modules().contains(&m))
                .ok_or_else(|| format!("there is no module {m}"))
        };
        Ok(match row.kind {
            EventKind::Dock => WorldEdit::Dock {
                front: robot_of(row.front)?,
                rear: robot_of(row.rear)?,
            },
            EventKind::AutoDock => WorldEdit::AutoDock {
                front: robot_of(row.front)?,
                rear: robot_of(row.rear)?,
            },
            EventKind::Undock => {
                let robot = robot_of(row.front)?;
                let at = robots[robot]
                    .modules()
                    .iter()
                    .position(|&m| m == row.front)
                    .map_or(0, |k| k + 1);
                WorldEdit::Undock { robot, at }
            }
        })
    }

    /// The exercise the current scene and routine make, titled as the window says.
    pub fn export_exercise(&self, title: &str) -> Result<Exercise, String> {
        export::exercise(&self.scenario(), title)
    }

    pub(super) fn export_window(&mut self, ctx: &egui::Context) {
        let Some(mut title) = self.exercises.export_title.take() else {
            return;
        };
        let mut open = true;
        let (mut save, mut copy) = (false, false);
        egui::Window::new("Export as exercise")
            .open(&mut open)
            .collapsible(false)
            .show(ctx, |ui| {
                ui.label(format!(
                    "The robot's start and this routine become an exercise: \"{}\", within {} mm and {}°.",
                    export::TASK,
                    export::POSITION_MM,
                    export::HEADING_DEG
                ));
                ui.horizontal(|ui| {
                    ui.label("Title:");
                    ui.add(
                        egui::TextEdit::singleline(&mut title)
                            .desired_width(260.0)
                            .char_limit(200),
                    );
                });
                ui.horizontal(|ui| {
                    save = ui.button("Save file...").clicked();
                    copy = ui
                        .button("Copy link")
                        .on_hover_text("A link that opens this exercise (#exercise=...)")
                        .clicked();
                });
            });
        if save || copy {
            match self.export_exercise(&title) {
                Ok(e) if save => {
                    self.files.save(
                        &format!("{}.json", e.id),
                        e.to_json().into_bytes(),
                        "application/json",
                    );
                }
                Ok(e) => {
                    let link = crate::platform::page_url(&teacher::fragment(&e));
                    ctx.copy_text(link);
                    self.tell(
                        "Link copied: it opens this exercise in the Exercises tab.",
                        false,
                    );
                }
                Err(why) => self.tell(why, true),
            }
        }
        if open {
            self.exercises.export_title = Some(title);
        }
    }

    /// The summary's part about exercises, for the browser test.
    pub(super) fn exercise_summary(&self) -> (serde_json::Value, serde_json::Value) {
        let x = &self.exercises;
        let exercise = x.selected().map(|e| {
            let record = x.progress.record(&e.id);
            // The stars this check earned: none once the answer was shown.
            let (passed, stars, reasons) = match x.feedback() {
                Some(crate::exercises::Feedback::Checked {
                    verdict,
                    answer_shown,
                }) => (
                    Some(verdict.passed),
                    Some(if *answer_shown { 0 } else { verdict.stars }),
                    verdict.reasons.clone(),
                ),
                _ => (None, None, Vec::new()),
            };
            serde_json::json!({
                "id": e.id,
                "started": x.is_active(),
                "passed": passed,
                "stars": stars,
                "reasons": reasons,
                "attempts": record.attempts,
                "best_stars": record.stars,
                "answer_shown": record.answer_shown,
            })
        });
        let (stars, most, solved, count) = x.builtin_totals();
        let progress = serde_json::json!({
            "stars": stars,
            "max_stars": most,
            "solved": solved,
            "exercises": count,
            "teacher_set": x.teacher().iter().map(|e| e.id.as_str()).collect::<Vec<_>>(),
        });
        (serde_json::json!(exercise), progress)
    }
}
