//! Hand-ins: what a student's app saves of a set of exercises (each exercise's last
//! attempt, tries, hints and the stars the app showed), and grading them again from
//! scratch. The grader never trusts a claim: it re-simulates every attempt against
//! the student's own variant, and flags where the file's claims differ.

use serde::{Deserialize, Serialize};

use super::{Attempt, Exercise, check, stars, variant_of};
use crate::scenario::ScenarioError;

/// The `kind` a hand-in file declares.
pub const HAND_IN_KIND: &str = "omnimod-hand-in";
/// The hand-in format this build writes and reads.
pub const HAND_IN_VERSION: u32 = 1;
/// Most exercises one hand-in holds.
pub const MAX_HANDED: usize = 200;

/// A student's hand-in file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HandIn {
    /// `HAND_IN_VERSION`.
    pub version: u32,
    /// `HAND_IN_KIND`.
    pub kind: String,
    /// The name the student worked under: it picks their variants.
    pub student: String,
    /// The ids of the set the student was given, if it was a teacher's set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub set: Option<Vec<String>>,
    /// The app that wrote it.
    pub app_version: String,
    /// Each exercise the student tried.
    pub exercises: Vec<Handed>,
}

/// One exercise of a hand-in: what the student did and what the app showed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Handed {
    /// The exercise's id.
    pub id: String,
    /// The variant the student worked on; missing means the one their name gives.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u32>,
    /// The last attempt checked.
    pub attempt: Attempt,
    /// How many times the student pressed Check.
    pub tries: u32,
    /// How many hints the student opened.
    pub hints: usize,
    /// Whether "Show answer" was used (a pass then earns no stars).
    #[serde(default)]
    pub answer_shown: bool,
    /// What the app said: passed or not.
    pub passed: bool,
    /// The stars the app showed.
    pub stars: u8,
}

/// The grader's view of one exercise of a hand-in.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Graded {
    /// The exercise's id.
    pub id: String,
    /// The re-simulation's verdict.
    pub passed: bool,
    /// The stars the re-simulation earns, hints, tries and a shown answer counted.
    pub stars: u8,
    /// What the file claimed.
    pub claimed_passed: bool,
    /// What the file claimed.
    pub claimed_stars: u8,
    /// The claim differs from the re-simulation, or the variant is not the student's.
    pub tampered: bool,
    /// Why it failed, and why it is flagged, one sentence each.
    pub reasons: Vec<String>,
}

/// The columns of a class's grades as CSV (the CLI's `--csv` and the app's export):
/// one row per student and exercise.
pub const GRADES_CSV_HEADER: [&str; 9] = [
    "student",
    "file",
    "exercise",
    "passed",
    "stars",
    "claimed_passed",
    "claimed_stars",
    "tampered",
    "reasons",
];

impl Graded {
    /// This exercise's row of the grades CSV, under [`GRADES_CSV_HEADER`].
    #[must_use]
    pub fn csv_row(&self, student: &str, file: &str) -> [String; 9] {
        [
            student.to_owned(),
            file.to_owned(),
            self.id.clone(),
            self.passed.to_string(),
            self.stars.to_string(),
            self.claimed_passed.to_string(),
            self.claimed_stars.to_string(),
            self.tampered.to_string(),
            self.reasons.join("; "),
        ]
    }
}

impl HandIn {
    /// Parses a hand-in file, naming what is wrong with it.
    pub fn from_json(text: &str) -> Result<Self, ScenarioError> {
        let h: Self = super::parse(text, "hand-in")?;
        if h.kind != HAND_IN_KIND {
            return Err(super::invalid(
                "kind",
                format!("must be \"{HAND_IN_KIND}\", got \"{}\"", h.kind),
            ));
        }
        if h.version != HAND_IN_VERSION {
            return Err(super::invalid(
                "version",
                format!(
                    "this build reads version {HAND_IN_VERSION}, the file is version {}",
                    h.version
                ),
            ));
        }
        if h.student.trim().is_empty() || h.student.chars().count() > 64 {
            return Err(super::invalid(
                "student",
                "must be a name of 1 to 64 characters",
            ));
        }
        if h.exercises.len() > MAX_HANDED {
            return Err(super::invalid(
                "exercises",
                format!("at most {MAX_HANDED} exercises"),
            ));
        }
        Ok(h)
    }

    /// The hand-in as a pretty-printed file that `HandIn::from_json` reads back.
    #[must_use]
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Grades every exercise of the hand-in. `find` gives an exercise by id (the
    /// built-ins, or a teacher's files); an unknown id is graded as failed, saying so.
    pub fn grade(&self, find: impl Fn(&str) -> Option<Exercise>) -> Vec<Graded> {
        self.exercises
            .iter()
            .map(|h| grade_one(&self.student, h, find(&h.id)))
            .collect()
    }
}

fn grade_one(student: &str, h: &Handed, exercise: Option<Exercise>) -> Graded {
    let mut graded = Graded {
        id: h.id.clone(),
        passed: false,
        stars: 0,
        claimed_passed: h.passed,
        claimed_stars: h.stars,
        tampered: false,
        reasons: Vec::new(),
    };
    let Some(written) = exercise else {
        graded
            .reasons
            .push(format!("no exercise is called '{}'", h.id));
        graded.tampered = h.passed || h.stars > 0;
        return graded;
    };
    let theirs = if written.has_variants() {
        variant_of(student, &written.id)
    } else {
        0
    };
    if let Some(seed) = h.seed
        && seed != theirs
    {
        graded.tampered = true;
        graded.reasons.push(format!(
            "the attempt is for variant {seed}, but {student}'s is variant {theirs}"
        ));
    }
    let variant = match written.variant(theirs) {
        Ok(v) => v,
        Err(e) => {
            graded
                .reasons
                .push(format!("the variant cannot be made: {e}"));
            return graded;
        }
    };
    let verdict = check(&variant, &h.attempt);
    graded.passed = verdict.passed;
    graded.stars = if h.answer_shown {
        0
    } else {
        stars(verdict.stars, h.tries.max(1), h.hints)
    };
    graded.reasons.extend(verdict.reasons);
    if graded.claimed_passed != graded.passed {
        graded.tampered = true;
        graded.reasons.push(format!(
            "the file claims {}, the re-simulation {}",
            if h.passed { "a pass" } else { "a fail" },
            if graded.passed { "passes" } else { "fails" }
        ));
    } else if graded.claimed_stars != graded.stars {
        graded.tampered = true;
        let how = if !graded.passed {
            "a fail".to_owned()
        } else if h.answer_shown {
            "a pass with the answer shown".to_owned()
        } else {
            format!(
                "a pass on try {} with {} hint{}",
                h.tries.max(1),
                h.hints,
                if h.hints == 1 { "" } else { "s" }
            )
        };
        graded.reasons.push(format!(
            "the file claims {} stars; {how} earns {}",
            h.stars, graded.stars
        ));
    }
    graded
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::exercise::builtin;

    /// `student`'s hand-in of `id` with their own answer key, claiming what it earns.
    fn honest(student: &str, id: &str, tries: u32, hints: usize, stars: u8) -> Handed {
        let e = builtin(id).unwrap().for_student(student).unwrap();
        Handed {
            id: id.to_owned(),
            seed: Some(e.variant),
            attempt: e.solution,
            tries,
            hints,
            answer_shown: false,
            passed: true,
            stars,
        }
    }

    fn graded(student: &str, h: &Handed) -> Graded {
        grade_one(student, h, builtin(&h.id))
    }

    #[test]
    fn an_honest_pass_keeps_the_stars_its_tries_and_hints_earn() {
        let g = graded("Ana", &honest("Ana", "lone-rank", 2, 1, 1));
        assert!(g.passed && !g.tampered, "{g:?}");
        assert_eq!((g.stars, g.reasons.len()), (1, 0));
    }

    #[test]
    fn raised_stars_are_flagged_and_the_grade_is_the_earned_one() {
        let g = graded("Ana", &honest("Ana", "lone-rank", 3, 0, 3));
        assert!(g.passed && g.tampered);
        assert_eq!(g.stars, 1);
        assert_eq!(
            g.reasons,
            ["the file claims 3 stars; a pass on try 3 with 0 hints earns 1"]
        );
    }

    #[test]
    fn a_shown_answer_earns_no_stars_whatever_the_file_claims() {
        let mut h = honest("Ana", "lone-rank", 1, 0, 0);
        h.answer_shown = true;
        assert!(!graded("Ana", &h).tampered);
        h.stars = 3;
        let g = graded("Ana", &h);
        assert!(g.passed && g.tampered && g.stars == 0, "{g:?}");
        assert_eq!(
            g.reasons,
            ["the file claims 3 stars; a pass with the answer shown earns 0"]
        );
    }

    #[test]
    fn a_claimed_pass_of_a_failing_attempt_is_flagged() {
        let mut h = honest("Ana", "lone-drive", 1, 0, 3);
        h.attempt = Attempt::default();
        let g = graded("Ana", &h);
        assert!(!g.passed && g.tampered && g.stars == 0);
        assert!(
            g.reasons
                .iter()
                .any(|r| r == "the file claims a pass, the re-simulation fails"),
            "{g:?}"
        );
        h.passed = false;
        let g = graded("Ana", &h);
        assert!(g.tampered);
        assert_eq!(
            g.reasons.last().unwrap(),
            "the file claims 3 stars; a fail earns 0"
        );
        h.stars = 0;
        assert!(
            !graded("Ana", &h).tampered,
            "an honest fail is no tampering"
        );
    }

    #[test]
    fn a_seed_that_is_not_the_students_is_flagged_and_their_own_variant_judges() {
        let mut h = honest("Ana", "lone-drive", 1, 0, 3);
        let theirs = variant_of("Ana", "lone-drive");
        h.seed = Some(theirs % crate::exercise::VARIANTS + 1);
        let g = graded("Ana", &h);
        assert!(g.passed && g.tampered, "{g:?}");
        assert!(
            g.reasons[0].ends_with(&format!("but Ana's is variant {theirs}")),
            "{g:?}"
        );
        h.seed = None;
        assert!(
            !graded("Ana", &h).tampered,
            "no seed means the student's own"
        );
    }

    #[test]
    fn an_unknown_exercise_fails_and_only_a_claim_on_it_is_flagged() {
        let mut h = honest("Ana", "lone-rank", 1, 0, 3);
        h.id = "no-such".to_owned();
        let g = graded("Ana", &h);
        assert!(!g.passed && g.tampered);
        assert_eq!(g.reasons, ["no exercise is called 'no-such'"]);
        h.passed = false;
        h.stars = 0;
        assert!(!graded("Ana", &h).tampered);
    }
}
