//! A teacher grading hand-ins: each file read with sim-core's `HandIn::from_json`
//! (a broken one is kept with its error, the rest graded), each attempt re-simulated
//! by `HandIn::grade` against the student's own variant; then the table of students
//! and exercises, the totals, each exercise's pass rate and the rows of the CSV.

use omnimod_sim::Exercise;
use omnimod_sim::exercise::{Graded, HandIn, Handed};

/// The most hand-ins graded at once: a few classes' worth.
pub const MAX_FILES: usize = 300;

/// The CSV's columns, one row per student and exercise: the CLI's.
pub use omnimod_sim::exercise::GRADES_CSV_HEADER as CSV_HEADER;

/// One file opened: its name, and the graded hand-in or why it could not be read.
#[derive(Clone, Debug, PartialEq)]
pub struct Sheet {
    pub file: String,
    pub result: Result<Marked, String>,
}

/// A hand-in and its grades, one per exercise in the file's order.
#[derive(Clone, Debug, PartialEq)]
pub struct Marked {
    pub hand_in: HandIn,
    pub graded: Vec<Graded>,
}

impl Marked {
    /// Stars earned, exercises passed, and how many were handed in.
    pub fn total(&self) -> (u32, usize, usize) {
        let stars = self.graded.iter().map(|g| u32::from(g.stars)).sum();
        let passed = self.graded.iter().filter(|g| g.passed).count();
        (stars, passed, self.graded.len())
    }

    /// The grade of exercise `id` (the first, should a file hold it twice).
    pub fn cell(&self, id: &str) -> Option<&Graded> {
        self.graded.iter().find(|g| g.id == id)
    }
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Grading {
    sheets: Vec<Sheet>,
}

impl Grading {
    pub fn sheets(&self) -> &[Sheet] {
        &self.sheets
    }

    pub fn is_empty(&self) -> bool {
        self.sheets.is_empty()
    }

    /// The hand-ins that could be read, with their place among the sheets.
    pub fn marked(&self) -> impl Iterator<Item = (usize, &Marked)> {
        self.sheets
            .iter()
            .enumerate()
            .filter_map(|(i, s)| Some((i, s.result.as_ref().ok()?)))
    }

    /// Grades the file `name` whose text is `text` (or the error reading it), with
    /// `find` giving the exercises by id, and says whether it could be read. A file of
    /// the same name is graded afresh in its place; past [`MAX_FILES`] it is refused (`None`).
    pub fn add(
        &mut self,
        name: &str,
        text: Result<&str, &str>,
        find: impl Fn(&str) -> Option<Exercise>,
    ) -> Option<bool> {
        let result = text
            .map_err(str::to_owned)
            .and_then(|t| HandIn::from_json(t).map_err(|e| e.to_string()))
            .map(|hand_in| Marked {
                graded: hand_in.grade(&find),
                hand_in,
            });
        let readable = result.is_ok();
        let sheet = Sheet {
            file: name.to_owned(),
            result,
        };
        if let Some(same) = self.sheets.iter_mut().find(|s| s.file == name) {
            *same = sheet;
        } else if self.sheets.len() < MAX_FILES {
            self.sheets.push(sheet);
        } else {
            return None;
        }
        Some(readable)
    }

    pub fn clear(&mut self) {
        self.sheets.clear();
    }

    /// Every exercise some hand-in holds, in the order they first appear.
    pub fn exercise_ids(&self) -> Vec<String> {
        let mut ids: Vec<String> = Vec::new();
        for (_, m) in self.marked() {
            for g in &m.graded {
                if !ids.contains(&g.id) {
                    ids.push(g.id.clone());
                }
            }
        }
        ids
    }

    /// How many students passed exercise `id`, of all whose hand-ins were read (one
    /// who did not hand it in did not pass it).
    pub fn pass_rate(&self, id: &str) -> (usize, usize) {
        let passed = self
            .marked()
            .filter(|(_, m)| m.cell(id).is_some_and(|g| g.passed))
            .count();
        (passed, self.marked().count())
    }

    /// The student of sheet `sheet` and their attempt at `id`, to replay.
    pub fn attempt(&self, sheet: usize, id: &str) -> Option<(&str, &Handed)> {
        let m = self.sheets.get(sheet)?.result.as_ref().ok()?;
        let handed = m.hand_in.exercises.iter().find(|h| h.id == id)?;
        Some((m.hand_in.student.as_str(), handed))
    }

    /// The CSV's rows after [`CSV_HEADER`]: one per student and exercise handed in; a
    /// file that could not be read gets one row, its error as the reason.
    pub fn csv_rows(&self) -> Vec<[String; 9]> {
        let mut rows = Vec::new();
        for sheet in &self.sheets {
            match &sheet.result {
                Ok(m) => rows.extend(
                    m.graded
                        .iter()
                        .map(|g| g.csv_row(&m.hand_in.student, &sheet.file)),
                ),
                Err(why) => rows.push([
                    String::new(),
                    sheet.file.clone(),
                    String::new(),
                    String::new(),
                    String::new(),
                    String::new(),
                    String::new(),
                    String::new(),
                    format!("the file cannot be read: {why}"),
                ]),
            }
        }
        rows
    }
}

impl super::Exercises {
    /// Grades the hand-in file `name` (its text, or why it could not be read) against
    /// the built-ins and the teacher's set open here: whether it could be read, or
    /// `None` when the grading is full.
    pub fn grade(&mut self, name: &str, text: Result<&str, &str>) -> Option<bool> {
        let mut grading = std::mem::take(&mut self.grading);
        let added = grading.add(name, text, |id| self.find(id));
        self.grading = grading;
        added
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use omnimod_sim::exercise::{HAND_IN_KIND, HAND_IN_VERSION, builtin};
    use omnimod_sim::{Attempt, exercise::Answer};

    use super::*;

    fn lone_rank(student: &str, answer: f64, claimed_stars: u8) -> String {
        HandIn {
            version: HAND_IN_VERSION,
            kind: HAND_IN_KIND.to_owned(),
            student: student.to_owned(),
            set: None,
            app_version: "test".to_owned(),
            exercises: vec![Handed {
                id: "lone-rank".to_owned(),
                seed: None,
                attempt: Attempt {
                    answer: Some(Answer::Number(answer)),
                    ..Attempt::default()
                },
                tries: 1,
                hints: 0,
                answer_shown: false,
                passed: (answer - 2.0).abs() < 1e-9,
                stars: claimed_stars,
            }],
        }
        .to_json()
    }

    fn graded() -> Grading {
        let mut g = Grading::default();
        assert_eq!(
            g.add("ana.json", Ok(&lone_rank("Ana", 2.0, 3)), builtin),
            Some(true)
        );
        assert_eq!(
            g.add("bo.json", Ok(&lone_rank("Bo", 2.0, 2)), builtin),
            Some(true)
        );
        assert_eq!(
            g.add("cy.json", Ok(&lone_rank("Cy", 5.0, 0)), builtin),
            Some(true)
        );
        assert_eq!(
            g.add("broken.json", Ok("{\"version\": 1"), builtin),
            Some(false)
        );
        assert_eq!(
            g.add("gone.json", Err("cannot open gone.json"), builtin),
            Some(false)
        );
        g
    }

    #[test]
    fn hand_ins_are_graded_and_a_broken_one_is_kept_with_its_error() {
        let mut g = graded();
        assert_eq!(g.sheets().len(), 5);
        assert_eq!(g.marked().count(), 3);
        assert_eq!(g.exercise_ids(), ["lone-rank"]);
        assert_eq!(g.pass_rate("lone-rank"), (2, 3));
        let bo = g.sheets()[1].result.as_ref().unwrap();
        let cell = bo.cell("lone-rank").unwrap();
        assert!(cell.passed && cell.tampered, "{cell:?}");
        assert_eq!(bo.total(), (3, 1, 1));
        assert!(g.sheets()[3].result.is_err());
        assert_eq!(
            g.attempt(0, "lone-rank").map(|(s, h)| (s, h.tries)),
            Some(("Ana", 1))
        );
        assert_eq!(g.attempt(3, "lone-rank"), None);
        // The same file again is graded in its place.
        g.add("cy.json", Ok(&lone_rank("Cy", 2.0, 3)), builtin);
        assert_eq!(g.sheets().len(), 5);
        assert_eq!(g.pass_rate("lone-rank"), (3, 3));
    }

    #[test]
    fn the_csv_has_a_row_per_student_and_exercise_and_one_per_broken_file() {
        let rows = graded().csv_rows();
        assert_eq!(rows.len(), 5);
        assert_eq!(
            rows[0][..8],
            [
                "Ana",
                "ana.json",
                "lone-rank",
                "true",
                "3",
                "true",
                "3",
                "false"
            ]
            .map(str::to_owned)
        );
        assert_eq!(rows[1][7], "true");
        assert!(rows[1][8].contains("claims 2 stars"), "{}", rows[1][8]);
        assert_eq!(rows[2][3], "false");
        assert!(!rows[2][8].is_empty(), "why it failed");
        assert_eq!(rows[3][1], "broken.json");
        assert!(
            rows[3][8].starts_with("the file cannot be read"),
            "{}",
            rows[3][8]
        );
        assert!(rows[4][8].contains("cannot open gone.json"));
    }

    #[test]
    fn the_number_of_files_is_bounded() {
        let mut g = Grading::default();
        for i in 0..MAX_FILES {
            assert!(g.add(&format!("{i}.json"), Err("x"), builtin).is_some());
        }
        assert_eq!(g.add("one-more.json", Err("x"), builtin), None);
        assert!(
            g.add("0.json", Err("y"), builtin).is_some(),
            "a file already there is replaced"
        );
        assert_eq!(g.sheets().len(), MAX_FILES);
    }
}
