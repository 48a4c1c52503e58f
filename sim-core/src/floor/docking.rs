//! The docking mechanism: when a module may couple to another (capture), and the
//! stages a coupling goes through (centring, latching, locked, unlatching, separating).

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::contact::{ParamError, check_fields};
use crate::twist::Pose;

/// Capture tolerances of the pin-hole connector and the mechanism's timing.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DockingParams {
    /// Most heading difference between the two modules (deg).
    pub heading: f64,
    /// Most sideways offset of the male tip from the female axis (mm): the lead-in cone's reach.
    pub lateral: f64,
    /// Most distance between the connectors (mm): the male must be in the cone's mouth.
    pub gap: f64,
    /// Fastest closing speed the connectors take without bouncing off (mm/s).
    pub approach_speed: f64,
    /// Servo speed of the latch arm (deg/s).
    pub servo_speed: f64,
    /// Arm angle past which the pin is in the locking holes (deg).
    pub engage: f64,
    /// Time the lead-in cone takes to centre the modules (s).
    pub centring_time: f64,
    /// How far and how fast the rear part backs away after unlatching (mm, mm/s).
    pub separation: f64,
    pub separation_speed: f64,
}

impl Default for DockingParams {
    /// The paper gives the 53 deg travel and the pin-hole principle; the tolerances
    /// are those of a 7.5 mm lead-in cone on a 15.5 mm male connector, the servo a hobby servo's.
    fn default() -> Self {
        Self {
            heading: 5.0,
            lateral: 6.0,
            gap: 12.0,
            approach_speed: 100.0,
            servo_speed: 60.0,
            engage: 35.0,
            centring_time: 0.25,
            separation: 60.0,
            separation_speed: 50.0,
        }
    }
}

impl DockingParams {
    /// Checks every field, naming the first outside its range.
    pub fn validate(&self) -> Result<(), ParamError> {
        let fields = [
            ("heading", self.heading, 0.1, 45.0, "deg"),
            ("lateral", self.lateral, 0.1, 50.0, "mm"),
            ("gap", self.gap, 0.5, 200.0, "mm"),
            ("approach_speed", self.approach_speed, 1.0, 2000.0, "mm/s"),
            ("servo_speed", self.servo_speed, 1.0, 2000.0, "deg/s"),
            ("engage", self.engage, 1.0, 52.0, "deg"),
            ("centring_time", self.centring_time, 0.0, 5.0, "s"),
            ("separation", self.separation, 0.0, 500.0, "mm"),
            (
                "separation_speed",
                self.separation_speed,
                1.0,
                500.0,
                "mm/s",
            ),
        ];
        check_fields(&fields)
    }
}

/// Where the rear module's male tip stands relative to the front module's female socket.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Capture {
    /// Rear heading minus front heading, wrapped to +-180 (deg).
    pub heading: f64,
    /// Sideways offset of the male tip from the socket's axis (mm, left positive).
    pub lateral: f64,
    /// Distance still to go along the axis (mm, negative when pushed past the seat).
    pub gap: f64,
    /// Speed at which the connectors close (mm/s, positive when approaching).
    pub closing_speed: f64,
}

/// Why a docking or undocking request was refused. Each message names the measure and its limit.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DockRefusal {
    #[error("heading differs by {got:.1} deg; at most {max} deg")]
    Heading { got: f64, max: f64 },
    #[error("the connectors are {got:.1} mm apart sideways; at most {max} mm")]
    Lateral { got: f64, max: f64 },
    #[error("the connectors are {got:.1} mm apart; at most {max} mm")]
    Gap { got: f64, max: f64 },
    #[error(
        "the rear module is behind the socket's seat by {got:.1} mm: back off and approach again"
    )]
    Overlap { got: f64 },
    #[error("closing at {got:.0} mm/s; at most {max} mm/s")]
    Speed { got: f64, max: f64 },
    #[error("there is no module {0}")]
    NoModule(usize),
    #[error("both modules are in the same robot")]
    SameRobot,
    #[error("module {0} is busy docking or undocking")]
    Busy(usize),
    #[error("the joined chain would have {got} modules; at most {max}")]
    TooLong { got: usize, max: usize },
    #[error("modules {front} and {rear} are not docked to each other")]
    NotDocked { front: usize, rear: usize },
}

/// Checks a capture against the tolerances; the first measure outside them is named.
pub fn check(c: &Capture, p: &DockingParams) -> Result<(), DockRefusal> {
    if c.heading.abs() > p.heading {
        return Err(DockRefusal::Heading {
            got: c.heading.abs(),
            max: p.heading,
        });
    }
    if c.lateral.abs() > p.lateral {
        return Err(DockRefusal::Lateral {
            got: c.lateral.abs(),
            max: p.lateral,
        });
    }
    if c.gap > p.gap {
        return Err(DockRefusal::Gap {
            got: c.gap,
            max: p.gap,
        });
    }
    if c.gap < -p.gap {
        return Err(DockRefusal::Overlap { got: -c.gap });
    }
    if c.closing_speed > p.approach_speed {
        return Err(DockRefusal::Speed {
            got: c.closing_speed,
            max: p.approach_speed,
        });
    }
    Ok(())
}

/// The capture of a rear module (pose, world velocity of its male tip) behind a front
/// module, with connectors `half_pitch` mm from each axle.
#[must_use]
pub fn measure(
    front: Pose,
    front_tip_velocity: DVec2,
    rear: Pose,
    rear_tip_velocity: DVec2,
    half_pitch: f64,
) -> Capture {
    let socket = front.transform_point(DVec2::new(-half_pitch, 0.0));
    let tip = rear.transform_point(DVec2::new(half_pitch, 0.0));
    let to_front = DVec2::from_angle(-front.theta);
    let offset = to_front.rotate(tip - socket);
    let closing = to_front.rotate(rear_tip_velocity - front_tip_velocity).x;
    let dh = (rear.theta - front.theta + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
        - std::f64::consts::PI;
    Capture {
        heading: dh.to_degrees(),
        lateral: offset.y,
        gap: -offset.x,
        closing_speed: closing,
    }
}

/// The stage a coupling is in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Stage {
    /// The lead-in cone pulls the modules into line.
    Centring,
    /// The latch arms turn; the pin has not reached the locking holes yet.
    Latching,
    /// The pin is in the locking holes: the two are one robot.
    Locked,
    /// The arms turn back; the pin is still in the holes.
    Unlatching,
    /// Unlocked, the rear part backs away.
    Separating,
}

impl Stage {
    /// The couplings whose connectors are joined (a spring-damper in the contact model).
    #[must_use]
    pub fn joined(self) -> bool {
        !matches!(self, Self::Separating)
    }

    /// The couplings whose pin holds the modules together as one robot.
    #[must_use]
    pub fn locked(self) -> bool {
        matches!(self, Self::Locked | Self::Unlatching)
    }
}

/// A coupling between a front module's female and a rear module's male connector.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Link {
    pub front: usize,
    pub rear: usize,
    pub stage: Stage,
    /// Time in the current stage (s).
    pub time: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_aligned_module_just_behind_is_captured() {
        let p = 66.0;
        let front = Pose::new(0.0, 0.0, 0.3);
        let rear = Pose::new(
            -2.0 * p * 0.3f64.cos() - 5.0 * 0.3f64.cos(),
            -2.0 * p * 0.3f64.sin() - 5.0 * 0.3f64.sin(),
            0.3,
        );
        let c = measure(front, DVec2::ZERO, rear, DVec2::ZERO, p);
        assert!((c.gap - 5.0).abs() < 1e-9 && c.lateral.abs() < 1e-9 && c.heading.abs() < 1e-9);
        assert_eq!(check(&c, &DockingParams::default()), Ok(()));
    }

    #[test]
    fn a_refusal_names_the_measure_and_its_limit() {
        let c = Capture {
            heading: -9.3,
            lateral: 0.0,
            gap: 1.0,
            closing_speed: 0.0,
        };
        let Err(e) = check(&c, &DockingParams::default()) else {
            panic!("accepted");
        };
        assert_eq!(e.to_string(), "heading differs by 9.3 deg; at most 5 deg");
    }
}
