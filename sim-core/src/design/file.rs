//! The robot file of `omnimod-sim jacobian --robot FILE`: a list of wheels in the
//! robot frame, read as one design whose origin is the robot's reference point R.

use serde::{Deserialize, Serialize};

use super::gallery::WHEEL_HALF_WIDTH;
use super::validate::check_wheels;
use super::{Body, Connectors, Design, DesignError, WheelSpec};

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
    /// Reads and checks a robot file; the message names the field that is wrong.
    pub fn parse(text: &str) -> Result<Self, String> {
        let file: Self = serde_json::from_str(text).map_err(|e| format!("robot file: {e}"))?;
        if file.version != ROBOT_FILE_VERSION {
            return Err(format!(
                "version: this build reads robot files of version {ROBOT_FILE_VERSION}, got {}",
                file.version
            ));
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
        let half_length = reach(|w| w.position().x);
        let half_width = self
            .wheels
            .iter()
            .map(|w| w.position().y.abs() + WHEEL_HALF_WIDTH)
            .fold(1.0, f64::max);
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
