//! What makes an exercise file sound before anyone is judged against it: sizes,
//! texts, the goal's numbers, and that its start and its solution can run.

use super::{Exercise, Goal, MAX_HINTS, MAX_TEXT, Question, invalid};
use crate::Geometry;
use crate::chain::MAX_MODULES;
use crate::limits;
use crate::scenario::ScenarioError;

/// Most choices of a `Choice` question.
pub const MAX_CHOICES: usize = 8;
/// Most modules an `OmniHolonomic` question asks for.
const OMNI_MODULES: usize = 8;

impl Exercise {
    pub(super) fn validate(&self) -> Result<(), ScenarioError> {
        let id_ok = !self.id.is_empty()
            && self.id.len() <= 64
            && self
                .id
                .chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-');
        if !id_ok {
            return Err(invalid(
                "id",
                "must be 1 to 64 characters of a-z, 0-9 and -",
            ));
        }
        if !(1..=9).contains(&self.level) {
            return Err(invalid(
                "level",
                format!("must be 1 to 9, got {}", self.level),
            ));
        }
        for (field, text) in [
            ("title", &self.title),
            ("concept", &self.concept),
            ("task", &self.task),
            ("explanation", &self.explanation),
        ] {
            if text.trim().is_empty() || text.len() > MAX_TEXT {
                return Err(invalid(
                    field,
                    format!("must be 1 to {MAX_TEXT} characters"),
                ));
            }
        }
        if self.hints.len() > MAX_HINTS || self.hints.iter().any(|h| h.len() > MAX_TEXT) {
            return Err(invalid(
                "hints",
                format!("at most {MAX_HINTS} hints of at most {MAX_TEXT} characters"),
            ));
        }
        if self.wrong.len() > MAX_HINTS {
            return Err(invalid(
                "wrong",
                format!("at most {MAX_HINTS} wrong attempts"),
            ));
        }
        if self.allowed.max_segments > limits::SEGMENTS {
            return Err(invalid(
                "allowed.max_segments",
                format!("at most {}", limits::SEGMENTS),
            ));
        }
        if let Some(t) = self.allowed.time_limit
            && !(t.is_finite() && t > 0.0 && t <= limits::ROUTINE_S)
        {
            return Err(invalid(
                "allowed.time_limit",
                format!("must be more than 0 and at most {} s", limits::ROUTINE_S),
            ));
        }
        // The start must be a scene the floor can hold.
        self.start_scenario().map_err(|e| match e {
            ScenarioError::Invalid { field, problem } => invalid(format!("start.{field}"), problem),
            other => other,
        })?;
        validate_goal(self)?;
        let solution = self.scenario(&self.solution).map_err(|e| match e {
            ScenarioError::Invalid { field, problem } => {
                invalid(format!("solution.{field}"), problem)
            }
            other => other,
        })?;
        if solution.duration() > self.time_limit() + 1e-9 {
            return Err(invalid(
                "allowed.time_limit",
                format!(
                    "the solution lasts {:.1} s, longer than the {:.1} s allowed",
                    solution.duration(),
                    self.time_limit()
                ),
            ));
        }
        Ok(())
    }
}

/// A goal's numbers must make sense before anyone is judged against them.
fn validate_goal(e: &Exercise) -> Result<(), ScenarioError> {
    let positive = |field: &str, v: f64, max: f64| {
        if v.is_finite() && v > 0.0 && v <= max {
            Ok(())
        } else {
            Err(invalid(
                format!("goal.{field}"),
                format!(
                    "must be more than 0 and at most {max}, got {}",
                    crate::text::quoted_number(v)
                ),
            ))
        }
    };
    let length = |field: &str, n: usize| {
        if n == 0 || n > MAX_MODULES {
            Err(invalid(
                format!("goal.{field}"),
                format!("must have 1 to {MAX_MODULES} modules"),
            ))
        } else {
            Ok(())
        }
    };
    // A chain names its modules as a scenario does; each name must name one.
    let types = |field: &str, names: &[String]| {
        length(field, names.len())?;
        for (i, name) in names.iter().enumerate() {
            super::judge::kinds(e, std::slice::from_ref(name), &Geometry::default())
                .map_err(|why| invalid(format!("goal.{field}[{i}]"), why))?;
        }
        Ok(())
    };
    match &e.goal {
        Goal::Reach(r) => {
            if !r.pose.is_finite() || r.pose.position().length() > limits::POSITION {
                return Err(invalid(
                    "goal.reach.pose",
                    "must be a finite pose on the floor",
                ));
            }
            positive("reach.position", r.position, 1e4)?;
            positive("reach.heading_deg", r.heading_deg, 360.0)?;
            if let Some(k) = r.keep_heading_deg {
                positive("reach.keep_heading_deg", k, 360.0)?;
            }
            if let Some(t) = r.time_limit {
                positive("reach.time_limit", t, limits::ROUTINE_S)?;
            }
            if let Some(m) = r.modules
                && !(1..=MAX_MODULES).contains(&m)
            {
                return Err(invalid(
                    "goal.reach.modules",
                    format!("must be 1 to {MAX_MODULES}"),
                ));
            }
        }
        Goal::Question(q) => match q {
            Question::Rank { chain }
            | Question::FightingWheels { chain }
            | Question::Mobility { chain } => {
                types("question.chain", chain)?;
            }
            Question::FreePoint { .. } => {}
            Question::WheelSpeeds {
                chain,
                twist,
                tolerance,
            } => {
                types("question.chain", chain)?;
                positive("question.tolerance", *tolerance, 100.0)?;
                if !twist.is_finite() {
                    return Err(invalid("goal.question.twist", "must be finite"));
                }
            }
            Question::NotHolonomic { modules } => {
                if !(1..=MAX_MODULES).contains(modules) {
                    return Err(invalid(
                        "goal.question.modules",
                        format!("must be 1 to {MAX_MODULES}"),
                    ));
                }
            }
            Question::Icr {
                chain,
                point,
                tolerance,
            } => {
                types("question.chain", chain)?;
                positive("question.tolerance", *tolerance, 1e4)?;
                if !point.iter().all(|v| v.is_finite() && v.abs() < 1e6) {
                    return Err(invalid("goal.question.point", "must be finite"));
                }
            }
            Question::BacklashWorse {
                backlash_deg,
                modules,
            } => {
                if !(backlash_deg.is_finite() && (0.0..=10.0).contains(backlash_deg)) {
                    return Err(invalid("goal.question.backlash_deg", "must be 0 to 10 deg"));
                }
                if modules.iter().any(|m| !(2..=8).contains(m)) || modules[0] == modules[1] {
                    return Err(invalid(
                        "goal.question.modules",
                        "two different chains of 2 to 8 modules",
                    ));
                }
            }
            Question::Rmse {
                quantity,
                tolerance,
                ..
            } => {
                if !crate::Rmse::NAMES.contains(&quantity.as_str()) {
                    return Err(invalid(
                        "goal.question.quantity",
                        "one of x, y, theta, vx, vy, omega",
                    ));
                }
                positive("question.tolerance", *tolerance, 1.0)?;
            }
            Question::Choice { choices } => {
                if !(2..=MAX_CHOICES).contains(&choices.len()) {
                    return Err(invalid(
                        "goal.question.choices",
                        format!("must be 2 to {MAX_CHOICES} choices"),
                    ));
                }
                if choices.iter().filter(|c| c.right).count() != 1 {
                    return Err(invalid(
                        "goal.question.choices",
                        "exactly one choice must be right",
                    ));
                }
                let bad_text = |t: &str| t.trim().is_empty() || t.len() > MAX_TEXT;
                if choices
                    .iter()
                    .any(|c| bad_text(&c.text) || bad_text(&c.feedback))
                {
                    return Err(invalid(
                        "goal.question.choices",
                        format!("each text and feedback must be 1 to {MAX_TEXT} characters"),
                    ));
                }
            }
            Question::TopSpeed {
                chain,
                direction_deg,
                max_rpm,
            } => {
                types("question.chain", chain)?;
                positive("question.max_rpm", *max_rpm, 1000.0)?;
                if !direction_deg.is_finite() {
                    return Err(invalid("goal.question.direction_deg", "must be finite"));
                }
            }
            Question::Constraint { heading_deg } => {
                if !heading_deg.is_finite() {
                    return Err(invalid("goal.question.heading_deg", "must be finite"));
                }
            }
            Question::IcrOfWheels {
                chain,
                wheels,
                tolerance,
            } => {
                types("question.chain", chain)?;
                positive("question.tolerance", *tolerance, 1e4)?;
                let count: usize = super::judge::kinds(e, chain, &Geometry::default())
                    .map_err(|why| invalid("goal.question.chain", why))?
                    .iter()
                    .map(|k| k.design(&Geometry::default()).driven_count())
                    .sum();
                if wheels.len() != count || !wheels.iter().all(|w| w.is_finite() && w.abs() <= 1e3)
                {
                    return Err(invalid(
                        "goal.question.wheels",
                        format!("must be {count} finite wheel speeds"),
                    ));
                }
            }
            Question::SingularPitch { chain, w } => {
                types("question.chain", chain)?;
                positive("question.w", *w, 1e3)?;
            }
            Question::SingularRollerAngle { chain, p, w } => {
                length("question.chain", chain.len())?;
                positive("question.p", *p, *Geometry::RANGE.end())?;
                positive("question.w", *w, *Geometry::RANGE.end())?;
                if *p < *Geometry::RANGE.start() || *w < *Geometry::RANGE.start() {
                    return Err(invalid(
                        "goal.question",
                        format!("p and w must be at least {} mm", Geometry::RANGE.start()),
                    ));
                }
                super::judge::singular_roller_angles(chain, *p, *w)
                    .map_err(|why| invalid("goal.question.chain", why))?;
            }
            Question::OmniHolonomic {
                modules,
                plain,
                offered,
            } => {
                if !offered.is_empty() {
                    types("question.offered", offered)?;
                    if plain.is_some_and(|k| k > 0) && !offered.iter().any(|o| o == "omni") {
                        return Err(invalid(
                            "goal.question.offered",
                            "must offer omni where the chain must hold some",
                        ));
                    }
                }
                if !(2..=OMNI_MODULES).contains(modules) {
                    return Err(invalid(
                        "goal.question.modules",
                        format!("must be 2 to {OMNI_MODULES}: the point is coupling modules"),
                    ));
                }
                if let Some(k) = plain
                    && *k >= *modules
                {
                    return Err(invalid(
                        "goal.question.plain",
                        format!(
                            "must be less than the {modules} modules: omni modules alone all drive along x"
                        ),
                    ));
                }
            }
            Question::Odometry { routine } => {
                if routine.is_empty() || routine.len() > limits::SEGMENTS {
                    return Err(invalid(
                        "goal.question.routine",
                        format!("must have 1 to {} segments", limits::SEGMENTS),
                    ));
                }
            }
        },
    }
    Ok(())
}
