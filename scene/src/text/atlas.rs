//! The glyph atlas: every glyph a frame's labels need, filled at its pixel size with
//! its halo beside it, packed in shelves into one texture. Red is the glyph's
//! coverage, green its halo (the coverage grown by a few pixels), so one sample
//! gives both and a label reads on any background.

use std::collections::HashMap;

use skrifa::GlyphId;

use super::font::{Coverage, Font};

/// The atlas starts this big and doubles up to the device's limit when it fills.
pub const START_SIDE: u32 = 512;

/// Where a glyph's image lies in the atlas, and where its top-left corner goes
/// relative to the pen position on the baseline (pixels, y down).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Entry {
    pub x: u32,
    pub y: u32,
    pub width: u32,
    pub height: u32,
    pub left: i32,
    pub top: i32,
}

/// The atlas is full: it must grow or start again.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Full;

#[derive(Debug)]
pub struct Atlas {
    side: u32,
    /// RGBA8 rows from the top.
    pixels: Vec<u8>,
    /// `None` for a glyph with nothing to draw (a space).
    entries: HashMap<(GlyphId, u16), Option<Entry>>,
    shelf_x: u32,
    shelf_y: u32,
    shelf_height: u32,
    /// The pixels changed since the texture was last written.
    pub dirty: bool,
}

/// The halo's radius around glyphs set at `px` pixels per em.
pub fn halo_radius(px: u16) -> f32 {
    (f32::from(px) * 0.12).max(1.6)
}

/// The whole pixels a glyph's image reaches past its ink on each side: the halo and its soft edge.
pub fn halo_pad(px: u16) -> u32 {
    halo_radius(px).ceil() as u32 + 1
}

/// A block of solid halo in the atlas's corner, for a label's backing box.
const SOLID: u32 = 4;

impl Atlas {
    pub fn new(side: u32) -> Self {
        let mut pixels = vec![0; (side * side * 4) as usize];
        for y in 0..SOLID.min(side) {
            for x in 0..SOLID.min(side) {
                pixels[((y * side + x) * 4 + 1) as usize] = 255;
            }
        }
        Self {
            side,
            pixels,
            entries: HashMap::new(),
            shelf_x: SOLID + 1,
            shelf_y: 0,
            shelf_height: SOLID + 1,
            dirty: true,
        }
    }

    /// Atlas coordinates inside the solid block: sampled there, a quad is all halo.
    pub fn solid_uv(&self) -> [f32; 2] {
        let c = SOLID as f32 / 2.0 / self.side as f32;
        [c, c]
    }

    pub fn side(&self) -> u32 {
        self.side
    }

    pub fn pixels(&self) -> &[u8] {
        &self.pixels
    }

    /// The glyph `id` at `px` pixels per em, filled and packed the first time it is asked for.
    pub fn glyph(&mut self, font: &Font, id: GlyphId, px: u16) -> Result<Option<Entry>, Full> {
        if let Some(entry) = self.entries.get(&(id, px)) {
            return Ok(*entry);
        }
        let entry = match font.rasterise(id, f32::from(px)) {
            Some(coverage) => Some(self.insert(&with_halo(&coverage, halo_radius(px)))?),
            None => None,
        };
        self.entries.insert((id, px), entry);
        Ok(entry)
    }

    fn insert(&mut self, glyph: &Haloed) -> Result<Entry, Full> {
        // One pixel of space around each glyph so linear sampling never reads a neighbour.
        let (w, h) = (glyph.width + 1, glyph.height + 1);
        if self.shelf_x + w > self.side {
            self.shelf_y += self.shelf_height;
            self.shelf_x = 0;
            self.shelf_height = 0;
        }
        if w > self.side || self.shelf_y + h > self.side {
            return Err(Full);
        }
        let (x0, y0) = (self.shelf_x, self.shelf_y);
        for row in 0..glyph.height {
            for col in 0..glyph.width {
                let src = (row * glyph.width + col) as usize;
                let dst = (((y0 + row) * self.side + x0 + col) * 4) as usize;
                self.pixels[dst] = glyph.fill[src];
                self.pixels[dst + 1] = glyph.halo[src];
                self.pixels[dst + 3] = 255;
            }
        }
        self.shelf_x += w;
        self.shelf_height = self.shelf_height.max(h);
        self.dirty = true;
        Ok(Entry {
            x: x0,
            y: y0,
            width: glyph.width,
            height: glyph.height,
            left: glyph.left,
            top: glyph.top,
        })
    }
}

/// A glyph's coverage padded for its halo, and the halo.
struct Haloed {
    width: u32,
    height: u32,
    left: i32,
    top: i32,
    fill: Vec<u8>,
    halo: Vec<u8>,
}

/// Grows the coverage by `radius` pixels with a soft edge: each pixel takes the strongest
/// coverage within reach, weakened by how far past the radius it lies.
fn with_halo(c: &Coverage, radius: f32) -> Haloed {
    let pad = radius.ceil() as u32 + 1;
    let (width, height) = (c.width + 2 * pad, c.height + 2 * pad);
    let mut fill = vec![0u8; (width * height) as usize];
    for y in 0..c.height {
        for x in 0..c.width {
            fill[((y + pad) * width + x + pad) as usize] = c.alpha[(y * c.width + x) as usize];
        }
    }
    let reach = pad as i32;
    let mut halo = vec![0u8; fill.len()];
    for y in 0..height as i32 {
        for x in 0..width as i32 {
            let mut best = 0.0f32;
            for dy in -reach..=reach {
                for dx in -reach..=reach {
                    let (sx, sy) = (x + dx, y + dy);
                    if sx < 0 || sy < 0 || sx >= width as i32 || sy >= height as i32 {
                        continue;
                    }
                    let a = f32::from(fill[(sy * width as i32 + sx) as usize]);
                    if a <= best {
                        continue;
                    }
                    let d = ((dx * dx + dy * dy) as f32).sqrt();
                    let weight = (radius + 0.5 - d).clamp(0.0, 1.0);
                    best = best.max(a * weight);
                }
            }
            halo[(y * width as i32 + x) as usize] = best.round() as u8;
        }
    }
    Haloed {
        width,
        height,
        left: c.left - pad as i32,
        top: c.top - pad as i32,
        fill,
        halo,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn font() -> Font {
        match Font::new() {
            Ok(f) => f,
            Err(e) => panic!("{e}"),
        }
    }

    #[test]
    fn a_glyph_is_packed_once_with_its_halo_around_it() {
        let font = font();
        let mut atlas = Atlas::new(128);
        let Some(id) = font.glyph('Q') else {
            panic!("no Q")
        };
        let Ok(Some(e)) = atlas.glyph(&font, id, 18) else {
            panic!("not packed")
        };
        assert_eq!(atlas.glyph(&font, id, 18), Ok(Some(e)));
        let at = |x: u32, y: u32, c: usize| atlas.pixels()[((y * 128 + x) * 4) as usize + c];
        // The halo covers every glyph pixel and more.
        let (mut fill, mut halo) = (0, 0);
        for y in e.y..e.y + e.height {
            for x in e.x..e.x + e.width {
                fill += usize::from(at(x, y, 0) > 128);
                halo += usize::from(at(x, y, 1) > 128);
                assert!(at(x, y, 1) >= at(x, y, 0).saturating_sub(1));
            }
        }
        assert!(fill > 20 && halo > 2 * fill, "{fill} {halo}");
    }

    #[test]
    fn a_full_atlas_says_so() {
        let font = font();
        let mut atlas = Atlas::new(32);
        let full = "CAPTURE"
            .chars()
            .filter_map(|c| font.glyph(c))
            .any(|id| atlas.glyph(&font, id, 24).is_err());
        assert!(full);
    }
}
