//! Links in both formats, damaged links, and garbage.
#![allow(clippy::unwrap_used)]
use omnimod_sim::{
    Chain, Command, Geometry, Integrator, ModuleType, MotorLimit, PAPER_SEGMENT_S, Pose, Preset,
    RunConfig, Segment, Twist,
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

/// The first format: the compact file in base64url, as links were made before deflate.
fn first_format(bytes: &[u8]) -> String {
    BASE64URL.encode(bytes)
}

/// Paper 2's link as the first format wrote it (`share::fragment` before deflate).
const PAPER_2_FIRST_FORMAT: &str = "1473 #scenario=eyJjaGFpbiI6WyJJIiwiSUkiXSwiY29udGFjdCI6eyJiYWNrbGFzaCI6MS41LCJjYXN0ZXJfbG9hZCI6MC4yLCJjYXN0ZXJfcmVzaXN0YW5jZSI6MC4wMywiZHQiOjAuMDAxLCJmcmljdGlvbiI6MC44LCJqb2ludF9zdGlmZm5lc3MiOjUwLjAsImpvaW50X3RvcnNpb24iOjIuMCwibW9kdWxlX21hc3MiOjAuNjI1LCJtb3Rvcl9nYWluIjozLjAsIm1vdG9yX25vX2xvYWRfcnBtIjoxMjAuMCwibW90b3Jfc3RhbGxfdG9ycXVlIjoyLjAsInJvbGxlcl9yZXNpc3RhbmNlIjowLjA1LCJyb2xsZXJfcmlwcGxlIjowLjMsInNsaXBfc3BlZWQiOjIuMCwid2hlZWxfaW5lcnRpYSI6MTAwMC4wfSwiZG9ja2luZyI6eyJhcHByb2FjaF9zcGVlZCI6MTAwLjAsImNlbnRyaW5nX3RpbWUiOjAuMjUsImVuZ2FnZSI6MzUuMCwiZ2FwIjoxMi4wLCJoZWFkaW5nIjo1LjAsImxhdGVyYWwiOjYuMCwic2VwYXJhdGlvbiI6NjAuMCwic2VwYXJhdGlvbl9zcGVlZCI6NTAuMCwic2Vydm9fc3BlZWQiOjYwLjB9LCJkdCI6MC4wMSwiZ2VvbWV0cnkiOnsicCI6MTMyLjAsInIiOjI3LjMsInciOjY2LjB9LCJpbnRlZ3JhdG9yIjoicms0IiwibGF0Y2giOnsiYmFsbF9yYWRpdXMiOjExLjAsImxpZnQiOjEyLjAsInBpdm90X3giOi0zOC4wLCJyZXN0X2FuZ2xlIjoxLjM5NjI2MzQwMTU5NTQ2MzYsInRyYXZlbCI6MC45MjUwMjQ1MDM1NTY5OTQ2fSwibW9kZWwiOiJraW5lbWF0aWMiLCJtb3Rvcl9saW1pdCI6eyJlbmZvcmNlIjpmYWxzZSwibWF4X3JwbSI6MzAuMH0sInJvbGxlcnMiOnsiY291bnQiOjEwLCJyYWRpdXMiOjYuMH0sInJvdXRpbmUiOlt7ImR1cmF0aW9uIjo1LjAsInR3aXN0Ijp7Im9tZWdhIjotMC40NSwidngiOjAuMCwidnkiOjEyMC4wfX0seyJkdXJhdGlvbiI6NS4wLCJ0d2lzdCI6eyJvbWVnYSI6MC4wLCJ2eCI6MTIwLjAsInZ5Ijo2MC4wfX0seyJkdXJhdGlvbiI6NS4wLCJ0d2lzdCI6eyJvbWVnYSI6MC4wLCJ2eCI6MC4wLCJ2eSI6MTIwLjB9fSx7ImR1cmF0aW9uIjo1LjAsInR3aXN0Ijp7Im9tZWdhIjowLjQ1LCJ2eCI6MC4wLCJ2eSI6MC4wfX1dLCJzdGFydF9wb3NlIjp7InRoZXRhIjowLjAsIngiOjAuMCwieSI6MC4wfSwidmVyc2lvbiI6Mn0";

#[test]
fn a_link_of_the_first_format_still_opens() {
    // The link was written when the motors' speed loop had gain 3 (now 0, open loop): it
    // keeps the value it says, and every field it predates takes its default.
    let mut linked = paper();
    linked.floor.contact.motor_gain = 3.0;
    assert_eq!(
        from_link(PAPER_2_FIRST_FORMAT).unwrap(),
        Some(linked.clone())
    );
    let url = format!("https://example.org/omnimod/{PAPER_2_FIRST_FORMAT}");
    assert_eq!(from_link(&url).unwrap(), Some(linked.clone()));
    // The same, padded by a tool that "fixes" base64.
    assert_eq!(
        from_link(&format!("{PAPER_2_FIRST_FORMAT}==")).unwrap(),
        Some(linked)
    );
    for scenario in [paper(), hand_built()] {
        let old = format!(
            "#scenario={}",
            first_format(compact(&scenario.to_json()).as_bytes())
        );
        assert_eq!(from_link(&old).unwrap(), Some(scenario));
    }
}

#[test]
fn deflated_links_are_shorter_for_every_preset_of_the_paper() {
    // Measured: the first format gave 1460, 1473, 1478 and 1486 characters for
    // paper-1 ... paper-4; deflated they are 690, 704, 712 and 704 (48 %).
    let mut lengths = Vec::new();
    for preset in Preset::ALL {
        let scenario = Scenario::preset(preset, PAPER_SEGMENT_S);
        let old = format!(
            "#scenario={}",
            first_format(compact(&scenario.to_json()).as_bytes())
        );
        let new = fragment(&scenario);
        assert!(new.starts_with("#scenario=z."), "{new}");
        assert!(
            new.len() * 2 < old.len(),
            "{preset:?}: {} vs {}",
            new.len(),
            old.len()
        );
        lengths.push(new.len());
    }
    assert_eq!(lengths.len(), 4);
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
        assert_eq!(first_format(plain.as_bytes()), coded);
        assert_eq!(decode(coded, 0).unwrap(), plain.as_bytes());
    }
    // The two characters that differ from standard base64.
    assert_eq!(first_format(&[0xfb, 0xff]), "-_8");
    assert_eq!(decode("-_8", 0).unwrap(), [0xfb, 0xff]);
}

#[test]
fn every_byte_value_round_trips_at_every_length() {
    let bytes: Vec<u8> = (0..=255).collect();
    for end in 0..bytes.len() {
        let coded = pack(&bytes[..end]);
        assert!(!coded.contains('='));
        assert_eq!(
            unpack(&coded).map(String::into_bytes),
            String::from_utf8(bytes[..end].to_vec())
                .map(String::into_bytes)
                .map_err(|_| LinkError::NotText)
        );
        let old = first_format(&bytes[..end]);
        assert_eq!(decode(&old, 0).unwrap(), &bytes[..end]);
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
    let not_text = first_format(&[0xff, 0xfe, 0x00]);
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
fn damaged_deflated_links_say_why() {
    let good = fragment(&paper());
    assert_eq!(from_link("#scenario=z.").unwrap_err(), LinkError::Empty);
    // The position counts from the value's start, its marker included.
    assert_eq!(
        from_link("#scenario=z.ab*d").unwrap_err(),
        LinkError::BadCharacter {
            found: '*',
            position: 5
        }
    );
    // Cut in the middle: the deflate stream ends early.
    let cut = &good[..good.len() / 2];
    let cut = &cut[..cut.len() - cut.len() % 4];
    assert_eq!(from_link(cut).unwrap_err(), LinkError::CannotUnpack);
    // Valid base64url that is no deflate stream.
    assert_eq!(
        from_link(&format!("#scenario=z.{}", first_format(&[0xff; 40]))).unwrap_err(),
        LinkError::CannotUnpack
    );
    assert_eq!(
        from_link(&format!("#scenario={}", pack(&[0xff, 0xfe, 0x00]))).unwrap_err(),
        LinkError::NotText
    );
    let json = hand_built().to_json().replace("2.5", "-4");
    let message = from_link(&format!("#scenario={}", pack(json.as_bytes())))
        .unwrap_err()
        .to_string();
    assert!(message.contains("routine[0].duration"), "{message}");
}

#[test]
fn a_zip_bomb_in_a_link_is_refused() {
    // 64 MB of spaces deflate to about 64 KB: a short link that would fill memory.
    let bomb = pack(&vec![b' '; 64 << 20]);
    assert!(bomb.len() < MAX_ENCODED, "{}", bomb.len());
    let err = from_link(&format!("#scenario={bomb}")).unwrap_err();
    assert_eq!(err, LinkError::TooLarge);
    assert!(err.to_string().contains("more than 1048576 bytes"), "{err}");
    // A file of exactly the limit still unpacks (and then is not a scenario).
    let full = pack(&vec![b' '; limits::FILE_BYTES]);
    assert!(matches!(
        from_link(&format!("#scenario={full}")).unwrap_err(),
        LinkError::Scenario(_)
    ));
}

#[test]
fn a_bad_scenario_names_the_field() {
    let json = hand_built().to_json().replace("2.5", "-4");
    let url = format!("#scenario={}", first_format(json.as_bytes()));
    let err = from_link(&url).unwrap_err();
    assert!(matches!(err, LinkError::Scenario(_)));
    let message = err.to_string();
    assert!(message.contains("routine[0].duration"), "{message}");

    let url = format!("#scenario={}", first_format(b"{\"version\": 1}"));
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
        LinkError::CannotUnpack,
        LinkError::TooLarge,
    ];
    for err in errors {
        let message = err.to_string();
        assert!(message.starts_with("the link is"), "{message}");
        assert!(!message.contains('\n'), "{message}");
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
    // The same garbage on every run.
    let mut noise = omnimod_sim::rng::Rng::new(0x9e37_79b9_7f4a_7c15);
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
        let bytes: Vec<u8> = (0..len).map(|_| noise.byte()).collect();
        let _ = from_link(&format!("#scenario={}", first_format(&bytes)));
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
    // Valid characters for one byte more than a file may have.
    let huge_valid_chars = ["#scenario=", &"Zm9v".repeat(MAX_ENCODED / 4)].concat();
    assert!(matches!(
        from_link(&huge_valid_chars),
        Err(LinkError::TooLarge)
    ));
    let _ = from_link(&"#&=".repeat(100_000));
}

/// A design saved in the designer travels in the link: its wheels, body and connectors.
#[test]
fn a_robot_of_a_saved_design_survives_a_link() {
    let mut tri = omnimod_sim::design::gallery_design("omni-3", &Geometry::default()).unwrap();
    tri.name = "my tri".to_owned();
    tri.wheels[0].set_position(omnimod_sim::glam::DVec2::new(12.0, 70.0));
    tri.body.length = 190.0;
    let chain = Chain::new(
        vec![
            omnimod_sim::ModuleKind::from(ModuleType::I),
            omnimod_sim::ModuleKind::from(tri.clone()),
        ],
        Geometry::default(),
    )
    .unwrap();
    let scenario = Scenario {
        chain: chain.clone(),
        ..paper()
    };
    let back = from_link(&link("https://example.org/omnimod/", &scenario))
        .unwrap()
        .unwrap();
    assert_eq!(back.chain, chain);
    assert_eq!(back.chain.designs()[1].as_ref(), &tri);
}
