//! Check's verdict: the checker's judgement of the attempt, held back while the
//! attempt plays in the scene, then shown and counted once, with the stars that the
//! hints shown and the earlier tries left of the checker's. The attempt is kept with
//! it, as a hand-in carries it.

use omnimod_sim::exercise::{Goal, Handed, check, stars};
use omnimod_sim::{Segment, Verdict};

use super::{Exercises, Feedback, answer, attempt};

/// A verdict not yet shown: the exercise it judged, and the verdict.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Checked {
    pub(super) id: String,
    pub(super) feedback: Feedback,
    /// The attempt as judged, with its variant, tries, hints and what the app shows.
    pub(super) handed: Handed,
}

impl Exercises {
    /// Whether a verdict waits for its attempt to finish playing.
    pub fn is_checking(&self) -> bool {
        self.checking.is_some()
    }

    /// The verdict held back, now shown and counted in the progress.
    pub fn settle(&mut self) {
        let Some(Checked {
            id,
            feedback,
            handed,
        }) = self.checking.take()
        else {
            return;
        };
        if let Feedback::Checked { verdict, stars, .. } = &feedback {
            self.progress.checked(&id, verdict.passed, *stars);
            // One too big to keep is left out of a hand-in; the progress still counts it.
            self.progress.keep_check(handed);
        }
        self.feedback = Some(feedback);
    }

    /// Checks the picked exercise against `routine` (a driving goal) or the typed
    /// answer (a question), and counts the attempt. Returns the verdict, if it was one.
    pub fn check(&mut self, routine: &[Segment]) -> Option<&Verdict> {
        self.check_later(routine);
        self.settle();
        match &self.feedback {
            Some(Feedback::Checked { verdict, .. }) => Some(verdict),
            _ => None,
        }
    }

    /// As `check`, but the verdict is held back (and not yet counted) until `settle`,
    /// while the attempt plays. Returns whether there is a verdict to wait for: an
    /// unreadable answer is said at once. An exercise waiting for the student's name
    /// (`needs_name`) is not checked: the numbers would not be theirs.
    pub fn check_later(&mut self, routine: &[Segment]) -> bool {
        self.settle();
        if self.needs_name() {
            return false;
        }
        let Some(exercise) = self.selected().cloned() else {
            return false;
        };
        let attempt = match &exercise.goal {
            Goal::Reach(_) => attempt::attempt(routine, &self.events, None),
            Goal::Question(_) => match answer::parse_naming(
                &self.answer,
                &exercise
                    .designs()
                    .into_iter()
                    .map(|d| d.name)
                    .collect::<Vec<_>>(),
            ) {
                Ok(a) => attempt::attempt(&[], &[], Some(a)),
                Err(why) => {
                    self.feedback = Some(Feedback::Unreadable(why));
                    return false;
                }
            },
        };
        let verdict = check(&exercise, &attempt);
        let record = self.progress.record(&exercise.id);
        let tries = record.attempts.saturating_add(1);
        let earned = if record.answer_shown {
            0
        } else {
            stars(verdict.stars, tries, self.hints)
        };
        self.feedback = None;
        let handed = Handed {
            id: exercise.id.clone(),
            seed: Some(exercise.variant),
            attempt,
            tries,
            hints: self.hints,
            answer_shown: record.answer_shown,
            passed: verdict.passed,
            stars: earned,
        };
        self.checking = Some(Checked {
            id: exercise.id,
            handed,
            feedback: Feedback::Checked {
                verdict,
                answer_shown: record.answer_shown,
                stars: earned,
            },
        });
        true
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::super::tests::pick_of;
    use super::*;

    #[test]
    fn a_question_is_checked_from_the_typed_answer() {
        let mut x = Exercises::default();
        x.set_name("Ana");
        x.select(pick_of(&x, "lone-rank"));
        x.answer = "3".to_owned();
        let v = x.check(&[]).unwrap();
        assert!(!v.passed && !v.reasons.is_empty());
        x.answer = "two".to_owned();
        assert!(x.check(&[]).is_none());
        assert!(matches!(x.feedback(), Some(Feedback::Unreadable(_))));
        x.answer = "2".to_owned();
        assert!(x.check(&[]).is_some_and(|v| v.passed && v.stars == 3));
        let r = x.progress.record("lone-rank");
        assert_eq!(
            (r.attempts, r.stars, r.solved),
            (2, 2, true),
            "an unreadable answer is no attempt; the second try costs a star"
        );
    }

    #[test]
    fn a_typed_chain_may_name_the_exercises_own_designs() {
        let mut x = Exercises::default();
        // A student whose variant offers omni-side, one of the exercise's own designs.
        let name = (1..200)
            .map(|i| format!("Student {i}"))
            .find(|n| {
                let e = omnimod_sim::exercise::builtin("omni-holonomic").unwrap();
                let v = e.for_student(n).unwrap();
                v.task.contains("omni-side (") && v.task.contains("exactly 2 docked modules")
            })
            .unwrap();
        x.set_name(&name);
        x.select(pick_of(&x, "omni-holonomic"));
        x.answer = "Omni-Side, omni".to_owned();
        assert!(x.check(&[]).is_some_and(|v| v.passed), "{:?}", x.feedback());
        x.answer = "omni, omni".to_owned();
        let v = x.check(&[]).unwrap();
        assert_eq!(
            v.reasons,
            [
                "all 4 wheels drive along x: nothing drives vy, J's vy column is zero and its rank is 2"
            ]
        );
    }

    /// The first built-in question the typed `answer` passes.
    fn question_passing(x: &Exercises) -> (super::super::Pick, String) {
        x.builtins()
            .iter()
            .enumerate()
            .filter(|(_, e)| matches!(e.goal, Goal::Question(_)) && !e.has_variants())
            .find_map(|(index, e)| {
                let a = e.solution.answer.as_ref()?;
                let pick = super::super::Pick {
                    teacher: false,
                    index,
                };
                Some((pick, answer::format(a)))
            })
            .unwrap()
    }

    #[test]
    fn a_second_try_and_each_hint_earn_fewer_stars() {
        let mut x = Exercises::default();
        let (pick, right) = question_passing(&x);
        x.select(pick);
        x.answer = right.clone();
        x.check(&[]);
        let earned = |x: &Exercises| match x.feedback() {
            Some(Feedback::Checked { stars, .. }) => *stars,
            _ => u8::MAX,
        };
        assert_eq!(earned(&x), 3, "the first try without hints");
        x.check(&[]);
        assert_eq!(earned(&x), 2, "the second try");
        x.check(&[]);
        x.check(&[]);
        assert_eq!(earned(&x), 1, "a pass keeps one star");
        // Another exercise: a hint shown costs a star on the first try too.
        let id = x.selected().map(|e| e.id.clone()).unwrap();
        assert_eq!(x.progress.record(&id).stars, 3, "the best stays");
        let mut y = Exercises::default();
        y.select(pick);
        y.reveal_hint();
        y.answer = right;
        y.check(&[]);
        let hints = y.selected().map_or(0, |e| e.hints.len());
        assert_eq!(earned(&y), if hints > 0 { 2 } else { 3 });
        // The answer shown: a pass earns none.
        y.show_answer().unwrap();
        y.check(&[]);
        assert_eq!(earned(&y), 0);
    }

    #[test]
    fn an_exercise_with_variants_is_not_checked_without_a_name() {
        let mut x = Exercises::default();
        let e = omnimod_sim::Exercise::from_json(super::super::student::tests::VARIED).unwrap();
        let (routine, _) = attempt::solution(&e).unwrap();
        x.add_teacher(vec![e]);
        assert!(!x.check_later(&routine));
        assert_eq!(x.progress.record("drive-my-distance").attempts, 0);
        x.set_name("Ada");
        // The variant's own solution passes.
        let mine = x.selected().cloned().unwrap();
        let (routine, _) = attempt::solution(&mine).unwrap();
        assert!(x.check(&routine).is_some_and(|v| v.passed));
    }

    #[test]
    fn a_verdict_held_back_is_counted_once_when_settled() {
        let mut x = Exercises::default();
        x.set_name("Ana");
        x.select(pick_of(&x, "lone-drive"));
        assert!(x.check_later(&[]));
        assert!(x.is_checking() && x.feedback().is_none());
        assert_eq!(x.progress.record("lone-drive").attempts, 0);
        x.settle();
        x.settle();
        assert!(matches!(x.feedback(), Some(Feedback::Checked { verdict, .. }) if !verdict.passed));
        assert_eq!(x.progress.record("lone-drive").attempts, 1);
        // Leaving mid-check still counts the attempt it judged.
        assert!(x.check_later(&[]));
        x.select(pick_of(&x, "lone-rank"));
        assert!(!x.is_checking() && x.feedback().is_none());
        assert_eq!(x.progress.record("lone-drive").attempts, 2);
    }
}
