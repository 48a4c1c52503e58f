//! Whether two convex polygons overlap, by separating axes, and where they touch.
//! The modules' footprints use it against each other; anything else solid on the
//! floor (a wall is a long thin rectangle) can use it the same way.
//!
//! Polygons are given counter-clockwise, convex, with at least three corners.

use glam::DVec2;

/// How far apart two polygons are along the axis that separates them best.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Separation {
    /// Gap along `normal` (mm): positive apart, negative overlapping (minus the depth).
    pub distance: f64,
    /// Unit axis pointing from the first polygon towards the second.
    pub normal: DVec2,
}

/// A point where one polygon reaches into the other, and how deep along the normal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactPoint {
    /// The point (world, mm).
    pub point: DVec2,
    /// How far it reaches in along the separation's normal (mm, positive).
    pub depth: f64,
}

/// The rectangle `2 half_length x 2 half_width` centred on `centre`, its length along
/// `theta`, counter-clockwise from the front left corner.
#[must_use]
pub fn rectangle(centre: DVec2, theta: f64, half_length: f64, half_width: f64) -> [DVec2; 4] {
    let rot = DVec2::from_angle(theta);
    [
        DVec2::new(half_length, half_width),
        DVec2::new(-half_length, half_width),
        DVec2::new(-half_length, -half_width),
        DVec2::new(half_length, -half_width),
    ]
    .map(|c| centre + rot.rotate(c))
}

fn span(poly: &[DVec2], axis: DVec2) -> (f64, f64) {
    poly.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            let d = p.dot(axis);
            (lo.min(d), hi.max(d))
        })
}

/// Outward unit normals of a counter-clockwise polygon's edges (degenerate edges skipped).
fn normals(poly: &[DVec2]) -> impl Iterator<Item = DVec2> + '_ {
    (0..poly.len()).filter_map(|i| {
        let e = poly[(i + 1) % poly.len()] - poly[i];
        DVec2::new(e.y, -e.x).try_normalize()
    })
}

/// The separation of `b` from `a`: the edge normal of either along which they are
/// furthest apart. `None` for a polygon with fewer than three corners or a non-finite one.
#[must_use]
pub fn separation(a: &[DVec2], b: &[DVec2]) -> Option<Separation> {
    if a.len() < 3 || b.len() < 3 || !a.iter().chain(b).all(|p| p.is_finite()) {
        return None;
    }
    let mut best: Option<Separation> = None;
    for axis in normals(a).chain(normals(b)) {
        let (alo, ahi) = span(a, axis);
        let (blo, bhi) = span(b, axis);
        let (distance, normal) = if blo - ahi >= alo - bhi {
            (blo - ahi, axis)
        } else {
            (alo - bhi, -axis)
        };
        if best.is_none_or(|s| distance > s.distance) {
            best = Some(Separation { distance, normal });
        }
    }
    best
}

/// Whether `p` lies inside (or on) the counter-clockwise convex polygon.
#[must_use]
pub fn contains(poly: &[DVec2], p: DVec2) -> bool {
    poly.len() >= 3
        && (0..poly.len()).all(|i| {
            let (s, e) = (poly[i], poly[(i + 1) % poly.len()]);
            (e - s).perp_dot(p - s) >= 0.0
        })
}

/// The point of the polygon nearest `p` (`p` itself inside it).
#[must_use]
pub fn closest_point(poly: &[DVec2], p: DVec2) -> DVec2 {
    if contains(poly, p) {
        return p;
    }
    (0..poly.len())
        .map(|i| {
            let (s, e) = (poly[i], poly[(i + 1) % poly.len()]);
            let d = e - s;
            let t = if d.length_squared() > 0.0 {
                ((p - s).dot(d) / d.length_squared()).clamp(0.0, 1.0)
            } else {
                0.0
            };
            s + d * t
        })
        .min_by(|a, b| (*a - p).length().total_cmp(&(*b - p).length()))
        .unwrap_or(p)
}

/// Distance from `p` to the polygon (zero inside it).
#[must_use]
pub fn distance_to(poly: &[DVec2], p: DVec2) -> f64 {
    if poly.is_empty() {
        return f64::INFINITY;
    }
    (closest_point(poly, p) - p).length()
}

/// Where two overlapping polygons touch: each corner of one inside the other, with
/// its depth along `sep.normal`. When no corner is inside (two bars crossing), the
/// middle of the overlap along the normal stands for them all.
#[must_use]
pub fn contact_points(a: &[DVec2], b: &[DVec2], sep: &Separation) -> Vec<ContactPoint> {
    if sep.distance >= 0.0 {
        return Vec::new();
    }
    let n = sep.normal;
    let (_, ahi) = span(a, n);
    let (blo, _) = span(b, n);
    let mut points: Vec<ContactPoint> = b
        .iter()
        .filter(|&&v| contains(a, v))
        .map(|&v| ContactPoint {
            point: v,
            depth: (ahi - v.dot(n)).clamp(0.0, -sep.distance),
        })
        .chain(
            a.iter()
                .filter(|&&v| contains(b, v))
                .map(|&v| ContactPoint {
                    point: v,
                    depth: (v.dot(n) - blo).clamp(0.0, -sep.distance),
                }),
        )
        .filter(|c| c.depth > 0.0)
        .collect();
    if points.is_empty() {
        let centre = |p: &[DVec2]| p.iter().sum::<DVec2>() / p.len() as f64;
        points.push(ContactPoint {
            point: (centre(a) + centre(b)) / 2.0,
            depth: -sep.distance,
        });
    }
    points
}

/// Where polygon `b` touches (or nearly touches) `a`, on `a`'s outline: the corners of
/// either nearest the other, brought onto `a` and averaged, so a face flat against a
/// face gives the middle of their contact and a corner against a face gives the point
/// under the corner.
#[must_use]
pub fn touch_point(a: &[DVec2], b: &[DVec2]) -> DVec2 {
    let near: Vec<(f64, DVec2)> = b
        .iter()
        .map(|&p| {
            let on_a = closest_point(a, p);
            ((on_a - p).length(), on_a)
        })
        .chain(a.iter().map(|&p| (distance_to(b, p), p)))
        .collect();
    let closest = near.iter().map(|(d, _)| *d).fold(f64::INFINITY, f64::min);
    // Corners this much (mm) further than the nearest still touch along with it.
    let slack = 0.1;
    let (sum, n) = near
        .iter()
        .filter(|(d, _)| *d <= closest + slack)
        .fold((DVec2::ZERO, 0.0), |(s, n), (_, p)| (s + *p, n + 1.0));
    if n > 0.0 { sum / n } else { DVec2::ZERO }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x: f64, y: f64, theta: f64) -> [DVec2; 4] {
        rectangle(DVec2::new(x, y), theta, 10.0, 10.0)
    }

    #[test]
    fn apart_touching_and_overlapping_squares() {
        let a = square(0.0, 0.0, 0.0);
        let Some(s) = separation(&a, &square(25.0, 0.0, 0.0)) else {
            panic!("no separation");
        };
        assert!((s.distance - 5.0).abs() < 1e-12 && (s.normal - DVec2::X).length() < 1e-12);
        let Some(s) = separation(&a, &square(0.0, -17.0, 0.0)) else {
            panic!("no separation");
        };
        assert!((s.distance + 3.0).abs() < 1e-12 && (s.normal + DVec2::Y).length() < 1e-12);
        let Some(s) = separation(&a, &square(20.0, 0.0, 0.0)) else {
            panic!("no separation");
        };
        assert!(s.distance.abs() < 1e-12);
    }

    #[test]
    fn a_corner_turned_into_a_face_is_found_by_the_other_polygons_axes() {
        // A diamond's corner 2 mm into a square's right face: only the square's axis sees it.
        let a = square(0.0, 0.0, 0.0);
        let diamond = square(
            10.0 + 10.0 * 2f64.sqrt() - 2.0,
            3.0,
            std::f64::consts::FRAC_PI_4,
        );
        let Some(s) = separation(&a, &diamond) else {
            panic!("no separation");
        };
        assert!((s.distance + 2.0).abs() < 1e-9, "{s:?}");
        let points = contact_points(&a, &diamond, &s);
        assert_eq!(points.len(), 1);
        assert!((points[0].point - DVec2::new(8.0, 3.0)).length() < 1e-9);
        assert!((points[0].depth - 2.0).abs() < 1e-9);
        // Turned just clear, the separating axis is the diamond's own edge.
        let clear = square(
            10.0 + 10.0 * 2f64.sqrt() + 1.0,
            12.0,
            std::f64::consts::FRAC_PI_4,
        );
        assert!(separation(&a, &clear).is_some_and(|s| s.distance > 0.0));
    }

    #[test]
    fn crossing_bars_overlap_without_a_corner_inside() {
        let bar = rectangle(DVec2::ZERO, 0.0, 50.0, 2.0);
        let across = rectangle(DVec2::ZERO, std::f64::consts::FRAC_PI_2, 50.0, 2.0);
        let Some(s) = separation(&bar, &across) else {
            panic!("no separation");
        };
        // Either must move 52 mm to clear the other.
        assert!((s.distance + 52.0).abs() < 1e-9, "{s:?}");
        let points = contact_points(&bar, &across, &s);
        assert_eq!(points.len(), 1);
        assert!(points[0].point.length() < 1e-9 && (points[0].depth - 52.0).abs() < 1e-9);
    }

    #[test]
    fn a_face_touches_in_its_middle_and_a_corner_at_the_corner() {
        let wall = rectangle(DVec2::new(0.0, 20.0), 0.0, 100.0, 10.0);
        // A square's top face 0.2 mm under the wall's bottom face, off to one side.
        let flat = square(30.0, -0.2, 0.0);
        assert!((touch_point(&wall, &flat) - DVec2::new(30.0, 10.0)).length() < 1e-9);
        // A diamond's corner just under the wall.
        let d = 10.0 * 2f64.sqrt();
        let corner = square(-40.0, 10.0 - d - 0.3, std::f64::consts::FRAC_PI_4);
        let p = touch_point(&wall, &corner);
        assert!((p - DVec2::new(-40.0, 10.0)).length() < 1e-9, "{p}");
    }

    #[test]
    fn bad_polygons_are_refused_and_points_measured() {
        let a = square(0.0, 0.0, 0.0);
        assert_eq!(separation(&a, &a[..2]), None);
        let mut nan = a;
        nan[1].x = f64::NAN;
        assert_eq!(separation(&a, &nan), None);
        assert!(contains(&a, DVec2::new(10.0, 0.0)) && !contains(&a, DVec2::new(10.1, 0.0)));
        assert!((distance_to(&a, DVec2::new(13.0, 14.0)) - 5.0).abs() < 1e-12);
        assert!(distance_to(&a, DVec2::new(1.0, 1.0)).abs() < 1e-12);
    }
}
