//! The app's side of an LMS session (SCORM 1.2): what it takes from the LMS at start and
//! what it reports on. The calls to the LMS are the page's (`platform::lms`).

use super::OmnimodApp;
use crate::command::Command;
use crate::io::{scorm, teacher};

impl OmnimodApp {
    /// The exercises an LMS session reports on: the teacher's set the query names (the
    /// package's launch page names one), or else every built-in.
    pub fn lms_set(&self, query: &str) -> Vec<String> {
        let named = teacher::from_query(query)
            .map(|n| n.exercises)
            .unwrap_or_default();
        let list = if named.is_empty() {
            self.state.exercises().builtins()
        } else {
            &named
        };
        list.iter().map(|e| e.id.clone()).collect()
    }

    /// Starts from what the LMS knows: its name for the student (which picks their
    /// variants, so it is the same in every session) and the progress it kept.
    pub fn lms_start(&mut self, name: Option<&str>, suspend: Option<&str>) {
        let name = name.map(scorm::student_name).unwrap_or_default();
        if !name.is_empty() {
            self.handle(Command::SetStudentName(name));
        }
        let progress = &mut self.state.exercises_mut().progress;
        if let Err(why) = suspend.map_or(Ok(0), |s| scorm::resume(progress, s)) {
            log::warn!("ignoring the LMS's suspend data: {why}");
            self.state.tell(
                format!(
                    "the progress the LMS kept could not be read ({why}); this browser's is used"
                ),
                true,
            );
        }
    }

    /// What to tell the LMS now about `set`.
    pub fn lms_report(&self, set: &[String]) -> scorm::Report {
        scorm::report(&self.state.exercises().progress, set)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_lms_session_starts_with_its_name_and_progress() {
        let mut app = OmnimodApp::from_storage(None, None);
        let set = app.lms_set("?exercises=lone-rank,nope&scorm=1");
        assert_eq!(set, ["lone-rank"]);
        assert_eq!(
            app.lms_set("?scorm=1").len(),
            app.state().exercises().builtins().len()
        );
        app.lms_start(
            Some("Lovelace, Ada"),
            Some(r#"{"v":1,"e":{"lone-rank":[1,3,1]}}"#),
        );
        assert_eq!(app.state().exercises().name(), "Ada Lovelace");
        let r = app.lms_report(&set);
        assert_eq!((r.score, r.max, r.status), (3, 3, "passed"));
        // Damaged data is said, and changes nothing.
        app.lms_start(None, Some("{"));
        assert!(app.state().notice().is_some_and(|n| n.error));
        assert_eq!(app.lms_report(&set).score, 3);
    }
}
