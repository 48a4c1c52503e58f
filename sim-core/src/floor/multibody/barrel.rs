//! A roller's barrel: the surface the wheel's outer cylinder sweeps about the roller's
//! axle, the profile that keeps a Mecanum wheel round as it rolls.
//!
//! The plane through the wheel's axle-normal radius and the roller's axle cuts the outer
//! cylinder (radius `R`) in an ellipse, `R cos(phi)` along the radius and
//! `R sin(phi) / cos(gamma)` along the axle; at gamma 0 (an omni wheel) it is the wheel's
//! outer circle itself. Each point of that arc, for the wheel angles `phi` the roller
//! covers, turned about the roller's axle makes a ring; the convex hull of the rings is
//! the roller. Every point of the arc lies on the outer cylinder, so the wheel touches
//! the floor at radius `R` wherever along a roller it does, and dips only where two
//! rollers meet (the impacts the paper names).

use glam::{DVec2, DVec3};

/// Points along the arc (odd: one at the roller's middle).
const ARC_POINTS: usize = 7;
/// Points round each ring: the rounded ring's radius then varies by 0.03 mm as a roller
/// turns (by 0.1 mm at 10 points, enough to slow a strafing pair measurably).
const RING_POINTS: usize = 16;
/// The thinnest a roller's end may be, as a share of its middle radius: a wheel of few
/// rollers (each covering a wide arc) would otherwise need ends of no thickness.
const END_SHARE: f64 = 0.35;
/// The share of a roller's end radius its hull is rounded by ([`Barrel::border`]).
const ROUNDING: f64 = 0.95;

/// One roller's shape and place on its wheel, in the roller's own frame (mm): x along
/// its axle, the origin on the axle at its middle.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Barrel {
    /// Points whose convex hull, grown by `border`, is the roller (mm, roller frame).
    pub(super) points: Vec<DVec3>,
    /// How far the hull is grown all round (mm): a hull of few points has flat facets and
    /// sharp edges a turning roller would bump over; grown by a ball it is round.
    pub(super) border: f64,
    /// Distance of the roller's axle from the wheel's centre (mm).
    pub(super) axle_radius: f64,
    /// Half the wheel angle the roller covers (rad).
    pub(super) half_span: f64,
    /// Length of the roller along its axle (mm).
    pub(super) length: f64,
}

/// The point of the roller's arc at wheel angle `phi` from its middle, as (along the
/// roller's axle, from it) in mm, and the barrel's outward normal there.
fn arc(wheel: f64, axle_radius: f64, gamma: f64, phi: f64) -> (DVec2, DVec2) {
    let cos_g = gamma.cos();
    let at = DVec2::new(wheel * phi.sin() / cos_g, wheel * phi.cos() - axle_radius);
    (at, DVec2::new(phi.tan() * cos_g, 1.0).normalize())
}

/// The barrel of each of `count` rollers of middle radius `radius` on a wheel of outer
/// radius `wheel`, its axle at `gamma` to the wheel's plane. `None` for a roller no
/// wheel can carry (not thinner than the wheel, or gamma at 90 deg).
pub(super) fn barrel(wheel: f64, radius: f64, gamma: f64, count: u32) -> Option<Barrel> {
    let cos_g = gamma.cos();
    if !(radius > 0.0 && radius < wheel && cos_g > 1e-3 && count > 0) {
        return None;
    }
    let axle_radius = wheel - radius;
    // The arc's end radius is R cos(phi) - axle_radius; keep it above END_SHARE * radius.
    let widest = ((axle_radius + END_SHARE * radius) / wheel)
        .clamp(-1.0, 1.0)
        .acos();
    let half_span = (std::f64::consts::PI / f64::from(count)).min(widest);
    let border = ROUNDING * (wheel * half_span.cos() - axle_radius);
    let mut points = Vec::with_capacity(ARC_POINTS * RING_POINTS);
    for i in 0..ARC_POINTS {
        let phi = half_span * (2.0 * i as f64 / (ARC_POINTS - 1) as f64 - 1.0);
        // The arc's point, moved in along the barrel's normal by the rounding.
        let (at, normal) = arc(wheel, axle_radius, gamma, phi);
        let inner = at - border * normal;
        for k in 0..RING_POINTS {
            let psi = std::f64::consts::TAU * k as f64 / RING_POINTS as f64;
            points.push(DVec3::new(
                inner.x,
                inner.y * psi.cos(),
                inner.y * psi.sin(),
            ));
        }
    }
    Some(Barrel {
        points,
        border,
        axle_radius,
        half_span,
        length: 2.0 * wheel * half_span.sin() / cos_g,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_barrel_touches_the_wheels_outer_circle_at_its_middle_and_tapers_to_its_ends() {
        let Some(b) = barrel(27.3, 6.0, std::f64::consts::FRAC_PI_4, 10) else {
            panic!("a paper roller");
        };
        // The rounded hull's radius: its inner ring's, grown by the border.
        let radius_at = |x: f64| {
            b.points
                .iter()
                .filter(|p| (p.x - x).abs() < 1e-9)
                .map(|p| p.y.hypot(p.z))
                .fold(0.0, f64::max)
                + b.border
        };
        assert!((radius_at(0.0) - 6.0).abs() < 1e-9, "middle radius");
        let end = b.points.iter().map(|p| p.x).fold(0.0, f64::max);
        assert!(
            radius_at(end) < 6.0 && radius_at(end) > 0.35 * 6.0,
            "{}",
            radius_at(end)
        );
        // Ten rollers each cover 36 deg of the wheel: no gap, no overlap.
        assert!((b.half_span - std::f64::consts::PI / 10.0).abs() < 1e-12);
        // At 45 deg the roller is longer than the arc it covers by 1 / cos(45 deg).
        let arc_chord = 2.0 * 27.3 * b.half_span.sin();
        assert!((b.length - arc_chord * std::f64::consts::SQRT_2).abs() < 1e-9);
    }

    #[test]
    fn every_point_of_the_arc_lies_on_the_wheels_outer_cylinder() {
        let (wheel, gamma, axle_radius) = (30.0, 0.5, 25.0);
        for phi in [-0.4, -0.1, 0.0, 0.2, 0.4] {
            let (at, normal) = arc(wheel, axle_radius, gamma, phi);
            // Back in the wheel's frame: the radius, and the wheel's plane's share of the axle.
            let radial = axle_radius + at.y;
            let in_plane = at.x * gamma.cos();
            assert!((radial.hypot(in_plane) - wheel).abs() < 1e-9, "{phi}");
            assert!((normal.length() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn a_few_rollers_keep_ends_of_some_thickness_and_bad_rollers_are_refused() {
        let Some(b) = barrel(27.3, 6.0, 0.0, 4) else {
            panic!("roller");
        };
        assert!(b.half_span < std::f64::consts::PI / 4.0, "clamped");
        assert!(barrel(27.3, 30.0, 0.0, 10).is_none());
        assert!(barrel(27.3, 6.0, std::f64::consts::FRAC_PI_2, 10).is_none());
        assert!(barrel(27.3, 6.0, 0.0, 0).is_none());
    }
}
