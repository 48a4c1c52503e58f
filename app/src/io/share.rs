//! Scenarios in links: `https://…/#scenario=<base64url of the scenario file>`.
//!
//! The fragment never reaches a server, so a teacher can hand out a link to a
//! static page and the scenario travels with it. base64url (RFC 4648 §5, no
//! padding) keeps the text free of characters a chat program or e-mail client
//! would escape or cut at.

use omnimod_sim::{Scenario, ScenarioError, limits};

const KEY: &str = "scenario";

/// The longest encoded scenario read: what a file of `limits::FILE_BYTES` encodes to.
/// Checked before decoding, so a huge link costs no memory.
pub const MAX_ENCODED: usize = limits::FILE_BYTES.div_ceil(3) * 4;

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
    #[error("the link is damaged: the scenario in it is not text")]
    NotText,
    #[error("the link is too long: {length} characters, at most {max}", max = MAX_ENCODED)]
    TooLong { length: usize },
    #[error("the link's scenario cannot be used: {0}")]
    Scenario(#[from] ScenarioError),
}

/// `#scenario=…` for `scenario`; append it to the page's address (without its own fragment).
#[must_use]
pub fn fragment(scenario: &Scenario) -> String {
    // The file format is pretty-printed for people; a link is shorter without the layout.
    let pretty = scenario.to_json();
    let compact =
        serde_json::from_str::<serde_json::Value>(&pretty).map_or(pretty, |v| v.to_string());
    format!("#{KEY}={}", encode(compact.as_bytes()))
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
    let Some(value) = scenario_value(text.trim()) else {
        return Ok(None);
    };
    if value.is_empty() {
        return Err(LinkError::Empty);
    }
    if value.len() > MAX_ENCODED {
        return Err(LinkError::TooLong {
            length: value.chars().count(),
        });
    }
    let bytes = decode(value)?;
    let json = String::from_utf8(bytes).map_err(|_| LinkError::NotText)?;
    Ok(Some(Scenario::from_json(&json)?))
}

/// The value of the fragment's `scenario` key, if it has one.
fn scenario_value(text: &str) -> Option<&str> {
    fragment_value(text, KEY)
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

/// `bytes` in base64url without padding, as links carry files.
#[must_use]
pub fn encode_base64url(bytes: &[u8]) -> String {
    encode(bytes)
}

/// The bytes base64url `text` holds (padding tolerated), or why it is damaged.
pub fn decode_base64url(text: &str) -> Result<Vec<u8>, LinkError> {
    decode(text)
}

const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

fn encode(bytes: &[u8]) -> String {
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            chunk.get(1).copied().unwrap_or(0),
            chunk.get(2).copied().unwrap_or(0),
        ];
        let n = u32::from(b[0]) << 16 | u32::from(b[1]) << 8 | u32::from(b[2]);
        // A chunk of k bytes carries 8k bits: k + 1 characters hold them.
        for i in 0..=chunk.len() {
            let sextet = (n >> (18 - 6 * i)) & 0x3f;
            out.push(char::from(ALPHABET[sextet as usize]));
        }
    }
    out
}

fn sextet(c: u8) -> Option<u32> {
    let v = match c {
        b'A'..=b'Z' => c - b'A',
        b'a'..=b'z' => c - b'a' + 26,
        b'0'..=b'9' => c - b'0' + 52,
        b'-' => 62,
        b'_' => 63,
        _ => return None,
    };
    Some(u32::from(v))
}

fn decode(text: &str) -> Result<Vec<u8>, LinkError> {
    // Padding is not written, but a tool that "fixes" the link may add it.
    let text = text.trim_end_matches('=');
    let mut out = Vec::with_capacity(text.len() / 4 * 3 + 2);
    let mut chunk = [0u32; 4];
    let mut filled = 0;
    for (position, c) in text.char_indices() {
        let value = u8::try_from(c).ok().and_then(sextet);
        let Some(value) = value else {
            return Err(LinkError::BadCharacter {
                found: c,
                position: text[..position].chars().count() + 1,
            });
        };
        chunk[filled] = value;
        filled += 1;
        if filled == 4 {
            push_bytes(&mut out, chunk, 3);
            filled = 0;
        }
    }
    match filled {
        0 => {}
        // One character holds 6 bits: not even one byte.
        1 => return Err(LinkError::CutShort),
        n => push_bytes(&mut out, chunk, n - 1),
    }
    Ok(out)
}

/// The first `count` bytes of the 24 bits in four sextets.
fn push_bytes(out: &mut Vec<u8>, chunk: [u32; 4], count: usize) {
    let n = chunk[0] << 18 | chunk[1] << 12 | chunk[2] << 6 | chunk[3];
    out.extend_from_slice(&n.to_be_bytes()[1..=count]);
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use omnimod_sim::{
        Chain, Command, Geometry, Integrator, ModuleType, MotorLimit, PAPER_SEGMENT_S, Pose,
        Preset, RunConfig, Segment, Twist,
    };

    use super::*;

    fn paper() -> Scenario {
        Scenario::preset(Preset::Paper2, PAPER_SEGMENT_S)
    }

    fn hand_built() -> Scenario {
        let chain = Chain::new(
            vec![ModuleType::II, ModuleType::I, ModuleType::II],
            Geometry {
                r: 30.5,
                w: 70.0,
                p: 140.25,
            },
        )
        .unwrap();
        Scenario {
            chain,
            start_pose: Pose::new(-120.0, 35.5, 0.75),
            routine: vec![
                Segment {
                    command: Command::Twist(Twist::new(10.0, -80.0, 0.3)),
                    duration: 2.5,
                },
                Segment {
                    command: Command::Wheels(vec![1.0, -1.5, 0.25, 2.0, -0.5, 3.0]),
                    duration: 1.0,
                },
            ],
            config: RunConfig {
                dt: 0.005,
                integrator: Integrator::Exact,
                motor_limit: MotorLimit {
                    max_rpm: 60.0,
                    enforce: true,
                },
            },
            floor: omnimod_sim::scenario::FloorSetup::default(),
        }
    }

    #[test]
    fn base64url_matches_rfc_4648_vectors() {
        let vectors = [
            ("", ""),
            ("f", "Zg"),
            ("fo", "Zm8"),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg"),
            ("fooba", "Zm9vYmE"),
            ("foobar", "Zm9vYmFy"),
        ];
        for (plain, coded) in vectors {
            assert_eq!(encode(plain.as_bytes()), coded);
            assert_eq!(decode(coded).unwrap(), plain.as_bytes());
        }
        // The two characters that differ from standard base64.
        assert_eq!(encode(&[0xfb, 0xff]), "-_8");
        assert_eq!(decode("-_8").unwrap(), [0xfb, 0xff]);
    }

    #[test]
    fn every_byte_value_round_trips_at_every_length() {
        let bytes: Vec<u8> = (0..=255).collect();
        for end in 0..bytes.len() {
            let coded = encode(&bytes[..end]);
            assert!(!coded.contains('='));
            assert_eq!(decode(&coded).unwrap(), &bytes[..end]);
        }
    }

    #[test]
    fn scenarios_round_trip() {
        for scenario in [paper(), hand_built()] {
            scenario.validate().unwrap();
            let fragment = fragment(&scenario);
            assert!(fragment.starts_with("#scenario="));
            assert_eq!(from_link(&fragment).unwrap(), Some(scenario));
        }
    }

    #[test]
    fn all_three_link_shapes_are_read() {
        let scenario = hand_built();
        let fragment = fragment(&scenario);
        let shapes = [
            format!("https://example.org/omnimod/{fragment}"),
            fragment.clone(),
            fragment[1..].to_owned(),
            format!("  https://example.org/{fragment}\n"),
        ];
        for shape in shapes {
            assert_eq!(
                from_link(&shape).unwrap().as_ref(),
                Some(&scenario),
                "{shape}"
            );
        }
    }

    #[test]
    fn link_replaces_the_page_fragment() {
        let scenario = paper();
        let url = link("https://example.org/app/#old=1", &scenario);
        assert_eq!(
            url,
            format!("https://example.org/app/{}", fragment(&scenario))
        );
        assert_eq!(from_link(&url).unwrap(), Some(scenario));
    }

    #[test]
    fn other_keys_are_ignored() {
        let scenario = paper();
        let value = &fragment(&scenario)["#scenario=".len()..];
        let url = format!("https://x/y/#view=top&scenario={value}&speed=2");
        assert_eq!(from_link(&url).unwrap(), Some(scenario));
        assert_eq!(from_link("#view=top&scenarios=abc").unwrap(), None);
    }

    #[test]
    fn ordinary_links_have_no_scenario() {
        for text in [
            "",
            "   ",
            "https://example.org/",
            "https://example.org/#",
            "https://example.org/#top",
            "https://example.org/?scenario=Zm9v",
            "#view=top",
            "view=top",
        ] {
            assert_eq!(from_link(text).unwrap(), None, "{text:?}");
        }
    }

    #[test]
    fn damaged_links_say_why() {
        assert_eq!(from_link("#scenario=").unwrap_err(), LinkError::Empty);
        assert_eq!(
            from_link("#scenario=ab*d").unwrap_err(),
            LinkError::BadCharacter {
                found: '*',
                position: 3
            }
        );
        // Standard base64's '+' and '/' are not base64url.
        assert!(matches!(
            from_link("#scenario=ab+/").unwrap_err(),
            LinkError::BadCharacter { found: '+', .. }
        ));
        assert_eq!(
            from_link("#scenario=ééa").unwrap_err(),
            LinkError::BadCharacter {
                found: 'é',
                position: 1
            }
        );
        assert_eq!(
            from_link("#scenario=Zm9vY").unwrap_err(),
            LinkError::CutShort
        );
        let not_text = encode(&[0xff, 0xfe, 0x00]);
        assert_eq!(
            from_link(&format!("#scenario={not_text}")).unwrap_err(),
            LinkError::NotText
        );
        let too_long = "A".repeat(MAX_ENCODED + 1);
        assert!(matches!(
            from_link(&format!("#scenario={too_long}")).unwrap_err(),
            LinkError::TooLong { .. }
        ));
    }

    #[test]
    fn a_bad_scenario_names_the_field() {
        let json = hand_built().to_json().replace("2.5", "-4");
        let url = format!("#scenario={}", encode(json.as_bytes()));
        let err = from_link(&url).unwrap_err();
        assert!(matches!(err, LinkError::Scenario(_)));
        let message = err.to_string();
        assert!(message.contains("routine[0].duration"), "{message}");

        let url = format!("#scenario={}", encode(b"{\"version\": 1}"));
        let message = from_link(&url).unwrap_err().to_string();
        assert!(message.contains("chain"), "{message}");
    }

    #[test]
    fn messages_are_one_readable_line() {
        let errors = [
            LinkError::Empty,
            LinkError::BadCharacter {
                found: '\n',
                position: 7,
            },
            LinkError::CutShort,
            LinkError::NotText,
            LinkError::TooLong { length: 2_000_000 },
        ];
        for err in errors {
            let message = err.to_string();
            assert!(message.starts_with("the link is"), "{message}");
            assert!(!message.contains('\n'), "{message}");
        }
    }

    /// A small deterministic generator (xorshift): the same garbage on every run.
    struct Noise(u64);

    impl Noise {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            self.0
        }

        fn below(&mut self, n: usize) -> usize {
            usize::try_from(self.next() % n as u64).unwrap()
        }
    }

    #[test]
    fn garbage_never_panics() {
        let pieces = [
            "#",
            "scenario=",
            "&",
            "=",
            "A",
            "z",
            "-",
            "_",
            "+",
            "/",
            "é",
            "日本",
            "🤖",
            "\0",
            "\n",
            "%20",
            "://",
            "ey",
            "Zm9v",
        ];
        let mut noise = Noise(0x9e37_79b9_7f4a_7c15);
        for _ in 0..5000 {
            let mut text = String::new();
            for _ in 0..noise.below(40) {
                text.push_str(pieces[noise.below(pieces.len())]);
            }
            if let Ok(Some(scenario)) = from_link(&text) {
                scenario.validate().unwrap();
            }
        }
        // Random bytes through the decoder, then the JSON reader.
        for _ in 0..2000 {
            let len = noise.below(300);
            let bytes: Vec<u8> = (0..len).map(|_| noise.next().to_le_bytes()[0]).collect();
            let _ = from_link(&format!("#scenario={}", encode(&bytes)));
        }
        // Damaged copies of a real link: cut, and one character changed.
        let good = fragment(&paper());
        for _ in 0..500 {
            let cut = noise.below(good.len());
            let _ = from_link(&good[..cut]);
            let mut changed: Vec<char> = good.chars().collect();
            let at = noise.below(changed.len());
            changed[at] = ['A', '_', '#', '&', 'é', '='][noise.below(6)];
            let _ = from_link(&changed.into_iter().collect::<String>());
        }
        let huge = ["#scenario=", &"🤖".repeat(MAX_ENCODED)].concat();
        assert!(matches!(from_link(&huge), Err(LinkError::TooLong { .. })));
        let huge_valid_chars = ["#scenario=", &"Zm9v".repeat(MAX_ENCODED / 4)].concat();
        assert!(matches!(
            from_link(&huge_valid_chars),
            Err(LinkError::Scenario(_))
        ));
        let _ = from_link(&"#&=".repeat(100_000));
    }
}
