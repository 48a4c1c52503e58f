//! The student's name and what it picks: their variant of each exercise (their own
//! numbers, so one answer key does not fit the class), and what the picked exercise
//! hides while it is open.

use omnimod_sim::Exercise;
use omnimod_sim::exercise::Panel;

use super::Exercises;

/// Said where an exercise with variants is started or checked before a name is typed.
pub const NAME_NEEDED: &str = "Type your name above: each student gets their own numbers.";

impl Exercises {
    /// The student's name, as typed.
    pub fn name(&self) -> &str {
        self.progress.name()
    }

    /// Keeps the student's name and gives them their variant of the picked exercise.
    /// Returns whether that changed the variant: the attempt built for the old numbers
    /// is then dropped (answer, events, hints, verdict, and the start on the floor).
    pub fn set_name(&mut self, name: &str) -> bool {
        if name == self.name() {
            return false;
        }
        let before = self.current.as_ref().map(|e| e.variant);
        self.progress.set_name(name);
        self.repick();
        let after = self.current.as_ref().map(|e| e.variant);
        if after == before {
            return false;
        }
        self.settle();
        self.active = None;
        self.answer.clear();
        self.events.clear();
        self.hints = 0;
        self.feedback = None;
        true
    }

    /// Makes the picked exercise's variant for the student's name.
    pub(super) fn repick(&mut self) {
        let picked = self.selected.and_then(|p| self.get(p));
        let made = picked.map(|e| e.for_student(self.progress.name()).map_err(|why| (e, why)));
        // A teacher's file whose variant does not validate: the exercise as written
        // still works, and the panel says why the numbers are not the student's.
        (self.current, self.variant_problem) = match made {
            None => (None, None),
            Some(Ok(e)) => (Some(e), None),
            Some(Err((e, why))) => (Some(e.clone()), Some(why.to_string())),
        };
    }

    /// Why the student's variant of the picked exercise could not be made.
    pub fn variant_problem(&self) -> Option<&str> {
        self.variant_problem.as_deref()
    }

    /// Whether the picked exercise waits for a name: it has variants and none was typed.
    pub fn needs_name(&self) -> bool {
        self.selected().is_some_and(Exercise::has_variants) && self.name().trim().is_empty()
    }

    /// Whether the picked exercise hides `panel`: hiding the whole Jacobian panel hides
    /// its rank and null spaces too.
    pub fn hides(&self, panel: Panel) -> bool {
        self.selected().is_some_and(|e| {
            let hide = &e.allowed.hide;
            hide.contains(&panel) || (panel == Panel::Mobility && hide.contains(&Panel::Jacobian))
        })
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
pub(crate) mod tests {
    use omnimod_sim::exercise::variant_of;

    use super::*;

    /// An exercise whose distance differs between students, hiding the ICR marker.
    pub(crate) const VARIED: &str = r#"{
        "version": 1, "id": "drive-my-distance", "level": 1,
        "title": "Drive your distance", "concept": "Distance is speed times time.",
        "task": "Drive the lone module {dist} mm straight ahead.",
        "start": {"chain": ["I"]},
        "allowed": {"twist": true, "wheels": false, "max_segments": 2, "hide": ["icr"]},
        "goal": {"reach": {"pose": {"x": {"param": "dist"}, "y": 0, "theta": 0},
                 "position": 10, "heading_deg": 5}},
        "hints": ["50 mm/s for 2 s is 100 mm.", "Divide."],
        "explanation": "x = vx t.",
        "solution": {"routine": [{"twist": {"vx": 50, "vy": 0, "omega": 0},
                     "duration": {"param": "dist", "scale": 0.02}}]},
        "params": {"dist": {"default": 200, "min": 100, "max": 400, "step": 10}}
    }"#;

    fn varied() -> Exercises {
        let mut x = Exercises::default();
        x.add_teacher(vec![Exercise::from_json(VARIED).unwrap()]);
        x
    }

    #[test]
    fn a_name_picks_the_same_variant_every_time() {
        let mut x = varied();
        assert!(x.needs_name());
        assert_eq!(x.selected().unwrap().variant, 0);
        x.set_name("Ada");
        let ada = variant_of("Ada", "drive-my-distance");
        assert!(!x.needs_name());
        assert_eq!(x.selected().unwrap().variant, ada);
        let task = x.selected().unwrap().task.clone();
        x.set_name("Grace");
        x.set_name("Ada");
        assert_eq!(x.selected().unwrap().task, task);
        assert!(x.hides(Panel::Icr) && !x.hides(Panel::Mobility));
    }

    #[test]
    fn a_new_name_drops_the_attempt_for_the_old_numbers() {
        let mut x = varied();
        x.set_name("Ada");
        x.started();
        x.reveal_hint();
        assert!(x.is_active());
        let other = (b'a'..=b'z')
            .map(|c| format!("Student {}", c as char))
            .find(|n| variant_of(n, "drive-my-distance") != variant_of("Ada", "drive-my-distance"))
            .unwrap();
        assert!(x.set_name(&other));
        assert!(!x.is_active() && x.hints == 0);
        // A name for an exercise without variants changes nothing of the attempt.
        let mut plain = Exercises::default();
        let fixed = omnimod_sim::exercise::builtins()
            .into_iter()
            .filter(|e| !e.has_variants())
            .take(1)
            .collect();
        plain.add_teacher(fixed);
        plain.started();
        assert!(!plain.set_name("Ada") && plain.is_active());
    }
}
