//! The labels' typeface: Hack, the app's monospace font, from `omnimod-fonts`,
//! so the web page carries no second copy of it. Its serifed "I" keeps a module's
//! type "I" / "II" from reading as a bar, "1" or "11", as egui's Ubuntu Light does.
//! Outlines come from skrifa and are filled with `vello_cpu`, as egui does.

use skrifa::instance::{LocationRef, Size};
use skrifa::outline::{DrawSettings, OutlineGlyphCollection, OutlinePen};
use skrifa::{FontRef, GlyphId, MetadataProvider as _};
use vello_cpu::kurbo::{BezPath, Shape as _};
use vello_cpu::{color, kurbo};

/// The font file the labels are set in.
pub const FONT_BYTES: &[u8] = omnimod_fonts::MONOSPACE;

#[derive(Debug, thiserror::Error)]
pub enum FontError {
    #[error("the labels' font could not be read: {0}")]
    Read(String),
}

/// One parsed font face.
pub struct Font {
    font: FontRef<'static>,
    outlines: OutlineGlyphCollection<'static>,
}

impl std::fmt::Debug for Font {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Font").finish_non_exhaustive()
    }
}

/// A glyph of a laid-out line: which glyph, and its pen position (pixels from the line's start).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlacedGlyph {
    pub id: GlyphId,
    pub x: f32,
}

/// A line of text set at one pixel size.
#[derive(Clone, Debug, PartialEq)]
pub struct Line {
    pub glyphs: Vec<PlacedGlyph>,
    /// Advance width of the whole line (pixels).
    pub width: f32,
    /// Above and below the baseline (pixels, both positive), glyphs' ink included.
    pub ascent: f32,
    pub descent: f32,
    /// How far the ink reaches left of the pen's start (0 or less) and right of it.
    pub ink_left: f32,
    pub ink_right: f32,
}

/// A glyph's coverage (0 to 255), rows from the top, and where its top-left corner sits
/// relative to the pen position on the baseline (pixels, y down).
#[derive(Clone, Debug, PartialEq)]
pub struct Coverage {
    pub width: u32,
    pub height: u32,
    pub left: i32,
    pub top: i32,
    pub alpha: Vec<u8>,
}

impl Font {
    pub fn new() -> Result<Self, FontError> {
        let font = FontRef::new(FONT_BYTES).map_err(|e| FontError::Read(e.to_string()))?;
        let outlines = font.outline_glyphs();
        Ok(Self { font, outlines })
    }

    /// The glyph for `c`, if the font has one (a space has one, with no outline).
    pub fn glyph(&self, c: char) -> Option<GlyphId> {
        self.font
            .charmap()
            .map(c)
            .filter(|id| *id != GlyphId::NOTDEF)
    }

    /// The characters of `text` the font lacks.
    pub fn missing(&self, text: &str) -> Vec<char> {
        text.chars().filter(|&c| self.glyph(c).is_none()).collect()
    }

    /// Sets `text` on one line at `px` pixels per em; a character without a glyph is skipped.
    pub fn line(&self, text: &str, px: f32) -> Line {
        let size = Size::new(px);
        let metrics = self.font.metrics(size, LocationRef::default());
        let advances = self.font.glyph_metrics(size, LocationRef::default());
        let mut x = 0.0;
        let (mut ascent, mut descent) = (metrics.ascent, -metrics.descent);
        let (mut ink_left, mut ink_right) = (0.0f32, 0.0f32);
        let mut glyphs = Vec::with_capacity(text.len());
        for c in text.chars() {
            let Some(id) = self.glyph(c) else { continue };
            glyphs.push(PlacedGlyph { id, x });
            if let Some(b) = advances.bounds(id) {
                ink_left = ink_left.min(x + b.x_min);
                ink_right = ink_right.max(x + b.x_max);
                ascent = ascent.max(b.y_max);
                descent = descent.max(-b.y_min);
            }
            x += advances.advance_width(id).unwrap_or(0.0);
        }
        Line {
            glyphs,
            width: x,
            ascent,
            descent,
            ink_left,
            ink_right: ink_right.max(x),
        }
    }

    /// The glyph `id` filled at `px` pixels per em; `None` for one with no outline (a space).
    pub fn rasterise(&self, id: GlyphId, px: f32) -> Option<Coverage> {
        let outline = self.outlines.get(id)?;
        let mut path = BezPath::new();
        let settings = DrawSettings::unhinted(Size::new(px), LocationRef::default());
        outline.draw(settings, &mut Pen(&mut path)).ok()?;
        let bounds = path.bounding_box().expand();
        let (width, height) = (bounds.width() as u16, bounds.height() as u16);
        if width == 0 || height == 0 {
            return None;
        }
        let mut ctx = vello_cpu::RenderContext::new(width, height);
        ctx.set_transform(kurbo::Affine::translate((-bounds.x0, -bounds.y0)));
        ctx.set_paint(color::OpaqueColor::<color::Srgb>::WHITE);
        ctx.fill_path(&path);
        let mut pixmap = vello_cpu::Pixmap::new(width, height);
        let mut resources = vello_cpu::Resources::new();
        ctx.render(&mut pixmap, &mut resources);
        // Premultiplied white: any channel is the coverage.
        let alpha = pixmap
            .data_as_u8_slice()
            .chunks_exact(4)
            .map(|px| px[3])
            .collect();
        Some(Coverage {
            width: u32::from(width),
            height: u32::from(height),
            left: bounds.x0 as i32,
            top: bounds.y0 as i32,
            alpha,
        })
    }
}

/// Font units to a path with y down, as images are.
struct Pen<'a>(&'a mut BezPath);

impl OutlinePen for Pen<'_> {
    fn move_to(&mut self, x: f32, y: f32) {
        self.0.move_to((f64::from(x), -f64::from(y)));
    }

    fn line_to(&mut self, x: f32, y: f32) {
        self.0.line_to((f64::from(x), -f64::from(y)));
    }

    fn quad_to(&mut self, cx0: f32, cy0: f32, x: f32, y: f32) {
        self.0.quad_to(
            (f64::from(cx0), -f64::from(cy0)),
            (f64::from(x), -f64::from(y)),
        );
    }

    fn curve_to(&mut self, cx0: f32, cy0: f32, cx1: f32, cy1: f32, x: f32, y: f32) {
        self.0.curve_to(
            (f64::from(cx0), -f64::from(cy0)),
            (f64::from(cx1), -f64::from(cy1)),
            (f64::from(x), -f64::from(y)),
        );
    }

    fn close(&mut self) {
        self.0.close_path();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_font_reads_and_fills_its_glyphs() {
        let Ok(font) = Font::new() else {
            panic!("the font");
        };
        let line = font.line("CAPTURE", 20.0);
        assert_eq!(line.glyphs.len(), 7);
        assert!(line.width > 60.0 && line.ascent > 10.0 && line.descent > 0.0);
        let Some(p) = font.glyph('P').and_then(|id| font.rasterise(id, 20.0)) else {
            panic!("no P");
        };
        assert!(p.height >= 12 && p.alpha.contains(&255));
        assert!(
            font.glyph(' ')
                .and_then(|id| font.rasterise(id, 20.0))
                .is_none()
        );
        assert_eq!(font.missing("Q FREE\u{E000}"), vec!['\u{E000}']);
    }
}
