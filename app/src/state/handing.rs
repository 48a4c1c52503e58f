//! Hand-ins on the floor: the student's hand-in as the app writes it, and a graded
//! attempt replayed in the scene from the start of that student's variant, with the
//! routine and events the grader simulated.

use super::AppState;
use super::exercises::HandInFile;
use super::exercises::answer;

impl AppState {
    /// The student's hand-in of every exercise checked, as this build writes it.
    pub fn hand_in(&self) -> Result<HandInFile, String> {
        self.exercises.hand_in(env!("CARGO_PKG_VERSION"))
    }

    /// Puts sheet `sheet`'s attempt at `id` on the floor as the grader simulated it
    /// (the student's variant, their routine and events) and plays it; a question's
    /// answer is said. Undo brings back the floor it replaced.
    pub fn replay_hand_in(&mut self, sheet: usize, id: &str) {
        let Some((student, handed)) = self.exercises.grading.attempt(sheet, id) else {
            return;
        };
        let (student, handed) = (student.to_owned(), handed.clone());
        let Some(written) = self.exercises.find(id) else {
            self.tell(
                format!(
                    "no exercise called '{id}' is open here, so {student}'s attempt cannot be shown"
                ),
                true,
            );
            return;
        };
        let scenario = written
            .for_student(&student)
            .and_then(|variant| variant.scenario(&handed.attempt));
        let scenario = match scenario {
            Ok(s) => s,
            Err(e) => {
                self.tell(
                    format!("{student}'s attempt at '{id}' cannot be shown: {e}"),
                    true,
                );
                return;
            }
        };
        let plays = !scenario.routine.is_empty();
        self.replace_with(
            scenario,
            &format!("{student}'s attempt at \"{}\"", written.title),
        );
        match &handed.attempt.answer {
            Some(a) => self.tell(
                format!(
                    "{student} answered \"{}\": {}",
                    written.title,
                    answer::format(a)
                ),
                false,
            ),
            None if plays => self.play(),
            None => {}
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use omnimod_sim::exercise::{Goal, builtin};

    use super::super::exercises::{Pick, attempt};
    use super::super::{ExerciseStep, Tab};
    use super::*;

    #[test]
    fn a_graded_attempt_is_put_on_the_floor_and_played() {
        let mut s = AppState::default();
        s.set_student_name("Ana");
        let index = s
            .exercises()
            .builtins()
            .iter()
            .position(|e| e.id == "lone-drive")
            .unwrap();
        s.exercises_mut().select(Pick {
            teacher: false,
            index,
        });
        s.exercise_step(ExerciseStep::ShowAnswer);
        s.exercise_step(ExerciseStep::Check);
        s.exercise_step(ExerciseStep::Skip);
        let file = s.hand_in().unwrap();
        let routine = s.player().routine.clone();
        s.exercises_mut()
            .grade("ana.json", Ok(&file.hand_in.to_json()));
        // Elsewhere meanwhile: the replay puts the exercise's start back.
        s.load_preset(omnimod_sim::Preset::Paper3);
        s.replay_hand_in(0, "lone-drive");
        assert_eq!(s.player().routine, routine);
        assert!(s.player().playing && s.tab() == Tab::Routine);
        let mine = builtin("lone-drive").unwrap().for_student("Ana").unwrap();
        assert_eq!(s.robot().modules().len(), 1);
        assert!(matches!(mine.goal, Goal::Reach(_)));
        assert_eq!(
            attempt::attempt(&s.player().routine, &[], None),
            file.hand_in.exercises[0].attempt
        );
        // A sheet or exercise that is not there changes nothing.
        s.replay_hand_in(7, "lone-drive");
        s.replay_hand_in(0, "nope");
        assert_eq!(s.player().routine, routine);
    }
}
