//! A manoeuvre that brings a refused rear robot's male tip onto the socket's axis, as
//! the refusal's message says it (`advice` works the numbers out).

use serde::Serialize;

/// A manoeuvre that brings the rear robot's male tip onto the socket's axis.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Manoeuvre {
    /// A robot that can strafe moves sideways (mm, positive to its left), then drives in.
    Strafe {
        /// How far to its left (negative: right).
        left: f64,
    },
    /// A robot that cannot strafe (a lone module) turns, drives and turns back.
    TurnDriveTurn {
        /// How far to back up first (mm).
        back: f64,
        /// The first turn (deg, positive to the left), towards the socket's axis.
        turn: f64,
        /// How far to drive across (mm).
        drive: f64,
        /// The turn back into line with the socket (deg, positive to the left).
        turn_back: f64,
        /// How far to drive in at the end (mm).
        drive_in: f64,
    },
}

fn side(deg: f64) -> &'static str {
    if deg >= 0.0 { "left" } else { "right" }
}

/// Rounded as a student would read a ruler: to 5 mm.
fn mm(x: f64) -> f64 {
    (x / 5.0).round() * 5.0
}

impl std::fmt::Display for Manoeuvre {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Self::Strafe { left } => write!(
                f,
                "strafe {:.1} mm {}, then drive in",
                left.abs(),
                side(left)
            ),
            Self::TurnDriveTurn {
                back,
                turn,
                drive,
                turn_back,
                drive_in,
            } => {
                f.write_str("a lone module cannot strafe: ")?;
                if mm(back) > 0.0 {
                    write!(f, "back up about {:.0} mm, ", mm(back))?;
                }
                write!(
                    f,
                    "turn {:.0} deg {} towards the socket's axis, drive about {:.0} mm, \
                     turn {:.0} deg {}, then drive in about {:.0} mm",
                    turn.abs().round(),
                    side(turn),
                    mm(drive),
                    turn_back.abs().round(),
                    side(turn_back),
                    mm(drive_in)
                )
            }
        }
    }
}

/// The advice a refusal for an offset adds to its message.
pub(super) fn advice(fix: Option<&Manoeuvre>) -> String {
    fix.map_or_else(String::new, |m| {
        let text = m.to_string();
        let mut chars = text.chars();
        let first = chars.next().map(|c| c.to_ascii_uppercase());
        format!(
            ". {}{}",
            first.map(String::from).unwrap_or_default(),
            chars.as_str()
        )
    })
}
