//! On the floor: its metre and axis labels, and the trails, which fade with age.

use omnimod_sim::glam::DVec3;

use super::Builder;
use crate::paint::colors;
use crate::snapshot::{TrailKind, TrailView};
use crate::text::{LabelKind, texts};

/// How far the oldest part of a trail fades towards the floor colour.
const TRAIL_FADE: f32 = 0.75;

pub(super) fn labels(b: &mut Builder<'_>) {
    let ink = colors::ink();
    let z = 0.8;
    let (ox, oy) = (b.origin.x, b.origin.y);
    // Metre labels within 5 m of the view, on both axes where they cross it.
    for i in -5..=5 {
        let x = (ox / 1000.0).round() * 1000.0 + f64::from(i) * 1000.0;
        if x != 0.0 {
            let label = texts::metres((x / 1000.0) as i64);
            b.label(label, DVec3::new(x + 60.0, -60.0, z), LabelKind::Metre, ink);
        }
        let y = (oy / 1000.0).round() * 1000.0 + f64::from(i) * 1000.0;
        if y != 0.0 {
            let label = texts::metres((y / 1000.0) as i64);
            b.label(label, DVec3::new(60.0, y + 60.0, z), LabelKind::Metre, ink);
        }
    }
    b.label(
        texts::X_AXIS,
        DVec3::new(500.0, 60.0, z),
        LabelKind::Axis,
        colors::icr().unlit(),
    );
    b.label(
        texts::Y_AXIS,
        DVec3::new(60.0, 500.0, z),
        LabelKind::Axis,
        colors::wheel_velocity().unlit(),
    );
}

pub(super) fn trail(b: &mut Builder<'_>, trail: &TrailView, now: f64) {
    let (paint, width, z) = match trail.kind {
        TrailKind::Reference => (colors::reference_trail(), 5.0, 1.4),
        TrailKind::Module(ty) => (colors::module(ty), 3.0, 1.0),
        TrailKind::Kinematic => (colors::kinematic_path(), 6.0, 1.6),
        TrailKind::Contact => (colors::contact_path(), 6.0, 1.6),
    };
    let paint = paint.unlit();
    let Some(&(t0, _)) = trail.points.first() else {
        return;
    };
    let span = (now - t0).max(1e-9);
    // A comparison's paths are a finished run: they do not fade.
    let fades = matches!(trail.kind, TrailKind::Reference | TrailKind::Module(_));
    for w in trail.points.windows(2) {
        let (t, a) = w[0];
        let (_, c) = w[1];
        let age = if fades {
            ((now - t) / span) as f32
        } else {
            0.0
        };
        let faded = paint.mix(b.theme.fade.unlit(), age * TRAIL_FADE);
        b.beam(a.extend(z), c.extend(z), width, 0.8, faded);
    }
}
