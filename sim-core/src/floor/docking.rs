//! The docking mechanism: when a module may couple to another (capture), and the
//! stages a coupling goes through (centring, latching, locked, unlatching, separating).

use glam::DVec2;
use serde::Serialize;

use super::manoeuvre::{Manoeuvre, advice};
use super::params::DockingParams;
use crate::twist::Pose;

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
    /// The headings differ too much.
    #[error("heading differs by {got:.1} deg; at most {max} deg")]
    Heading {
        /// The difference (deg).
        got: f64,
        /// The tolerance (deg).
        max: f64,
    },
    /// The connectors are too far apart sideways. A dock request on the floor adds what
    /// manoeuvre fixes it ([`Floor::lateral_manoeuvre`](super::Floor::lateral_manoeuvre)).
    #[error(
        "the connectors are {got:.1} mm apart sideways; at most {max} mm{}",
        advice(.fix.as_ref())
    )]
    Lateral {
        /// The offset (mm).
        got: f64,
        /// The tolerance (mm).
        max: f64,
        /// What brings the male tip onto the socket's axis, where known.
        fix: Option<Manoeuvre>,
    },
    /// The connectors are too far apart along the axis.
    #[error("the connectors are {got:.1} mm apart; at most {max} mm")]
    Gap {
        /// The gap (mm).
        got: f64,
        /// The tolerance (mm).
        max: f64,
    },
    #[error(
        "the rear module is behind the socket's seat by {got:.1} mm: back off and approach again"
    )]
    /// The rear module is pushed past the socket's seat.
    Overlap {
        /// How far past (mm).
        got: f64,
    },
    /// The connectors close too fast.
    #[error("closing at {got:.0} mm/s; at most {max} mm/s")]
    Speed {
        /// The closing speed (mm/s).
        got: f64,
        /// The tolerance (mm/s).
        max: f64,
    },
    /// No module has this number.
    #[error("there is no module {0}")]
    NoModule(usize),
    /// A robot cannot dock to itself.
    #[error("both modules are in the same robot")]
    SameRobot,
    /// A connector of this module is being coupled or uncoupled.
    #[error("module {0} is busy docking or undocking")]
    Busy(usize),
    /// The joined chain would be too long.
    #[error("the joined chain would have {got} modules; at most {max}")]
    TooLong {
        /// Its module count.
        got: usize,
        /// `MAX_MODULES`.
        max: usize,
    },
    /// An undock between modules that are not locked together.
    #[error("modules {front} and {rear} are not docked to each other")]
    NotDocked {
        /// The module undocked after.
        front: usize,
        /// The module behind it.
        rear: usize,
    },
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
            fix: None,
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
/// module, the front's socket `socket` mm along its x axis (negative: behind its
/// origin) and the rear's tip `tip` mm along its own.
#[must_use]
pub fn measure(
    front: Pose,
    front_tip_velocity: DVec2,
    rear: Pose,
    rear_tip_velocity: DVec2,
    (socket, tip): (f64, f64),
) -> Capture {
    let socket = front.transform_point(DVec2::new(socket, 0.0));
    let tip = rear.transform_point(DVec2::new(tip, 0.0));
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
    /// The module whose female (rear) connector takes part.
    pub front: usize,
    /// The module whose male (front) connector takes part.
    pub rear: usize,
    /// How far the coupling has got.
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
        let c = measure(front, DVec2::ZERO, rear, DVec2::ZERO, (-p, p));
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
