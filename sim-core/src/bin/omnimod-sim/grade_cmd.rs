//! `omnimod-sim exercise grade FILE... [--exercise FILE]... [--csv OUT]`: a class's
//! hand-ins graded from scratch. Every attempt is re-simulated against its student's
//! own variant (`HandIn::grade`); the file's claims are only compared, never trusted.
//! One broken hand-in must not cost the rest of the class their grades, so it is
//! reported beside them; the command fails only when nothing could be graded.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use omnimod_sim::Exercise;
use omnimod_sim::exercise::{BUILTIN, Graded, HandIn, builtins};
use omnimod_sim::files::read_capped;
use serde_json::{Value, json};

use crate::cli::GradeArgs;
use crate::grade_csv;

/// One hand-in file, graded.
pub struct Student {
    /// The name the student worked under.
    pub student: String,
    /// The file's path as given on the command line.
    pub file: String,
    /// Each exercise of the file, as the re-simulation judges it.
    pub exercises: Vec<Graded>,
    /// The ids of the set the student was given, if the file names one.
    set: Vec<String>,
}

impl Student {
    /// The stars the re-simulation earns: an exercise listed twice counts once, at its best.
    fn total_stars(&self) -> u32 {
        let mut best: BTreeMap<&str, u8> = BTreeMap::new();
        for g in &self.exercises {
            let stars = best.entry(&g.id).or_default();
            *stars = (*stars).max(g.stars);
        }
        best.values().map(|&s| u32::from(s)).sum()
    }
}

/// Grades `flags.files` and prints the class's grades, or fails if none could be graded.
pub fn grade(flags: &GradeArgs) -> Result<Value, String> {
    let teachers = load_exercises(&flags.exercises)?;
    let library: BTreeMap<String, Exercise> = builtins()
        .into_iter()
        .chain(teachers.iter().cloned())
        .map(|e| (e.id.clone(), e))
        .collect();
    let mut students = Vec::new();
    let mut errors = Vec::new();
    for path in &flags.files {
        match read_hand_in(path) {
            Ok(hand_in) => students.push(Student {
                student: hand_in.student.clone(),
                file: path.display().to_string(),
                exercises: hand_in.grade(|id| library.get(id).cloned()),
                set: hand_in.set.unwrap_or_default(),
            }),
            Err(error) => errors.push((path, error)),
        }
    }
    if students.is_empty() {
        let each: Vec<String> = errors
            .iter()
            .map(|(path, error)| format!("{}: {error}", named(path)))
            .collect();
        return Err(format!("no hand-in could be graded: {}", each.join("; ")));
    }
    if let Some(path) = &flags.csv {
        grade_csv::write(path, &students)?;
    }
    let teacher_ids: Vec<&str> = teachers.iter().map(|e| e.id.as_str()).collect();
    Ok(json!({
        "students": students.iter().map(|s| json!({
            "student": s.student,
            "file": s.file,
            "exercises": s.exercises,
            "total_stars": s.total_stars(),
        })).collect::<Vec<_>>(),
        "exercises": summary(&students, &teacher_ids),
        "errors": errors.iter().map(|(path, error)| json!({
            "file": path.display().to_string(),
            "error": error,
        })).collect::<Vec<_>>(),
    }))
}

/// The teacher's `--exercise` files; a bad one is the command's error, since every
/// hand-in using it would otherwise be graded as failed.
fn load_exercises(paths: &[std::path::PathBuf]) -> Result<Vec<Exercise>, String> {
    let mut loaded: Vec<Exercise> = Vec::new();
    for path in paths {
        let text = read_capped(path).map_err(|e| format!("--exercise {}: {e}", named(path)))?;
        let exercise =
            Exercise::from_json(&text).map_err(|e| format!("--exercise {}: {e}", named(path)))?;
        if loaded.iter().any(|e| e.id == exercise.id) {
            return Err(format!(
                "--exercise {}: another --exercise file is also called '{}'",
                named(path),
                omnimod_sim::text::one_line(&exercise.id)
            ));
        }
        loaded.push(exercise);
    }
    Ok(loaded)
}

/// The hand-in at `path`, or why it cannot be graded, in one line.
fn read_hand_in(path: &Path) -> Result<HandIn, String> {
    let text = read_capped(path).map_err(|e| format!("cannot be read: {e}"))?;
    HandIn::from_json(&text).map_err(|e| e.to_string())
}

/// Per exercise, how many students attempted it and how many passed on re-simulation:
/// every exercise a hand-in holds or its set names, and the teacher's own, built-ins
/// in teaching order and then the others by id. A student who handed in twice counts once.
fn summary(students: &[Student], teacher_ids: &[&str]) -> Vec<Value> {
    #[derive(Default)]
    struct Tally {
        attempted: BTreeSet<String>,
        passed: BTreeSet<String>,
    }
    // A built-in sorts by its place in the teaching order, every other id after them.
    let key = |id: &str| {
        let place = BUILTIN
            .iter()
            .position(|(b, _)| *b == id)
            .unwrap_or(usize::MAX);
        (place, id.to_owned())
    };
    let mut tallies: BTreeMap<(usize, String), Tally> = BTreeMap::new();
    for id in teacher_ids {
        tallies.entry(key(id)).or_default();
    }
    for s in students {
        let who = same_student(&s.student);
        for id in &s.set {
            tallies.entry(key(id)).or_default();
        }
        for g in &s.exercises {
            let t = tallies.entry(key(&g.id)).or_default();
            t.attempted.insert(who.clone());
            if g.passed {
                t.passed.insert(who.clone());
            }
        }
    }
    tallies
        .into_iter()
        .map(|((_, id), t)| {
            json!({"id": id, "attempted": t.attempted.len(), "passed": t.passed.len()})
        })
        .collect()
}

/// A student's name as the variants read it (case and spacing do not matter), so
/// "Ana  Lopez" and "ana lopez" are one student, as they get one variant.
fn same_student(name: &str) -> String {
    name.split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .to_lowercase()
}

/// A path as the messages show it: whole up to `text::ECHO_CHARS`, since a class's files
/// often differ only at the end of a long path (`args::shown` keeps 40 characters).
pub fn named(path: &Path) -> String {
    omnimod_sim::text::one_line(&path.display().to_string())
}
