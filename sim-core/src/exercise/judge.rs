//! Questions: the model computes the right answer and says what is wrong with a
//! student's. Numbers are compared in the unit the task uses or relatively,
//! directions by angle (any scale and sign), whole numbers exactly.

use glam::{DVec2, DVec3};

use super::{Answer, Exercise, Question};
use crate::chain::Chain;
use crate::compare::{Runner, compare};
use crate::geometry::Geometry;
use crate::kinematics::Kinematics;
use crate::motor::MotorLimit;
use crate::scenario::Scenario;

/// A direction answer may be this far from the right one (deg).
pub const DIRECTION_DEG: f64 = 2.0;
/// A speed or a pitch may be this far from the right one (a fraction).
pub const RELATIVE: f64 = 0.02;

fn chain(types: &[crate::ModuleType]) -> Result<Chain, String> {
    Chain::with_types(types).map_err(|e| e.to_string())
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
            let want = Kinematics::new(chain(types)?).mobility().rank;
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
            let want = chain(&[*module])?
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
            let kin = Kinematics::new(chain(types)?);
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
            let kin = Kinematics::new(chain(types)?);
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
            let Answer::Chain(types) = answer else {
                return Err("the answer must be a chain of module types".to_owned());
            };
            if types.len() != *modules {
                return Err(format!("give {modules} modules, not {}", types.len()));
            }
            let m = Kinematics::new(chain(types)?).mobility();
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
            let kin = Kinematics::new(chain(types)?);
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
                Ok(compare(&s, |_, _| {})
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
            let want = top_speed(&chain(types)?, *direction_deg, *max_rpm)?;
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
            let want = 3 - sliding_rank(&chain(types)?);
            let got = number(answer)?;
            if got.fract() != 0.0 {
                return Err(format!("a degree of mobility is a whole number, not {got}"));
            }
            if (got - want as f64).abs() < 0.5 {
                Ok(())
            } else if (got - Kinematics::new(chain(types)?).mobility().rank as f64).abs() < 0.5
                && want != Kinematics::new(chain(types)?).mobility().rank
            {
                Err(format!(
                    "{got} is the rank of J, what the wheels can drive; the degree of mobility counts what the sliding constraints leave free"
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
            let kin = Kinematics::new(chain(types)?);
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
            let want = singular_pitch(types, *w)?;
            let got = number(answer)?;
            if (got - want).abs() <= 0.01 * want {
                Ok(())
            } else {
                let rank = pitch_rank(types, *w, got)
                    .map_or_else(|| "no chain".to_owned(), |r| format!("rank {r}"));
                Err(format!(
                    "at p = {got} mm the chain has {rank}: the rank drops only where the rows of J become dependent"
                ))
            }
        }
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
    let r = compare(&Scenario::preset(preset, crate::PAPER_SEGMENT_S), |_, _| {})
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
fn pitch_rank(types: &[crate::ModuleType], w: f64, p: f64) -> Option<usize> {
    let g = Geometry {
        p,
        w,
        ..Geometry::default()
    };
    let c = Chain::new(types.to_vec(), g).ok()?;
    Some(Kinematics::new(c).mobility().rank)
}

/// Where the chain's smallest singular value (relative to the middle one, which
/// stays put while the largest swings with p) is least, over pitches from w/10 to
/// 10 w: a coarse scan, then a golden-section search.
fn singular_pitch(types: &[crate::ModuleType], w: f64) -> Result<f64, String> {
    let ratio = |p: f64| -> f64 {
        let g = Geometry {
            p,
            w,
            ..Geometry::default()
        };
        Chain::new(types.to_vec(), g).map_or(f64::INFINITY, |c| {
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
    let (mut a, mut b) = ((best - step).max(lo), (best + step).min(hi));
    let g = (5.0_f64.sqrt() - 1.0) / 2.0;
    for _ in 0..60 {
        let (c, d) = (b - g * (b - a), a + g * (b - a));
        if ratio(c) < ratio(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let p = (a + b) / 2.0;
    if ratio(p) > 1e-6 {
        return Err("this chain keeps rank 3 at every pitch".to_owned());
    }
    Ok(p)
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
    let read = |r: &Runner<'_>| r.floor().encoders(0);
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

/// The rank of the sliding constraints the kinematic model puts on a chain: a lone
/// module's closure (no sideways speed at the axle, the row (0, 1, 0) in R); a chain
/// of Mecanum modules has none, its rollers roll freely across every wheel.
fn sliding_rank(chain: &Chain) -> usize {
    let rows: Vec<DVec3> = if chain.is_lone() {
        vec![DVec3::new(0.0, 1.0, 0.0)]
    } else {
        Vec::new()
    };
    if rows.is_empty() {
        return 0;
    }
    let s = crate::linalg::svd(&rows).sigma;
    s.iter().filter(|v| **v > 1e-9 * s[0]).count()
}
