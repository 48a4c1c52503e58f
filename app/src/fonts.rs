//! The fonts the app's text is drawn with: Ubuntu Light for text and Hack for numbers and code,
//! the faces egui bundles, cut to a classroom's characters (`omnimod-fonts`, 110 KB of the page
//! gzipped against 320 KB for egui's whole files). A character they lack is drawn as a box, on the
//! web and on the desktop alike, so the app's own text must stay within them: the test here reads
//! every string and char literal of the workspace's shipped code and checks each non-ASCII
//! character against the fonts; another checks what students type (Spanish, Greek, Cyrillic).

use std::sync::Arc;

use egui::FontFamily;
use egui::epaint::text::{FontData, FontDefinitions};
use omnimod_fonts::{MONOSPACE, MONOSPACE_NAME, PROPORTIONAL, PROPORTIONAL_NAME};

/// The app's fonts: each family falls back on the other face for what it lacks.
#[must_use]
pub fn definitions() -> FontDefinitions {
    let mut d = FontDefinitions::empty();
    d.font_data.insert(
        PROPORTIONAL_NAME.to_owned(),
        Arc::new(FontData::from_static(PROPORTIONAL)),
    );
    d.font_data.insert(
        MONOSPACE_NAME.to_owned(),
        Arc::new(FontData::from_static(MONOSPACE)),
    );
    d.families.insert(
        FontFamily::Proportional,
        vec![PROPORTIONAL_NAME.to_owned(), MONOSPACE_NAME.to_owned()],
    );
    d.families.insert(
        FontFamily::Monospace,
        vec![MONOSPACE_NAME.to_owned(), PROPORTIONAL_NAME.to_owned()],
    );
    d
}

/// Sets the app's fonts on `ctx`.
pub fn install(ctx: &egui::Context) {
    ctx.set_fonts(definitions());
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use std::path::{Path, PathBuf};

    use egui::epaint::text::{Fonts, TextOptions};
    use egui::{FontFamily, FontId};

    /// The characters inside string and char literals of Rust source, comments skipped.
    fn literal_chars(src: &str) -> Vec<char> {
        let chars: Vec<char> = src.chars().collect();
        let mut found = Vec::new();
        let mut i = 0;
        let ident = |c: char| c.is_alphanumeric() || c == '_';
        while i < chars.len() {
            let rest = &chars[i..];
            match rest {
                ['/', '/', ..] => {
                    while i < chars.len() && chars[i] != '\n' {
                        i += 1;
                    }
                }
                ['/', '*', ..] => {
                    let mut depth = 0;
                    while i < chars.len() {
                        match &chars[i..] {
                            ['/', '*', ..] => {
                                depth += 1;
                                i += 2;
                            }
                            ['*', '/', ..] => {
                                depth -= 1;
                                i += 2;
                                if depth == 0 {
                                    break;
                                }
                            }
                            _ => i += 1,
                        }
                    }
                }
                ['r', '"' | '#', ..] if i == 0 || !ident(chars[i - 1]) => {
                    let hashes = rest[1..].iter().take_while(|&&c| c == '#').count();
                    let open = i + 1 + hashes;
                    if chars.get(open) != Some(&'"') {
                        i += 1;
                        continue;
                    }
                    let mut j = open + 1;
                    while j < chars.len() {
                        let closes = chars[j] == '"'
                            && chars[j + 1..]
                                .iter()
                                .take(hashes)
                                .filter(|&&c| c == '#')
                                .count()
                                == hashes;
                        if closes {
                            break;
                        }
                        found.push(chars[j]);
                        j += 1;
                    }
                    i = j + 1 + hashes;
                }
                ['"', ..] => {
                    i += 1;
                    while i < chars.len() && chars[i] != '"' {
                        if chars[i] == '\\' {
                            i += 1;
                        } else {
                            found.push(chars[i]);
                        }
                        i += 1;
                    }
                    i += 1;
                }
                // A char literal ('x', '\n'); a lifetime ('a) has no closing quote after one char.
                ['\'', '\\', ..] => {
                    i += 2;
                    while i < chars.len() && chars[i] != '\'' {
                        i += 1;
                    }
                    i += 1;
                }
                ['\'', c, '\'', ..] => {
                    found.push(*c);
                    i += 3;
                }
                _ => i += 1,
            }
        }
        found
    }

    /// The shipped part of a source file: the tests come last, after the first `#[cfg(test)]`.
    fn shipped(src: &str) -> &str {
        src.find("#[cfg(test)]").map_or(src, |at| &src[..at])
    }

    fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
        let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        for entry in entries {
            let path = entry.unwrap().path();
            if path.is_dir() {
                rust_files(&path, out);
            } else if path.extension().is_some_and(|e| e == "rs")
                // A module's tests kept in a file of their own (`#[path = "x_tests.rs"]`).
                && !path.to_string_lossy().ends_with("_tests.rs")
            {
                out.push(path);
            }
        }
    }

    /// Every non-ASCII character in the literals of the workspace crates' `src/` (not the tests
    /// crate, which draws nothing), with the file it first appears in.
    fn workspace_text() -> Vec<(char, PathBuf)> {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let mut files = Vec::new();
        for entry in std::fs::read_dir(&root).unwrap() {
            let krate = entry.unwrap().path();
            let name = krate.file_name().unwrap_or_default();
            if name != "tests" && krate.join("Cargo.toml").is_file() && krate.join("src").is_dir() {
                rust_files(&krate.join("src"), &mut files);
            }
        }
        assert!(files.len() > 20, "found only {} source files", files.len());
        let mut text: Vec<(char, PathBuf)> = Vec::new();
        for file in files {
            let src = std::fs::read_to_string(&file).unwrap();
            for c in literal_chars(shipped(&src)) {
                if !c.is_ascii() && !text.iter().any(|(seen, _)| *seen == c) {
                    text.push((c, file.strip_prefix(&root).unwrap_or(&file).to_path_buf()));
                }
            }
        }
        text
    }

    fn bundled_fonts() -> Fonts {
        Fonts::new(TextOptions::default(), super::definitions())
    }

    #[test]
    fn literals_are_read_and_comments_skipped() {
        let src = "// é in a comment\n/* ω /* nested θ */ ° */ fn f<'a>(x: &'a str) {\n\
                   let _ = (\"x = {} mm, heading {}°\", 'ω', '\\n', r#\"J · \"v\"\"#, b'x', \"\\\"…\");";
        let found: String = literal_chars(src)
            .into_iter()
            .filter(|c| !c.is_ascii())
            .collect();
        assert_eq!(found, "°ω·…");
    }

    #[test]
    fn the_tests_of_a_file_are_not_shipped() {
        let src = "const A: &str = \"°\";\n#[cfg(test)]\nmod tests { const B: &str = \"🤖\"; }";
        assert_eq!(literal_chars(shipped(src)), vec!['°']);
    }

    #[test]
    fn every_character_the_app_prints_has_a_glyph() {
        let text = workspace_text();
        // The app's own text has degrees, Greek letters and ellipses: the scan must see them.
        for expected in ['°', 'ω', '…'] {
            assert!(
                text.iter().any(|(c, _)| *c == expected),
                "{expected:?} not found: {text:?}"
            );
        }
        let mut fonts = bundled_fonts();
        let id = FontId::new(14.0, FontFamily::Monospace);
        let missing: Vec<String> = text
            .iter()
            .filter(|(c, _)| !fonts.has_glyph(&id, *c))
            .map(|(c, file)| format!("{c:?} (U+{:04X}) in {}", *c as u32, file.display()))
            .collect();
        assert!(
            missing.is_empty(),
            "no glyph in the bundled fonts for {missing:?}"
        );
    }

    #[test]
    fn the_text_fonts_cover_what_users_type() {
        let mut fonts = bundled_fonts();
        for family in [FontFamily::Proportional, FontFamily::Monospace] {
            let id = FontId::new(14.0, family);
            for text in [
                "Émile's chain: 3 modules",
                "Ünïcode façade",
                "θ ω ° × − · … §",
                "Быстро",
                "¿Por qué? ¡Año, pingüino, corazón, Núñez!",
                "Łódź, Ærø, İstanbul, Đorđe",
                "→ ← ↑ ↓ ≤ ≥ ≈ √ ■ ▶",
            ] {
                assert!(fonts.has_glyphs(&id, text), "{text:?} in {id:?}");
            }
        }
    }

    #[test]
    fn the_emoji_fonts_stay_out_of_the_download() {
        let mut fonts = bundled_fonts();
        let id = FontId::proportional(14.0);
        for emoji in ['🤖', '✔', '🔍'] {
            assert!(
                !fonts.has_glyph(&id, emoji),
                "{emoji:?} has a bundled glyph: an emoji font is back in"
            );
        }
    }
}
