//! The Exercises tab's effect on the floor and the routine: starting an exercise,
//! checking an attempt, showing the answer, a teacher's set, the student's name, and
//! the student's docking events played with the routine as the checker plays them.

use omnimod_sim::Exercise;
use omnimod_sim::exercise::{Goal, Panel};

use omnimod_sim::scenario::{Action, Event};

use super::exercises::events::{self, EventRow};
use super::exercises::{NAME_NEEDED, export};
use super::player::PLAYBACK_SPEEDS;
use super::world::WorldEdit;
use super::{AppState, ExerciseStep, Tab};

/// About how long a checked attempt plays in the scene before its verdict (s).
pub const CHECK_PLAY_S: f64 = 4.0;
/// The slowest a checked attempt plays: brisk, even for a short routine.
const CHECK_SPEED_MIN: f64 = 2.0;
const CHECK_SPEED_MAX: f64 = *PLAYBACK_SPEEDS.end();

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
        if step != ExerciseStep::Skip && self.exercises.needs_name() {
            self.tell(NAME_NEEDED, true);
            return;
        }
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
            ExerciseStep::Check => self.check_attempt(),
            ExerciseStep::Skip => self.skip_check(),
        }
    }

    /// The checker judges the attempt; a driving goal's attempt then plays from the
    /// exercise's start (the checker's start, routine, events and model) while the
    /// verdict waits, so the student sees the run that was judged.
    fn check_attempt(&mut self) {
        let reach = self
            .exercises
            .selected()
            .is_some_and(|e| matches!(e.goal, Goal::Reach(_)));
        if !reach {
            self.exercises.check(&self.player.routine);
            return;
        }
        if !self.start_exercise(true) {
            return;
        }
        if self.exercises.check_later(&self.player.routine) {
            self.player.start = self.world.selected().track.pose();
            self.player.playing = true;
        }
    }

    /// The student's name: it picks their variant of each exercise. A new variant
    /// drops the attempt made for the old numbers, a checked one still playing first.
    pub fn set_student_name(&mut self, name: &str) {
        if name != self.exercises.name() {
            self.skip_check();
            self.exercises.set_name(name);
        }
    }

    /// Whether the exercise picked in the Exercises tab hides `panel` (it would give
    /// the answer away). Panels ask this and show a line in its place.
    pub fn hidden(&self, panel: Panel) -> bool {
        self.exercises.hides(panel)
    }

    /// The student's docking events for the attempt.
    pub fn set_events(&mut self, rows: Vec<EventRow>) {
        // As for the routine: the attempt that plays is the one that was judged.
        self.skip_check();
        self.exercises.events = rows;
    }

    /// The rest of the checked attempt at once, so the scene shows where it ended, then the verdict.
    pub(super) fn skip_check(&mut self) {
        if !self.exercises.is_checking() {
            return;
        }
        let pieces = self.player.finish_now();
        self.play_pieces(&pieces);
        self.player.playing = false;
        self.exercises.settle();
    }

    /// How fast a checked attempt plays: the student's speed, or faster, so that
    /// it takes about `CHECK_PLAY_S` of wall time.
    pub fn check_speed(&self) -> f64 {
        let brisk = (self.player.duration() / CHECK_PLAY_S).clamp(CHECK_SPEED_MIN, CHECK_SPEED_MAX);
        brisk.max(self.player.speed)
    }

    /// Puts the picked exercise's start on the floor; the routine is kept or emptied
    /// (or, for a question about a routine, that routine is loaded to play).
    pub(super) fn start_exercise(&mut self, keep_routine: bool) -> bool {
        let Some(exercise) = self.exercises.selected() else {
            return false;
        };
        let scenario = match exercise.start_scenario() {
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
        // A notice about an earlier action (a loaded preset, say) does not belong here.
        self.dismiss_notice();
        true
    }

    /// The student's docking events of the kinds the open exercise allows.
    pub(super) fn exercise_events(&self) -> Vec<Event> {
        let Some(e) = self.exercises.active() else {
            return Vec::new();
        };
        if !matches!(e.goal, Goal::Reach(_)) {
            return Vec::new();
        }
        self.exercises
            .events
            .iter()
            .filter(|row| row.kind.allowed(&e.allowed))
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

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use omnimod_sim::exercise::{builtins, check};
    use omnimod_sim::{Attempt, Command, Pose, Preset, Segment, Twist};

    use super::super::exercises::{Feedback, Pick, attempt};
    use super::*;

    const FRAME: f64 = 1.0 / 60.0;

    /// `id` picked by a student who typed their name (so exercises with variants open).
    fn picked(id: &str) -> (AppState, Exercise) {
        let mut s = AppState::default();
        s.set_student_name("Ana");
        let index = s
            .exercises()
            .builtins()
            .iter()
            .position(|e| e.id == id)
            .unwrap();
        s.exercises_mut().select(Pick {
            teacher: false,
            index,
        });
        let exercise = s.exercises().selected().unwrap().clone();
        (s, exercise)
    }

    fn start_of(e: &Exercise) -> Pose {
        e.scenario(&Attempt::default()).unwrap().start_pose
    }

    fn near(a: Pose, b: Pose) -> bool {
        (a.position() - b.position()).length() < 1.0 && (a.theta - b.theta).abs() < 1e-3
    }

    #[test]
    fn check_showed_the_verdict_without_playing_the_attempt() {
        let (mut s, exercise) = picked("lone-drive");
        s.exercise_step(ExerciseStep::Start);
        // Forward only: it ends facing the wrong way.
        let routine = vec![Segment {
            command: Command::Twist(Twist::new(100.0, 0.0, 0.0)),
            duration: 2.0,
        }];
        s.set_routine(routine.clone());
        // Half-way through a run of its own, the robot is away from the start.
        s.playback(super::super::Playback::Play);
        for _ in 0..30 {
            s.frame(FRAME);
        }
        let start = start_of(&exercise);
        assert!(!near(s.world().selected().track.pose(), start));

        s.exercise_step(ExerciseStep::Check);
        assert!(near(s.world().selected().track.pose(), start));
        assert!(s.exercises().is_checking() && s.exercises().feedback().is_none());
        let want = check(&exercise, &attempt::attempt(&routine, &[], None));
        assert!(!want.passed);
        let mut frames = 0;
        let mut moved = false;
        while s.exercises().is_checking() && frames < 10_000 {
            assert!(
                s.exercises().feedback().is_none(),
                "no verdict while it plays"
            );
            assert_eq!(s.exercises().progress.record("lone-drive").attempts, 0);
            s.frame(FRAME);
            moved |= !near(s.world().selected().track.pose(), start);
            frames += 1;
        }
        assert!(moved, "the attempt played in the scene");
        // Over frames, at a brisk speed: 2 s of routine at twice the speed or faster.
        let most = (2.0 / CHECK_SPEED_MIN / FRAME).ceil() as usize + 2;
        assert!(frames > 5 && frames <= most, "{frames} frames");
        assert!(
            !s.world().selected().track.trail_views(s.robot().chain())[0]
                .points
                .is_empty()
        );
        assert_eq!(
            s.exercises().feedback(),
            Some(&Feedback::Checked {
                verdict: want.clone(),
                answer_shown: false,
                stars: 0,
            }),
            "the checker's verdict"
        );
        let end = want.end_pose.unwrap();
        assert!(near(s.world().selected().track.pose(), end), "the same run");
        assert_eq!(s.exercises().progress.record("lone-drive").attempts, 1);
    }

    #[test]
    fn every_solution_played_for_check_ends_where_the_checker_says() {
        for e in builtins() {
            if !matches!(e.goal, Goal::Reach(_)) {
                continue;
            }
            let (mut s, e) = picked(&e.id);
            s.exercise_step(ExerciseStep::Start);
            let (routine, events) = attempt::solution(&e).unwrap();
            s.set_routine(routine.clone());
            s.exercises_mut().events = events.clone();
            s.exercise_step(ExerciseStep::Check);
            let mut frames = 0;
            while s.exercises().is_checking() && frames < 100_000 {
                s.frame(FRAME);
                frames += 1;
            }
            let want = check(&e, &attempt::attempt(&routine, &events, None));
            let Some(Feedback::Checked { verdict, .. }) = s.exercises().feedback() else {
                panic!("{}: no verdict", e.id);
            };
            assert!(verdict.passed && *verdict == want, "{}: {verdict:?}", e.id);
            let end = want.end_pose.unwrap();
            let played = s.world().selected().track.pose();
            assert!(
                (played.position() - end.position()).length() < 2.0,
                "{}: played to {played:?}, checked {end:?}",
                e.id
            );
        }
    }

    #[test]
    fn skip_shows_the_checkers_verdict_with_the_robot_where_it_ends() {
        let (mut s, exercise) = picked("lone-drive");
        s.exercise_step(ExerciseStep::Start);
        let (routine, _) = attempt::solution(&exercise).unwrap();
        s.set_routine(routine.clone());
        s.exercise_step(ExerciseStep::Check);
        s.frame(FRAME);
        assert!(s.exercises().is_checking());
        s.exercise_step(ExerciseStep::Skip);
        let want = check(&exercise, &attempt::attempt(&routine, &[], None));
        assert!(want.passed);
        assert!(!s.exercises().is_checking() && !s.player().playing);
        assert!(
            matches!(s.exercises().feedback(), Some(Feedback::Checked { verdict, .. }) if *verdict == want)
        );
        assert!(near(
            s.world().selected().track.pose(),
            want.end_pose.unwrap()
        ));
        assert_eq!(s.exercises().progress.record("lone-drive").stars, 3);
    }

    #[test]
    fn an_edit_while_the_check_played_ran_a_routine_it_did_not_judge() {
        let (mut s, exercise) = picked("lone-drive");
        s.exercise_step(ExerciseStep::Start);
        let (routine, _) = attempt::solution(&exercise).unwrap();
        s.set_routine(routine.clone());
        s.exercise_step(ExerciseStep::Check);
        s.frame(FRAME);
        s.set_routine(Vec::new());
        let want = check(&exercise, &attempt::attempt(&routine, &[], None));
        assert!(!s.exercises().is_checking());
        assert!(near(
            s.world().selected().track.pose(),
            want.end_pose.unwrap()
        ));
        s.exercise_step(ExerciseStep::Check);
        s.frame(FRAME);
        s.set_events(Vec::new());
        assert!(!s.exercises().is_checking());
    }

    #[test]
    fn a_loaded_presets_notice_stayed_in_the_exercise() {
        let (mut s, _) = picked("lone-drive");
        s.load_preset(Preset::Paper3);
        assert!(s.notice().is_some_and(|n| n.text.contains("paper-3")));
        s.exercise_step(ExerciseStep::Start);
        assert_eq!(s.notice(), None);
    }

    /// A question about a routine: where the encoders say the robot ends.
    const ODOMETRY: &str = r#"{
        "version": 1, "id": "read-the-encoders", "level": 1,
        "title": "Read the encoders", "concept": "Odometry integrates the wheels' turns.",
        "task": "Play the routine, read the encoders, and say where the robot ends (x, y).",
        "start": {"chain": ["I"]},
        "goal": {"question": {"odometry": {"routine": [
            {"twist": {"vx": 50, "vy": 0, "omega": 0}, "duration": 2}]}}},
        "explanation": "Each wheel turned 100 mm / r.",
        "solution": {"answer": [100, 0]}
    }"#;

    #[test]
    fn an_odometry_question_starts_with_its_routine_to_play_and_read() {
        let mut s = AppState::default();
        s.open_teacher_set(vec![Exercise::from_json(ODOMETRY).unwrap()]);
        s.exercise_step(ExerciseStep::Start);
        assert!(s.exercises().is_active());
        assert_eq!(s.tab(), Tab::Exercises);
        assert_eq!(s.player().routine.len(), 1, "the question's routine is in");
        assert!(s.encoders().iter().all(|e| *e == 0.0));
        s.playback(super::super::Playback::Play);
        for _ in 0..200 {
            s.frame(FRAME);
        }
        let turned = s.encoders();
        assert_eq!(turned.len(), 2);
        let r = s.robot().chain().geometry().r;
        // 100 mm forward: each wheel turned 100 mm / r, the right one mirrored.
        assert!(
            turned.iter().all(|e| (e.abs() - 100.0 / r).abs() < 0.05),
            "{turned:?}"
        );
        s.exercises_mut().answer = "100, 0".to_owned();
        s.exercise_step(ExerciseStep::Check);
        assert!(matches!(
            s.exercises().feedback(),
            Some(Feedback::Checked { verdict, .. }) if verdict.passed
        ));
    }
}
