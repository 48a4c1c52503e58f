//! Opening the comparison and rerunning it: with another model, or with another
//! length for the segments the paper does not time.

use omnimod_sim::{Model, Preset, Scenario, segment_seconds};

use super::{MAX_ROUTINE_S, Pending, Setup};
use crate::state::AppState;

/// The segment length typed in the comparison window (s), checked: a positive, finite
/// number that keeps `segments` segments within the comparison's longest routine.
fn segment_length(text: &str, segments: usize) -> Result<f64, String> {
    let shown = omnimod_sim::text::one_line_within(text.trim(), 20);
    let s: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("'{shown}' is not a number of seconds"))?;
    if !s.is_finite() {
        return Err(format!("'{shown}' is not a finite number of seconds"));
    }
    if s <= 0.0 {
        return Err(format!("a segment must last more than 0 s, not {shown}"));
    }
    if segments == 0 {
        return Err("the routine has no segments to time".to_owned());
    }
    let most = MAX_ROUTINE_S / segments as f64;
    if s > most {
        return Err(format!(
            "at most {} s per segment: the comparison runs routines of at most {MAX_ROUTINE_S:.0} s, and this one has {segments} segments",
            omnimod_sim::text::short_number(most)
        ));
    }
    Ok(s)
}

/// The paper's routine `scenario` runs, whatever its segments' one length: its chain
/// and its twists in order.
fn paper_routine(scenario: &Scenario) -> Option<Preset> {
    let seconds = segment_seconds(scenario)?;
    Preset::ALL.into_iter().find(|p| {
        let s = Scenario::preset(*p, seconds);
        s.chain.modules() == scenario.chain.modules() && s.routine == scenario.routine
    })
}

impl AppState {
    /// Runs the routine in the kinematic model and in the contact one (the multibody
    /// one when the floor runs it), as the paper's section IV does, and opens the result.
    pub fn compare(&mut self) {
        let model = match self.world.model() {
            Model::Multibody => Model::Multibody,
            Model::Kinematic | Model::Contact => Model::Contact,
        };
        self.compare_as(model, None);
    }

    /// Compares `model` instead, at the segment length the window chose, if any.
    pub fn compare_model(&mut self, model: Model) {
        let chosen = self.comparison.as_ref().and_then(|c| c.chosen_segment_s);
        self.compare_as(model, chosen);
    }

    /// Compares again with every segment lasting `text` seconds; a bad length is
    /// refused with its reason and the comparison stays as it was.
    pub fn compare_segments(&mut self, text: &str) {
        let model = self.comparison.as_ref().map_or(Model::Contact, |c| c.model);
        match segment_length(text, self.player.routine.len()) {
            Ok(s) => self.compare_as(model, Some(s)),
            Err(why) => self.tell(format!("segment duration: {why}"), true),
        }
    }

    fn compare_as(&mut self, model: Model, chosen_segment_s: Option<f64>) {
        if model == Model::Kinematic {
            self.tell(
                "cannot compare: the kinematic model is the reference; pick the contact or the multibody model",
                true,
            );
            return;
        }
        let mut scenario = self.scenario();
        if let Some(s) = chosen_segment_s {
            for segment in &mut scenario.routine {
                segment.duration = s;
            }
        }
        let setup = Setup {
            model,
            preset: paper_routine(&scenario),
            chosen_segment_s,
        };
        match Pending::start(&scenario, setup) {
            Ok(pending) => self.comparing = Some(pending),
            Err(e) => self.tell(format!("cannot compare: {e}"), true),
        }
    }

    /// Advances the comparison under way by up to `steps` steps and opens it once the
    /// routine is done; true while it has more to run.
    pub fn advance_comparison(&mut self, steps: usize) -> bool {
        let Some(pending) = self.comparing.as_mut() else {
            return false;
        };
        if pending.advance(steps) {
            return true;
        }
        if let Some(done) = self.comparing.take() {
            self.comparison = Some(done.finish());
        }
        false
    }

    /// How far the comparison under way is (0 to 1) and which model it runs, if one is.
    #[must_use]
    pub fn comparing(&self) -> Option<(Model, f64)> {
        self.comparing.as_ref().map(|p| (p.model(), p.progress()))
    }

    /// Closing the comparison takes its paths out of the scene too, and stops one under way.
    pub fn close_comparison(&mut self) {
        self.comparison = None;
        self.comparing = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_segment_length_is_a_positive_finite_number_within_the_longest_routine() {
        assert_eq!(segment_length(" 3 ", 4), Ok(3.0));
        assert_eq!(segment_length("150", 4), Ok(150.0));
        for (text, says) in [
            ("0", "more than 0 s, not 0"),
            ("-2", "more than 0 s, not -2"),
            ("NaN", "'NaN' is not a finite number"),
            ("inf", "'inf' is not a finite number"),
            ("1e300", "at most 150 s per segment"),
            ("150.5", "at most 150 s per segment"),
            ("five", "'five' is not a number of seconds"),
            ("", "'' is not a number"),
        ] {
            let Err(why) = segment_length(text, 4) else {
                panic!("{text} was taken");
            };
            assert!(why.contains(says), "{text}: {why}");
        }
        assert!(segment_length("1", 0).is_err());
    }

    #[test]
    fn a_papers_routine_is_known_at_any_segment_length() {
        let s = Scenario::preset(Preset::Paper3, 2.5);
        assert_eq!(paper_routine(&s), Some(Preset::Paper3));
        let mut uneven = s.clone();
        uneven.routine[0].duration = 1.0;
        assert_eq!(paper_routine(&uneven), None);
        let mut other = s;
        other.chain = Preset::Paper2.chain();
        assert_eq!(paper_routine(&other), None);
    }
}
