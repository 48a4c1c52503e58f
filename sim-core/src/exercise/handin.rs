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
        graded.reasons.push(format!(
            "the file claims {} stars; {} tries with {} hints earn {}",
            h.stars, h.tries, h.hints, graded.stars
        ));
    }
    graded
}
