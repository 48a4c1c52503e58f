//! The robot file of `omnimod-sim jacobian --robot FILE`: a list of wheels in the
//! robot frame, read as one design whose origin is the robot's reference point R.

use serde::{Deserialize, Serialize};

use super::gallery::WHEEL_HALF_WIDTH;
use super::validate::{REACH, check_wheels};
use super::{Body, Connectors, Design, DesignError, WheelSpec};
use crate::limits;
use crate::text::one_line;

/// The robot file's format version.
pub const ROBOT_FILE_VERSION: u32 = 1;

/// `{"version": 1, "wheels": [...]}`: wheels in the paper's conventions, in J's order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotFile {
    /// [`ROBOT_FILE_VERSION`].
    pub version: u32,
    /// The wheels, in the robot frame R (mm, rad).
    pub wheels: Vec<WheelSpec>,
}

impl RobotFile {
    /// Reads and checks a robot file; the one-line message names the field that is
    /// wrong (`wheels[1].gamma: ...`, `wheels[0]: missing field ...`, `file: ...`).
    pub fn parse(text: &str) -> Result<Self, String> {
        if text.len() > limits::FILE_BYTES {
            return Err(format!(
                "file: has more than {} bytes, the most a robot file may have",
                limits::FILE_BYTES
            ));
        }
        // The version first: a newer file may have fields this build does not know,
        // and "this build reads version 1" is the message that helps.
        #[derive(Deserialize)]
        struct VersionOnly {
            version: u32,
        }
        let version = |v: u32| {
            format!(
                "version: this build reads robot files of version {ROBOT_FILE_VERSION}, got {v}"
            )
        };
        if let Ok(VersionOnly { version: v }) = serde_json::from_str(text)
            && v != ROBOT_FILE_VERSION
        {
            return Err(version(v));
        }
        // serde would also read a struct from an array, field by position.
        if !matches!(text.trim_start().chars().next(), Some('{') | None) {
            return Err("file: must be a JSON object, {...}".to_owned());
        }
        let mut de = serde_json::Deserializer::from_str(text);
        let syntax = |path: String, message: String| {
            // "?" is serde_path_to_error's unknown place: a file cut short ends there.
            let path = match path.trim() {
                "" | "." | "?" => "file".to_owned(),
                p => one_line(p),
            };
            format!("{path}: {}", one_line(&message))
        };
        let file: Self = serde_path_to_error::deserialize(&mut de).map_err(|e| {
            let path = e.path().to_string();
            let path = wrong_type_in(text, &path).unwrap_or(path);
            syntax(path, e.into_inner().to_string())
        })?;
        de.end().map_err(|e| syntax(String::new(), e.to_string()))?;
        if file.version != ROBOT_FILE_VERSION {
            return Err(version(file.version));
        }
        check_wheels(&file.wheels).map_err(|e: DesignError| e.to_string())?;
        Ok(file)
    }

    /// The robot as a module design: its body spans its wheels, its connectors are
    /// at the body's ends.
    #[must_use]
    pub fn design(&self, name: &str) -> Design {
        let reach = |f: fn(&WheelSpec) -> f64| {
            self.wheels
                .iter()
                .map(|w| f(w).abs() + w.radius())
                .fold(1.0, f64::max)
        };
        // Within what a design admits: a huge wheel's body stops at the reach.
        let half_length = reach(|w| w.position().x).min(REACH);
        let half_width = self
            .wheels
            .iter()
            .map(|w| w.position().y.abs() + WHEEL_HALF_WIDTH)
            .fold(1.0, f64::max)
            .min(REACH);
        Design {
            name: name.to_owned(),
            wheels: self.wheels.clone(),
            body: Body {
                length: 2.0 * half_length,
                width: 2.0 * half_width,
                mass: Body::default().mass,
            },
            connectors: Connectors {
                front: half_length,
                rear: -half_length,
            },
        }
    }
}

/// Where in `wheels[i]` a value has the wrong type: serde reads a wheel whole (its
/// `kind` first), so its error stops at the wheel; this finds the field.
fn wrong_type_in(text: &str, path: &str) -> Option<String> {
    let i: usize = path
        .strip_prefix("wheels[")?
        .strip_suffix(']')?
        .parse()
        .ok()?;
    let value: serde_json::Value = serde_json::from_str(text).ok()?;
    let wheel = value.get("wheels")?.get(i)?.as_object()?;
    let wrong = |key: &str, v: &serde_json::Value| match key {
        "x" | "y" | "beta" | "gamma" | "radius" => !v.is_number(),
        "rollers" => v.as_u64().and_then(|n| u32::try_from(n).ok()).is_none(),
        _ => false,
    };
    let key = ["x", "y", "beta", "gamma", "radius", "rollers"]
        .into_iter()
        .find(|k| wheel.get(*k).is_some_and(|v| wrong(k, v)))?;
    Some(format!("{path}.{key}"))
}
