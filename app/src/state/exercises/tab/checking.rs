//! Check's verdict: the checker's judgement of the attempt, held back while the
//! attempt plays in the scene, then shown and counted once.

use omnimod_sim::exercise::{Goal, check};
use omnimod_sim::{Segment, Verdict};

use super::{Exercises, Feedback, answer, attempt};

/// A verdict not yet shown: the exercise it judged, and the verdict.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Checked {
    pub(super) id: String,
    pub(super) feedback: Feedback,
}

impl Exercises {
    /// Whether a verdict waits for its attempt to finish playing.
    pub fn is_checking(&self) -> bool {
        self.checking.is_some()
    }

    /// The verdict held back, now shown and counted in the progress.
    pub fn settle(&mut self) {
        let Some(Checked { id, feedback }) = self.checking.take() else {
            return;
        };
        if let Feedback::Checked { verdict, .. } = &feedback {
            self.progress.checked(&id, verdict);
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
    /// unreadable answer is said at once.
    pub fn check_later(&mut self, routine: &[Segment]) -> bool {
        self.settle();
        let Some(exercise) = self.selected().cloned() else {
            return false;
        };
        let attempt = match &exercise.goal {
            Goal::Reach(_) => attempt::attempt(routine, &self.events, None),
            Goal::Question(_) => match answer::parse(&self.answer) {
                Ok(a) => attempt::attempt(&[], &[], Some(a)),
                Err(why) => {
                    self.feedback = Some(Feedback::Unreadable(why));
                    return false;
                }
            },
        };
        let verdict = check(&exercise, &attempt);
        let answer_shown = self.progress.record(&exercise.id).answer_shown;
        self.feedback = None;
        self.checking = Some(Checked {
            id: exercise.id,
            feedback: Feedback::Checked {
                verdict,
                answer_shown,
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
            (2, 3, true),
            "an unreadable answer is no attempt"
        );
    }

    #[test]
    fn a_verdict_held_back_is_counted_once_when_settled() {
        let mut x = Exercises::default();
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
