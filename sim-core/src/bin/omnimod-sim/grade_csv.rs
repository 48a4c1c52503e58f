//! `exercise grade --csv`: the class's grades as a spreadsheet, one row per student and
//! exercise, through the `csv` crate (a reason with a comma or a quote stays one cell).

use std::path::Path;

use crate::grade_cmd::{Student, named};

/// The columns, in order.
pub const HEADER: [&str; 9] = [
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

/// Writes every student's grades to `path`, naming the file on failure.
pub fn write(path: &Path, students: &[Student]) -> Result<(), String> {
    let fail = |e: csv::Error| format!("--csv {}: {e}", named(path));
    let mut out = csv::Writer::from_path(path).map_err(fail)?;
    out.write_record(HEADER).map_err(fail)?;
    for s in students {
        for g in &s.exercises {
            out.write_record([
                s.student.as_str(),
                s.file.as_str(),
                g.id.as_str(),
                &g.passed.to_string(),
                &g.stars.to_string(),
                &g.claimed_passed.to_string(),
                &g.claimed_stars.to_string(),
                &g.tampered.to_string(),
                &g.reasons.join("; "),
            ])
            .map_err(fail)?;
        }
    }
    out.flush().map_err(|e| fail(e.into()))
}
