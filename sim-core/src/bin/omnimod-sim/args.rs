//! What the flags' text means: chains, robot files, lists of numbers, the geometry,
//! the motor limit. Each refusal names its flag and quotes the text through `echo`.

use std::path::Path;

use omnimod_sim::design::{GALLERY, RobotFile, kind_named};
use omnimod_sim::{Chain, Geometry, Model, MotorLimit, Twist};

pub use crate::cli::echo;
use crate::cli::{ChainArgs, GeometryArgs};

/// A path as messages show it.
pub fn shown(path: &Path) -> String {
    echo(&path.display().to_string())
}

/// A finite number given to `--name`.
pub fn number(name: &str, raw: &str) -> Result<f64, String> {
    let v: f64 = raw
        .trim()
        .parse()
        .map_err(|_| format!("--{name}: '{}' is not a number", echo(raw.trim())))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("--{name}: {v} is not a finite number"))
    }
}

/// A number as a message quotes it: e-notation past a million, so 1e300 is not 301 digits.
pub fn readable(v: f64) -> String {
    if v.abs() >= 1e6 {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// A finite number, if `--name` is given.
pub fn optional_number(name: &str, raw: Option<&str>) -> Result<Option<f64>, String> {
    raw.map(|v| number(name, v)).transpose()
}

/// A comma-separated list of finite numbers given to `--name`.
pub fn numbers(name: &str, raw: &str) -> Result<Vec<f64>, String> {
    raw.split(',').map(|v| number(name, v)).collect()
}

/// The geometry: `base`, overridden by `--r`, `--w`, `--p`.
pub fn geometry(flags: &GeometryArgs, base: Geometry) -> Result<Geometry, String> {
    let g = Geometry {
        r: optional_number("r", flags.r.as_deref())?.unwrap_or(base.r),
        w: optional_number("w", flags.w.as_deref())?.unwrap_or(base.w),
        p: optional_number("p", flags.p.as_deref())?.unwrap_or(base.p),
    };
    g.validate().map_err(|e| e.to_string())?;
    Ok(g)
}

/// Whether any of `--r`, `--w`, `--p` is given.
pub fn geometry_given(flags: &GeometryArgs) -> bool {
    flags.r.is_some() || flags.w.is_some() || flags.p.is_some()
}

/// The robot `--chain` or `--robot` names, with the geometry flags.
pub fn chain(flags: &ChainArgs) -> Result<Chain, String> {
    match (&flags.chain, &flags.robot) {
        (Some(names), None) => named_chain(names, &flags.geometry),
        (None, Some(path)) => {
            if geometry_given(&flags.geometry) {
                return Err(GEOMETRY_WITH_ROBOT.to_owned());
            }
            robot(path)
        }
        // clap takes exactly one of the two.
        _ => Err("give --chain TYPES or --robot FILE, not both".to_owned()),
    }
}

/// Why `--r`, `--w`, `--p` do not go with `--robot`.
pub const GEOMETRY_WITH_ROBOT: &str =
    "--r, --w and --p size the paper's modules; a robot file gives its own lengths";

/// `--chain I,II,omni,...` at the geometry the flags give.
fn named_chain(names: &str, flags: &GeometryArgs) -> Result<Chain, String> {
    let g = geometry(flags, Geometry::default())?;
    let kinds = names
        .split(',')
        .map(|t| {
            kind_named(t.trim(), &[], &g).ok_or_else(|| {
                format!(
                    "--chain: unknown module type '{}' (use I, II or a design of the gallery: {})",
                    echo(t.trim()),
                    GALLERY[2..].join(", ")
                )
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    Chain::new(kinds, g).map_err(|e| format!("--chain: {e}"))
}

/// `--robot FILE`: the robot file's wheels as a lone module, its origin at R.
pub fn robot(path: &Path) -> Result<Chain, String> {
    let refuse = |e: String| format!("--robot {}: {e}", shown(path));
    let text = omnimod_sim::files::read_capped(path).map_err(|e| refuse(e.to_string()))?;
    let file = RobotFile::parse(&text).map_err(refuse)?;
    Chain::of_design(file.design("robot")).map_err(|e| refuse(e.to_string()))
}

/// `--twist VX,VY,OMEGA`.
pub fn twist(raw: &str) -> Result<Twist, String> {
    match numbers("twist", raw)?.as_slice() {
        [vx, vy, omega] => Ok(Twist::new(*vx, *vy, *omega)),
        other => Err(format!(
            "--twist needs 3 numbers VX,VY,OMEGA, got {}",
            other.len()
        )),
    }
}

/// `--max-rpm R` as an enforced limit, if given.
pub fn max_rpm(raw: Option<&str>) -> Result<Option<MotorLimit>, String> {
    optional_number("max-rpm", raw)?
        .map(|rpm| MotorLimit::new(rpm, true).map_err(|e| format!("--max-rpm: {e}")))
        .transpose()
}

/// `--model NAME`: kinematic, contact or multibody.
pub fn model(raw: &str) -> Result<Model, String> {
    Model::parse(raw.trim()).ok_or_else(|| {
        format!(
            "--model: unknown model '{}' (kinematic, contact or multibody)",
            echo(raw.trim())
        )
    })
}
