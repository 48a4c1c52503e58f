//! What makes a design admissible, each refusal naming its field.

use super::{Design, MAX_WHEELS, WheelSpec};

/// Most a contact point may lie from the module's origin, and most a body or a
/// connector may reach (mm): a module the size of a room is not one.
pub(super) const REACH: f64 = 2000.0;
/// Closest two wheels' contact points may be (mm).
const MIN_SPACING: f64 = 1.0;
/// Rollers a Swedish wheel may have.
const ROLLERS: std::ops::RangeInclusive<u32> = 3..=24;
/// `cos gamma` below which a roller counts as across the wheel: at 90 deg the
/// wheel drives nothing and its row of J is infinite.
const MIN_COS_GAMMA: f64 = 1e-3;

/// Why a design cannot be built, naming the field as the file spells it.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DesignError {
    /// A field outside its range, or not a finite number.
    #[error("{field}: {why}, got {}", crate::text::quoted_number(*.value))]
    Field {
        /// The field, e.g. `wheels[1].gamma`.
        field: String,
        /// What it must be.
        why: &'static str,
        /// What it was.
        value: f64,
    },
    /// Too few or too many wheels.
    #[error("wheels: a module has 1 to {MAX_WHEELS} wheels, got {0}")]
    WheelCount(usize),
    /// Only castors.
    #[error("wheels: no driven wheel (Swedish or fixed); a module of castors cannot move")]
    NoDrivenWheel,
    /// Two contact points in one place.
    #[error(
        "wheels[{0}] and wheels[{1}] touch the floor at one point; wheels need at least 1 mm between them"
    )]
    SamePoint(usize, usize),
    /// A name that is empty, too long or not printable.
    #[error("name: a design needs a name of 1 to 40 letters, digits, spaces or - _ ( ), got {0:?}")]
    Name(String),
}

fn field(field: String, why: &'static str, value: f64) -> DesignError {
    DesignError::Field { field, why, value }
}

fn within(name: String, v: f64, lo: f64, hi: f64, why: &'static str) -> Result<(), DesignError> {
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(field(name, why, v))
    }
}

/// Checks one wheel; `at` is its index.
pub(super) fn check_wheel(at: usize, w: &WheelSpec) -> Result<(), DesignError> {
    let f = |name: &str| format!("wheels[{at}].{name}");
    let p = w.position();
    within(
        f("x"),
        p.x,
        -REACH,
        REACH,
        "must be a finite number of mm within 2000 mm of the origin",
    )?;
    within(
        f("y"),
        p.y,
        -REACH,
        REACH,
        "must be a finite number of mm within 2000 mm of the origin",
    )?;
    if w.driven() {
        let tau = std::f64::consts::TAU;
        within(
            f("beta"),
            w.beta(),
            -2.0 * tau,
            2.0 * tau,
            "must be a finite angle in rad",
        )?;
        let r = w.radius();
        within(f("radius"), r, 1.0, 5000.0, "must be between 1 and 5000 mm")?;
    }
    if let WheelSpec::Swedish { gamma, rollers, .. } = *w {
        if !gamma.is_finite() || gamma.cos() < MIN_COS_GAMMA || gamma.abs() > 2.0 {
            return Err(field(
                f("gamma"),
                "must lie strictly between -90 and 90 deg (in rad; +-pi/2 is a roller across the wheel, which drives nothing)",
                gamma,
            ));
        }
        if !ROLLERS.contains(&rollers) {
            return Err(field(
                f("rollers"),
                "must be 3 to 24 rollers",
                f64::from(rollers),
            ));
        }
    }
    Ok(())
}

/// Checks a list of wheels as a robot or a design has them.
pub(super) fn check_wheels(wheels: &[WheelSpec]) -> Result<(), DesignError> {
    if wheels.is_empty() || wheels.len() > MAX_WHEELS {
        return Err(DesignError::WheelCount(wheels.len()));
    }
    for (i, w) in wheels.iter().enumerate() {
        check_wheel(i, w)?;
    }
    if !wheels.iter().any(WheelSpec::driven) {
        return Err(DesignError::NoDrivenWheel);
    }
    for (i, a) in wheels.iter().enumerate() {
        for (j, b) in wheels.iter().enumerate().skip(i + 1) {
            if a.position().distance(b.position()) < MIN_SPACING {
                return Err(DesignError::SamePoint(i, j));
            }
        }
    }
    Ok(())
}

impl Design {
    /// Checks the name, every wheel, the body and the connectors.
    pub fn validate(&self) -> Result<(), DesignError> {
        let name = self.name.trim();
        let printable = name
            .chars()
            .all(|c| c.is_alphanumeric() || " -_()".contains(c));
        if name.is_empty() || name.chars().count() > 40 || !printable {
            return Err(DesignError::Name(crate::text::one_line_within(
                &self.name, 40,
            )));
        }
        check_wheels(&self.wheels)?;
        let b = self.body;
        let size = "must be between 1 and 4000 mm";
        within("body.length".into(), b.length, 1.0, 2.0 * REACH, size)?;
        within("body.width".into(), b.width, 1.0, 2.0 * REACH, size)?;
        within(
            "body.mass".into(),
            b.mass,
            0.05,
            20.0,
            "must be between 0.05 and 20 kg",
        )?;
        let c = self.connectors;
        within(
            "connectors.front".into(),
            c.front,
            1.0,
            REACH,
            "must be 1 to 2000 mm ahead of the origin",
        )?;
        within(
            "connectors.rear".into(),
            c.rear,
            -REACH,
            -1.0,
            "must be 1 to 2000 mm behind the origin (negative)",
        )?;
        Ok(())
    }
}
