//! Questions: the model computes the right answer and says what is wrong with a
//! student's. Numbers are compared in the unit the task uses or relatively,
//! directions by angle (any scale and sign), whole numbers exactly.

use glam::{DVec2, DVec3};

use super::{Answer, Exercise, Question};
use crate::chain::Chain;
use crate::compare::{Runner, compare};
use crate::design::{Design, GALLERY, ModuleKind, WheelKind, WheelSpec, kind_named};
use crate::floor::Model;
use crate::geometry::Geometry;
use crate::kinematics::{Closure, Kinematics};
use crate::module::ModuleType;
use crate::motor::MotorLimit;
use crate::scenario::Scenario;
use crate::text::short_number;

/// A direction answer may be this far from the right one (deg).
pub const DIRECTION_DEG: f64 = 2.0;
/// A speed or a pitch may be this far from the right one (a fraction).
pub const RELATIVE: f64 = 0.02;
/// A roller angle may be this far from the right one (deg).
pub const ANGLE_DEG: f64 = 0.5;

/// What `name` names at geometry `g`: the paper's I or II, one of `designs`, or a
/// design of the gallery (its name in any case).
fn kind_of(name: &str, designs: &[Design], g: &Geometry) -> Result<ModuleKind, String> {
    let spelled = designs
        .iter()
        .map(|d| d.name.as_str())
        .chain(GALLERY)
        .find(|n| n.eq_ignore_ascii_case(name))
        .unwrap_or(name);
    kind_named(spelled, designs, g).ok_or_else(|| {
        let own: Vec<&str> = designs.iter().map(|d| d.name.as_str()).collect();
        format!(
            "no module is called '{}': use I, II{} or a design of the gallery ({})",
            crate::text::one_line_within(name, 40),
            own.iter().map(|n| format!(", {n}")).collect::<String>(),
            GALLERY[2..].join(", ")
        )
    })
}

/// The modules `names` name, as the exercise resolves them at geometry `g`.
pub(super) fn kinds(
    exercise: &Exercise,
    names: &[String],
    g: &Geometry,
) -> Result<Vec<ModuleKind>, String> {
    let designs = exercise.designs();
    names.iter().map(|n| kind_of(n, &designs, g)).collect()
}

/// The chain `names` name at geometry `g`.
fn chain_at(exercise: &Exercise, names: &[String], g: Geometry) -> Result<Chain, String> {
    Chain::new(kinds(exercise, names, &g)?, g).map_err(|e| e.to_string())
}

/// The chain `names` name, at the paper's geometry.
fn chain(exercise: &Exercise, names: &[String]) -> Result<Chain, String> {
    chain_at(exercise, names, Geometry::default())
}

fn number(answer: &Answer) -> Result<f64, String> {
    match answer {
        Answer::Number(v) if v.is_finite() => Ok(*v),
        Answer::Numbers(v) if v.len() == 1 && v[0].is_finite() => Ok(v[0]),
        _ => Err("the answer must be one number".to_owned()),
    }
}

fn numbers(answer: &Answer, n: usize) -> Result<Vec<f64>, String> {
    let v = match answer {
        Answer::Numbers(v) => v.clone(),
        Answer::Number(v) => vec![*v],
        Answer::Chain(_) => return Err(format!("the answer must be {n} numbers")),
    };
    if v.len() != n || v.iter().any(|x| !x.is_finite()) {
        return Err(format!("the answer must be {n} numbers, got {}", v.len()));
    }
    Ok(v)
}

const NO_LIMIT: MotorLimit = MotorLimit {
    max_rpm: 30.0,
    enforce: false,
};

/// Whether `answer` is right; if not, what is wrong with it.
pub(super) fn judge(exercise: &Exercise, q: &Question, answer: &Answer) -> Result<(), String> {
    match q {
        Question::Rank { chain: types } => {
            let want = Kinematics::new(chain(exercise, types)?).mobility().rank;
            let got = number(answer)?;
            if got.fract() != 0.0 {
                return Err(format!("a rank is a whole number, not {got}"));
            }
            if (got - want as f64).abs() < 0.5 {
                Ok(())
            } else {
                Err(format!(
                    "the rank is not {got}: count the independent rows of J"
                ))
            }
        }
        Question::FreePoint { module } => {
            let want = Chain::with_types(&[*module])
                .map_err(|e| e.to_string())?
                .free_rotation_point()
                .map_or(0.0, |q| q.x);
            let got = number(answer)?;
            if (got - want).abs() <= 1.0 {
                Ok(())
            } else {
                Err(format!(
                    "Q is not at x = {got} mm: it is where the two rollers' axle lines cross"
                ))
            }
        }
        Question::WheelSpeeds {
            chain: types,
            twist,
            tolerance,
        } => {
            let kin = Kinematics::new(chain(exercise, types)?);
            let want = kin
                .inverse(*twist, &NO_LIMIT)
                .map_err(|e| e.to_string())?
                .wheel_speeds;
            let got = numbers(answer, want.len())?;
            let worst = got
                .iter()
                .zip(&want)
                .enumerate()
                .map(|(i, (g, w))| (i, (g - w).abs()))
                .max_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap_or((0, 0.0));
            if worst.1 <= *tolerance {
                Ok(())
            } else {
                Err(format!(
                    "wheel {} is {:.2} rad/s off; each must be within {tolerance}",
                    worst.0 + 1,
                    worst.1
                ))
            }
        }
        Question::FightingWheels { chain: types } => {
            let kin = Kinematics::new(chain(exercise, types)?);
            let got = numbers(answer, kin.chain().wheel_count())?;
            let size = got.iter().map(|v| v * v).sum::<f64>().sqrt();
            if size < 1.0 {
                return Err(format!(
                    "those speeds are {size:.2} rad/s in all: turn the wheels at least 1 rad/s"
                ));
            }
            let null = kin.mobility().null_jt;
            let along: f64 = null
                .iter()
                .map(|b| crate::linalg::dot(b, &got).powi(2))
                .sum::<f64>()
                .sqrt();
            let off = (along / size).clamp(0.0, 1.0).acos().to_degrees();
            if off <= DIRECTION_DEG {
                return Ok(());
            }
            let t = kin.forward(&got).map_err(|e| e.to_string())?.twist;
            Err(format!(
                "those speeds are {off:.1} deg from null(J^T) (at most {DIRECTION_DEG} deg): they move the robot at ({:.1} mm/s, {:.1} mm/s, {:.3} rad/s)",
                t.vx, t.vy, t.omega
            ))
        }
        Question::NotHolonomic { modules } => {
            let Answer::Chain(names) = answer else {
                return Err("the answer must be a chain of module types".to_owned());
            };
            if names.len() != *modules {
                return Err(format!("give {modules} modules, not {}", names.len()));
            }
            // The question is about the order of the paper's two types: a design
            // whose wheels drive no sideways motion at all would answer it without
            // the thinking.
            let kinds = kinds(exercise, names, &Geometry::default())?;
            let types: Vec<ModuleType> = kinds.iter().filter_map(ModuleKind::paper).collect();
            if types.len() != kinds.len() {
                return Err(
                    "this question is about the order of the paper's modules: write I or II for each"
                        .to_owned(),
                );
            }
            let m =
                Kinematics::new(Chain::with_types(&types).map_err(|e| e.to_string())?).mobility();
            if m.holonomic() {
                Err("that chain is holonomic (rank 3): try another order".to_owned())
            } else {
                Ok(())
            }
        }
        Question::Icr {
            chain: types,
            point,
            tolerance,
        } => {
            let kin = Kinematics::new(chain(exercise, types)?);
            let v = numbers(answer, 3)?;
            let twist = crate::Twist::new(v[0], v[1], v[2]);
            if twist.omega.abs() < 0.05 {
                return Err("turn at least 0.05 rad/s, or the centre is at infinity".to_owned());
            }
            let (done, _) = kin.achieved(twist, &NO_LIMIT).map_err(|e| e.to_string())?;
            let Some(c) = done.rotation_centre() else {
                return Err("that twist does not turn the robot".to_owned());
            };
            let off = (c - DVec2::from(*point)).length();
            if off <= *tolerance {
                Ok(())
            } else {
                Err(format!(
                    "the robot turns about ({:.0}, {:.0}) mm, {off:.0} mm from the point",
                    c.x, c.y
                ))
            }
        }
        Question::BacklashWorse {
            backlash_deg,
            modules,
        } => {
            let theta = |n: usize| -> Result<f64, String> {
                let mut s = Scenario::preset(crate::Preset::Paper4, crate::PAPER_SEGMENT_S);
                s.chain = Chain::paper(n);
                s.floor.contact.backlash = *backlash_deg;
                Ok(compare(&s, Model::Contact, |_, _| {})
                    .map_err(|e| e.to_string())?
                    .rmse
                    .theta)
            };
            let (a, b) = (theta(modules[0])?, theta(modules[1])?);
            let worse = if a > b { modules[0] } else { modules[1] };
            let got = number(answer)?;
            if (got - worse as f64).abs() < 1e-9 {
                Ok(())
            } else {
                Err(format!(
                    "not {got}: the model gives {:.3} rad for {} modules and {:.3} rad for {}",
                    a, modules[0], b, modules[1]
                ))
            }
        }
        Question::Rmse {
            preset,
            quantity,
            tolerance,
        } => {
            let want = rmse_of(*preset, quantity)?;
            let got = number(answer)?;
            if (got - want).abs() <= tolerance * want.abs() {
                Ok(())
            } else {
                Err(format!(
                    "{got} is more than {:.0}% from the model's RMSE: run the comparison and read the table",
                    100.0 * tolerance
                ))
            }
        }
        Question::Choice { choices } => {
            let got = number(answer)?;
            let picked = (got.fract() == 0.0 && got >= 1.0)
                .then(|| choices.get(got as usize - 1))
                .flatten()
                .ok_or_else(|| format!("pick one of the choices 1 to {}", choices.len()))?;
            if picked.right {
                Ok(())
            } else {
                Err(picked.feedback.clone())
            }
        }
        Question::TopSpeed {
            chain: types,
            direction_deg,
            max_rpm,
        } => {
            let want = top_speed(&chain(exercise, types)?, *direction_deg, *max_rpm)?;
            let got = number(answer)?;
            if (got - want).abs() <= RELATIVE * want {
                Ok(())
            } else if (got - want).abs() <= 0.25 * want {
                Err(format!(
                    "{got} mm/s is close but more than {:.0}% off: find the wheel that turns fastest and scale the twist until it turns at the motors' top speed",
                    100.0 * RELATIVE
                ))
            } else {
                Err(format!(
                    "{got} mm/s is not the top speed in that direction: with every wheel at most {max_rpm} rpm, the fastest wheel sets the limit"
                ))
            }
        }
        Question::Mobility { chain: types } => {
            let kin = Kinematics::new(chain(exercise, types)?);
            let (want, rows) = degree_of_mobility(&kin);
            let rank = kin.mobility().rank;
            let fixed = !kin.jacobian().sliding().is_empty();
            let got = number(answer)?;
            if got.fract() != 0.0 {
                return Err(format!("a degree of mobility is a whole number, not {got}"));
            }
            if (got - want as f64).abs() < 0.5 {
                Ok(())
            } else if !(0.0..=3.0).contains(&got) {
                Err(format!(
                    "not {got}: a degree of mobility is 0 to 3, the planar directions the sliding constraints leave free"
                ))
            } else if (got - rank as f64).abs() < 0.5 && want != rank {
                Err(format!(
                    "{got} is the rank of J, what the wheels can drive; the degree of mobility counts what the sliding constraints leave free"
                ))
            } else if fixed && rows > 3 - want && (got - (3.0 - rows as f64)).abs() < 0.5 {
                Err(format!(
                    "{got} counts {rows} sliding rows, but not all of them are independent: the two fixed wheels on one axle forbid the same sideways motion; take the rank of the rows from 3"
                ))
            } else if fixed && got > want as f64 {
                Err(format!(
                    "not {got}: a fixed wheel cannot slip along its axle, and that sliding constraint forbids a direction whatever the motors do; the degree of mobility is 3 less the rank of the sliding constraints"
                ))
            } else {
                Err(format!(
                    "not {got}: the degree of mobility is 3 less the rank of the sliding constraints"
                ))
            }
        }
        Question::Constraint { heading_deg } => {
            let v = numbers(answer, 3)?;
            let got = DVec3::new(v[0], v[1], v[2]);
            if got.length() < 1e-9 {
                return Err("the zero row constrains nothing".to_owned());
            }
            let theta = heading_deg.to_radians();
            let want = DVec3::new(-theta.sin(), theta.cos(), 0.0);
            let off = (got.dot(want).abs() / got.length())
                .clamp(0.0, 1.0)
                .acos()
                .to_degrees();
            if off <= DIRECTION_DEG {
                Ok(())
            } else if got.z.abs() > 0.1 * got.length() {
                Err("the axle midpoint's sideways speed does not depend on the turn rate: the third entry is 0".to_owned())
            } else {
                Err(format!(
                    "that row is {off:.0} deg from the constraint: it must forbid the velocity along the axle, across the heading of {heading_deg} deg, in the world frame"
                ))
            }
        }
        Question::IcrOfWheels {
            chain: types,
            wheels,
            tolerance,
        } => {
            let kin = Kinematics::new(chain(exercise, types)?);
            let t = kin.forward(wheels).map_err(|e| e.to_string())?.twist;
            let want = t
                .rotation_centre()
                .ok_or_else(|| "these wheel speeds do not turn the robot".to_owned())?;
            let v = numbers(answer, 2)?;
            let off = (DVec2::new(v[0], v[1]) - want).length();
            if off <= *tolerance {
                Ok(())
            } else {
                Err(format!(
                    "the robot does not turn about ({:.0}, {:.0}) mm: it is {off:.0} mm off (at most {tolerance} mm). Work out the twist the wheels give, then where the velocity is zero",
                    v[0], v[1]
                ))
            }
        }
        Question::SingularPitch { chain: types, w } => {
            let want = singular_pitch(exercise, types, *w)?;
            let got = number(answer)?;
            if (got - want).abs() <= 0.01 * want {
                Ok(())
            } else {
                let rank = pitch_rank(exercise, types, *w, got)
                    .map_or_else(|| "no chain".to_owned(), |r| format!("rank {r}"));
                Err(format!(
                    "at p = {got} mm the chain has {rank}: the rank drops only where the rows of J become dependent"
                ))
            }
        }
        Question::SingularRollerAngle { chain: types, p, w } => {
            let roots = singular_roller_angles(types, *p, *w)?;
            let got = number(answer)?;
            let near = |a: f64| (got - a).abs() <= ANGLE_DEG;
            let (ps, ws) = (short_number(*p), short_number(*w));
            if got <= 0.0 || got >= 90.0 {
                Err(if near(0.0) {
                    "at 0 deg the rollers make omni wheels: every wheel of the chain drives along x and nothing drives vy, so the chain is not holonomic there either; find the angle strictly between 0 and 90 deg".to_owned()
                } else if near(90.0) || got > 90.0 {
                    "gamma lies strictly between 0 and 90 deg: at 90 deg the rollers lie across the wheel's drive, cos gamma = 0, and the wheel drives nothing".to_owned()
                } else {
                    "give gamma between 0 and 90 deg: the modules' rollers sit at +gamma and -gamma, the layout says which".to_owned()
                })
            } else if roots.iter().any(|r| near(*r)) {
                Ok(())
            } else if near(45.0) {
                Err(format!(
                    "45 deg is the paper's angle, and II,I is singular there only because the paper has p = 2w; here p = {ps} mm and w = {ws} mm"
                ))
            } else if roots.iter().any(|r| near(90.0 - r)) {
                Err(format!(
                    "{} deg is the complement of the angle: a module's Q lies w / tan(gamma) from its axle, not w tan(gamma)",
                    short_number(got)
                ))
            } else {
                let rank = roller_chain(types, *p, *w, got).map_or_else(
                    || "no chain".to_owned(),
                    |c| format!("rank {}", Kinematics::new(c).mobility().rank),
                );
                Err(format!(
                    "at gamma = {} deg the chain has {rank}: the rank drops only where both modules leave the same turn free, where their points Q meet",
                    short_number(got)
                ))
            }
        }
        Question::OmniHolonomic {
            modules,
            plain,
            offered,
        } => omni_holonomic(exercise, *modules, *plain, offered, answer),
        Question::Odometry { routine } => {
            let (odometry, truth) = odometry(exercise, routine)?;
            let v = numbers(answer, 2)?;
            let got = DVec2::new(v[0], v[1]);
            let allow = (RELATIVE * odometry.length()).max(3.0);
            let off = (got - odometry).length();
            if off <= allow {
                Ok(())
            } else if (got - truth).length() <= allow {
                Err("that is where the robot really is: the encoders do not know the wheels slipped; work the pose out from the encoder readings".to_owned())
            } else {
                Err(format!(
                    "({:.0}, {:.0}) mm is {off:.0} mm from what the encoders give (at most {allow:.0} mm)",
                    got.x, got.y
                ))
            }
        }
    }
}

fn rmse_of(preset: crate::Preset, quantity: &str) -> Result<f64, String> {
    // The comparison window's default: the contact model, velocities in the world frame.
    let r = compare(
        &Scenario::preset(preset, crate::PAPER_SEGMENT_S),
        Model::Contact,
        |_, _| {},
    )
    .map_err(|e| e.to_string())?
    .rmse;
    r.by_name(quantity)
        .ok_or_else(|| format!("unknown quantity '{quantity}'"))
}

/// The top speed in a direction: the twist whose fastest wheel turns at the limit.
fn top_speed(chain: &Chain, direction_deg: f64, max_rpm: f64) -> Result<f64, String> {
    let kin = Kinematics::new(chain.clone());
    let d = direction_deg.to_radians();
    let unit = crate::Twist::new(d.cos(), d.sin(), 0.0);
    let speeds = kin
        .inverse(unit, &NO_LIMIT)
        .map_err(|e| e.to_string())?
        .wheel_speeds;
    let fastest = speeds.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let limit = MotorLimit {
        max_rpm,
        enforce: true,
    }
    .max_wheel_speed();
    if fastest < 1e-12 {
        return Err("that direction needs no wheel to turn".to_owned());
    }
    Ok(limit / fastest)
}

/// The chain's rank with pitch `p`, if that geometry is valid.
fn pitch_rank(exercise: &Exercise, types: &[String], w: f64, p: f64) -> Option<usize> {
    let g = Geometry {
        p,
        w,
        ..Geometry::default()
    };
    let c = chain_at(exercise, types, g).ok()?;
    Some(Kinematics::new(c).mobility().rank)
}

/// The smallest singular value of the chain's unit-balanced J (see `Jacobian`)
/// relative to its largest: zero exactly where the rank drops.
fn balanced_ratio(chain: &Chain) -> f64 {
    let j = crate::Jacobian::of(chain);
    let l = j.balance_length();
    let rows: Vec<DVec3> = j
        .rows()
        .iter()
        .map(|r| DVec3::new(r.x, r.y, r.z / l))
        .collect();
    let s = crate::linalg::svd(&rows).sigma;
    if s[0] > 0.0 { s[2] / s[0] } else { 0.0 }
}

/// Golden-section search for the least `f` in `[a, b]`.
fn golden_min(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let g = (5.0_f64.sqrt() - 1.0) / 2.0;
    for _ in 0..60 {
        let (c, d) = (b - g * (b - a), a + g * (b - a));
        if f(c) < f(d) {
            b = d;
        } else {
            a = c;
        }
    }
    (a + b) / 2.0
}

/// Where the chain's smallest singular value (relative to the middle one, which
/// stays put while the largest swings with p) is least, over pitches from w/10 to
/// 10 w: a coarse scan, then a golden-section search.
fn singular_pitch(exercise: &Exercise, types: &[String], w: f64) -> Result<f64, String> {
    let ratio = |p: f64| -> f64 {
        let g = Geometry {
            p,
            w,
            ..Geometry::default()
        };
        chain_at(exercise, types, g).map_or(f64::INFINITY, |c| {
            let s = crate::Jacobian::of(&c).mobility().singular_values;
            s[2] / s[1].max(1e-12)
        })
    };
    let (lo, hi) = (0.1 * w, 10.0 * w);
    let n = 400;
    let best = (0..=n)
        .map(|i| lo + (hi - lo) * f64::from(i) / f64::from(n))
        .min_by(|a, b| ratio(*a).total_cmp(&ratio(*b)))
        .unwrap_or(lo);
    let step = (hi - lo) / f64::from(n);
    let p = golden_min(ratio, (best - step).max(lo), (best + step).min(hi));
    if ratio(p) > 1e-6 {
        return Err("this chain keeps rank 3 at every pitch".to_owned());
    }
    Ok(p)
}

/// The chain of the paper's layouts `types` at pitch `p` and half-track `w`, every
/// module's rollers at +-`gamma_deg` (module I: left -gamma, right +gamma; II mirrored).
fn roller_chain(types: &[ModuleType], p: f64, w: f64, gamma_deg: f64) -> Option<Chain> {
    let g = Geometry {
        p,
        w,
        ..Geometry::default()
    };
    let gamma = gamma_deg.to_radians();
    let kinds: Vec<ModuleKind> = types
        .iter()
        .map(|ty| {
            let mut d = crate::design::gallery_design(ty.name(), &g)?;
            let (left, right) = ty.roller_angles();
            for (spec, sign) in d.wheels.iter_mut().zip([left.signum(), right.signum()]) {
                if let WheelSpec::Swedish { gamma: at, .. } = spec {
                    *at = sign * gamma;
                }
            }
            d.name = format!("{} rollers", ty.name());
            Some(ModuleKind::from(d))
        })
        .collect::<Option<_>>()?;
    Chain::new(kinds, g).ok()
}

// The closed form, by hand. A module of the paper's layout with its left roller at
// -gamma and its right at +gamma (type I) fixes each wheel's contact velocity along
// the roller's axle, the line through the contact point along
// (sin(beta + gamma), -cos(beta + gamma)): from the left wheel (0, w), beta = -90 deg,
// the line (-cos gamma, sin gamma) t; from the right wheel (0, -w), beta = +90 deg,
// (cos gamma, sin gamma) s. They meet on the axis at Q = (w cot gamma, 0): the lone
// module is free to turn about that point, w cot gamma ahead of its axle (type II,
// mirrored, w cot gamma behind it). Two modules' J have a common null twist, and so
// rank 2, exactly when their free turns are the same one: when their points Q
// coincide. For II in front (axle at +p/2) of I (axle at -p/2):
//     p/2 - w cot gamma = -p/2 + w cot gamma  <=>  tan gamma = 2w / p.
// The paper's p = 132 mm, w = 66 mm gives gamma = atan(1) = 45 deg; p = 110 mm,
// w = 66 mm gives atan(1.2) = 50.19 deg; p = 200 mm, w = 66 mm gives
// atan(0.66) = 33.42 deg. I in front of II would need p = -2w cot gamma: never, for
// gamma in (0, 90) deg. At gamma -> 0 both points Q run off to infinity (both free
// motions become the sideways translation): the omni chain, singular too, which is
// why the search stays inside the open interval. The tests check the search against
// this formula.

/// Roller angles (deg, strictly between 0 and 90) at which the chain of layouts
/// `types` loses rank: a scan at 0.25 deg for the interior local minima of the
/// balanced smallest singular value, each refined by a golden-section search and
/// kept where it vanishes.
pub(super) fn singular_roller_angles(
    types: &[ModuleType],
    p: f64,
    w: f64,
) -> Result<Vec<f64>, String> {
    let ratio =
        |gamma: f64| roller_chain(types, p, w, gamma).map_or(f64::INFINITY, |c| balanced_ratio(&c));
    let step = 0.25;
    let grid: Vec<(f64, f64)> = (2..=358)
        .map(|i| {
            let gamma = step * f64::from(i);
            (gamma, ratio(gamma))
        })
        .collect();
    let roots: Vec<f64> = grid
        .windows(3)
        .filter(|w3| w3[1].1 <= w3[0].1 && w3[1].1 < w3[2].1)
        .map(|w3| golden_min(ratio, w3[0].0, w3[2].0))
        .filter(|gamma| ratio(*gamma) < 1e-6)
        .collect();
    if roots.is_empty() {
        return Err(
            "this chain keeps rank 3 at every roller angle between 0 and 90 deg".to_owned(),
        );
    }
    Ok(roots)
}

/// Whether `module` is a two-wheel omni module: two driven wheels, both Swedish with
/// their rollers at 0 deg (castors allowed); if not, why not.
fn omni_module(name: &str, d: &Design) -> Result<(), String> {
    let driven: Vec<&WheelSpec> = d.driven().collect();
    if driven.iter().any(|w| w.kind() == WheelKind::Fixed) {
        return Err(format!(
            "{name} has fixed wheels: a fixed wheel cannot slip along its axle, and that sliding constraint forbids a direction of motion whatever the others do; use omni wheels only"
        ));
    }
    if let Some(w) = driven.iter().find(|w| w.gamma().abs() > 1e-9) {
        return Err(format!(
            "{name}'s rollers are at {} deg: those are Mecanum wheels, not omni wheels (rollers at 0 deg)",
            short_number(w.gamma().to_degrees())
        ));
    }
    if driven.len() != 2 {
        return Err(format!(
            "{name} has {} driven wheels: this exercise couples two-wheel omni modules",
            driven.len()
        ));
    }
    Ok(())
}

/// A holonomic chain of `modules` two-wheel omni modules of those `offered`, `plain`
/// of them `omni`.
fn omni_holonomic(
    exercise: &Exercise,
    modules: usize,
    plain: Option<usize>,
    offered: &[String],
    answer: &Answer,
) -> Result<(), String> {
    let Answer::Chain(names) = answer else {
        return Err("the answer must be a chain of module names, front first".to_owned());
    };
    let g = Geometry::default();
    if names.len() == 1 {
        let lone = kinds(exercise, names, &g)?;
        let c = Chain::new(lone, g).map_err(|e| e.to_string())?;
        return Err(if Kinematics::new(c).mobility().holonomic() {
            format!(
                "{} is holonomic on its own: this exercise is about coupling two-wheel omni modules, none of which is; give {modules} of them",
                names[0]
            )
        } else {
            format!(
                "one module is not a coupling: a lone two-wheel module drives only two directions; give {modules} modules"
            )
        });
    }
    if names.len() != modules {
        return Err(format!("give {modules} modules, not {}", names.len()));
    }
    let kinds = kinds(exercise, names, &g)?;
    for (name, k) in names.iter().zip(&kinds) {
        omni_module(name, &k.design(&g))?;
    }
    if let Some(k) = kinds
        .iter()
        .find(|k| !offered.is_empty() && !offered.iter().any(|o| o == k.name()))
    {
        return Err(format!(
            "{} is not offered in this exercise: use {}",
            k.name(),
            offered.join(", ")
        ));
    }
    let plain_count = kinds.iter().filter(|k| k.name() == "omni").count();
    let c = Chain::new(kinds, g).map_err(|e| e.to_string())?;
    let kin = Kinematics::new(c);
    let m = kin.mobility();
    if m.holonomic() {
        return match plain {
            Some(want) if plain_count != want => Err(format!(
                "use exactly {want} of the omni module (omni wheels on the axle), not {plain_count}"
            )),
            _ => Ok(()),
        };
    }
    let wheels = kin.chain().wheels();
    let first = wheels
        .first()
        .map_or(DVec2::X, crate::Wheel::drive_direction);
    let parallel = wheels
        .iter()
        .all(|w| first.perp_dot(w.drive_direction()).abs() < 1e-9);
    let n = wheels.len();
    Err(if parallel && first.y.abs() < 1e-9 {
        format!(
            "all {n} wheels drive along x: nothing drives vy, J's vy column is zero and its rank is {}",
            m.rank
        )
    } else if parallel && first.x.abs() < 1e-9 {
        format!(
            "all {n} wheels drive along y: nothing drives vx, J's vx column is zero and its rank is {}",
            m.rank
        )
    } else if parallel {
        format!(
            "all {n} wheels drive in one direction: nothing drives the motion across it (rank {})",
            m.rank
        )
    } else {
        format!(
            "that chain has rank {}: its wheels cannot drive every twist; the modules leave the same motion undriven",
            m.rank
        )
    })
}

/// Runs a question's routine on the exercise's floor: the pose the encoders give
/// (dead reckoning of their increments) and where the robot truly is (mm, world).
pub fn odometry(
    exercise: &Exercise,
    routine: &[serde_json::Value],
) -> Result<(DVec2, DVec2), String> {
    let scenario: Scenario = exercise
        .scenario(&super::Attempt {
            routine: routine.to_vec(),
            ..super::Attempt::default()
        })
        .map_err(|e| e.to_string())?;
    let kin = Kinematics::new(scenario.chain.clone());
    let mut runner = Runner::new(&scenario, scenario.floor.model).map_err(|e| e.to_string())?;
    let read = |r: &Runner| r.floor().encoders(0);
    let mut last = read(&runner);
    let mut pose = scenario.start_pose;
    while runner.advance() {
        let now = read(&runner);
        let delta: Vec<f64> = now.iter().zip(&last).map(|(a, b)| a - b).collect();
        last = now;
        let step = kin.forward(&delta).map_err(|e| e.to_string())?.twist;
        pose = crate::Integrator::Exact.step(pose, step, 1.0);
    }
    let truth = runner.sample().pose;
    Ok((pose.position(), truth.position()))
}

/// Siegwart's degree of mobility as the kinematic model treats the chain: 3 less the
/// rank of its sliding constraints, the fixed wheels' sliding rows and the rows of
/// the closure the model adds where the wheels leave a motion undetermined (a lone
/// Mecanum module: no lateral slip at R; a chain of Mecanum modules needs none).
/// With the number of those rows.
fn degree_of_mobility(kin: &Kinematics) -> (usize, usize) {
    let j = kin.jacobian();
    let mut rows = j.sliding().to_vec();
    rows.extend(kin.closure().iter().map(|c| match c {
        Closure::NoLateralSlip => DVec3::Y,
        Closure::NoTurn => DVec3::Z,
        Closure::NoForward => DVec3::X,
    }));
    let rank = crate::jacobian::balanced_rank(&rows, j.balance_length());
    (3 - rank.min(3), rows.len())
}
