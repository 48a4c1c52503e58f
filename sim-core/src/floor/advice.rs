//! What to do when a dock is refused for a sideways offset: a robot that can strafe
//! strafes; a lone module, which cannot, backs up, turns towards the socket's axis,
//! drives onto it, turns back and drives in.
//!
//! The turn-drive-turn is worked out in the socket's frame (x forward along the front
//! robot, the socket at the origin). The lone module turns on the spot about its axle.
//! Backing up `b` along its heading `h`, turning to `psi`, driving `d` and turning to 0
//! puts its axle at `a0 - b (cos h, sin h) + d (cos psi, sin psi)`; the tip is on the
//! axis when that point's y is 0, and `s` behind the socket when its x is `-s - p/2`.
//! Each turn happens clear of the front robot's body.

use glam::DVec2;

use super::docking::Capture;
use super::manoeuvre::Manoeuvre;

/// How far off the socket's axis the lone module heads while it drives across (deg):
/// the slant that crosses its offset over `CROSSING_RUN` mm, within these bounds, so a
/// small offset needs little backing up and a large one no very long drive.
const CROSSING: (f64, f64) = (15.0, 45.0);
const CROSSING_RUN: f64 = 150.0;
/// Where the last turn leaves the male tip: this far behind the socket (mm).
const DRIVE_IN: f64 = 30.0;
/// Room kept between the bodies while the module turns on the spot (mm).
const CLEAR: f64 = 5.0;

/// A module's body as the manoeuvre needs it: half a pitch to each connector and the
/// body's half length and width (mm).
#[derive(Clone, Copy, Debug)]
pub(super) struct Body {
    pub half_pitch: f64,
    pub half_length: f64,
    pub half_width: f64,
}

impl Body {
    /// How far ahead of its axle the body reaches while turned `phi` from the axis.
    fn reach(self, phi: f64) -> f64 {
        let phi = phi.abs().min(std::f64::consts::FRAC_PI_2);
        self.half_length * phi.cos() + self.half_width * phi.sin()
    }
}

/// The turn-drive-turn that puts a lone module's male tip on the socket's axis.
pub(super) fn turn_drive_turn(c: &Capture, body: Body) -> Manoeuvre {
    let half = body.half_pitch;
    let h = c.heading.to_radians();
    let a0 = DVec2::new(-c.gap, c.lateral) - half * DVec2::from_angle(h);
    // The front robot's body begins this far behind the socket (negative: ahead of it).
    let face = half - body.half_length;
    let plan = |psi: f64| {
        let drive_for = |back: f64| (back * h.sin() - a0.y) / psi.sin();
        let tip_behind = |back: f64| -(a0.x - back * h.cos() + drive_for(back) * psi.cos()) - half;
        // s is linear in the backing: solve for the least drive-in, then respect the turns' room.
        let (s0, s1) = (tip_behind(0.0), tip_behind(1.0));
        let slope = s1 - s0;
        let least_in = DRIVE_IN.max(body.reach(psi) - 2.0 * half + body.half_length + CLEAR);
        let for_drive_in = if slope > 0.0 {
            (least_in - s0) / slope
        } else {
            0.0
        };
        let turn_room = a0.x + body.reach(h.abs().max(psi.abs())) - face + CLEAR;
        let back = for_drive_in.max(turn_room / h.cos()).max(0.0);
        (back, drive_for(back), tip_behind(back))
    };
    let toward = if a0.y > 0.0 { -1.0 } else { 1.0 };
    let slant = (a0.y.abs() / CROSSING_RUN)
        .atan()
        .clamp(CROSSING.0.to_radians(), CROSSING.1.to_radians());
    let mut psi = toward * slant;
    let (mut back, mut drive, mut drive_in) = plan(psi);
    if drive < 0.0 {
        // Backing up along its slant already carries it past the axis: cross the other way.
        psi = -psi;
        (back, drive, drive_in) = plan(psi);
    }
    Manoeuvre::TurnDriveTurn {
        back,
        turn: (psi - h).to_degrees(),
        drive,
        turn_back: -psi.to_degrees(),
        drive_in: drive_in.max(0.0),
    }
}
