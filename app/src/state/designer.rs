//! The module designer: the design being edited and what its wheels make of a lone
//! module of it (J, its rank and singular values, the sliding rows, the degree of
//! mobility, the kind and the closure), worked out again at every edit so that the
//! numbers follow a wheel as it is dragged.
//!
//! Every edit keeps the design admissible (sim-core's `Design::validate`) except for
//! its name, which is checked when it is saved to the palette: a value out of range
//! is clamped and a change that would break the design is refused, each with a
//! message that says why.

use std::ops::RangeInclusive;

use omnimod_sim::design::{Body, DEFAULT_ROLLERS, GALLERY, MAX_WHEELS, gallery_design};
use omnimod_sim::glam::DVec2;
use omnimod_sim::{Chain, Closure, Design, Geometry, Kinematics, Mobility, WheelKind, WheelSpec};

/// How far from the module's origin (mm, along x and along y) a wheel may be dragged.
pub const REACH: f64 = 250.0;
/// The steepest roller the designer allows (deg): at 90 deg the rollers lie across
/// the wheel, which then drives nothing (its row of J is infinite).
pub const MAX_GAMMA_DEG: f64 = 89.0;
/// Wheel radii the designer allows (mm).
pub const RADIUS_MM: RangeInclusive<f64> = 5.0..=200.0;
/// Rollers a Swedish wheel may have (as `Design::validate` allows).
pub const ROLLERS: RangeInclusive<u32> = 3..=24;
/// A body's length and width (mm).
pub const BODY_MM: RangeInclusive<f64> = 20.0..=600.0;
/// A body's mass (kg), as `Design::validate` allows.
pub const MASS_KG: RangeInclusive<f64> = 0.05..=20.0;
/// How far a connector may be from the origin (mm).
pub const CONNECTOR_MM: RangeInclusive<f64> = 1.0..=REACH;
/// The longest name kept while typing; `Design::validate` allows 40 characters.
const NAME_CHARS: usize = 60;
/// Closest two contact points may be (mm), as `Design::validate` allows.
const MIN_SPACING: f64 = 1.0;
/// A new wheel goes at least this far (mm) from the others, so it can be seen and grabbed.
const NEW_WHEEL_CLEARANCE: f64 = 30.0;

/// The gallery's design the designer starts with.
pub const FIRST_DESIGN: &str = "omni";

/// One change to the design being edited. Angles are in degrees, lengths in mm.
#[derive(Clone, Debug, PartialEq)]
pub enum DesignerEdit {
    /// Start from this design (a copy of the gallery's, a saved one, a chain's module).
    Start(Design),
    /// The wheel the per-wheel controls act on.
    Select(usize),
    /// Move a wheel's contact point (snapped to 1 mm, kept within [`REACH`]).
    Move {
        wheel: usize,
        to: DVec2,
    },
    Kind {
        wheel: usize,
        kind: WheelKind,
    },
    /// The wheel angle beta (deg).
    Beta {
        wheel: usize,
        deg: f64,
    },
    /// The roller angle gamma (deg), strictly inside (-90, 90).
    Gamma {
        wheel: usize,
        deg: f64,
    },
    Radius {
        wheel: usize,
        mm: f64,
    },
    Rollers {
        wheel: usize,
        count: u32,
    },
    /// A wheel like the selected one, at a free place.
    AddWheel,
    RemoveWheel(usize),
    Name(String),
    /// The body's length, width (mm) and mass (kg).
    Body(Body),
    /// The connectors' places on x (mm): front > 0, rear < 0.
    Connectors {
        front: f64,
        rear: f64,
    },
}

/// What a lone module of the design does.
#[derive(Clone, Debug)]
pub struct Analysis {
    kinematics: Kinematics,
    mobility: Mobility,
    /// Each driven wheel's number in the design (J's rows skip the castors).
    rows_of: Vec<usize>,
}

impl Analysis {
    fn of(design: &Design) -> Result<Self, String> {
        // The name is only checked when the design is saved: a half-typed one still has a J.
        let mut d = design.clone();
        d.name = "designer".to_owned();
        let chain = Chain::of_design(d).map_err(|e| e.to_string())?;
        let kinematics = Kinematics::new(chain);
        let mobility = kinematics.mobility();
        let rows_of = design
            .wheels
            .iter()
            .enumerate()
            .filter(|(_, w)| w.driven())
            .map(|(i, _)| i)
            .collect();
        Ok(Self {
            kinematics,
            mobility,
            rows_of,
        })
    }

    pub fn kinematics(&self) -> &Kinematics {
        &self.kinematics
    }

    pub fn mobility(&self) -> &Mobility {
        &self.mobility
    }

    /// The rows the kinematic model adds for a robot its wheels leave undetermined.
    pub fn closure(&self) -> &[Closure] {
        self.kinematics.closure()
    }

    /// The design's wheel (0-based) that row `row` of J belongs to.
    pub fn wheel_of_row(&self, row: usize) -> Option<usize> {
        self.rows_of.get(row).copied()
    }
}

/// The design being edited, the selected wheel, and what the design does.
#[derive(Clone, Debug)]
pub struct Designer {
    design: Design,
    selected: usize,
    analysis: Result<Analysis, String>,
    /// Why the last edit was refused or clamped, or what a save did.
    message: Option<Message>,
}

/// A line the designer shows under its controls.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Message {
    pub text: String,
    /// A refusal or a clamp, rather than news.
    pub error: bool,
}

impl Default for Designer {
    fn default() -> Self {
        let g = Geometry::default();
        let design = gallery_design(FIRST_DESIGN, &g)
            .map(|d| copy_of(&d))
            .unwrap_or_else(|| fallback(&g));
        Self::new(design)
    }
}

/// A design the gallery always has; only if it lost its omni module.
fn fallback(g: &Geometry) -> Design {
    Design {
        name: "my design".to_owned(),
        wheels: vec![
            WheelSpec::Swedish {
                x: 0.0,
                y: g.w,
                beta: -std::f64::consts::FRAC_PI_2,
                gamma: 0.0,
                radius: g.r,
                rollers: DEFAULT_ROLLERS,
            },
            WheelSpec::Swedish {
                x: 0.0,
                y: -g.w,
                beta: std::f64::consts::FRAC_PI_2,
                gamma: 0.0,
                radius: g.r,
                rollers: DEFAULT_ROLLERS,
            },
        ],
        body: Body::default(),
        connectors: omnimod_sim::design::Connectors::default(),
    }
}

/// A copy of a built-in design to make one's own: "my omni" for "omni".
pub fn copy_of(design: &Design) -> Design {
    let mut d = design.clone();
    if GALLERY.contains(&design.name.as_str()) {
        d.name = format!("my {}", design.name);
    }
    d
}

impl Designer {
    pub fn new(design: Design) -> Self {
        let analysis = Analysis::of(&design);
        Self {
            design,
            selected: 0,
            analysis,
            message: None,
        }
    }

    pub fn design(&self) -> &Design {
        &self.design
    }

    pub fn selected(&self) -> usize {
        self.selected
    }

    /// J and what it means, or why the design has none.
    pub fn analysis(&self) -> Result<&Analysis, &str> {
        self.analysis.as_ref().map_err(String::as_str)
    }

    pub fn message(&self) -> Option<&Message> {
        self.message.as_ref()
    }

    /// Says `text` under the designer's controls.
    pub fn say(&mut self, text: impl Into<String>, error: bool) {
        self.message = Some(Message {
            text: text.into(),
            error,
        });
    }

    /// Applies one edit: a value out of range is clamped and a change that would
    /// break the design is refused, each saying why.
    pub fn apply(&mut self, edit: DesignerEdit) {
        self.message = None;
        let before = self.design.clone();
        if let Err(why) = self.try_apply(edit) {
            self.design = before;
            self.say(why, true);
        }
        self.selected = self
            .selected
            .min(self.design.wheels.len().saturating_sub(1));
        self.analysis = Analysis::of(&self.design);
    }

    fn wheel_mut(&mut self, wheel: usize) -> Result<&mut WheelSpec, String> {
        self.design
            .wheels
            .get_mut(wheel)
            .ok_or_else(|| format!("the design has no wheel {}", wheel + 1))
    }

    fn try_apply(&mut self, edit: DesignerEdit) -> Result<(), String> {
        match edit {
            DesignerEdit::Start(design) => {
                *self = Self::new(design);
            }
            DesignerEdit::Select(wheel) => {
                if wheel < self.design.wheels.len() {
                    self.selected = wheel;
                }
            }
            DesignerEdit::Move { wheel, to } => self.move_wheel(wheel, to)?,
            DesignerEdit::Kind { wheel, kind } => {
                let others_driven = self
                    .design
                    .wheels
                    .iter()
                    .enumerate()
                    .any(|(i, w)| i != wheel && w.driven());
                if kind == WheelKind::Castor && !others_driven {
                    return Err(NO_DRIVEN.to_owned());
                }
                let w = self.wheel_mut(wheel)?;
                *w = w.with_kind(kind);
            }
            DesignerEdit::Beta { wheel, deg } => {
                let deg = finite(deg, "beta")?;
                let w = self.wheel_mut(wheel)?;
                match w {
                    WheelSpec::Swedish { beta, .. } | WheelSpec::Fixed { beta, .. } => {
                        *beta = wrap_deg(deg).to_radians();
                    }
                    WheelSpec::Castor { .. } => {
                        return Err("a castor has no wheel angle: it turns freely".to_owned());
                    }
                }
            }
            DesignerEdit::Gamma { wheel, deg } => {
                let deg = finite(deg, "gamma")?;
                let w = self.wheel_mut(wheel)?;
                let WheelSpec::Swedish { gamma, .. } = w else {
                    return Err("only a Swedish wheel has rollers to turn".to_owned());
                };
                let kept = round_to(deg, 0.1).clamp(-MAX_GAMMA_DEG, MAX_GAMMA_DEG);
                *gamma = kept.to_radians();
                if (kept - deg).abs() > 0.05 {
                    self.say(
                        format!(
                            "gamma must lie strictly between -90 and 90 deg (at 90 deg the rollers \
                             lie across the wheel, which then drives nothing): set to {kept} deg"
                        ),
                        true,
                    );
                }
            }
            DesignerEdit::Radius { wheel, mm } => {
                let mm = finite(mm, "radius")?;
                let w = self.wheel_mut(wheel)?;
                let kept = round_to(mm, 0.1).clamp(*RADIUS_MM.start(), *RADIUS_MM.end());
                match w {
                    WheelSpec::Swedish { radius, .. } | WheelSpec::Fixed { radius, .. } => {
                        *radius = kept;
                    }
                    WheelSpec::Castor { .. } => {
                        return Err("a castor's size does not matter to the kinematics".to_owned());
                    }
                }
                if (kept - mm).abs() > 0.05 {
                    self.say(
                        format!(
                            "a wheel's radius is {} to {} mm: set to {kept} mm",
                            RADIUS_MM.start(),
                            RADIUS_MM.end()
                        ),
                        true,
                    );
                }
            }
            DesignerEdit::Rollers { wheel, count } => {
                let w = self.wheel_mut(wheel)?;
                let WheelSpec::Swedish { rollers, .. } = w else {
                    return Err("only a Swedish wheel has rollers".to_owned());
                };
                let kept = count.clamp(*ROLLERS.start(), *ROLLERS.end());
                *rollers = kept;
                if kept != count {
                    self.say(
                        format!(
                            "a Swedish wheel has {} to {} rollers: set to {kept}",
                            ROLLERS.start(),
                            ROLLERS.end()
                        ),
                        true,
                    );
                }
            }
            DesignerEdit::AddWheel => self.add_wheel()?,
            DesignerEdit::RemoveWheel(wheel) => {
                let wheels = &self.design.wheels;
                if wheel >= wheels.len() {
                    return Err(format!("the design has no wheel {}", wheel + 1));
                }
                if wheels.len() <= 1 {
                    return Err("a module keeps at least one wheel".to_owned());
                }
                let others_driven = wheels
                    .iter()
                    .enumerate()
                    .any(|(i, w)| i != wheel && w.driven());
                if !others_driven {
                    return Err(NO_DRIVEN.to_owned());
                }
                self.design.wheels.remove(wheel);
                if self.selected > wheel {
                    self.selected -= 1;
                }
            }
            DesignerEdit::Name(name) => {
                self.design.name = name
                    .chars()
                    .filter(|c| !c.is_control())
                    .take(NAME_CHARS)
                    .collect();
            }
            DesignerEdit::Body(body) => {
                let clamp = |v: f64, r: &RangeInclusive<f64>, was: f64| {
                    if v.is_finite() {
                        v.clamp(*r.start(), *r.end())
                    } else {
                        was
                    }
                };
                let b = &mut self.design.body;
                b.length = clamp(body.length, &BODY_MM, b.length);
                b.width = clamp(body.width, &BODY_MM, b.width);
                b.mass = clamp(body.mass, &MASS_KG, b.mass);
            }
            DesignerEdit::Connectors { front, rear } => {
                let c = &mut self.design.connectors;
                if front.is_finite() {
                    c.front =
                        round_to(front, 1.0).clamp(*CONNECTOR_MM.start(), *CONNECTOR_MM.end());
                }
                if rear.is_finite() {
                    c.rear = round_to(rear, 1.0).clamp(-CONNECTOR_MM.end(), -CONNECTOR_MM.start());
                }
            }
        }
        Ok(())
    }

    fn move_wheel(&mut self, wheel: usize, to: DVec2) -> Result<(), String> {
        if !to.is_finite() {
            return Err("a wheel's place must be a number of mm".to_owned());
        }
        let to = DVec2::new(
            to.x.round().clamp(-REACH, REACH),
            to.y.round().clamp(-REACH, REACH),
        );
        if let Some(other) = self
            .design
            .wheels
            .iter()
            .enumerate()
            .find(|(i, w)| *i != wheel && w.position().distance(to) < MIN_SPACING)
            .map(|(i, _)| i)
        {
            return Err(format!(
                "wheel {} would touch the floor where wheel {} does: wheels need at least 1 mm between them",
                wheel + 1,
                other + 1
            ));
        }
        self.wheel_mut(wheel)?.set_position(to);
        self.selected = wheel;
        Ok(())
    }

    fn add_wheel(&mut self) -> Result<(), String> {
        let wheels = &self.design.wheels;
        if wheels.len() >= MAX_WHEELS {
            return Err(format!("a module has at most {MAX_WHEELS} wheels"));
        }
        let like = wheels
            .get(self.selected)
            .copied()
            .filter(WheelSpec::driven)
            .or_else(|| wheels.iter().copied().find(WheelSpec::driven))
            .unwrap_or(WheelSpec::Swedish {
                x: 0.0,
                y: 0.0,
                beta: 0.0,
                gamma: 0.0,
                radius: Geometry::default().r,
                rollers: DEFAULT_ROLLERS,
            });
        let free = |p: DVec2| {
            wheels
                .iter()
                .all(|w| w.position().distance(p) >= NEW_WHEEL_CLEARANCE)
        };
        // The origin first, then rings around it.
        let place = std::iter::once(DVec2::ZERO)
            .chain((1..=6).flat_map(|ring| {
                (0..8).map(move |k| {
                    let a = f64::from(k) * std::f64::consts::FRAC_PI_4;
                    DVec2::new(a.cos(), a.sin()) * (40.0 * f64::from(ring))
                })
            }))
            .map(DVec2::round)
            .find(|p| free(*p))
            .ok_or_else(|| "there is no free place for another wheel".to_owned())?;
        let mut wheel = like;
        wheel.set_position(place);
        self.design.wheels.push(wheel);
        self.selected = self.design.wheels.len() - 1;
        Ok(())
    }
}

const NO_DRIVEN: &str =
    "at least one driven wheel (Swedish or fixed) must remain: a module of castors cannot move";

fn finite(v: f64, what: &str) -> Result<f64, String> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{what} must be a number"))
    }
}

fn round_to(v: f64, step: f64) -> f64 {
    (v / step).round() * step
}

/// An angle in (-180, 180] deg, to 0.1 deg.
pub fn wrap_deg(deg: f64) -> f64 {
    let d = round_to(deg, 0.1);
    let w = d - 360.0 * ((d + 180.0) / 360.0).floor();
    if w <= -180.0 { w + 360.0 } else { w }
}

/// What a Swedish wheel of roller angle `gamma` (rad) is called.
pub fn wheel_words(w: &WheelSpec) -> String {
    match *w {
        WheelSpec::Swedish { gamma, .. } if gamma.abs() < 1e-9 => {
            "omni (Swedish at 0 deg)".to_owned()
        }
        WheelSpec::Swedish { gamma, .. } => {
            format!(
                "Swedish, rollers at {} deg",
                round_to(gamma.to_degrees(), 0.1)
            )
        }
        WheelSpec::Fixed { .. } => "fixed (no sideways slip)".to_owned(),
        WheelSpec::Castor { .. } => "castor (support only)".to_owned(),
    }
}

#[allow(clippy::expect_used)]
#[cfg(test)]
mod tests {
    use omnimod_sim::RobotKind;

    use super::*;

    fn from_gallery(name: &str) -> Designer {
        let d = gallery_design(name, &Geometry::default()).expect("a gallery design");
        Designer::new(copy_of(&d))
    }

    fn rank(d: &Designer) -> usize {
        d.analysis().map(|a| a.mobility().rank).unwrap_or(0)
    }

    fn kind(d: &Designer) -> Option<RobotKind> {
        d.analysis().ok().map(|a| a.mobility().kind())
    }

    #[test]
    fn a_copy_of_a_gallery_design_is_named_as_ones_own() {
        let d = from_gallery("omni");
        assert_eq!(d.design().name, "my omni");
        assert!(d.design().validate().is_ok());
        assert_eq!(Designer::default().design().name, "my omni");
    }

    #[test]
    fn a_dragged_wheel_snaps_to_a_millimetre_and_stays_within_reach() {
        let mut d = from_gallery("omni");
        d.apply(DesignerEdit::Move {
            wheel: 0,
            to: DVec2::new(12.4, 70.6),
        });
        assert_eq!(d.design().wheels[0].position(), DVec2::new(12.0, 71.0));
        d.apply(DesignerEdit::Move {
            wheel: 1,
            to: DVec2::new(1e6, -900.0),
        });
        assert_eq!(d.design().wheels[1].position(), DVec2::new(REACH, -REACH));
        assert_eq!(d.selected(), 1);
        assert!(d.design().validate().is_ok());
    }

    #[test]
    fn j_follows_a_wheel_as_it_moves() {
        let mut d = from_gallery("omni");
        let before = d
            .analysis()
            .expect("a J")
            .kinematics()
            .jacobian()
            .rows()
            .to_vec();
        d.apply(DesignerEdit::Move {
            wheel: 0,
            to: DVec2::new(0.0, 100.0),
        });
        let after = d
            .analysis()
            .expect("a J")
            .kinematics()
            .jacobian()
            .rows()
            .to_vec();
        assert_ne!(before[0], after[0]);
        assert_eq!(before[1], after[1]);
        // The third entry of an omni row at beta = -90 deg is -y / r.
        let r = Geometry::default().r;
        assert!((after[0].z * r - -100.0).abs() < 1e-9, "{:?}", after[0]);
    }

    #[test]
    fn a_wheel_cannot_be_dropped_on_another() {
        let mut d = from_gallery("omni");
        let other = d.design().wheels[1].position();
        d.apply(DesignerEdit::Move {
            wheel: 0,
            to: other + DVec2::new(0.3, 0.0),
        });
        assert_ne!(d.design().wheels[0].position(), other);
        assert!(
            d.message()
                .is_some_and(|m| m.error && m.text.contains("1 mm"))
        );
        assert!(d.design().validate().is_ok());
    }

    #[test]
    fn omni_wheels_all_driving_along_x_need_a_tilted_roller_to_strafe() {
        let mut d = from_gallery("omni");
        assert_eq!(rank(&d), 2);
        assert_eq!(kind(&d), Some(RobotKind::Underactuated));
        // A third omni wheel like the first, at the origin: still every wheel drives along x.
        d.apply(DesignerEdit::AddWheel);
        assert_eq!(d.design().wheels.len(), 3);
        assert_eq!(d.selected(), 2);
        assert_eq!(d.design().wheels[2].position(), DVec2::ZERO);
        assert_eq!(rank(&d), 2);
        // Its rollers at 45 deg drive it sideways too: rank 3, holonomic.
        d.apply(DesignerEdit::Gamma {
            wheel: 2,
            deg: 45.0,
        });
        assert_eq!(rank(&d), 3);
        assert_eq!(kind(&d), Some(RobotKind::Holonomic));
        assert!(d.analysis().is_ok_and(|a| a.closure().is_empty()));
    }

    #[test]
    fn omni_x_becomes_holonomic_with_a_third_wheel() {
        let mut d = from_gallery("omni-x");
        assert_eq!(rank(&d), 2);
        let closure = d
            .analysis()
            .map(|a| a.closure().to_vec())
            .unwrap_or_default();
        assert_eq!(closure, [Closure::NoLateralSlip]);
        d.apply(DesignerEdit::AddWheel);
        d.apply(DesignerEdit::Beta { wheel: 2, deg: 0.0 });
        d.apply(DesignerEdit::Move {
            wheel: 2,
            to: DVec2::new(80.0, 0.0),
        });
        assert_eq!(rank(&d), 3);
        assert_eq!(kind(&d), Some(RobotKind::Holonomic));
    }

    #[test]
    fn gamma_at_90_degrees_is_clamped_and_said() {
        let mut d = from_gallery("mecanum-30");
        d.apply(DesignerEdit::Gamma {
            wheel: 0,
            deg: 90.0,
        });
        let gamma = d.design().wheels[0].gamma().to_degrees();
        assert!((gamma - MAX_GAMMA_DEG).abs() < 1e-9, "{gamma}");
        let m = d.message().expect("a message");
        assert!(
            m.error && m.text.contains("strictly between -90 and 90"),
            "{}",
            m.text
        );
        assert!(d.design().validate().is_ok());
        assert!(d.analysis().is_ok());
        d.apply(DesignerEdit::Gamma {
            wheel: 0,
            deg: -1e9,
        });
        assert!((d.design().wheels[0].gamma().to_degrees() + MAX_GAMMA_DEG).abs() < 1e-9);
        d.apply(DesignerEdit::Gamma {
            wheel: 0,
            deg: f64::NAN,
        });
        assert!((d.design().wheels[0].gamma().to_degrees() + MAX_GAMMA_DEG).abs() < 1e-9);
        // A good value clears the message.
        d.apply(DesignerEdit::Gamma {
            wheel: 0,
            deg: 60.0,
        });
        assert_eq!(d.message(), None);
    }

    #[test]
    fn the_last_driven_wheel_stays() {
        let mut d = from_gallery("omni");
        d.apply(DesignerEdit::Kind {
            wheel: 0,
            kind: WheelKind::Castor,
        });
        assert_eq!(d.design().wheels[0].kind(), WheelKind::Castor);
        d.apply(DesignerEdit::Kind {
            wheel: 1,
            kind: WheelKind::Castor,
        });
        assert_eq!(d.design().wheels[1].kind(), WheelKind::Swedish);
        assert!(d.message().is_some_and(|m| m.text.contains("driven wheel")));
        d.apply(DesignerEdit::RemoveWheel(1));
        assert_eq!(d.design().wheels.len(), 2);
        d.apply(DesignerEdit::RemoveWheel(0));
        assert_eq!(d.design().wheels.len(), 1);
        d.apply(DesignerEdit::RemoveWheel(0));
        assert_eq!(d.design().wheels.len(), 1);
        assert!(d.design().validate().is_ok());
    }

    #[test]
    fn at_most_eight_wheels() {
        let mut d = from_gallery("omni");
        for _ in 0..10 {
            d.apply(DesignerEdit::AddWheel);
        }
        assert_eq!(d.design().wheels.len(), MAX_WHEELS);
        assert!(d.message().is_some_and(|m| m.text.contains("at most 8")));
        assert!(d.design().validate().is_ok());
    }

    #[test]
    fn a_differential_module_is_nonholonomic_with_one_sliding_row() {
        let d = from_gallery("differential");
        let a = d.analysis().expect("a J");
        assert_eq!(a.mobility().kind(), RobotKind::Nonholonomic);
        assert_eq!(a.mobility().sliding_rows.len(), 2);
        assert_eq!(a.mobility().sliding_rank, 1);
        assert_eq!(a.mobility().degree_of_mobility(), 2);
        assert!(a.closure().is_empty());
    }

    #[test]
    fn castors_are_no_rows_of_j() {
        let mut d = from_gallery("omni-3");
        d.apply(DesignerEdit::AddWheel);
        d.apply(DesignerEdit::Kind {
            wheel: 3,
            kind: WheelKind::Castor,
        });
        let a = d.analysis().expect("a J");
        assert_eq!(a.kinematics().jacobian().rows().len(), 3);
        assert_eq!(a.wheel_of_row(2), Some(2));
        assert_eq!(a.wheel_of_row(3), None);
        assert_eq!(a.mobility().kind(), RobotKind::Holonomic);
    }

    #[test]
    fn radius_rollers_and_angles_are_kept_in_range() {
        let mut d = from_gallery("omni");
        d.apply(DesignerEdit::Radius { wheel: 0, mm: 0.0 });
        assert!((d.design().wheels[0].radius() - RADIUS_MM.start()).abs() < 1e-12);
        d.apply(DesignerEdit::Rollers {
            wheel: 0,
            count: 100,
        });
        assert_eq!(d.design().wheels[0].rollers(), *ROLLERS.end());
        d.apply(DesignerEdit::Beta {
            wheel: 0,
            deg: 270.0,
        });
        assert!((d.design().wheels[0].beta().to_degrees() + 90.0).abs() < 1e-9);
        d.apply(DesignerEdit::Body(Body {
            length: -5.0,
            width: f64::NAN,
            mass: 100.0,
        }));
        d.apply(DesignerEdit::Connectors {
            front: -3.0,
            rear: 40.0,
        });
        assert!(d.design().validate().is_ok(), "{:?}", d.design().validate());
    }

    #[test]
    fn angles_wrap_into_one_turn() {
        assert!((wrap_deg(180.0) - 180.0).abs() < 1e-9);
        assert!((wrap_deg(-180.0) - 180.0).abs() < 1e-9);
        assert!((wrap_deg(-190.0) - 170.0).abs() < 1e-9);
        assert!((wrap_deg(725.0) - 5.0).abs() < 1e-9);
    }
}
