//! A module's wheels as drawn. Each driven wheel stands in its own plane, the one its
//! drive direction lies in (any `beta`), and turns about its own axle by its phase (a
//! positive phase rolls it along `drive`). A Swedish wheel carries its rollers at
//! `gamma` to that plane: an omni wheel's (`gamma = 0`) lie along its rim, their axles
//! tangent to it; a Mecanum wheel's slant across it. A fixed wheel is a plain tyre. A
//! castor is a ball in its cup.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use omnimod_sim::glam::{DQuat, DVec2, DVec3};
use omnimod_sim::{Rollers, WheelKind};

use super::{Builder, Frame};
use crate::body;
use crate::mesh::Kind;
use crate::paint::colors;
use crate::snapshot::WheelView;

/// The rollers' room across a wheel between its side plates, and around its rim before
/// a straight roller's ends sink too far into it (mm).
const ROLLER_ROOM: f64 = body::WHEEL_WIDTH - 12.0;

/// A wheel's plane: the rotation about z from the module's x to the wheel's rolling
/// direction (chosen within +-90 deg, so the paper's left and right wheels both keep
/// the frame they were always drawn in), and whether `drive` points along that
/// direction (+1) or against it (-1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct WheelPlane {
    pub angle: f64,
    pub sign: f64,
}

impl WheelPlane {
    pub(crate) fn of(drive: DVec2) -> Self {
        let a = drive.y.atan2(drive.x);
        if !a.is_finite() {
            return Self {
                angle: 0.0,
                sign: 1.0,
            };
        }
        if a > FRAC_PI_2 {
            Self {
                angle: a - PI,
                sign: -1.0,
            }
        } else if a <= -FRAC_PI_2 {
            Self {
                angle: a + PI,
                sign: -1.0,
            }
        } else {
            Self {
                angle: a,
                sign: 1.0,
            }
        }
    }

    /// The rotation from the module frame to the wheel's: x along the rolling
    /// direction, y along the axle, z up.
    pub(crate) fn rotation(self) -> DQuat {
        DQuat::from_rotation_z(self.angle)
    }

    /// The rolling direction, on the floor.
    pub(crate) fn along(self) -> DVec2 {
        DVec2::from_angle(self.angle)
    }

    /// The axle's direction, on the floor.
    pub(crate) fn axle(self) -> DVec2 {
        self.along().perp()
    }
}

/// How big a wheel is drawn, across and in its rollers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Shape {
    /// Across the wheel, side plates included (mm).
    pub width: f64,
    /// Each roller's length and radius at its middle (mm); 0 rollers for a tyre.
    pub roller_length: f64,
    pub roller_radius: f64,
    pub rollers: u32,
}

impl Shape {
    /// A wheel of `kind` with rollers at `gamma` (rad) to its plane, of `radius`, with
    /// `count` rollers of the floor's roller radius.
    pub(crate) fn of(
        kind: WheelKind,
        gamma: f64,
        radius: f64,
        count: u32,
        rollers: &Rollers,
    ) -> Self {
        let rho = rollers.radius.min(radius * 0.45);
        if kind != WheelKind::Swedish {
            return Self {
                width: body::TYRE_WIDTH,
                roller_length: 0.0,
                roller_radius: rho,
                rollers: 0,
            };
        }
        let n = count.clamp(3, 32);
        let (across, along) = (gamma.sin().abs(), gamma.cos().abs());
        // Along the rim, rollers one after the other: an omni wheel's are about as long
        // as the space between two; the more they slant, the longer they may be, up to
        // the room across the wheel and around its rim (the paper's 45 deg: 45 mm).
        let pitch = TAU * (radius - rho) / f64::from(n);
        let length = (ROLLER_ROOM / across)
            .min(ROLLER_ROOM / along)
            .min(0.9 * pitch + 2.0 * ROLLER_ROOM * across)
            .max(rho);
        // Side plates 6 mm either side of what the rollers span across.
        let width = (length * across + 12.0)
            .max(2.0 * rho + 12.0)
            .min(body::WHEEL_WIDTH);
        Self {
            width,
            roller_length: length,
            roller_radius: rho,
            rollers: n,
        }
    }
}

/// Draws a driven wheel with `count` rollers (a Swedish wheel's) or as a tyre.
pub(super) fn draw(b: &mut Builder<'_>, f: &Frame, w: &WheelView, count: u32, rollers: &Rollers) {
    let shape = Shape::of(w.kind, w.gamma, w.radius, count, rollers);
    let plane = WheelPlane::of(w.drive);
    let centre = DVec3::new(w.position.x, w.position.y, w.radius);
    // The wheel's frame in the world, turned about its axle (local y) by its phase.
    let wheel_rot = f.yaw * plane.rotation() * DQuat::from_rotation_y(plane.sign * w.phase);
    let along_y = DQuat::from_rotation_x(FRAC_PI_2);
    let axle = plane.axle().extend(0.0);
    let hub_paint = if w.over_limit {
        colors::over_limit()
    } else {
        colors::hub()
    };
    let half = shape.width / 2.0;
    if w.kind != WheelKind::Swedish {
        // A conventional tyre; the striped hub caps on both faces show it turn.
        b.push(
            Kind::Cylinder,
            f.point(centre),
            wheel_rot * along_y,
            DVec3::new(w.radius, w.radius, shape.width),
            colors::tyre(),
        );
        for side in [1.0, -1.0] {
            b.push(
                Kind::Hub,
                f.point(centre + axle * (side * (half + 0.5))),
                wheel_rot * along_y,
                DVec3::new(w.radius * 0.62, w.radius * 0.62, 1.5),
                hub_paint,
            );
        }
        return;
    }
    b.push(
        Kind::Hub,
        f.point(centre),
        wheel_rot * along_y,
        DVec3::new(w.radius * 0.5, w.radius * 0.5, shape.width - 6.0),
        hub_paint,
    );
    for side in [1.0, -1.0] {
        b.push(
            Kind::Hub,
            f.point(centre + axle * (side * (half - 1.0))),
            wheel_rot * along_y,
            DVec3::new(w.radius * 0.72, w.radius * 0.72, 2.0),
            colors::metal(),
        );
    }
    // Rollers: around the wheel, each with its axle where the ground roller's is
    // (`roller_axis`, in the wheel's own frame), turned with the wheel, and spun about
    // its own axle by the roller phase.
    let rho = shape.roller_radius;
    let axis = plane.rotation().inverse() * DVec3::new(w.roller_axis.x, w.roller_axis.y, 0.0);
    let align = DQuat::from_rotation_arc(DVec3::X, axis.normalize_or(DVec3::X));
    let own_spin = DQuat::from_rotation_x(w.roller_phase);
    let n = shape.rollers;
    for j in 0..n {
        let around = DQuat::from_rotation_y(TAU * f64::from(j) / f64::from(n));
        let local = around * DVec3::new(0.0, 0.0, -(w.radius - rho));
        let at = f.point(centre) + wheel_rot * local;
        let rot = wheel_rot * around * align * own_spin;
        b.push(
            Kind::Roller,
            at,
            rot,
            DVec3::new(shape.roller_length, rho, rho),
            colors::roller(),
        );
    }
}

/// A ball castor at its contact point `p` (module frame, mm; `ax` the module's origin
/// on `x_R`): the ball, its cup and the post up to the chassis, with a strut across to
/// the chassis (`half` its half length and width) where the castor lies outside it.
pub(super) fn castor(b: &mut Builder<'_>, f: &Frame, ax: f64, p: DVec2, half: DVec2) {
    let r = omnimod_sim::design::CASTOR_RADIUS;
    let at = |x: f64, y: f64, z: f64| f.point(DVec3::new(ax + x, y, z));
    b.push(
        Kind::Sphere,
        at(p.x, p.y, r),
        f.yaw,
        DVec3::splat(r),
        colors::metal(),
    );
    let cup = r * 2.0;
    b.push(
        Kind::Cylinder,
        at(p.x, p.y, cup),
        f.yaw,
        DVec3::new(r + 2.5, r + 2.5, 10.0),
        colors::frame(),
    );
    let post_bottom = cup + 5.0;
    b.push(
        Kind::Cylinder,
        at(p.x, p.y, (post_bottom + body::BOTTOM) / 2.0),
        f.yaw,
        DVec3::new(5.0, 5.0, body::BOTTOM - post_bottom + 1.0),
        colors::frame(),
    );
    let inside = p.clamp(-half, half);
    if inside.distance(p) > 1.0 {
        let z = body::BOTTOM - 4.0;
        b.beam(
            at(p.x, p.y, z),
            at(inside.x, inside.y, z),
            8.0,
            8.0,
            colors::frame(),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shape(gamma_deg: f64) -> Shape {
        Shape::of(
            WheelKind::Swedish,
            gamma_deg.to_radians(),
            27.3,
            10,
            &Rollers::default(),
        )
    }

    #[test]
    fn the_papers_wheel_keeps_its_width_and_rollers() {
        let s = shape(45.0);
        assert!((s.width - body::WHEEL_WIDTH).abs() < 1e-9, "{s:?}");
        assert!(
            (s.roller_length - ROLLER_ROOM / 45f64.to_radians().sin()).abs() < 1e-9,
            "{s:?}"
        );
        assert_eq!(s.rollers, 10);
        assert!((shape(-45.0).roller_length - s.roller_length).abs() < 1e-9);
    }

    #[test]
    fn an_omni_wheels_rollers_are_short_and_it_is_narrower() {
        let omni = shape(0.0);
        let pitch = TAU * (27.3 - 6.0) / 10.0;
        assert!(
            omni.roller_length < pitch,
            "rollers along the rim must not run into each other: {omni:?}"
        );
        assert!(omni.width < body::WHEEL_WIDTH);
        // 30 and 60 deg rollers differ from each other and from the omni wheel's.
        let (thirty, sixty) = (shape(30.0), shape(60.0));
        assert!(thirty.roller_length > omni.roller_length);
        assert!(sixty.width > thirty.width);
    }

    #[test]
    fn a_fixed_wheel_has_no_rollers() {
        let s = Shape::of(WheelKind::Fixed, 0.0, 27.3, 10, &Rollers::default());
        assert_eq!(s.rollers, 0);
        assert!((s.width - body::TYRE_WIDTH).abs() < 1e-9);
    }

    #[test]
    fn a_wheel_plane_keeps_the_papers_frame_and_turns_with_beta() {
        for beta in [-FRAC_PI_2, FRAC_PI_2] {
            let drive = DVec2::new(-beta.sin(), beta.cos());
            let p = WheelPlane::of(drive);
            assert!(p.angle.abs() < 1e-12, "{p:?}");
            assert!((p.along() * p.sign - drive).length() < 1e-12);
        }
        for deg in [90.0_f64, 210.0, 330.0, 45.0, -45.0, 180.0] {
            let beta = deg.to_radians();
            let drive = DVec2::new(-beta.sin(), beta.cos());
            let p = WheelPlane::of(drive);
            assert!(p.angle.abs() <= FRAC_PI_2 + 1e-12);
            assert!((p.along() * p.sign - drive).length() < 1e-12, "{deg}");
            // The axle is across the wheel plane.
            assert!(p.axle().dot(drive).abs() < 1e-12);
        }
    }
}
