//! What the Exercises tab holds: the built-in and the teacher's exercises, which one
//! is picked (as the student's variant), the student's answer and events, the last
//! verdict, and the progress.

use omnimod_sim::exercise::Goal;
use omnimod_sim::{Exercise, Segment, Verdict};

use super::events::EventRow;
use super::grading::Grading;
use super::hand_in::slug;
use super::progress::Progress;
use super::{answer, attempt};

mod checking;
mod student;

use checking::Checked;
pub use student::NAME_NEEDED;

/// The most exercises a teacher's set holds.
pub const MAX_SET: usize = 50;

/// A group of exercises the student picks from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Level {
    Builtin(u32),
    /// The exercises a teacher's link or file opened.
    Teacher,
}

impl Level {
    pub fn name(self) -> String {
        match self {
            Self::Builtin(n) => format!("Level {n}"),
            Self::Teacher => "Teacher's set".to_owned(),
        }
    }
}

/// One exercise of the built-in list or of the teacher's set, by position.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Pick {
    pub teacher: bool,
    pub index: usize,
}

/// What the last press of "Check" said.
#[derive(Clone, Debug, PartialEq)]
pub enum Feedback {
    Checked {
        /// The checker's verdict (its stars are for a first try without hints).
        verdict: Verdict,
        /// The answer had been shown: a pass earns no stars.
        answer_shown: bool,
        /// What the check earned: the checker's stars less what the hints shown and
        /// the earlier tries cost; 0 for a fail or once the answer was shown.
        stars: u8,
    },
    /// The typed answer could not be read; it was not an attempt.
    Unreadable(String),
}

#[derive(Debug)]
pub struct Exercises {
    builtins: Vec<Exercise>,
    teacher: Vec<Exercise>,
    /// The teacher's set's name, from where it came (a file's name), for the hand-in's.
    set_title: Option<String>,
    pub level: Level,
    selected: Option<Pick>,
    /// The picked exercise as this student gets it: the variant their name gives.
    current: Option<Exercise>,
    /// Why the student's variant could not be made (they get the exercise as written).
    variant_problem: Option<String>,
    /// The exercise whose start is on the floor.
    active: Option<Pick>,
    pub answer: String,
    pub events: Vec<EventRow>,
    /// How many of the picked exercise's hints are showing.
    pub hints: usize,
    feedback: Option<Feedback>,
    /// The checker's verdict, held back while the attempt plays in the scene.
    checking: Option<Checked>,
    pub progress: Progress,
    /// The teacher's grading of hand-ins, while the window has some.
    pub grading: Grading,
}

impl Default for Exercises {
    fn default() -> Self {
        Self::new(Progress::default())
    }
}

impl Exercises {
    pub fn new(progress: Progress) -> Self {
        Self {
            builtins: omnimod_sim::exercise::builtins(),
            teacher: Vec::new(),
            set_title: None,
            level: Level::Builtin(1),
            selected: None,
            current: None,
            variant_problem: None,
            active: None,
            answer: String::new(),
            events: Vec::new(),
            hints: 0,
            feedback: None,
            checking: None,
            progress,
            grading: Grading::default(),
        }
    }

    pub fn builtins(&self) -> &[Exercise] {
        &self.builtins
    }

    pub fn teacher(&self) -> &[Exercise] {
        &self.teacher
    }

    /// The levels to choose from: the built-ins', then the teacher's set if there is one.
    pub fn levels(&self) -> Vec<Level> {
        let mut levels: Vec<u32> = self.builtins.iter().map(|e| e.level).collect();
        levels.sort_unstable();
        levels.dedup();
        let mut out: Vec<Level> = levels.into_iter().map(Level::Builtin).collect();
        if !self.teacher.is_empty() {
            out.push(Level::Teacher);
        }
        out
    }

    /// The exercises of `level`, in teaching order.
    pub fn list(&self, level: Level) -> Vec<(Pick, &Exercise)> {
        match level {
            Level::Teacher => self
                .teacher
                .iter()
                .enumerate()
                .map(|(index, e)| {
                    (
                        Pick {
                            teacher: true,
                            index,
                        },
                        e,
                    )
                })
                .collect(),
            Level::Builtin(n) => self
                .builtins
                .iter()
                .enumerate()
                .filter(|(_, e)| e.level == n)
                .map(|(index, e)| {
                    (
                        Pick {
                            teacher: false,
                            index,
                        },
                        e,
                    )
                })
                .collect(),
        }
    }

    pub fn get(&self, pick: Pick) -> Option<&Exercise> {
        if pick.teacher {
            self.teacher.get(pick.index)
        } else {
            self.builtins.get(pick.index)
        }
    }

    pub fn selected_pick(&self) -> Option<Pick> {
        self.selected
    }

    /// The picked exercise, as the student's variant: what they read, do and are checked against.
    pub fn selected(&self) -> Option<&Exercise> {
        self.current.as_ref()
    }

    /// The picked exercise, if its start is on the floor.
    pub fn active(&self) -> Option<&Exercise> {
        self.active.filter(|a| Some(*a) == self.selected)?;
        self.selected()
    }

    pub fn is_active(&self) -> bool {
        self.active().is_some()
    }

    pub fn feedback(&self) -> Option<&Feedback> {
        self.feedback.as_ref()
    }

    /// Shows the level's exercises; a pick from another level is let go, so the
    /// level's page never shows an exercise that is not on it.
    pub fn set_level(&mut self, level: Level) {
        if !self.levels().contains(&level) {
            return;
        }
        self.level = level;
        let on_level = self
            .selected
            .is_some_and(|s| self.list(level).iter().any(|(p, _)| *p == s));
        if !on_level {
            self.settle();
            self.selected = None;
            self.repick();
            self.answer.clear();
            self.events.clear();
            self.hints = 0;
            self.feedback = None;
        }
    }

    /// Picks an exercise: a fresh answer, no events, no hints, no verdict.
    pub fn select(&mut self, pick: Pick) {
        if self.get(pick).is_none() || self.selected == Some(pick) {
            return;
        }
        self.settle();
        self.selected = Some(pick);
        self.repick();
        self.answer.clear();
        self.events.clear();
        self.hints = 0;
        self.feedback = None;
    }

    /// The picked exercise's start is now on the floor.
    pub fn started(&mut self) {
        self.active = self.selected;
    }

    /// No verdict showing; one still held back is counted first, since it was an attempt.
    pub fn clear_feedback(&mut self) {
        self.settle();
        self.feedback = None;
    }

    /// Something else replaced the floor (a scenario, a preset): no exercise is on it.
    pub fn left(&mut self) {
        self.settle();
        self.active = None;
    }

    /// Adds exercises to the teacher's set (one with the same id is replaced) and
    /// picks the first; says how many the set could not take.
    pub fn add_teacher(&mut self, exercises: Vec<Exercise>) -> Option<String> {
        let mut first = None;
        let mut refused = 0;
        for e in exercises {
            let index = if let Some(i) = self.teacher.iter().position(|t| t.id == e.id) {
                self.teacher[i] = e;
                i
            } else if self.teacher.len() < MAX_SET {
                self.teacher.push(e);
                self.teacher.len() - 1
            } else {
                refused += 1;
                continue;
            };
            first.get_or_insert(index);
        }
        if let Some(index) = first {
            let pick = Pick {
                teacher: true,
                index,
            };
            if self.active == Some(pick) {
                self.active = None;
            }
            // A replaced exercise is picked afresh.
            self.selected = None;
            self.level = Level::Teacher;
            self.select(pick);
        }
        (refused > 0).then(|| {
            format!("the teacher's set holds {MAX_SET} exercises; {refused} were left out")
        })
    }

    /// Names the teacher's set after where it came from ("Lesson 3.json" gives
    /// "lesson-3"), unless it has a name already.
    pub fn name_set(&mut self, source: &str) {
        if self.set_title.is_none() && !self.teacher.is_empty() {
            let stem = source.strip_suffix(".json").unwrap_or(source);
            self.set_title = Some(slug(stem, "set"));
        }
    }

    /// The teacher's set's name, if one is open: "set" when nothing named it.
    pub fn set_title(&self) -> Option<&str> {
        if self.teacher.is_empty() {
            return None;
        }
        Some(self.set_title.as_deref().unwrap_or("set"))
    }

    /// "Show answer": the reference answer goes in the answer field, or its routine is
    /// returned for the table and its events go in the editor. The exercise earns no stars after.
    pub fn show_answer(&mut self) -> Result<Option<Vec<Segment>>, String> {
        let Some(exercise) = self.selected().cloned() else {
            return Ok(None);
        };
        let id = exercise.id.clone();
        let routine = match &exercise.goal {
            Goal::Question(_) => {
                let text = exercise.solution.answer.as_ref().map(answer::format);
                self.answer = text.unwrap_or_default();
                None
            }
            Goal::Reach(_) => {
                let (routine, events) = attempt::solution(&exercise)
                    .map_err(|e| format!("the exercise's solution cannot be used: {e}"))?;
                self.events = events;
                Some(routine)
            }
        };
        self.settle();
        self.progress.answer_shown(&id);
        self.feedback = None;
        Ok(routine)
    }

    /// A hint more, up to the exercise's count.
    pub fn reveal_hint(&mut self) {
        let n = self.selected().map_or(0, |e| e.hints.len());
        self.hints = (self.hints + 1).min(n);
    }

    /// Best stars and the most there are, over `list`.
    pub fn stars_of(&self, list: &[(Pick, &Exercise)]) -> (u32, u32) {
        let got = self.progress.stars(list.iter().map(|(_, e)| e.id.as_str()));
        (got, 3 * list.len() as u32)
    }

    /// Every built-in: (stars, most stars, solved, how many).
    pub fn builtin_totals(&self) -> (u32, u32, usize, usize) {
        let ids = || self.builtins.iter().map(|e| e.id.as_str());
        (
            self.progress.stars(ids()),
            3 * self.builtins.len() as u32,
            self.progress.solved(ids()),
            self.builtins.len(),
        )
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
pub(super) mod tests {
    use super::*;

    /// The built-ins of these ids, in this order.
    fn named(ids: &[&str]) -> Vec<Exercise> {
        let all = omnimod_sim::exercise::builtins();
        ids.iter()
            .filter_map(|id| all.iter().find(|e| e.id == *id).cloned())
            .collect()
    }

    pub(crate) fn pick_of(x: &Exercises, id: &str) -> Pick {
        x.builtins
            .iter()
            .position(|e| e.id == id)
            .map(|index| Pick {
                teacher: false,
                index,
            })
            .unwrap()
    }

    #[test]
    fn three_levels_of_built_ins_then_the_teachers_set() {
        let mut x = Exercises::default();
        assert_eq!(
            x.levels(),
            [Level::Builtin(1), Level::Builtin(2), Level::Builtin(3)]
        );
        let total: usize = x.levels().iter().map(|l| x.list(*l).len()).sum();
        assert_eq!(total, x.builtins().len());
        assert_eq!(x.builtin_totals(), (0, 3 * total as u32, 0, total));
        x.add_teacher(named(&["order-matters", "lone-drive"]));
        assert_eq!(x.levels().last(), Some(&Level::Teacher));
        assert_eq!(x.level, Level::Teacher);
        assert_eq!(x.selected().map(|e| e.id.as_str()), Some("order-matters"));
        // The same id again replaces, rather than adds.
        x.add_teacher(named(&["lone-drive"]));
        assert_eq!(x.teacher().len(), 2);
    }

    #[test]
    fn a_shown_answer_passes_without_stars() {
        let mut x = Exercises::default();
        x.set_name("Ana");
        x.select(pick_of(&x, "couple-and-strafe"));
        let routine = x.show_answer().unwrap().unwrap();
        assert_eq!(x.events.len(), 1);
        let v = x.check(&routine).unwrap();
        assert!(v.passed, "{v:?}");
        assert!(matches!(
            x.feedback(),
            Some(Feedback::Checked {
                answer_shown: true,
                ..
            })
        ));
        assert_eq!(x.progress.record("couple-and-strafe").stars, 0);
        x.select(pick_of(&x, "order-matters"));
        assert_eq!(x.show_answer(), Ok(None));
        assert_eq!(x.answer, "II, I");
    }

    #[test]
    fn level_2_still_had_the_level_1_pick() {
        let mut x = Exercises::default();
        x.select(pick_of(&x, "lone-rank"));
        x.answer = "2".to_owned();
        x.set_level(Level::Builtin(2));
        assert_eq!(x.level, Level::Builtin(2));
        assert_eq!(x.selected(), None);
        assert!(x.answer.is_empty());
        // A pick on the level stays.
        x.select(pick_of(&x, "couple-and-strafe"));
        x.set_level(Level::Builtin(2));
        assert_eq!(
            x.selected().map(|e| e.id.as_str()),
            Some("couple-and-strafe")
        );
        // No such level: nothing changes.
        x.set_level(Level::Teacher);
        assert_eq!(x.level, Level::Builtin(2));
    }

    #[test]
    fn hints_come_one_at_a_time_up_to_the_last() {
        let mut x = Exercises::default();
        x.set_name("Ana");
        x.select(pick_of(&x, "couple-and-strafe"));
        let n = x.selected().unwrap().hints.len();
        for _ in 0..n + 3 {
            x.reveal_hint();
        }
        assert_eq!(x.hints, n);
        x.select(pick_of(&x, "lone-drive"));
        assert_eq!(x.hints, 0);
    }
}
