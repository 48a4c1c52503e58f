//! The app's and the scene's typefaces, as bytes. `subset.py` makes them from the fonts egui
//! bundles (`epaint_default_fonts` 0.37), keeping every outline and kerning pair of the
//! characters listed there and dropping the TrueType hinting, which egui's rasteriser replaces
//! with its own auto-hinter. Together they are about 110 KB gzipped where egui's two are 320 KB:
//! the web page's download budget (BENCHMARKS.md).

/// Ubuntu Light, derivative Omnimod: every text of the app. Latin (Spanish and the other
/// Latin-script European languages), Greek, Cyrillic, punctuation, arrows,
/// mathematical and technical symbols, box drawing and geometric shapes, as far as
/// Ubuntu Light has them.
pub const PROPORTIONAL: &[u8] = include_bytes!("../files/Ubuntu-Light-derivative-Omnimod.ttf");

/// Hack, derivative Omnimod: numbers, code and the scene's labels. Latin to Latin
/// Extended-A, Greek, punctuation, arrows, mathematical operators, box drawing and
/// geometric shapes; the app's monospace family falls back to [`PROPORTIONAL`] for the rest.
pub const MONOSPACE: &[u8] = include_bytes!("../files/Hack-derivative-Omnimod.ttf");

/// The names the app registers the fonts under.
pub const PROPORTIONAL_NAME: &str = "Ubuntu-Light";
/// See [`PROPORTIONAL_NAME`].
pub const MONOSPACE_NAME: &str = "Hack";

#[cfg(test)]
mod tests {
    use super::*;

    /// A TrueType font file starts with version 1.0 and names its tables in its directory.
    fn tables(font: &[u8]) -> Vec<String> {
        assert_eq!(&font[..4], &[0, 1, 0, 0], "a TrueType font");
        let count = usize::from(u16::from_be_bytes([font[4], font[5]]));
        (0..count)
            .map(|i| String::from_utf8_lossy(&font[12 + 16 * i..16 + 16 * i]).into_owned())
            .collect()
    }

    #[test]
    fn both_fonts_keep_their_outlines_metrics_and_kerning_and_drop_the_hinting() {
        for font in [PROPORTIONAL, MONOSPACE] {
            let t = tables(font);
            for needed in ["cmap", "glyf", "loca", "hmtx", "head", "name"] {
                assert!(t.iter().any(|n| n == needed), "{needed} missing: {t:?}");
            }
            for dropped in ["fpgm", "prep", "cvt "] {
                assert!(!t.iter().any(|n| n == dropped), "{dropped} kept: {t:?}");
            }
        }
        assert!(tables(PROPORTIONAL).iter().any(|n| n == "GPOS"), "kerning");
    }
}
