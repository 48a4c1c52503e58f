//! `omnimod screenshot` as a teacher runs it: a PNG of the right size with a scene
//! in it, and clear messages (with nothing written) for bad requests.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

use std::path::PathBuf;

use image::GenericImageView as _;
use std::process::{Command, Output};

fn omnimod(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_omnimod"))
        .args(args)
        .output()
        .expect("the omnimod binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("omnimod-screenshot-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    dir
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn a_screenshot_is_a_png_of_the_asked_size_with_a_scene_in_it() {
    let dir = scratch("ok");
    for camera in ["orbit", "top"] {
        let png = dir.join(format!("paper-2-{camera}.png"));
        let out = omnimod(&[
            "screenshot",
            "--preset",
            "paper-2",
            "--t",
            "3.0",
            "--size",
            "320x180",
            "--camera",
            camera,
            "--out",
            png.to_str().expect("utf-8 path"),
        ]);
        assert!(out.status.success(), "{}", stderr(&out));
        assert!(stderr(&out).contains("wrote"), "{}", stderr(&out));
        let image = image::open(&png).expect("a readable PNG").to_rgba8();
        assert_eq!(image.dimensions(), (320, 180));
        // Floor, robot and overlays: many distinct colours, not a cleared target.
        let mut colours: Vec<[u8; 4]> = image.pixels().map(|p| p.0).collect();
        colours.sort_unstable();
        colours.dedup();
        assert!(
            colours.len() > 200,
            "{camera}: only {} colours",
            colours.len()
        );
    }
}

#[test]
fn bad_requests_get_a_message_and_write_nothing() {
    let dir = scratch("bad");
    let bad_file = dir.join("bad.json");
    std::fs::write(&bad_file, r#"{"version": 1, "chain": ["I", "III"]}"#).expect("write");
    let png = dir.join("never.png");
    let png_arg = png.to_str().expect("utf-8 path");
    let cases: [(&[&str], &str); 4] = [
        (
            &["--scenario", "/nonexistent/omnimod.json"],
            "could not open /nonexistent/omnimod.json",
        ),
        (
            &["--scenario", bad_file.to_str().expect("utf-8 path")],
            "bad.json",
        ),
        (
            &["--preset", "paper-1", "--t", "99"],
            "after the routine ends, at 20 s",
        ),
        (&["--preset", "paper-1", "--size", "1x0"], "--size"),
    ];
    for (args, expected) in cases {
        let mut all = vec!["screenshot", "--out", png_arg];
        all.extend_from_slice(args);
        let out = omnimod(&all);
        assert!(!out.status.success(), "{args:?} succeeded");
        let message = stderr(&out);
        assert!(message.contains(expected), "{args:?}: {message}");
        assert!(!message.contains("panicked"), "{args:?}: {message}");
        assert!(!png.exists(), "{args:?} wrote a file");
    }
}

#[test]
fn a_bad_flag_exits_2_with_the_usage_line() {
    for (args, named) in [
        (&["--fast"][..], "'--fast'"),
        (
            &["screenshot", "--out", "x.png", "--frames", "2"],
            "'--frames'",
        ),
        (&["screenshot", "--size", "big", "--out", "x.png"], "'big'"),
        (&["screenshot"], "--out"),
    ] {
        let out = omnimod(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        let message = stderr(&out);
        let first = message.lines().next().unwrap_or_default();
        assert!(first.starts_with("error: "), "{args:?}: {message}");
        assert!(message.contains(named), "{args:?}: {message}");
        assert!(
            message.lines().any(|l| l.starts_with("Usage: omnimod")),
            "{args:?}: {message}"
        );
        assert!(out.stdout.is_empty(), "{args:?}");
    }
}

#[test]
fn help_and_version_for_every_command() {
    for args in [
        &["--help"][..],
        &["screenshot", "--help"],
        &["help", "screenshot"],
    ] {
        let out = omnimod(args);
        assert_eq!(out.status.code(), Some(0), "{args:?}: {}", stderr(&out));
        let help = String::from_utf8_lossy(&out.stdout);
        assert!(help.contains("Usage: omnimod"), "{args:?}: {help}");
    }
    for (args, name) in [
        (&["--version"][..], "omnimod"),
        (&["screenshot", "--version"], "omnimod-screenshot"),
    ] {
        let out = omnimod(args);
        assert_eq!(out.status.code(), Some(0), "{args:?}");
        let version = format!("{name} {}", env!("CARGO_PKG_VERSION"));
        assert_eq!(String::from_utf8_lossy(&out.stdout).trim(), version);
    }
}

/// A teacher's folder named in another encoding: the PNG lands at that very path.
#[cfg(unix)]
#[test]
fn a_path_that_is_not_utf8_is_written_as_given() {
    use std::os::unix::ffi::OsStrExt as _;
    let dir = scratch("bytes");
    let png = dir.join(std::ffi::OsStr::from_bytes(b"le\xe7on.png"));
    let out = Command::new(env!("CARGO_BIN_EXE_omnimod"))
        .args([
            "screenshot",
            "--preset",
            "paper-1",
            "--size",
            "64x36",
            "--out",
        ])
        .arg(&png)
        .output()
        .expect("the omnimod binary runs");
    assert!(out.status.success(), "{}", stderr(&out));
    assert_eq!(
        image::open(&png).expect("a readable PNG").dimensions(),
        (64, 36)
    );
}
