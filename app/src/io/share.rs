//! Scenarios in links: `https://…/#scenario=z.<base64url of the deflated scenario file>`.
//!
//! The fragment never reaches a server, so a teacher can hand out a link to a
//! static page and the scenario travels with it. base64url (RFC 4648 §5, no
//! padding) keeps the text free of characters a chat program or e-mail client
//! would escape or cut at; deflate makes the link about a third as long.
//!
//! Links made before deflate carry the file's base64url alone, and still open:
//! their value never starts with `z.`, because `.` is not a base64url character.

use base64::Engine as _;
use base64::engine::{DecodePaddingMode, GeneralPurpose, GeneralPurposeConfig};
use omnimod_sim::{Scenario, ScenarioError, limits};

const KEY: &str = "scenario";

/// What starts a deflated value: the second format of links.
pub const DEFLATED: &str = "z.";

/// The longest encoded value read: what a file of `limits::FILE_BYTES` encodes to.
/// Checked before decoding, so a huge link costs no memory.
pub const MAX_ENCODED: usize = limits::FILE_BYTES.div_ceil(3) * 4;

/// base64url without padding; a padded value (a tool that "fixes" the link) has
/// its padding cut before decoding, and stray bits in the last character are
/// ignored, as the first format's own decoder did.
const BASE64URL: GeneralPurpose = GeneralPurpose::new(
    &base64::alphabet::URL_SAFE,
    GeneralPurposeConfig::new()
        .with_encode_padding(false)
        .with_decode_padding_mode(DecodePaddingMode::RequireNone)
        .with_decode_allow_trailing_bits(true),
);

/// Why a link that names a scenario could not be read. Displays as one line.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LinkError {
    #[error("the link is damaged: it has no scenario after \"scenario=\"")]
    Empty,
    #[error(
        "the link is damaged: {found:?} (character {position}) cannot be part of a scenario; was the link copied in full?"
    )]
    BadCharacter { found: char, position: usize },
    #[error("the link is damaged: it was cut short; was the link copied in full?")]
    CutShort,
    #[error(
        "the link is damaged: the scenario in it cannot be unpacked; was the link copied in full?"
    )]
    CannotUnpack,
    #[error("the link is damaged: the scenario in it is not text")]
    NotText,
    #[error("the link is too long: {length} characters, at most {max}", max = MAX_ENCODED)]
    TooLong { length: usize },
    #[error("the link is refused: it unpacks to more than {max} bytes", max = limits::FILE_BYTES)]
    TooLarge,
    #[error("the link's scenario cannot be used: {0}")]
    Scenario(#[from] ScenarioError),
}

/// A link cut short: the student's most likely mistake, said plainly.
pub const CUT_SHORT: &str =
    "This link is damaged or cut short (it ends too early); nothing was loaded.";
const DAMAGED: &str =
    "This link is damaged (it holds characters a link never has); nothing was loaded.";
const TOO_LONG: &str = "This link is too long to open; nothing was loaded.";
const UNUSABLE: &str = "What this link carries cannot be used here; nothing was loaded.";

/// A link that cannot be opened, as a student is told: one plain sentence, and the
/// technical detail (a parser's words) for the "details" toggle.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{detail}")]
pub struct LinkProblem {
    pub headline: &'static str,
    pub detail: String,
}

impl LinkProblem {
    /// A problem in the JSON the link unpacked to: cut short if the parser ran out of text.
    pub fn in_json(detail: String) -> Self {
        let cut = detail.contains("EOF while parsing");
        Self {
            headline: if cut { CUT_SHORT } else { UNUSABLE },
            detail,
        }
    }
}

impl From<LinkError> for LinkProblem {
    fn from(e: LinkError) -> Self {
        let headline = match &e {
            LinkError::Empty | LinkError::CutShort | LinkError::CannotUnpack => CUT_SHORT,
            LinkError::BadCharacter { .. } | LinkError::NotText => DAMAGED,
            LinkError::TooLong { .. } | LinkError::TooLarge => TOO_LONG,
            LinkError::Scenario(inner) => return Self::in_json(format!("{e}: {inner}")),
        };
        Self {
            headline,
            detail: e.to_string(),
        }
    }
}

/// `#scenario=…` for `scenario`; append it to the page's address (without its own fragment).
#[must_use]
pub fn fragment(scenario: &Scenario) -> String {
    format!("#{KEY}={}", pack(compact(&scenario.to_json()).as_bytes()))
}

/// A file's JSON without the layout: the file format is pretty-printed for people.
#[must_use]
pub fn compact(pretty: &str) -> String {
    serde_json::from_str::<serde_json::Value>(pretty)
        .map_or_else(|_| pretty.to_owned(), |v| v.to_string())
}

/// The page address `page` (any fragment it has dropped) pointing at `scenario`.
#[must_use]
pub fn link(page: &str, scenario: &Scenario) -> String {
    let base = page.split_once('#').map_or(page, |(base, _)| base);
    format!("{base}{}", fragment(scenario))
}

/// The scenario in a link: a whole address, `#scenario=…`, or the text after `#`.
///
/// `Ok(None)` means the link names no scenario (an ordinary link); an error means
/// it names one that cannot be read.
pub fn from_link(text: &str) -> Result<Option<Scenario>, LinkError> {
    let Some(value) = fragment_value(text.trim(), KEY) else {
        return Ok(None);
    };
    let json = unpack(value)?;
    Ok(Some(Scenario::from_json(&json)?))
}

/// The value of `key` in a link's fragment (a whole address, `#key=...`, or the
/// text after `#`), if it has one; other keys (`&view=top`) are skipped.
pub fn fragment_value<'a>(text: &'a str, key: &str) -> Option<&'a str> {
    let fragment = match text.split_once('#') {
        Some((_, after)) => after,
        // An address without a fragment is an ordinary link, even if its query
        // happens to say `scenario=`.
        None if text.contains("://") => return None,
        None => text,
    };
    fragment
        .split('&')
        .find_map(|pair| pair.strip_prefix(key)?.strip_prefix('='))
}

/// `bytes` as a link carries them: deflated, in base64url, marked as such.
#[must_use]
pub fn pack(bytes: &[u8]) -> String {
    let level = miniz_oxide::deflate::CompressionLevel::BestCompression as u8;
    let deflated = miniz_oxide::deflate::compress_to_vec(bytes, level);
    format!("{DEFLATED}{}", BASE64URL.encode(deflated))
}

/// The text a link's value carries, in either format, or why it cannot be read.
/// What it unpacks to is capped at `limits::FILE_BYTES`, as a file is.
pub fn unpack(value: &str) -> Result<String, LinkError> {
    let (deflated, coded) = match value.strip_prefix(DEFLATED) {
        Some(rest) => (true, rest),
        None => (false, value),
    };
    if coded.is_empty() {
        return Err(LinkError::Empty);
    }
    if coded.len() > MAX_ENCODED {
        return Err(LinkError::TooLong {
            length: value.chars().count(),
        });
    }
    let skipped = value.len() - coded.len();
    let bytes = decode(coded, skipped)?;
    let bytes = if deflated {
        // One byte past the cap is enough to know it is over (and a full file still fits).
        let limit = limits::FILE_BYTES.saturating_add(1);
        miniz_oxide::inflate::decompress_to_vec_with_limit(&bytes, limit).map_err(|e| {
            match e.status {
                miniz_oxide::inflate::TINFLStatus::HasMoreOutput => LinkError::TooLarge,
                _ => LinkError::CannotUnpack,
            }
        })?
    } else {
        bytes
    };
    if bytes.len() > limits::FILE_BYTES {
        return Err(LinkError::TooLarge);
    }
    String::from_utf8(bytes).map_err(|_| LinkError::NotText)
}

/// The bytes base64url `text` holds; `skipped` characters came before it in the value.
fn decode(text: &str, skipped: usize) -> Result<Vec<u8>, LinkError> {
    let text = text.trim_end_matches('=');
    // Found here rather than from the decoder's byte offset, to name a whole character.
    let bad = text
        .chars()
        .enumerate()
        .find(|(_, c)| !(c.is_ascii_alphanumeric() || matches!(c, '-' | '_')));
    if let Some((index, found)) = bad {
        return Err(LinkError::BadCharacter {
            found,
            position: skipped + index + 1,
        });
    }
    BASE64URL.decode(text).map_err(|_| LinkError::CutShort)
}

#[cfg(test)]
#[path = "share_tests.rs"]
mod tests;
