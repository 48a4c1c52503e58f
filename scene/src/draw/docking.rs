//! Docking aids: the capture zone behind a socket, and the guide that shows a student
//! steering a module in where the socket's axis runs and how far off it the male tip is.

use omnimod_sim::glam::{DVec2, DVec3};

use super::Builder;
use crate::paint::colors;
use crate::snapshot::{GuideView, ZoneView};
use crate::text::{LabelKind, texts};

/// How far the axis reaches behind the male tip (mm), and at least behind the socket.
const AXIS_BEYOND_TIP: f64 = 200.0;
const AXIS_MIN: f64 = 350.0;
/// How far ahead of the male tip the offset is drawn (mm), so the module does not hide it.
const AHEAD: f64 = 10.0;

/// The capture zone: a box behind the socket as deep as the capture gap and as wide
/// as twice the lateral tolerance, a funnel leading into it, and its state in words.
pub(super) fn zone(b: &mut Builder<'_>, zone: &ZoneView) {
    let paint = if zone.inside {
        colors::capture_inside()
    } else {
        colors::capture_outside()
    }
    .unlit();
    let along = DVec2::from_angle(zone.heading);
    let across = along.perp();
    let z = 1.8;
    let at = |back: f64, side: f64| (zone.socket - along * back + across * side).extend(z);
    let (d, w) = (zone.gap.max(1.0), zone.lateral.max(1.0));
    for (a, c) in [
        (at(0.0, w), at(d, w)),
        (at(d, w), at(d, -w)),
        (at(d, -w), at(0.0, -w)),
        (at(0.0, -w), at(0.0, w)),
    ] {
        b.beam(a, c, 3.0, 0.8, paint);
    }
    // The funnel is drawn wider than the tolerance so it shows at a classroom's distance.
    for side in [1.0, -1.0] {
        b.dashed(
            at(d, side * w),
            at(d + 250.0, side * (w + 60.0)),
            14.0,
            2.5,
            paint,
        );
    }
    let text = if zone.inside {
        texts::IN_CAPTURE
    } else {
        texts::CAPTURE
    };
    b.label(text, at(d + 200.0, -(w + 150.0)), LabelKind::Zone, paint);
}

/// The socket's axis, dashed back from the socket past the male tip, and the tip's
/// sideways offset from it: a segment from the tip to the axis, green within the
/// capture tolerance and red outside it, labelled in mm.
pub(super) fn guide(b: &mut Builder<'_>, guide: &GuideView) {
    let values = [
        guide.socket.x,
        guide.socket.y,
        guide.heading,
        guide.lateral,
        guide.gap,
    ];
    if !values.iter().all(|v| v.is_finite()) {
        return;
    }
    let z = 2.2;
    let along = DVec2::from_angle(guide.heading);
    let reach = (guide.gap.max(0.0) + AXIS_BEYOND_TIP).max(AXIS_MIN);
    let axis = colors::guide().unlit();
    b.dashed(
        guide.socket.extend(z),
        (guide.socket - along * reach).extend(z),
        18.0,
        3.0,
        axis,
    );
    let within = guide.lateral.abs() <= guide.tolerance;
    let offset = if within {
        colors::capture_inside()
    } else {
        colors::over_limit()
    }
    .unlit();
    // Just ahead of the male cone, where the floor shows in front of the module.
    let ahead = along * AHEAD;
    let (tip, foot) = (
        (guide.tip() + ahead).extend(z + 0.4),
        (guide.foot() + ahead).extend(z + 0.4),
    );
    b.beam(tip, foot, 4.0, 1.0, offset);
    // Short ticks across the segment's ends, so a small offset still reads as a measure.
    for end in [tip, foot] {
        let tick = DVec3::new(along.x, along.y, 0.0) * 9.0;
        b.beam(end - tick, end + tick, 3.0, 1.0, offset);
    }
    let side = if guide.lateral < 0.0 { -1.0 } else { 1.0 };
    let across = along.perp() * side;
    let label_at = guide.tip() + across * 25.0 + along * 70.0;
    b.label(
        texts::millimetres(guide.lateral.abs()),
        label_at.extend(z),
        LabelKind::Guide,
        offset,
    );
}
