//! The command line as people type it, right and wrong.

use super::*;

fn run(frames: Option<u64>, open: Option<Opening>) -> Cli {
    Cli::Run {
        frames,
        open,
        play: false,
        compare: false,
        exercises: None,
        exercise: None,
        student: None,
    }
}

/// The refusal of `args`: exit 2 on stderr, naming `named`, with the usage line.
fn refused(args: &[&str], named: &str) -> String {
    let Err(stop) = parse(args) else {
        panic!("{args:?} was accepted");
    };
    assert_eq!((stop.code, stop.to_stderr), (2, true), "{args:?}: {stop:?}");
    let first = stop.text.lines().next().unwrap_or_default();
    assert!(first.starts_with("error: "), "{args:?}: {}", stop.text);
    assert!(
        stop.text.contains(named),
        "{args:?} does not name {named}: {}",
        stop.text
    );
    assert!(
        stop.text.lines().any(|l| l.starts_with("Usage: omnimod")),
        "{args:?}: no usage line in {}",
        stop.text
    );
    stop.text
}

#[test]
fn no_arguments_opens_the_window() {
    assert_eq!(parse::<[&str; 0], &str>([]), Ok(run(None, None)));
}

#[test]
fn frames_in_both_spellings() {
    let want = Ok(run(Some(200), None));
    assert_eq!(parse(["--frames", "200"]), want);
    assert_eq!(parse(["--frames=200"]), want);
}

#[test]
fn the_window_can_open_a_preset_a_file_or_a_link_and_play() {
    let Ok(Cli::Run { open, play, .. }) = parse(["--preset", "paper-3", "--play"]) else {
        panic!("a preset was refused");
    };
    assert_eq!(open, Some(Opening::Source(Source::Preset(Preset::Paper3))));
    assert!(play);
    let Ok(Cli::Run { compare, .. }) = parse(["--preset", "paper-2", "--compare"]) else {
        panic!("--compare opens the comparison");
    };
    assert!(compare);
    let Ok(Cli::Run { open, .. }) = parse(["--link=#scenario=abc"]) else {
        panic!("a link was refused");
    };
    assert_eq!(open, Some(Opening::Link("#scenario=abc".to_owned())));
    refused(&["--compare=1"], "--compare");
    refused(
        &["--preset", "paper-1", "--scenario", "x.json"],
        "--scenario",
    );
    refused(&["--link", "#x", "--scenario", "x.json"], "--link");
    refused(&["--play=yes"], "--play");
}

#[test]
fn the_window_can_open_exercises() {
    let Ok(Cli::Run {
        exercises,
        exercise,
        open,
        student,
        ..
    }) = parse([
        "--exercises",
        "lone-drive,order-matters",
        "--student",
        "Ana López",
        "--exercise=mine.json",
        "--preset",
        "paper-1",
    ])
    else {
        panic!("exercises were refused");
    };
    assert_eq!(exercises.as_deref(), Some("lone-drive,order-matters"));
    assert_eq!(student.as_deref(), Some("Ana López"));
    refused(&["--student"], "--student");
    refused(&["--student", " "], "the student's name");
    refused(&["--student", &"a".repeat(65)], "at most 64 characters");
    assert_eq!(exercise, Some(PathBuf::from("mine.json")));
    assert_eq!(open, Some(Opening::Source(Source::Preset(Preset::Paper1))));
    refused(&["--exercises"], "--exercises");
    refused(&["--exercise"], "--exercise");
    refused(&["--exercises", "a", "--exercises=b"], "--exercises");
    refused(
        &["--exercise", "a.json", "--exercise", "b.json"],
        "--exercise",
    );
}

#[test]
fn help_and_version_for_every_command_exit_zero_on_stdout() {
    for args in [
        &["--help"][..],
        &["-h"],
        &["--frames", "3", "--help"],
        &["screenshot", "--help"],
        &["help", "screenshot"],
    ] {
        let Err(stop) = parse(args) else {
            panic!("{args:?} did not stop at the help");
        };
        assert_eq!((stop.code, stop.to_stderr), (0, false), "{args:?}");
        assert!(
            stop.text.contains("Usage: omnimod"),
            "{args:?}: {}",
            stop.text
        );
    }
    let Err(help) = parse(["screenshot", "--help"]) else {
        unreachable!("checked above");
    };
    for flag in [
        "--out",
        "--preset",
        "--scenario",
        "--t",
        "--size",
        "--camera",
        "--zoom",
    ] {
        assert!(help.text.contains(flag), "{flag} is missing: {}", help.text);
    }
    let Err(help) = parse(["--help"]) else {
        unreachable!("checked above");
    };
    for flag in [
        "screenshot",
        "--preset",
        "--link",
        "--frames",
        "--exercises",
        "--version",
    ] {
        assert!(help.text.contains(flag), "{flag} is missing: {}", help.text);
    }
    // clap names a command's version after it: "omnimod-screenshot 0.1.0".
    for (args, name) in [
        (&["--version"][..], "omnimod"),
        (&["-V"], "omnimod"),
        (&["screenshot", "--version"], "omnimod-screenshot"),
    ] {
        let Err(stop) = parse(args) else {
            panic!("{args:?} did not print the version");
        };
        let version = format!("{name} {}", env!("CARGO_PKG_VERSION"));
        assert_eq!(
            (stop.code, stop.text.trim()),
            (0, version.as_str()),
            "{args:?}"
        );
    }
}

#[test]
fn bad_arguments_are_refused_with_the_usage() {
    refused(&["--frames"], "--frames");
    refused(&["--frames", "0"], "above 0");
    refused(&["--frames", "-3"], "'-3' for '--frames <N>'");
    refused(&["--frames", "many"], "'many'");
    refused(&["--frames", "1", "--frames", "2"], "--frames");
    let text = refused(&["--fast"], "'--fast'");
    assert!(text.contains("--fast"), "{text}");
    refused(&["extra"], "'extra'");
    refused(&["--help=yes"], "--help");
    refused(
        &["--frames", "3", "screenshot", "--out", "a.png"],
        "screenshot",
    );
}

#[test]
fn a_screenshot_with_every_option() {
    let parsed = parse([
        "screenshot",
        "--preset",
        "paper-3",
        "--t",
        "3.0",
        "--size",
        "640x360",
        "--out",
        "a.png",
        "--camera",
        "top",
        "--zoom",
        "2.5",
    ]);
    assert_eq!(
        parsed,
        Ok(Cli::Screenshot(ScreenshotArgs {
            source: Source::Preset(Preset::Paper3),
            t: Some(3.0),
            width: 640,
            height: 360,
            out: PathBuf::from("a.png"),
            camera: Projection::Top,
            zoom: 2.5,
        }))
    );
}

#[test]
fn a_screenshot_has_defaults_but_needs_an_output() {
    let Ok(Cli::Screenshot(s)) = parse(["screenshot", "--out=x.png"]) else {
        panic!("a plain screenshot was refused");
    };
    assert_eq!((s.width, s.height, s.t), (1280, 720, None));
    assert_eq!(s.source, Source::Preset(Preset::Paper2));
    assert_eq!(s.camera, Projection::Orbit);
    assert!((s.zoom - 1.0).abs() < 1e-12);
    refused(&["screenshot"], "--out");
}

#[test]
fn bad_screenshot_arguments_are_refused() {
    let out = ["screenshot", "--out", "a.png"];
    let with = |more: &[&'static str]| [&out[..], more].concat();
    for (more, named) in [
        (
            &["--t", "-1"][..],
            "'-1' for '--t <SECONDS>': needs a time in seconds, 0 or more",
        ),
        (&["--t", "NaN"], "0 or more"),
        (&["--size", "0x10"], "--size"),
        (&["--size", "100000x10"], "each 1 to 8192"),
        (&["--size", "big"], "'big'"),
        (&["--camera", "side"], "orbit or top"),
        (&["--zoom", "0"], "0.1 to 20"),
        (&["--zoom", "NaN"], "0.1 to 20"),
        (&["--preset", "paper-9"], "paper-1, paper-2"),
        (
            &["--preset", "paper-1", "--scenario", "f.json"],
            "--scenario",
        ),
        (&["--out", "b.png"], "--out"),
        (&["--frames", "2"], "--frames"),
    ] {
        refused(&with(more), named);
    }
    refused(&["screenshot", "--out"], "--out");
}

#[test]
fn echoed_arguments_stay_on_one_short_line() {
    let long = "x".repeat(10_000);
    let text = refused(&[long.as_str()], "xxxx...");
    let first = text.lines().next().unwrap_or_default();
    assert!(first.len() < 120, "{first}");
    let value = format!("--frames={long}");
    let text = refused(&[value.as_str()], "...");
    assert!(text.lines().all(|l| l.len() < 200), "{text}");
    let text = refused(&["--fast\nest"], "'--fast\\nest'");
    assert!(
        text.lines().next().is_some_and(|l| l.contains("est'")),
        "{text}"
    );
}

#[cfg(unix)]
#[test]
fn paths_that_are_not_utf8_are_kept() {
    use std::os::unix::ffi::OsStrExt as _;
    let name = std::ffi::OsStr::from_bytes(b"le\xffon.json");
    let args = [
        OsString::from("--scenario"),
        name.to_owned(),
        OsString::from("--exercise"),
        name.to_owned(),
    ];
    let Ok(Cli::Run { open, exercise, .. }) = parse(args) else {
        panic!("a non-UTF-8 path was refused");
    };
    assert_eq!(
        open,
        Some(Opening::Source(Source::File(PathBuf::from(name))))
    );
    assert_eq!(exercise, Some(PathBuf::from(name)));
    let shot = [
        OsString::from("screenshot"),
        OsString::from("--out"),
        name.to_owned(),
    ];
    let Ok(Cli::Screenshot(s)) = parse(shot) else {
        panic!("a non-UTF-8 output was refused");
    };
    assert_eq!(s.out, PathBuf::from(name));
}
