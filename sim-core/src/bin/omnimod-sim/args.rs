//! What the flags' text means: chains, lists of numbers, the geometry, the motor
//! limit. Each refusal names its flag and quotes the text through `echo`.

use std::path::Path;

use omnimod_sim::{Chain, Geometry, ModuleType, MotorLimit, Twist};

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

/// `--chain I,II,...` with the geometry flags.
pub fn chain(flags: &ChainArgs) -> Result<Chain, String> {
    let types = flags
        .chain
        .split(',')
        .map(|t| {
            ModuleType::parse(t).ok_or_else(|| {
                format!(
                    "--chain: unknown module type '{}' (use I or II)",
                    echo(t.trim())
                )
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    Chain::new(types, geometry(&flags.geometry, Geometry::default())?)
        .map_err(|e| format!("--chain: {e}"))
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
