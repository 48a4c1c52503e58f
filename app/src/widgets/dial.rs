//! A dial for an angle: drag round it (or tap where the angle should point) to turn it,
//! as a student turns a wheel or its rollers in the designer's top view. Drawn the way
//! the top view is, with x up and y to the left, so a dial's needle points the way the
//! wheel or roller it sets points in the view. The number field beside it is the
//! keyboard's and the screen reader's way to the same value.

use std::ops::RangeInclusive;

use egui::{Pos2, Response, Sense, Stroke, Ui, Vec2, WidgetInfo};

/// The dial's side (points): big enough for a finger.
const SIZE: f32 = 44.0;

/// How the dial reads its needle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reading {
    /// A direction: a whole turn of angles.
    Direction,
    /// A line, as a roller's axle is: the needle and its opposite are one angle, in (-90, 90].
    Line,
}

/// Draws the dial for `deg` (degrees from x towards y) named `name`, limited to `range`
/// and snapped to whole degrees, with `origin` (deg) the direction its 0 points along.
/// Returns the response, `changed()` when the pointer turned it.
pub fn dial(
    ui: &mut Ui,
    deg: &mut f64,
    (range, reading): (RangeInclusive<f64>, Reading),
    origin: f64,
    name: &str,
) -> Response {
    let (rect, mut response) = ui.allocate_exact_size(Vec2::splat(SIZE), Sense::click_and_drag());
    let centre = rect.center();
    let radius = SIZE / 2.0 - 3.0;
    if (response.dragged() || response.clicked())
        && let Some(pointer) = response.interact_pointer_pos()
        && let Some(angle) = angle_at(centre, pointer)
    {
        let mut turned = wrap(angle - origin);
        if reading == Reading::Line && turned.abs() > 90.0 {
            turned -= 180.0_f64.copysign(turned);
        }
        let turned = snap(turned, &range);
        if (turned - *deg).abs() > 1e-9 {
            *deg = turned;
            response.mark_changed();
        }
    }
    let value = *deg;
    response.widget_info(|| WidgetInfo::slider(true, value, name));
    let visuals = ui.style().interact(&response);
    let painter = ui.painter();
    painter.circle(
        centre,
        radius,
        ui.visuals().extreme_bg_color,
        Stroke::new(1.0, visuals.fg_stroke.color),
    );
    // The limits of the range, where it is less than a whole turn.
    if range.end() - range.start() < 359.0 {
        for limit in [*range.start(), *range.end()] {
            let d = direction(limit + origin);
            painter.line_segment(
                [centre + d * (radius - 5.0), centre + d * radius],
                Stroke::new(1.5, ui.visuals().weak_text_color()),
            );
        }
    }
    let needle = direction(value + origin);
    let tail = if reading == Reading::Line {
        centre - needle * (radius - 2.0)
    } else {
        centre
    };
    painter.line_segment(
        [tail, centre + needle * (radius - 2.0)],
        Stroke::new(2.5, visuals.fg_stroke.color),
    );
    painter.circle_filled(centre, 3.0, visuals.fg_stroke.color);
    response.on_hover_text(format!("{name}: drag round the dial to turn it"))
}

/// Screen direction of an angle measured from x (up) towards y (left).
fn direction(deg: f64) -> Vec2 {
    let (s, c) = deg.to_radians().sin_cos();
    Vec2::new(-s as f32, -c as f32)
}

/// The angle (deg, from x up towards y left) the pointer makes about the centre;
/// `None` at the centre itself, where no angle is meant.
fn angle_at(centre: Pos2, pointer: Pos2) -> Option<f64> {
    let d = pointer - centre;
    if d.length() < 2.0 {
        return None;
    }
    Some(f64::from(-d.x).atan2(f64::from(-d.y)).to_degrees())
}

/// `deg` into (-180, 180].
fn wrap(deg: f64) -> f64 {
    let w = deg.rem_euclid(360.0);
    if w > 180.0 { w - 360.0 } else { w }
}

/// Whole degrees, inside `range`.
fn snap(deg: f64, range: &RangeInclusive<f64>) -> f64 {
    deg.round().clamp(*range.start(), *range.end())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Equal to `want` within a hundredth of a degree.
    fn close(got: Option<f64>, want: f64) {
        assert!(
            got.is_some_and(|g| (g - want).abs() < 0.01),
            "{got:?} is not {want}"
        );
    }

    #[test]
    fn the_pointer_sets_the_angle_it_points_at() {
        let c = Pos2::new(100.0, 100.0);
        // Up is x (0 deg), left is y (90 deg), right is -90 deg, down is 180.
        assert_eq!(
            angle_at(c, Pos2::new(100.0, 80.0)).map(f64::round),
            Some(0.0)
        );
        assert_eq!(
            angle_at(c, Pos2::new(80.0, 100.0)).map(f64::round),
            Some(90.0)
        );
        assert_eq!(
            angle_at(c, Pos2::new(120.0, 100.0)).map(f64::round),
            Some(-90.0)
        );
        assert_eq!(
            angle_at(c, Pos2::new(80.0, 80.0)).map(f64::round),
            Some(45.0)
        );
        assert_eq!(angle_at(c, c), None);
        for deg in [-170.0, -45.0, 0.0, 30.0, 135.0] {
            let d = direction(deg);
            let at = angle_at(c, c + d * 20.0).unwrap_or(f64::NAN);
            assert!((at - deg).abs() < 1e-3, "{deg} -> {at}");
        }
    }

    #[test]
    fn a_turn_snaps_to_whole_degrees_inside_the_range() {
        close(Some(snap(44.6, &(-89.0..=89.0))), 45.0);
        close(Some(snap(120.0, &(-89.0..=89.0))), 89.0);
        close(Some(snap(-95.0, &(-89.0..=89.0))), -89.0);
        close(Some(wrap(270.0)), -90.0);
        close(Some(wrap(-190.0)), 170.0);
        close(Some(wrap(180.0)), 180.0);
    }
}
