//! Routines: what the robot is told to do, segment by segment, and the paper's four.

use serde::{Deserialize, Serialize};

use crate::chain::Chain;
use crate::twist::Twist;

/// What the robot is told during one segment: a body twist, or each wheel's speed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Command {
    /// Robot-frame twist (mm/s, mm/s, rad/s); the wheels get `J xi`.
    Twist(Twist),
    /// Wheel speeds (rad/s) in the Jacobian's order; the body follows the least-squares twist.
    Wheels(Vec<f64>),
}

/// A command held for a duration (s).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    /// What the robot is told for the segment.
    pub command: Command,
    /// How long the segment lasts (s).
    pub duration: f64,
}

/// The paper's segment length is not given; 5 s per segment shows each motion clearly.
pub const PAPER_SEGMENT_S: f64 = 5.0;

/// The four simulation scenarios of the paper's section IV.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Preset {
    /// The paper's routine 1.
    #[serde(rename = "paper-1")]
    Paper1,
    /// The paper's routine 2.
    #[serde(rename = "paper-2")]
    Paper2,
    /// The paper's routine 3.
    #[serde(rename = "paper-3")]
    Paper3,
    /// The paper's routine 4.
    #[serde(rename = "paper-4")]
    Paper4,
}

impl Preset {
    /// The four presets, in order.
    pub const ALL: [Self; 4] = [Self::Paper1, Self::Paper2, Self::Paper3, Self::Paper4];

    /// The preset's name (`paper-1` to `paper-4`).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Paper1 => "paper-1",
            Self::Paper2 => "paper-2",
            Self::Paper3 => "paper-3",
            Self::Paper4 => "paper-4",
        }
    }

    /// The preset a name (`paper-1` to `paper-4`) means.
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.name() == s)
    }

    /// Number of modules: scenario k of the paper uses k modules.
    #[must_use]
    pub fn modules(self) -> usize {
        match self {
            Self::Paper1 => 1,
            Self::Paper2 => 2,
            Self::Paper3 => 3,
            Self::Paper4 => 4,
        }
    }

    /// The paper's chain: type I in front, type II behind, default geometry.
    #[must_use]
    pub fn chain(self) -> Chain {
        Chain::paper(self.modules())
    }

    /// The routine's twists (robot frame), as printed in section IV.
    #[must_use]
    pub fn twists(self) -> [Twist; 4] {
        let t = Twist::new;
        match self {
            Self::Paper1 => [
                t(80.0, 0.0, 0.3),
                t(80.0, 0.0, 0.0),
                t(0.0, 0.0, -0.3),
                t(-80.0, 0.0, 0.0),
            ],
            Self::Paper2 => [
                t(0.0, 120.0, -0.45),
                t(120.0, 60.0, 0.0),
                t(0.0, 120.0, 0.0),
                t(0.0, 0.0, 0.45),
            ],
            Self::Paper3 => [
                t(0.0, 0.0, -0.45),
                t(0.0, 120.0, 0.0),
                t(120.0, 15.0, 0.45),
                t(120.0, 0.0, 0.0),
            ],
            Self::Paper4 => [
                t(0.0, 120.0, 0.0),
                t(120.0, 0.0, 0.0),
                t(0.0, 0.0, -0.45),
                t(120.0, 15.0, -0.45),
            ],
        }
    }

    /// The routine with `segment_s` seconds per segment.
    #[must_use]
    pub fn routine(self, segment_s: f64) -> Vec<Segment> {
        self.twists()
            .into_iter()
            .map(|twist| Segment {
                command: Command::Twist(twist),
                duration: segment_s,
            })
            .collect()
    }
}
