//! The auto-dock's route, in the socket's frame (x forward along the front robot,
//! the socket at the origin): straight to the staging point behind the socket when
//! nothing is in the way, else round the front robot's box by its corners.

use std::f64::consts::PI;

use glam::DVec2;

/// An axis-aligned box in the socket's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Box2 {
    pub lo: DVec2,
    pub hi: DVec2,
}

impl Box2 {
    /// The smallest box holding `points`.
    pub fn around(points: impl IntoIterator<Item = DVec2>) -> Self {
        points.into_iter().fold(
            Self {
                lo: DVec2::splat(f64::INFINITY),
                hi: DVec2::splat(f64::NEG_INFINITY),
            },
            |b, p| Self {
                lo: b.lo.min(p),
                hi: b.hi.max(p),
            },
        )
    }

    /// The box grown by `r` on every side.
    pub fn inflate(self, r: f64) -> Self {
        Self {
            lo: self.lo - DVec2::splat(r),
            hi: self.hi + DVec2::splat(r),
        }
    }

    /// Whether `p` is strictly inside.
    pub fn contains(self, p: DVec2) -> bool {
        p.x > self.lo.x && p.x < self.hi.x && p.y > self.lo.y && p.y < self.hi.y
    }

    /// The point of the box nearest `p`.
    pub fn nearest(self, p: DVec2) -> DVec2 {
        p.clamp(self.lo, self.hi)
    }

    /// Whether the segment from `a` to `b` runs through the box's inside.
    pub fn crosses(self, a: DVec2, b: DVec2) -> bool {
        let d = b - a;
        let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
        for k in 0..2 {
            let (lo, hi) = (self.lo[k], self.hi[k]);
            if d[k].abs() < 1e-12 {
                if a[k] <= lo || a[k] >= hi {
                    return false;
                }
                continue;
            }
            let (s, e) = ((lo - a[k]) / d[k], (hi - a[k]) / d[k]);
            t0 = t0.max(s.min(e));
            t1 = t1.min(s.max(e));
        }
        t1 - t0 > 1e-9
    }
}

/// Which point of the route R drives to, in the order it takes them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(super) enum Leg {
    /// The corner ahead of the front robot, on the chosen side.
    FrontCorner,
    /// The corner of the keep-out box behind the front robot, on the chosen side.
    RearCorner,
    /// The staging point on the socket's axis.
    Staging,
}

/// The points left on the way for R at `p` to `staging`, keeping out of `keep_out`,
/// going round it on `side` (+1 left of the socket's axis, -1 right) when it must,
/// and never back to a leg before `at_least`: the leg it is on, then the points to
/// drive to in turn, ending at `staging`. Corners are taken `out` mm outside the box;
/// a point counts as in sight only when the way to it stays most of that margin out,
/// so a leg starts from about its corner rather than from the box's edge. Ahead of the box the first corner is
/// set forward so that the way to it slants at most 45 deg off the axis.
pub(super) fn route(
    p: DVec2,
    staging: DVec2,
    keep_out: Box2,
    side: f64,
    out: f64,
    at_least: Leg,
) -> (Leg, Vec<DVec2>) {
    let wide = keep_out.inflate(0.8 * out);
    let test = if wide.contains(p) { keep_out } else { wide };
    let y = if side >= 0.0 {
        keep_out.hi.y + out
    } else {
        keep_out.lo.y - out
    };
    let rear = DVec2::new(keep_out.lo.x - out, y);
    let leg = if !test.crosses(p, staging) {
        Leg::Staging
    } else if !test.crosses(p, rear) {
        Leg::RearCorner
    } else {
        Leg::FrontCorner
    }
    .max(at_least);
    let front = DVec2::new((keep_out.hi.x + out).max(p.x + (y - p.y).abs()), y);
    let points = match leg {
        Leg::Staging => vec![staging],
        Leg::RearCorner => vec![rear, staging],
        Leg::FrontCorner => vec![front, rear, staging],
    };
    (leg, points)
}

/// Whether to drive the first leg backwards, choosing forwards or backwards for
/// every leg from `p` through `points` so that the turns from `heading` to the end,
/// facing along the axis (heading 0), add up to the least.
pub(super) fn backwards_first(p: DVec2, heading: f64, points: &[DVec2]) -> bool {
    let bearings: Vec<f64> = std::iter::once(p)
        .chain(points.iter().copied())
        .collect::<Vec<_>>()
        .windows(2)
        .map(|w| {
            let d = w[1] - w[0];
            d.y.atan2(d.x)
        })
        .collect();
    let n = bearings.len().min(8);
    let cost = |mask: u32| {
        let mut at = heading;
        let mut sum = 0.0;
        for (k, b) in bearings.iter().take(n).enumerate() {
            let facing = if mask >> k & 1 == 1 { b + PI } else { *b };
            sum += wrap(facing - at).abs();
            at = facing;
        }
        sum + wrap(-at).abs()
    };
    let best = (0..1u32 << n).min_by(|&a, &b| cost(a).total_cmp(&cost(b)));
    best.is_some_and(|m| m & 1 == 1)
}

/// An angle wrapped to +-pi.
pub(super) fn wrap(a: f64) -> f64 {
    (a + PI).rem_euclid(2.0 * PI) - PI
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chain() -> Box2 {
        Box2 {
            lo: DVec2::new(0.0, -100.0),
            hi: DVec2::new(300.0, 100.0),
        }
    }

    #[test]
    fn from_behind_it_goes_straight_and_from_ahead_round_both_corners() {
        let staging = DVec2::new(-250.0, 0.0);
        let b = chain();
        let first = Leg::FrontCorner;
        assert_eq!(
            route(DVec2::new(-400.0, 300.0), staging, b, 1.0, 10.0, first),
            (Leg::Staging, vec![staging])
        );
        // Ahead of it, the first corner is set forward to a 45 deg slant.
        let (rear, front) = (DVec2::new(-10.0, 110.0), DVec2::new(590.0, 110.0));
        let from = DVec2::new(500.0, 20.0);
        assert_eq!(
            route(from, staging, b, 1.0, 10.0, first),
            (Leg::FrontCorner, vec![front, rear, staging])
        );
        assert_eq!(
            route(front, staging, b, 1.0, 10.0, first).0,
            Leg::RearCorner
        );
        assert_eq!(route(rear, staging, b, 1.0, 10.0, first).0, Leg::Staging);
        // Beside it on the right, it goes round the right-hand rear corner.
        let (leg, points) = route(DVec2::new(150.0, -120.0), staging, b, -1.0, 10.0, first);
        assert_eq!(
            (leg, points[0]),
            (Leg::RearCorner, DVec2::new(-10.0, -110.0))
        );
        // Just off the box's front corner the rear corner is not yet in sight, the way
        // there hugging the side; once past a leg, never back.
        let edge = DVec2::new(330.0, 104.0);
        assert_eq!(
            route(edge, staging, b, 1.0, 10.0, first).0,
            Leg::FrontCorner
        );
        let back = route(from, staging, b, 1.0, 10.0, Leg::RearCorner);
        assert_eq!(back.0, Leg::RearCorner);
    }

    #[test]
    fn round_the_front_it_backs_along_the_side_rather_than_loop_round() {
        // Facing away from the box ahead of it: forwards to the corner, then backwards
        // along the side and into the axis, ending the way it started (no full turn).
        let staging = DVec2::new(-250.0, 0.0);
        let b = chain();
        let from = DVec2::new(400.0, 0.0);
        let (_, points) = route(from, staging, b, 1.0, 10.0, Leg::FrontCorner);
        assert!(!backwards_first(from, 0.0, &points));
        assert!(backwards_first(points[0], 0.8, &points[1..]));
        // Facing away from a point straight behind, it backs there rather than turn round.
        assert!(backwards_first(
            DVec2::ZERO,
            0.0,
            &[DVec2::new(-100.0, 0.0)]
        ));
        assert!(!backwards_first(
            DVec2::ZERO,
            0.0,
            &[DVec2::new(100.0, 10.0)]
        ));
        assert!((wrap(2.5 * PI) - PI / 2.0).abs() < 1e-12);
    }

    #[test]
    fn a_segment_along_an_edge_or_past_a_corner_does_not_cross() {
        let b = chain();
        assert!(!b.crosses(DVec2::new(-10.0, 100.0), DVec2::new(400.0, 100.0)));
        assert!(!b.crosses(DVec2::new(-10.0, 110.0), DVec2::new(-250.0, 0.0)));
        assert!(b.crosses(DVec2::new(-10.0, 50.0), DVec2::new(400.0, 50.0)));
        assert!(b.contains(DVec2::new(1.0, 1.0)) && !b.contains(DVec2::new(0.0, 1.0)));
        assert_eq!(b.nearest(DVec2::new(-5.0, 300.0)), DVec2::new(0.0, 100.0));
    }
}
