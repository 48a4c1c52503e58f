//! `exercise grade --csv`: the class's grades as a spreadsheet, one row per student and
//! exercise, through the `csv` crate (a reason with a comma or a quote stays one cell).

use std::path::Path;

use omnimod_sim::exercise::GRADES_CSV_HEADER;

use crate::grade_cmd::{Student, named};

/// Writes every student's grades to `path`, naming the file on failure.
pub fn write(path: &Path, students: &[Student]) -> Result<(), String> {
    let fail = |e: csv::Error| format!("--csv {}: {e}", named(path));
    let mut out = csv::Writer::from_path(path).map_err(fail)?;
    out.write_record(GRADES_CSV_HEADER).map_err(fail)?;
    for s in students {
        for g in &s.exercises {
            out.write_record(g.csv_row(&s.student, &s.file))
                .map_err(fail)?;
        }
    }
    out.flush().map_err(|e| fail(e.into()))
}
