//! Labels to screen boxes, in priority order: each goes centred on its point if
//! that place is free and on screen, else to the first such place beside it, else
//! it is left out. No two laid-out labels overlap.

use omnimod_sim::glam::{DVec3, Mat4};

use super::atlas::halo_pad;
use super::font::{Font, Line};
use super::{Label, PlacedLabel};

/// Space kept between two labels (pixels at a scale of 1).
const GAP: f32 = 3.0;

/// What the layout needs of the view.
#[derive(Clone, Copy, Debug)]
pub struct Screen {
    pub view_proj: Mat4,
    /// The world point the view's coordinates are relative to (mm).
    pub origin: DVec3,
    /// The target's size in pixels.
    pub size: [u32; 2],
    /// Text size multiplier: the UI's pixels per point.
    pub scale: f32,
}

/// A laid-out label with what drawing it needs.
#[derive(Clone, Debug)]
pub struct Laid {
    pub placed: PlacedLabel,
    pub label_index: usize,
    /// The pixel size it is set at.
    pub px: u16,
    /// The pen's start on the baseline (pixels, whole).
    pub pen: [f32; 2],
    pub line: Line,
}

/// Where `p` (world mm) lands on screen, or `None` behind the camera.
fn project(screen: &Screen, p: DVec3) -> Option<[f32; 2]> {
    let clip = screen.view_proj * (p - screen.origin).as_vec3().extend(1.0);
    if !(clip.w > 1e-6 && clip.is_finite()) {
        return None;
    }
    let (w, h) = (screen.size[0] as f32, screen.size[1] as f32);
    Some([
        (clip.x / clip.w + 1.0) / 2.0 * w,
        (1.0 - clip.y / clip.w) / 2.0 * h,
    ])
}

/// The pixel size for `points` at `scale`, within what an atlas holds.
pub fn pixel_size(points: f32, scale: f32) -> u16 {
    let scale = if scale.is_finite() {
        scale.clamp(0.25, 8.0)
    } else {
        1.0
    };
    (points * scale).round().clamp(4.0, 160.0) as u16
}

/// Lays out `labels` on `screen`; the result is in priority order.
pub fn lay_out(font: &Font, labels: &[Label], screen: &Screen) -> Vec<Laid> {
    let mut order: Vec<usize> = (0..labels.len()).collect();
    // Stable: among equals, the first pushed wins.
    order.sort_by_key(|&i| labels[i].kind);
    let (sw, sh) = (screen.size[0] as f32, screen.size[1] as f32);
    let gap = GAP * screen.scale.clamp(0.25, 8.0);
    let mut out: Vec<Laid> = Vec::new();
    for i in order {
        let label = &labels[i];
        let Some(anchor) = project(screen, label.at) else {
            continue;
        };
        let px = pixel_size(label.kind.points(), screen.scale);
        let line = font.line(&label.text, f32::from(px));
        if line.glyphs.is_empty() {
            continue;
        }
        // The glyph images reach past the ink by the halo, and up to a pixel more where
        // the pen and the ink's edge are rounded to whole pixels.
        let margin = halo_pad(px) as f32 + 2.0;
        let w = (line.ink_right - line.ink_left + 2.0 * margin).ceil();
        let h = (line.ascent + line.descent + 2.0 * margin).ceil();
        let (step_x, step_y) = (w + gap, h + gap);
        let candidates = [
            (0.0, 0.0),
            (0.0, 1.0),
            (0.0, -1.0),
            (1.0, 0.0),
            (-1.0, 0.0),
            (0.0, 2.0),
            (0.0, -2.0),
            (1.0, 1.0),
            (-1.0, 1.0),
            (1.0, -1.0),
            (-1.0, -1.0),
        ];
        let found = candidates.iter().find_map(|&(dx, dy)| {
            // Whole pixels, so glyphs sample the atlas texel for texel.
            let x0 = (anchor[0] - w / 2.0 + dx * step_x).round();
            let y0 = (anchor[1] - h / 2.0 + dy * step_y).round();
            let rect = [x0, y0, x0 + w, y0 + h];
            // Whole or not at all: a label cut by the edge misreads ("-1m" as "m").
            let on_screen = rect[0] >= 0.0 && rect[2] <= sw && rect[1] >= 0.0 && rect[3] <= sh;
            let padded = [rect[0] - gap, rect[1] - gap, rect[2] + gap, rect[3] + gap];
            let free = out.iter().all(|o| {
                let r = o.placed.rect;
                !(padded[0] < r[2] && r[0] < padded[2] && padded[1] < r[3] && r[1] < padded[3])
            });
            (on_screen && free).then_some(rect)
        });
        let Some(rect) = found else { continue };
        out.push(Laid {
            placed: PlacedLabel {
                text: label.text.clone(),
                kind: label.kind,
                rect,
                color: [0; 3],
                halo: [0; 3],
            },
            label_index: i,
            px,
            pen: [
                (rect[0] + margin - line.ink_left).round(),
                (rect[1] + margin + line.ascent).round(),
            ],
            line,
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paint::Paint;
    use crate::text::LabelKind;

    #[test]
    fn two_labels_at_one_point_do_not_overlap_and_the_first_in_priority_stays_put() {
        let Ok(font) = Font::new() else {
            panic!("font")
        };
        let label = |text: &str, kind| Label {
            text: text.to_owned(),
            at: DVec3::ZERO,
            kind,
            paint: Paint::srgb(0, 0, 0),
            halo: None,
        };
        let screen = Screen {
            view_proj: Mat4::IDENTITY,
            origin: DVec3::ZERO,
            size: [400, 300],
            scale: 1.0,
        };
        let labels = [
            label("Q FREE", LabelKind::Free),
            label("CAPTURE", LabelKind::Zone),
        ];
        let laid = lay_out(&font, &labels, &screen);
        assert_eq!(laid.len(), 2);
        assert_eq!(laid[0].placed.text, "CAPTURE");
        let r = laid[0].placed.rect;
        assert!((r[0] + r[2] - 400.0).abs() <= 1.0 && (r[1] + r[3] - 300.0).abs() <= 1.0);
        assert!(!laid[0].placed.overlaps(&laid[1].placed));
        // Crowded out entirely: a label with nowhere free is left out, never drawn over another.
        let many: Vec<Label> = (0..200)
            .map(|_| label("ICR AT INFINITY", LabelKind::Icr))
            .collect();
        let laid = lay_out(&font, &many, &screen);
        assert!(laid.len() < 200);
        for (i, a) in laid.iter().enumerate() {
            for b in &laid[i + 1..] {
                assert!(!a.placed.overlaps(&b.placed));
            }
        }
    }
}
