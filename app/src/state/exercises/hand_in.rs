//! The student's hand-in: the last attempt checked of each exercise tried, with its
//! variant, tries, hints and what the app showed, as sim-core's hand-in file, named
//! after the student (and the teacher's set) so that a teacher's folder of them sorts.

use omnimod_sim::Exercise;
use omnimod_sim::exercise::{
    HAND_IN_KIND, HAND_IN_VERSION, HandIn, Handed, MAX_HANDED, variant_of,
};

use super::Exercises;

/// Said when Hand in is pressed before a name is typed.
pub const HAND_IN_NAME_NEEDED: &str =
    "Type your name above first: the teacher grades a hand-in by its student's name.";
/// Said when nothing was checked yet.
pub const NOTHING_TO_HAND_IN: &str = "Nothing to hand in yet: check an exercise first.";

/// A hand-in ready to save.
#[derive(Clone, Debug, PartialEq)]
pub struct HandInFile {
    /// "ana-lopez-hand-in.json", or "ana-lopez-lesson-hand-in.json" for a teacher's set.
    pub file_name: String,
    pub hand_in: HandIn,
    /// Attempts made under another name (another variant), not handed in as this student's.
    pub left_out: usize,
}

impl Exercises {
    /// The hand-in of every exercise checked, as `app_version` writes it; or why there is none.
    pub fn hand_in(&self, app_version: &str) -> Result<HandInFile, String> {
        let student = self.name().trim();
        if student.is_empty() {
            return Err(HAND_IN_NAME_NEEDED.to_owned());
        }
        let (mut mine, others): (Vec<&Handed>, Vec<&Handed>) = self
            .progress
            .last_checks()
            .partition(|h| self.is_theirs(student, h));
        if mine.is_empty() {
            return Err(NOTHING_TO_HAND_IN.to_owned());
        }
        // The file holds at most MAX_HANDED: the most recently checked stay.
        mine.sort_by_key(|h| std::cmp::Reverse(self.progress.touched(&h.id)));
        mine.truncate(MAX_HANDED);
        mine.sort_by(|a, b| a.id.cmp(&b.id));
        let set = (!self.teacher().is_empty())
            .then(|| self.teacher().iter().map(|e| e.id.clone()).collect());
        let hand_in = HandIn {
            version: HAND_IN_VERSION,
            kind: HAND_IN_KIND.to_owned(),
            student: student.to_owned(),
            set,
            app_version: app_version.to_owned(),
            exercises: mine.into_iter().cloned().collect(),
        };
        let set_part = self
            .set_title()
            .map(|s| format!("-{s}"))
            .unwrap_or_default();
        Ok(HandInFile {
            file_name: format!("{}{set_part}-hand-in.json", slug(student, "student")),
            hand_in,
            left_out: others.len(),
        })
    }

    /// Whether `h` was made on the variant `student`'s name gives (an exercise no
    /// longer open cannot say: it goes in, and the grader judges it).
    fn is_theirs(&self, student: &str, h: &Handed) -> bool {
        let Some(exercise) = self.find(&h.id) else {
            return true;
        };
        let theirs = if exercise.has_variants() {
            variant_of(student, &exercise.id)
        } else {
            0
        };
        h.seed.is_none_or(|seed| seed == theirs)
    }

    /// The exercise called `id`: the teacher's set first (it may replace a built-in's
    /// id), then the built-ins. As written, not a student's variant.
    pub fn find(&self, id: &str) -> Option<Exercise> {
        self.teacher()
            .iter()
            .chain(self.builtins())
            .find(|e| e.id == id)
            .cloned()
    }
}

/// `text` in plain a-z, 0-9 and single dashes ("Ana López" gives "ana-lopez"), at
/// most 40 characters; `fallback` when nothing is left.
pub fn slug(text: &str, fallback: &str) -> String {
    let mut out = String::new();
    for c in text.chars().flat_map(char::to_lowercase) {
        let plain = match c {
            'a'..='z' | '0'..='9' => Some(c),
            'à' | 'á' | 'â' | 'ã' | 'ä' | 'å' | 'ā' | 'ą' => Some('a'),
            'ç' | 'ć' | 'č' => Some('c'),
            'è' | 'é' | 'ê' | 'ë' | 'ē' | 'ę' | 'ě' => Some('e'),
            'ì' | 'í' | 'î' | 'ï' | 'ī' => Some('i'),
            'ñ' | 'ń' | 'ň' => Some('n'),
            'ò' | 'ó' | 'ô' | 'õ' | 'ö' | 'ø' | 'ō' | 'ő' => Some('o'),
            'ù' | 'ú' | 'û' | 'ü' | 'ū' | 'ů' | 'ű' => Some('u'),
            'ý' | 'ÿ' => Some('y'),
            'ś' | 'š' | 'ß' => Some('s'),
            'ź' | 'ż' | 'ž' => Some('z'),
            'ł' => Some('l'),
            'ř' => Some('r'),
            _ => None,
        };
        match plain {
            Some(p) => out.push(p),
            None if !out.is_empty() && !out.ends_with('-') => out.push('-'),
            None => {}
        }
    }
    let mut out: String = out.chars().take(40).collect();
    while out.ends_with('-') {
        out.pop();
    }
    if out.is_empty() {
        fallback.to_owned()
    } else {
        out
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use omnimod_sim::exercise::builtin;

    use super::super::tab::tests::pick_of;
    use super::*;

    #[test]
    fn file_names_are_plain_and_name_the_student_and_the_set() {
        assert_eq!(slug("Ana López", "student"), "ana-lopez");
        assert_eq!(slug("  Ana   LOPEZ!! ", "student"), "ana-lopez");
        assert_eq!(slug("李", "student"), "student");
        assert_eq!(slug(&"x".repeat(90), "s").len(), 40);
        let mut x = Exercises::default();
        x.set_name("Ana Lopez");
        x.select(pick_of(&x, "lone-rank"));
        x.answer = "2".to_owned();
        x.check(&[]);
        let file = x.hand_in("1.0").unwrap();
        assert_eq!(file.file_name, "ana-lopez-hand-in.json");
        assert_eq!(file.hand_in.set, None);
        x.add_teacher(vec![builtin("lone-drive").unwrap()]);
        x.name_set("Lesson 3.json");
        let file = x.hand_in("1.0").unwrap();
        assert_eq!(file.file_name, "ana-lopez-lesson-3-hand-in.json");
        assert_eq!(file.hand_in.set, Some(vec!["lone-drive".to_owned()]));
    }

    #[test]
    fn a_hand_in_needs_a_name_and_a_check_and_grades_as_the_app_showed() {
        let mut x = Exercises::default();
        assert_eq!(x.hand_in("1.0").unwrap_err(), HAND_IN_NAME_NEEDED);
        x.set_name("Ana");
        assert_eq!(x.hand_in("1.0").unwrap_err(), NOTHING_TO_HAND_IN);
        x.select(pick_of(&x, "lone-rank"));
        x.reveal_hint();
        x.answer = "3".to_owned();
        x.check(&[]);
        x.answer = "2".to_owned();
        x.check(&[]);
        let file = x.hand_in("1.0").unwrap();
        let h = &file.hand_in.exercises[0];
        assert_eq!((h.tries, h.hints, h.passed), (2, 1, true));
        let graded = HandIn::from_json(&file.hand_in.to_json())
            .unwrap()
            .grade(builtin);
        assert!(graded[0].passed && !graded[0].tampered, "{graded:?}");
        assert_eq!(graded[0].stars, h.stars);
        // An attempt made under another name is for another variant: left out.
        x.select(pick_of(&x, "lone-drive"));
        let routine = x.show_answer().unwrap().unwrap();
        assert!(x.check(&routine).is_some_and(|v| v.passed));
        assert_eq!(x.hand_in("1.0").unwrap().hand_in.exercises.len(), 2);
        let same = |n: &str, id: &str| variant_of(n, id) == variant_of("Ana", id);
        let other = (0..1000)
            .map(|i| format!("Student {i}"))
            .find(|n| same(n, "lone-rank") && !same(n, "lone-drive"))
            .unwrap();
        x.set_name(&other);
        let file = x.hand_in("1.0").unwrap();
        assert_eq!((file.hand_in.exercises.len(), file.left_out), (1, 1));
    }
}
