//! A student's progress: their name (which picks their variant of each exercise), and
//! attempts and best stars per exercise, in its own versioned
//! record (`io::progress_store` keeps it in eframe's storage: the browser's localStorage on the web),
//! and the last attempt checked of each, for a hand-in.
//!
//! Kept apart from the session's record, so that either can change version without
//! costing the other. A record this build cannot read is not half-used: progress
//! starts empty, and the old text is kept under [`UNREADABLE_KEY`] when the first
//! new record replaces it.

use std::collections::BTreeMap;

use omnimod_sim::exercise::Handed;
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
/// The longest record read: the exercises' records (about 30 KiB when full) and
/// the last attempts checked (at most [`MAX_ATTEMPTS_BYTES`]).
pub const MAX_RECORD_BYTES: usize = 2 << 20;
/// The largest attempt kept for a hand-in, as JSON: a long routine, far past any
/// exercise's segment limit; a bigger one is not kept (the hand-in then leaves it out).
pub const MAX_ATTEMPT_BYTES: usize = 64 << 10;
/// The most the kept attempts take together, so that the record fits a browser's
/// storage: past it, the least recently used exercise's attempt goes.
pub const MAX_ATTEMPTS_BYTES: usize = 1 << 20;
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
    /// The last check of each exercise (by id), as a hand-in carries it.
    checks: BTreeMap<String, Handed>,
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
    /// Missing in records written before hand-ins: none kept.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    checks: BTreeMap<String, Handed>,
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

    /// The last check of `id`, as the hand-in carries it; none for one never checked.
    pub fn last_check(&self, id: &str) -> Option<&Handed> {
        self.checks.get(id)
    }

    /// Every exercise's last check, by id.
    pub fn last_checks(&self) -> impl Iterator<Item = &Handed> {
        self.checks.values()
    }

    /// When `id` was last used (the record's own counter; 0 for one never used).
    pub fn touched(&self, id: &str) -> u64 {
        self.record(id).touched
    }

    /// Keeps `check` as its exercise's last check (replacing the one before). One
    /// over [`MAX_ATTEMPT_BYTES`] is not kept, and returns false; past
    /// [`MAX_ATTEMPTS_BYTES`] together, the least recently used go.
    pub fn keep_check(&mut self, check: Handed) -> bool {
        if attempt_bytes(&check) > MAX_ATTEMPT_BYTES || !self.exercises.contains_key(&check.id) {
            self.checks.remove(&check.id);
            return false;
        }
        self.checks.insert(check.id.clone(), check);
        let mut total: usize = self.checks.values().map(attempt_bytes).sum();
        while total > MAX_ATTEMPTS_BYTES {
            let oldest = self
                .checks
                .keys()
                .min_by_key(|id| self.record(id).touched)
                .cloned();
            let Some(gone) = oldest.and_then(|id| self.checks.remove(&id)) else {
                break;
            };
            total = total.saturating_sub(attempt_bytes(&gone));
        }
        true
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
                self.checks.remove(&oldest);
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
        if let Some((id, _)) = stored.checks.iter().find(|(id, c)| {
            *id != &c.id
                || !stored.exercises.contains_key(*id)
                || attempt_bytes(c) > MAX_ATTEMPT_BYTES
        }) {
            return Err(format!(
                "the last check of '{}' is out of range",
                id.chars().take(MAX_ID).collect::<String>()
            ));
        }
        Ok(Self {
            name: stored.name,
            exercises: stored.exercises,
            checks: stored.checks,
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
            checks: self.checks.clone(),
        };
        serde_json::to_string(&stored).unwrap_or_default()
    }
}

/// The size of a check's attempt as JSON.
fn attempt_bytes(check: &Handed) -> usize {
    serde_json::to_string(&check.attempt).map_or(usize::MAX, |t| t.len())
}

#[cfg(test)]
#[path = "progress_tests.rs"]
mod tests;
