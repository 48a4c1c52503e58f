//! A student's progress: their name (which picks their variant of each exercise), and
//! attempts and best stars per exercise, in its own versioned
//! record (`io::progress_store` keeps it in eframe's storage: the browser's localStorage on the web).
//!
//! Kept apart from the session's record, so that either can change version without
//! costing the other. A record this build cannot read is not half-used: progress
//! starts empty, and the old text is kept under [`UNREADABLE_KEY`] when the first
//! new record replaces it.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// The storage key of the record, and of the last one this build could not read.
pub const KEY: &str = "omnimod.progress";
pub const UNREADABLE_KEY: &str = "omnimod.progress.unreadable";
/// This build writes and reads version 1; anything else starts empty.
pub const VERSION: u32 = 1;
/// At most this many exercises are tracked: the least recently used one makes room.
pub const MAX_TRACKED: usize = 300;
/// Exercise ids are at most this long (as the exercise file's rule); longer ones are not tracked.
pub const MAX_ID: usize = 64;
/// The longest record read; a full one is about 30 KiB.
pub const MAX_RECORD_BYTES: usize = 256 << 10;
/// A student's name is at most this many characters.
pub const MAX_NAME: usize = 64;

/// One exercise's progress.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExerciseRecord {
    pub attempts: u32,
    /// The best stars earned, 0 to 3.
    pub stars: u8,
    /// Passed at least once without the answer shown.
    pub solved: bool,
    /// "Show answer" was used: later checks earn no stars.
    pub answer_shown: bool,
    /// When it was last used (the record's own counter), to know which to drop when full.
    pub touched: u64,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Progress {
    /// The name the student typed: the same name always gets the same variants.
    name: String,
    exercises: BTreeMap<String, ExerciseRecord>,
    clock: u64,
}

/// The record as stored.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Stored {
    version: u32,
    /// Missing in records written before students typed a name: it reads as none.
    #[serde(default)]
    name: String,
    clock: u64,
    exercises: BTreeMap<String, ExerciseRecord>,
}

#[derive(Deserialize)]
struct VersionOnly {
    version: u32,
}

impl Progress {
    /// The student's name, as typed (empty until one is).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Keeps the student's name, cut to `MAX_NAME` characters.
    pub fn set_name(&mut self, name: &str) {
        self.name = name.chars().take(MAX_NAME).collect();
    }

    /// The progress on `id`; nothing yet for one never tried.
    pub fn record(&self, id: &str) -> ExerciseRecord {
        self.exercises.get(id).copied().unwrap_or_default()
    }

    /// How many exercises are tracked.
    pub fn len(&self) -> usize {
        self.exercises.len()
    }

    pub fn is_empty(&self) -> bool {
        self.exercises.is_empty()
    }

    /// Best stars summed over `ids`.
    pub fn stars<'a>(&self, ids: impl IntoIterator<Item = &'a str>) -> u32 {
        ids.into_iter()
            .map(|id| u32::from(self.record(id).stars))
            .sum()
    }

    /// How many of `ids` were solved without the answer shown.
    pub fn solved<'a>(&self, ids: impl IntoIterator<Item = &'a str>) -> usize {
        ids.into_iter().filter(|id| self.record(id).solved).count()
    }

    /// Counts a check of `id` that `passed` (or not) earning `stars` (what the hints
    /// and tries left of the checker's); stars count only while the answer was never shown.
    pub fn checked(&mut self, id: &str, passed: bool, stars: u8) -> ExerciseRecord {
        let Some(r) = self.entry(id) else {
            return ExerciseRecord::default();
        };
        r.attempts = r.attempts.saturating_add(1);
        if passed && !r.answer_shown {
            r.solved = true;
            r.stars = r.stars.max(stars.min(3));
        }
        *r
    }

    /// Takes in progress kept elsewhere (an LMS's record of this student): the most
    /// attempts and stars of the two, solved or answer shown if either says so.
    pub fn absorb(&mut self, id: &str, other: ExerciseRecord) {
        if let Some(r) = self.entry(id) {
            r.attempts = r.attempts.max(other.attempts);
            r.stars = r.stars.max(other.stars.min(3));
            r.solved |= other.solved;
            r.answer_shown |= other.answer_shown;
        }
    }

    /// Marks `id`'s answer as shown: it earns no stars from now on (those earned stay).
    pub fn answer_shown(&mut self, id: &str) {
        if let Some(r) = self.entry(id) {
            r.answer_shown = true;
        }
    }

    fn entry(&mut self, id: &str) -> Option<&mut ExerciseRecord> {
        if id.is_empty() || id.len() > MAX_ID {
            return None;
        }
        if !self.exercises.contains_key(id) && self.exercises.len() >= MAX_TRACKED {
            let oldest = self
                .exercises
                .iter()
                .min_by_key(|(_, r)| r.touched)
                .map(|(id, _)| id.clone());
            if let Some(oldest) = oldest {
                self.exercises.remove(&oldest);
            }
        }
        self.clock = self.clock.saturating_add(1);
        let r = self.exercises.entry(id.to_owned()).or_default();
        r.touched = self.clock;
        Some(r)
    }

    /// The progress a record's text holds, or why this build cannot use it.
    pub fn read(text: &str) -> Result<Self, String> {
        if text.len() > MAX_RECORD_BYTES {
            return Err(format!(
                "the record has {} bytes, at most {MAX_RECORD_BYTES}",
                text.len()
            ));
        }
        let stored: Stored =
            serde_json::from_str(text).map_err(|e| {
                match serde_json::from_str::<VersionOnly>(text) {
                    Ok(v) if v.version != VERSION => {
                        format!("version {}, this build reads {VERSION}", v.version)
                    }
                    _ => format!("the record is damaged: {e}"),
                }
            })?;
        if stored.version != VERSION {
            return Err(format!(
                "version {}, this build reads {VERSION}",
                stored.version
            ));
        }
        if stored.exercises.len() > MAX_TRACKED {
            return Err(format!(
                "{} exercises, at most {MAX_TRACKED}",
                stored.exercises.len()
            ));
        }
        if stored.name.chars().count() > MAX_NAME {
            return Err(format!("the name is longer than {MAX_NAME} characters"));
        }
        if let Some((id, _)) = stored
            .exercises
            .iter()
            .find(|(id, r)| id.is_empty() || id.len() > MAX_ID || r.stars > 3)
        {
            return Err(format!(
                "the entry for '{}' is out of range",
                id.chars().take(MAX_ID).collect::<String>()
            ));
        }
        Ok(Self {
            name: stored.name,
            exercises: stored.exercises,
            clock: stored.clock,
        })
    }

    /// The record's text.
    pub fn to_text(&self) -> String {
        let stored = Stored {
            version: VERSION,
            name: self.name.clone(),
            clock: self.clock,
            exercises: self.exercises.clone(),
        };
        serde_json::to_string(&stored).unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn attempts_and_best_stars_are_counted() {
        let mut p = Progress::default();
        p.checked("lone-drive", false, 0);
        p.checked("lone-drive", true, 2);
        p.checked("lone-drive", true, 1);
        let r = p.record("lone-drive");
        assert_eq!((r.attempts, r.stars, r.solved), (3, 2, true));
        assert_eq!(p.record("never-tried"), ExerciseRecord::default());
        p.checked("lone-rank", true, 3);
        assert_eq!(p.stars(["lone-drive", "lone-rank", "free-point"]), 5);
        assert_eq!(p.solved(["lone-drive", "lone-rank", "free-point"]), 2);
    }

    #[test]
    fn a_shown_answer_earns_no_stars_but_keeps_those_earned() {
        let mut p = Progress::default();
        p.answer_shown("lone-drive");
        let r = p.checked("lone-drive", true, 3);
        assert_eq!(
            (r.attempts, r.stars, r.solved, r.answer_shown),
            (1, 0, false, true)
        );
        p.checked("lone-rank", true, 3);
        p.answer_shown("lone-rank");
        p.checked("lone-rank", true, 3);
        assert_eq!(p.record("lone-rank").stars, 3);
    }

    #[test]
    fn the_record_is_bounded() {
        let mut p = Progress::default();
        for i in 0..MAX_TRACKED + 50 {
            p.checked(&format!("custom-{i}"), true, 1);
            if i == 200 {
                // Used again, so it is not the oldest when room is made.
                p.checked("custom-0", true, 3);
            }
        }
        assert_eq!(p.len(), MAX_TRACKED);
        assert_eq!(p.record("custom-0").stars, 3);
        assert_eq!(
            p.record("custom-1"),
            ExerciseRecord::default(),
            "the oldest went"
        );
        assert_eq!(p.record(&format!("custom-{}", MAX_TRACKED + 49)).stars, 1);
        // An id longer than an exercise file allows is not tracked.
        let long = "x".repeat(MAX_ID + 1);
        p.checked(&long, true, 3);
        assert_eq!(p.record(&long), ExerciseRecord::default());
        assert_eq!(p.len(), MAX_TRACKED);
        // A full record is well under the size read back.
        let text = p.to_text();
        assert!(text.len() < MAX_RECORD_BYTES / 4, "{}", text.len());
        assert_eq!(Progress::read(&text), Ok(p));
        // A record with too many, or too long, is refused whole.
        let huge = format!(
            "{{\"version\":1,\"clock\":0,\"exercises\":{{\"a\":{}}}}}",
            " ".repeat(MAX_RECORD_BYTES)
        );
        assert!(Progress::read(&huge).is_err_and(|w| w.contains("bytes")));
        let mut many = BTreeMap::new();
        for i in 0..=MAX_TRACKED {
            many.insert(format!("e{i}"), ExerciseRecord::default());
        }
        let text = serde_json::to_string(&Stored {
            version: VERSION,
            name: String::new(),
            clock: 0,
            exercises: many,
        })
        .unwrap_or_default();
        assert!(Progress::read(&text).is_err_and(|w| w.contains("at most")));
    }

    #[test]
    fn absorbed_progress_keeps_the_best_of_both() {
        let mut p = Progress::default();
        p.checked("lone-rank", true, 2);
        p.checked("lone-rank", true, 1);
        let other = ExerciseRecord {
            attempts: 1,
            stars: 3,
            solved: true,
            answer_shown: true,
            touched: 99,
        };
        p.absorb("lone-rank", other);
        p.absorb("lone-drive", ExerciseRecord { stars: 9, ..other });
        let r = p.record("lone-rank");
        assert_eq!(
            (r.attempts, r.stars, r.solved, r.answer_shown),
            (2, 3, true, true)
        );
        assert_eq!(p.record("lone-drive").stars, 3, "never more than 3");
    }

    #[test]
    fn the_name_is_kept_across_a_save_and_a_load() {
        let mut p = Progress::default();
        p.set_name("Ada Lovelace");
        p.checked("lone-drive", true, 2);
        let back = Progress::read(&p.to_text());
        assert_eq!(back.as_ref().map(Progress::name), Ok("Ada Lovelace"));
        assert_eq!(back, Ok(p.clone()));
        // A record from before names were asked still loads, with no name.
        let old = "{\"version\":1,\"clock\":1,\"exercises\":{\"lone-rank\":{\"attempts\":1,\"stars\":3,\"solved\":true,\"answer_shown\":false,\"touched\":1}}}";
        let old = Progress::read(old);
        assert_eq!(old.as_ref().map(Progress::name), Ok(""));
        assert_eq!(old.map(|p| p.record("lone-rank").stars), Ok(3));
        // A long name is cut, and a record with a longer one is refused.
        p.set_name(&"n".repeat(MAX_NAME + 9));
        assert_eq!(p.name().len(), MAX_NAME);
        let long = p
            .to_text()
            .replace(&"n".repeat(MAX_NAME), &"n".repeat(MAX_NAME + 1));
        assert!(Progress::read(&long).is_err_and(|w| w.contains("name")));
    }
}
