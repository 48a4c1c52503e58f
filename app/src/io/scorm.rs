//! What the app tells an LMS that launched it as a SCORM 1.2 SCO, and what it takes
//! back: the score and status of the teacher's set, the progress as `cmi.suspend_data`,
//! and the student's name. Pure Rust; the calls to the LMS's API are in
//! `platform::lms` (the page only).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::state::exercises::Progress;
use crate::state::exercises::progress::{ExerciseRecord, MAX_ID};

/// The query flag the package's launch page adds: only then is an LMS looked for, so a
/// page merely framed by another site never calls an API that is not its own.
const QUERY_FLAG: &str = "scorm";
/// SCORM 1.2 gives `cmi.suspend_data` at most 4096 characters.
pub const MAX_SUSPEND: usize = 4096;
/// The suspend data's format; another one is not read.
const VERSION: u32 = 1;

/// What the LMS is told after each change of the progress.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Report {
    /// Stars earned over the set (`cmi.core.score.raw`).
    pub score: u32,
    /// Three per exercise of the set (`cmi.core.score.max`; the minimum is 0).
    pub max: u32,
    /// `cmi.core.lesson_status`: "incomplete" until every exercise is solved, then "passed".
    pub status: &'static str,
    /// `cmi.suspend_data`, at most [`MAX_SUSPEND`] characters.
    pub suspend: String,
}

impl Report {
    /// The (element, value) pairs to set, in the order they are set.
    pub fn values(&self) -> [(&'static str, String); 6] {
        [
            ("cmi.core.score.min", "0".to_owned()),
            ("cmi.core.score.max", self.max.to_string()),
            ("cmi.core.score.raw", self.score.to_string()),
            ("cmi.core.lesson_status", self.status.to_owned()),
            ("cmi.suspend_data", self.suspend.clone()),
            // The student may come back for more stars: the LMS keeps the suspend data
            // for the next session rather than starting a new attempt.
            ("cmi.core.exit", "suspend".to_owned()),
        ]
    }
}

/// Whether the page's query asks for an LMS (`?...&scorm=1`).
pub fn wanted(query: &str) -> bool {
    query
        .trim_start_matches('?')
        .split('&')
        .any(|pair| pair == QUERY_FLAG || pair.strip_prefix(QUERY_FLAG) == Some("=1"))
}

/// SCORM 1.2's scores range from 0 to 100.
const MAX_SCORE: u32 = 100;

/// The report on `set` (exercise ids) from the student's progress: the stars as they are
/// (a package holds at most 33 exercises, 99 stars), or as a percentage for a set whose
/// stars would pass SCORM's 100.
pub fn report(progress: &Progress, set: &[String]) -> Report {
    let ids = || set.iter().map(String::as_str);
    let all_solved = !set.is_empty() && progress.solved(ids()) == set.len();
    let stars = progress.stars(ids());
    let most = 3 * u32::try_from(set.len()).unwrap_or(u32::MAX / 3);
    let (score, max) = if most > MAX_SCORE {
        let percent = (f64::from(stars) * f64::from(MAX_SCORE) / f64::from(most)).round();
        (percent as u32, MAX_SCORE)
    } else {
        (stars, most)
    };
    Report {
        score,
        max,
        status: if all_solved { "passed" } else { "incomplete" },
        suspend: encode(progress, set),
    }
}

/// One exercise as stored: `[attempts, best stars, flags]`, flags 1 = solved, 2 = answer shown.
type Entry = [u32; 3];

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Suspend {
    v: u32,
    /// By exercise id: the set's exercises that were tried (or whose answer was shown).
    e: BTreeMap<String, Entry>,
}

/// The progress on `set` as compact JSON within [`MAX_SUSPEND`] characters: exercises
/// the student never touched are left out, and should the rest not fit (a set of
/// exercises with very long ids), the last of the set are.
pub fn encode(progress: &Progress, set: &[String]) -> String {
    let mut kept: Vec<(&str, Entry)> = set
        .iter()
        .map(|id| (id.as_str(), progress.record(id)))
        .filter(|(_, r)| r.attempts > 0 || r.answer_shown)
        .map(|(id, r)| {
            let flags = u32::from(r.solved) | (u32::from(r.answer_shown) << 1);
            (id, [r.attempts, u32::from(r.stars), flags])
        })
        .collect();
    loop {
        let stored = Suspend {
            v: VERSION,
            e: kept.iter().map(|(id, e)| ((*id).to_owned(), *e)).collect(),
        };
        let text = serde_json::to_string(&stored).unwrap_or_default();
        if text.chars().count() <= MAX_SUSPEND || kept.pop().is_none() {
            return text;
        }
    }
}

/// The records suspend data holds, or why it cannot be used.
pub fn decode(text: &str) -> Result<Vec<(String, ExerciseRecord)>, String> {
    // An LMS may keep more than SCORM asks; this build never writes more.
    if text.len() > 4 * MAX_SUSPEND {
        return Err(format!("{} bytes, at most {}", text.len(), 4 * MAX_SUSPEND));
    }
    let stored: Suspend =
        serde_json::from_str(text).map_err(|e| format!("it is not the app's: {e}"))?;
    if stored.v != VERSION {
        return Err(format!("version {}, this build reads {VERSION}", stored.v));
    }
    stored
        .e
        .into_iter()
        .map(|(id, [attempts, stars, flags])| {
            if id.is_empty() || id.len() > MAX_ID || stars > 3 || flags > 3 {
                return Err(format!("the entry for '{}' is out of range", shorten(&id)));
            }
            let record = ExerciseRecord {
                attempts,
                stars: u8::try_from(stars).unwrap_or(3),
                solved: flags & 1 != 0,
                answer_shown: flags & 2 != 0,
                touched: 0,
            };
            Ok((id, record))
        })
        .collect()
}

/// Takes the LMS's suspend data into the progress (the best of both, so a session on
/// another computer and this browser's own record both count). Returns how many
/// exercises it held; damaged data changes nothing.
pub fn resume(progress: &mut Progress, text: &str) -> Result<usize, String> {
    if text.trim().is_empty() {
        return Ok(0);
    }
    let records = decode(text)?;
    for (id, record) in &records {
        progress.absorb(id, *record);
    }
    Ok(records.len())
}

/// The student's name as the app shows it: SCORM's "Last, First" becomes "First Last";
/// a name without exactly one comma is kept as the LMS gives it.
pub fn student_name(lms: &str) -> String {
    let lms = lms.trim();
    match lms.split_once(',') {
        Some((last, first)) if !first.contains(',') => {
            let (first, last) = (first.trim(), last.trim());
            match (first.is_empty(), last.is_empty()) {
                (true, _) => last.to_owned(),
                (false, true) => first.to_owned(),
                (false, false) => format!("{first} {last}"),
            }
        }
        _ => lms.to_owned(),
    }
}

/// `cmi.core.session_time`, SCORM 1.2's `CMITimespan`: `HHHH:MM:SS.SS`.
pub fn session_time(seconds: f64) -> String {
    let centis = (seconds.max(0.0) * 100.0)
        .round()
        .min(9999.0 * 360_000.0 + 359_999.0) as u64;
    let (hours, rest) = (centis / 360_000, centis % 360_000);
    let (minutes, rest) = (rest / 6000, rest % 6000);
    format!(
        "{hours:04}:{minutes:02}:{:02}.{:02}",
        rest / 100,
        rest % 100
    )
}

fn shorten(s: &str) -> String {
    omnimod_sim::text::one_line_within(s, 40)
}

#[cfg(test)]
#[path = "scorm_tests.rs"]
mod tests;
