//! The app's parsers of outside data, as fuzz targets: shared links (a URL's fragment
//! and query), the desktop command line, and the saved state eframe hands back.
//! Used by `tests/fuzz_inputs.rs` and by cargo-fuzz's `share_link` target; the engine
//! and the scenario checks are sim-core's (`sim-core/tests/fuzzing/`).

// Each includer uses the targets it needs.
#![allow(dead_code)]

use omnimod::io::saved::{self, Restored, Saved, UNREADABLE_KEY};
use omnimod::io::share::{self, LinkError};
use omnimod::platform::cli::{self, Cli};
use omnimod::state::drive;
use omnimod_sim::{MAX_MODULES, Preset, Scenario, limits};

use crate::fuzzing::scenario_json::{self, check_scenario};
use crate::fuzzing::{Rng, Target, one_line};

pub const SHARE_LINK: Target = Target {
    name: "share_link",
    seeds: link_seeds,
    dictionary: &[
        "#",
        "scenario=",
        "&",
        "=",
        "?",
        "://",
        "https://example.org/omnimod/",
        "%20",
        "+",
        "/",
        "==",
        "Zm9v",
        "eyJ",
        "-",
        "_",
        " ",
        "\n",
        "é",
        "🤖",
        "#scenario=",
    ],
    generate: Some(generate_link),
    check: check_link,
    max_len: share::MAX_ENCODED + 4096,
};

pub const APP_CLI: Target = Target {
    name: "app_cli",
    seeds: cli_seeds,
    dictionary: &[
        "\0",
        "screenshot",
        "--preset",
        "--scenario",
        "--link",
        "--play",
        "--frames",
        "--t",
        "--size",
        "--out",
        "--camera",
        "--help",
        "-h",
        "=",
        "paper-1",
        "paper-4",
        "orbit",
        "top",
        "1280x720",
        "0x0",
        "8193x1",
        "NaN",
        "inf",
        "-0",
        "18446744073709551616",
        "#scenario=",
    ],
    generate: None,
    check: check_cli,
    max_len: 1 << 16,
};

pub const SAVED_RECORD: Target = Target {
    name: "saved_record",
    seeds: record_seeds,
    dictionary: &[
        "version:",
        "robots:",
        "selected:",
        "routine:",
        "input:",
        "settings:",
        "tab:",
        "mode:",
        "twist:",
        "wheels:",
        "enforce_limit:",
        "theme:",
        "scale:",
        "touch:",
        "Drive",
        "Routine",
        "Twist",
        "Wheels",
        "I",
        "II",
        "NaN",
        "inf",
        "-inf",
        "1e308",
        "18446744073709551615",
        "(",
        ")",
        "[",
        "]",
        ",",
        ":",
        "Some(",
        "None",
        "\"",
        "true",
        "false",
        "2",
        "1",
    ],
    generate: None,
    check: check_record,
    max_len: saved::MAX_RECORD_BYTES + 4096,
};

// ----------------------------------------------------------------------------
// Links

fn link_seeds() -> Vec<Vec<u8>> {
    let mut seeds = Vec::new();
    for preset in Preset::ALL {
        let fragment = share::fragment(&Scenario::preset(preset, 5.0));
        seeds.push(fragment.clone().into_bytes());
        seeds.push(format!("https://example.org/omnimod/?v=2{fragment}&view=top").into_bytes());
    }
    seeds.push(b"https://example.org/?scenario=Zm9v".to_vec());
    seeds.push(b"view=top&scenario=eyJ2ZXJzaW9uIjoxfQ".to_vec());
    seeds
}

/// A link around a generated scenario file: the shapes a student pastes, with the
/// noise that chat programs and address bars add.
fn generate_link(rng: &mut Rng) -> Vec<u8> {
    let generate = scenario_json::TARGET.generate.unwrap_or(|_| Vec::new());
    let value = base64url(&generate(rng));
    let page = rng.pick(&[
        "",
        "https://example.org/omnimod/",
        "http://[::1]:8080/?a=b",
        "#",
    ]);
    let before = rng.pick(&["", "view=top&", "scenario=&", "x=1&"]);
    let padding = rng.pick(&["", "=", "==", "%3D"]);
    let after = rng.pick(&["", "&speed=2", "&scenario=Zm9v", " ", "\n"]);
    let hash = if page.contains('#') { "" } else { "#" };
    format!("{page}{hash}{before}scenario={value}{padding}{after}").into_bytes()
}

/// RFC 4648 §5 without padding, written apart from the app's own to check it.
fn base64url(bytes: &[u8]) -> String {
    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";
    let mut out = String::new();
    for chunk in bytes.chunks(3) {
        let n = chunk
            .iter()
            .enumerate()
            .fold(0u32, |n, (i, b)| n | u32::from(*b) << (16 - 8 * i));
        for i in 0..=chunk.len() {
            out.push(char::from(ALPHABET[(n >> (18 - 6 * i)) as usize & 63]));
        }
    }
    out
}

fn check_link(data: &[u8]) -> Option<String> {
    let text = String::from_utf8_lossy(data);
    match share::from_link(&text) {
        Ok(None) => None,
        Ok(Some(scenario)) => {
            check_scenario(&scenario);
            // The app's own link for it opens it again.
            match share::from_link(&share::fragment(&scenario)) {
                Ok(Some(_)) => None,
                other => panic!("the app's link to an opened scenario gives {other:?}"),
            }
        }
        Err(e) => {
            let message = e.to_string();
            one_line(&message);
            let named = match &e {
                LinkError::Scenario(_) => message.starts_with("the link's scenario"),
                _ => message.starts_with("the link is"),
            };
            assert!(named, "a link error that does not say so: {message}");
            Some(message)
        }
    }
}

// ----------------------------------------------------------------------------
// The desktop command line

fn cli_seeds() -> Vec<Vec<u8>> {
    let lines: [&[&str]; 6] = [
        &["--preset", "paper-3", "--play"],
        &["--frames=200"],
        &["--link", "#scenario=eyJ2ZXJzaW9uIjoxfQ"],
        &["--scenario", "lesson.json", "--frames", "3"],
        &[
            "screenshot",
            "--preset",
            "paper-2",
            "--t",
            "3.0",
            "--size",
            "1280x720",
            "--out",
            "a.png",
            "--camera",
            "top",
        ],
        &["screenshot", "--out=x.png"],
    ];
    lines
        .iter()
        .map(|args| args.join("\0").into_bytes())
        .collect()
}

/// The longest line of a refusal (it shortens what it echoes).
const CLI_MESSAGE_MAX: usize = 400;

fn check_cli(data: &[u8]) -> Option<String> {
    let text = String::from_utf8_lossy(data);
    let argv: Vec<String> = if text.is_empty() {
        Vec::new()
    } else {
        text.split('\0').map(str::to_owned).collect()
    };
    match cli::parse(&argv) {
        Ok(Cli::Screenshot(s)) => {
            assert!((1..=cli::MAX_SIZE).contains(&s.width), "{s:?}");
            assert!((1..=cli::MAX_SIZE).contains(&s.height), "{s:?}");
            assert!(s.t.is_none_or(|t| t.is_finite() && t >= 0.0), "{s:?}");
            None
        }
        Ok(Cli::Run { frames, .. }) => {
            assert_ne!(frames, Some(0));
            None
        }
        // The help or the version.
        Err(stop) if stop.code == 0 => None,
        Err(stop) => {
            assert_eq!((stop.code, stop.to_stderr), (2, true), "{stop:?}");
            let mut lines = stop.text.lines();
            let first = lines.next().unwrap_or_default();
            assert!(first.starts_with("error: "), "{:.300}", stop.text);
            one_line(first);
            for line in stop.text.lines() {
                assert!(
                    line.len() <= CLI_MESSAGE_MAX,
                    "a {}-byte line: {line:.200}",
                    line.len()
                );
            }
            assert!(
                stop.text.lines().any(|l| l.starts_with("Usage: omnimod")),
                "no usage line: {:.300}",
                stop.text
            );
            Some(first.to_owned())
        }
    }
}

// ----------------------------------------------------------------------------
// The saved state

pub use omnimod::io::memory_storage::MemoryStorage;

/// The record `restored` saves as, as eframe stores it.
pub fn record_of(restored: &Restored) -> String {
    let mut storage = MemoryStorage::default();
    save(restored, &mut storage);
    storage.0.remove(eframe::APP_KEY).unwrap_or_default()
}

fn save(r: &Restored, storage: &mut MemoryStorage) {
    Saved::capture(&r.world, &r.routine, &r.input, r.settings, r.tab).store(storage);
}

fn record_seeds() -> Vec<Vec<u8>> {
    let mut seeds = vec![record_of(&Restored::default()).into_bytes()];
    for preset in [Preset::Paper1, Preset::Paper4] {
        let mut r = Restored {
            routine: preset.routine(3.0),
            ..Restored::default()
        };
        r.input.wheels = vec![1.0, -1.0, 0.5, 2.0];
        seeds.push(record_of(&r).into_bytes());
    }
    seeds
}

/// Reads a record as the app does at start-up, then saves over it: a record it can
/// use must be in range; one it cannot gets the defaults, and is kept aside whole;
/// the other records in the storage are never touched.
fn check_record(data: &[u8]) -> Option<String> {
    let text = String::from_utf8_lossy(data).into_owned();
    let mut storage = MemoryStorage::default();
    storage.0.insert(eframe::APP_KEY.to_owned(), text.clone());
    storage
        .0
        .insert("egui".to_owned(), "(egui's own)".to_owned());
    let restored = Saved::restore(Some(&storage));
    check_restored(&restored);
    save(&restored, &mut storage);
    assert_eq!(storage.0["egui"], "(egui's own)", "another record changed");
    assert!(Saved::read(&storage.0[eframe::APP_KEY]).is_ok());
    match restored.unreadable {
        None => {
            assert!(!storage.0.contains_key(UNREADABLE_KEY));
            None
        }
        Some(why) => {
            one_line(&why);
            assert_eq!(storage.0.get(UNREADABLE_KEY), Some(&text), "not kept aside");
            Some(why)
        }
    }
}

/// What every state the app starts with keeps to.
pub fn check_restored(r: &Restored) {
    let bodies = &r.world.bodies;
    assert!((1..=omnimod::state::world::MAX_ROBOTS).contains(&bodies.len()));
    assert!(r.world.selected < bodies.len());
    for body in bodies {
        let pose = body.track.pose();
        assert!(pose.is_finite(), "{pose:?}");
        assert!(pose.x.abs() <= limits::POSITION && pose.y.abs() <= limits::POSITION);
        assert!(pose.theta.abs() <= limits::HEADING, "{pose:?}");
        assert!((1..=MAX_MODULES).contains(&body.robot.modules().len()));
    }
    if !r.routine.is_empty() {
        let mut scenario = Scenario::preset(Preset::Paper2, 5.0);
        scenario.routine.clone_from(&r.routine);
        assert!(scenario.validate().is_ok(), "{:?}", r.routine);
    }
    let t = r.input.twist;
    assert!(
        t.is_finite() && drive::TWIST_SPEED_RANGE.contains(&t.vx),
        "{t:?}"
    );
    assert!(drive::TWIST_SPEED_RANGE.contains(&t.vy) && drive::OMEGA_RANGE.contains(&t.omega));
    assert!(r.input.wheels.len() <= 2 * MAX_MODULES);
}
