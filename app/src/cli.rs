//! The desktop command line. Plain std, so the app gains no parser dependency.

use std::path::PathBuf;

use omnimod_sim::Preset;

use omnimod_scene::Projection;

/// What the user asked for on the command line.
#[derive(Clone, Debug, PartialEq)]
pub enum Cli {
    /// Open the window; with `Some(n)` close it again after `n` frames (for CI).
    Run {
        frames: Option<u64>,
        /// A scenario to open instead of the saved state.
        open: Option<Opening>,
        /// Start playing the routine at once.
        play: bool,
        /// Open the kinematic-versus-contact comparison of the routine at once.
        compare: bool,
        /// Built-in exercises to open as the teacher's set ("id1,id2"), unchecked.
        exercises: Option<String>,
        /// An exercise file to open in the Exercises tab.
        exercise: Option<PathBuf>,
    },
    /// Render the scene at a moment to a PNG, with no window.
    Screenshot(ScreenshotArgs),
    Help,
}

/// What the window opens with.
#[derive(Clone, Debug, PartialEq)]
pub enum Opening {
    Source(Source),
    /// A shared link (or its fragment).
    Link(String),
}

/// Where a screenshot's scenario comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum Source {
    Preset(Preset),
    File(PathBuf),
}

#[derive(Clone, Debug, PartialEq)]
pub struct ScreenshotArgs {
    pub source: Source,
    /// Simulated time (s); `None` is the end of the routine.
    pub t: Option<f64>,
    pub width: u32,
    pub height: u32,
    pub out: PathBuf,
    pub camera: Projection,
}

pub const USAGE: &str = "\
omnimod: a sandbox for the kinematics of modular omnidirectional robots

usage: omnimod [--preset NAME | --scenario FILE | --link LINK] [--play] [--compare] [--frames N]
               [--exercises ID,ID,...] [--exercise FILE]
       omnimod screenshot --out FILE.png [--preset NAME | --scenario FILE]
                          [--t SECONDS] [--size WxH] [--camera orbit|top]

  --preset NAME    open one of the paper's routines (paper-1 ... paper-4)
  --scenario FILE  open a scenario file instead of the last session
  --link LINK      open a shared link (or its #scenario=... or #exercise=... part)
  --play           start playing the routine at once
  --compare        run the routine in the kinematic and the contact model and show both
  --frames N       render N frames, then close the window (a smoke test for CI)
  --exercises IDS  open these built-in exercises as the teacher's set (comma-separated;
                   `omnimod-sim exercise list` names them)
  --exercise FILE  open an exercise file in the Exercises tab
  -h, --help       print this help

screenshot renders the 3D scene at simulated time t to a PNG, with no window:
  --out FILE       the PNG to write
  --preset NAME    one of the paper's routines: paper-1, paper-2, paper-3, paper-4
                   (the default is paper-2)
  --scenario FILE  a scenario file (JSON, as omnimod-sim reads)
  --t SECONDS      the moment to show (default: the end of the routine)
  --size WxH       image size in pixels (default 1280x720)
  --camera VIEW    orbit (default) or top, a top-down orthographic view
";

/// The largest screenshot side (pixels); the GPU may allow less.
pub const MAX_SIZE: u32 = 8192;

/// Parses the arguments after the program name.
pub fn parse(args: &[String]) -> Result<Cli, String> {
    if args.first().map(String::as_str) == Some("screenshot") {
        return parse_screenshot(&args[1..]);
    }
    let mut frames = None;
    let mut open = None;
    let mut play = false;
    let mut compare = false;
    let mut exercises = None;
    let mut exercise = None;
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        let (flag, inline) = match arg.split_once('=') {
            Some((f, v)) => (f, Some(v)),
            None => (arg.as_str(), None),
        };
        match flag {
            "-h" | "--help" if inline.is_none() => return Ok(Cli::Help),
            "--exercises" | "--exercise" => {
                let value = inline
                    .or_else(|| it.next().map(String::as_str))
                    .ok_or_else(|| format!("{flag} needs a value"))?;
                let twice = format!("{flag} is given twice");
                if flag == "--exercises" {
                    if exercises.replace(value.to_owned()).is_some() {
                        return Err(twice);
                    }
                } else if exercise.replace(PathBuf::from(value)).is_some() {
                    return Err(twice);
                }
            }
            "--play" if inline.is_none() => play = true,
            "--compare" if inline.is_none() => compare = true,
            "--frames" => {
                if frames.is_some() {
                    return Err("--frames is given twice".to_owned());
                }
                let value = inline
                    .or_else(|| it.next().map(String::as_str))
                    .ok_or("--frames needs a number of frames")?;
                frames = Some(parse_frames(value)?);
            }
            "--preset" | "--scenario" | "--link" => {
                if open.is_some() {
                    return Err("give one of --preset, --scenario and --link, once".to_owned());
                }
                let value = inline
                    .or_else(|| it.next().map(String::as_str))
                    .ok_or_else(|| format!("{flag} needs a value"))?;
                open = Some(match flag {
                    "--preset" => Opening::Source(Source::Preset(parse_preset(value)?)),
                    "--scenario" => Opening::Source(Source::File(PathBuf::from(value))),
                    _ => Opening::Link(value.to_owned()),
                });
            }
            _ => {
                return Err(format!(
                    "unknown argument '{}'; try `omnimod --help`",
                    shorten(arg)
                ));
            }
        }
    }
    Ok(Cli::Run {
        frames,
        open,
        play,
        compare,
        exercises,
        exercise,
    })
}

fn parse_preset(value: &str) -> Result<Preset, String> {
    Preset::parse(value).ok_or_else(|| {
        format!(
            "--preset must be paper-1, paper-2, paper-3 or paper-4, got '{}'",
            shorten(value)
        )
    })
}

fn parse_screenshot(args: &[String]) -> Result<Cli, String> {
    let mut source = None;
    let mut t = None;
    let mut size = None;
    let mut out = None;
    let mut camera = None;
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        let (flag, inline) = match arg.split_once('=') {
            Some((f, v)) => (f, Some(v)),
            None => (arg.as_str(), None),
        };
        if matches!(flag, "-h" | "--help") && inline.is_none() {
            return Ok(Cli::Help);
        }
        let known = [
            "--preset",
            "--scenario",
            "--t",
            "--size",
            "--out",
            "--camera",
        ];
        if !known.contains(&flag) {
            return Err(format!(
                "unknown screenshot argument '{}'; try `omnimod --help`",
                shorten(arg)
            ));
        }
        let value = inline
            .or_else(|| it.next().map(String::as_str))
            .ok_or_else(|| format!("{flag} needs a value"))?;
        let twice = || format!("{flag} is given twice");
        match flag {
            "--preset" | "--scenario" => {
                if source.is_some() {
                    return Err("give one of --preset and --scenario, once".to_owned());
                }
                source = Some(if flag == "--preset" {
                    Source::Preset(parse_preset(value)?)
                } else {
                    Source::File(PathBuf::from(value))
                });
            }
            "--t" => {
                if t.is_some() {
                    return Err(twice());
                }
                t = Some(parse_time(value)?);
            }
            "--size" => {
                if size.is_some() {
                    return Err(twice());
                }
                size = Some(parse_size(value)?);
            }
            "--out" => {
                if out.is_some() {
                    return Err(twice());
                }
                out = Some(PathBuf::from(value));
            }
            _ => {
                if camera.is_some() {
                    return Err(twice());
                }
                camera = Some(Projection::parse(value).ok_or_else(|| {
                    format!("--camera must be orbit or top, got '{}'", shorten(value))
                })?);
            }
        }
    }
    let out = out.ok_or("screenshot needs --out FILE.png")?;
    let (width, height) = size.unwrap_or((1280, 720));
    Ok(Cli::Screenshot(ScreenshotArgs {
        source: source.unwrap_or(Source::Preset(Preset::Paper2)),
        t,
        width,
        height,
        out,
        camera: camera.unwrap_or_default(),
    }))
}

fn parse_time(value: &str) -> Result<f64, String> {
    match value.parse::<f64>() {
        Ok(t) if t.is_finite() && t >= 0.0 => Ok(t),
        _ => Err(format!(
            "--t needs a time in seconds, 0 or more, got '{}'",
            shorten(value)
        )),
    }
}

fn parse_size(value: &str) -> Result<(u32, u32), String> {
    let bad = || {
        format!(
            "--size needs WIDTHxHEIGHT in pixels, each 1 to {MAX_SIZE}, got '{}'",
            shorten(value)
        )
    };
    let (w, h) = value.split_once(['x', 'X']).ok_or_else(bad)?;
    let side = |s: &str| match s.trim().parse::<u32>() {
        Ok(n) if (1..=MAX_SIZE).contains(&n) => Ok(n),
        _ => Err(bad()),
    };
    Ok((side(w)?, side(h)?))
}

fn parse_frames(value: &str) -> Result<u64, String> {
    match value.parse::<u64>() {
        Ok(n) if n > 0 => Ok(n),
        _ => Err(format!(
            "--frames needs a whole number above 0, got '{}'",
            shorten(value)
        )),
    }
}

/// Keeps an error line readable when someone pastes a whole file as an argument.
/// An argument as an error quotes it: at most 40 characters, control characters
/// escaped, so the error stays one line.
fn shorten(s: &str) -> String {
    const MAX: usize = 40;
    let escaped: String = s.chars().take(MAX).flat_map(char::escape_debug).collect();
    if s.chars().nth(MAX).is_some() {
        format!("{escaped}...")
    } else {
        escaped
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| (*s).to_owned()).collect()
    }

    #[test]
    fn no_arguments_opens_the_window() {
        assert_eq!(
            parse(&[]),
            Ok(Cli::Run {
                frames: None,
                open: None,
                play: false,
                compare: false,
                exercises: None,
                exercise: None,
            })
        );
    }

    #[test]
    fn frames_in_both_spellings() {
        let want = Ok(Cli::Run {
            frames: Some(200),
            open: None,
            play: false,
            compare: false,
            exercises: None,
            exercise: None,
        });
        assert_eq!(parse(&args(&["--frames", "200"])), want);
        assert_eq!(parse(&args(&["--frames=200"])), want);
    }

    #[test]
    fn the_window_can_open_a_preset_a_file_or_a_link_and_play() {
        let Ok(Cli::Run { open, play, .. }) = parse(&args(&["--preset", "paper-3", "--play"]))
        else {
            unreachable!("a preset was refused");
        };
        assert_eq!(open, Some(Opening::Source(Source::Preset(Preset::Paper3))));
        assert!(play);
        let Ok(Cli::Run { compare, .. }) = parse(&args(&["--preset", "paper-2", "--compare"]))
        else {
            panic!("--compare opens the comparison");
        };
        assert!(compare);
        assert!(parse(&args(&["--compare=1"])).is_err());
        let Ok(Cli::Run { open, .. }) = parse(&args(&["--link=#scenario=abc"])) else {
            unreachable!("a link was refused");
        };
        assert_eq!(open, Some(Opening::Link("#scenario=abc".to_owned())));
        assert!(parse(&args(&["--preset", "paper-1", "--scenario", "x.json"])).is_err());
        assert!(parse(&args(&["--play=yes"])).is_err());
    }

    #[test]
    fn the_window_can_open_exercises() {
        let Ok(Cli::Run {
            exercises,
            exercise,
            open,
            ..
        }) = parse(&args(&[
            "--exercises",
            "lone-drive,order-matters",
            "--exercise=mine.json",
            "--preset",
            "paper-1",
        ]))
        else {
            unreachable!("exercises were refused");
        };
        assert_eq!(exercises.as_deref(), Some("lone-drive,order-matters"));
        assert_eq!(exercise, Some(PathBuf::from("mine.json")));
        assert_eq!(open, Some(Opening::Source(Source::Preset(Preset::Paper1))));
        for bad in [
            &["--exercises"][..],
            &["--exercise"],
            &["--exercises", "a", "--exercises=b"],
            &["--exercise", "a.json", "--exercise", "b.json"],
        ] {
            assert!(parse(&args(bad)).is_err(), "{bad:?} was accepted");
        }
    }

    #[test]
    fn help_wins_wherever_it_is() {
        assert_eq!(parse(&args(&["--frames", "3", "--help"])), Ok(Cli::Help));
        assert_eq!(parse(&args(&["-h"])), Ok(Cli::Help));
    }

    #[test]
    fn bad_arguments_are_refused() {
        for bad in [
            &["--frames"][..],
            &["--frames", "0"],
            &["--frames", "-3"],
            &["--frames", "many"],
            &["--frames", "1", "--frames", "2"],
            &["--fast"],
            &["extra"],
            &["--help=yes"],
        ] {
            assert!(parse(&args(bad)).is_err(), "{bad:?} was accepted");
        }
    }

    #[test]
    fn a_screenshot_with_every_option() {
        let parsed = parse(&args(&[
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
        ]));
        assert_eq!(
            parsed,
            Ok(Cli::Screenshot(ScreenshotArgs {
                source: Source::Preset(Preset::Paper3),
                t: Some(3.0),
                width: 640,
                height: 360,
                out: PathBuf::from("a.png"),
                camera: Projection::Top,
            }))
        );
    }

    #[test]
    fn a_screenshot_has_defaults_but_needs_an_output() {
        let Ok(Cli::Screenshot(s)) = parse(&args(&["screenshot", "--out=x.png"])) else {
            unreachable!("a plain screenshot was refused");
        };
        assert_eq!((s.width, s.height, s.t), (1280, 720, None));
        assert_eq!(s.source, Source::Preset(Preset::Paper2));
        assert!(parse(&args(&["screenshot"])).is_err());
    }

    #[test]
    fn bad_screenshot_arguments_are_refused() {
        for bad in [
            &["screenshot", "--out", "a.png", "--t", "-1"][..],
            &["screenshot", "--out", "a.png", "--t", "NaN"],
            &["screenshot", "--out", "a.png", "--size", "0x10"],
            &["screenshot", "--out", "a.png", "--size", "100000x10"],
            &["screenshot", "--out", "a.png", "--size", "big"],
            &["screenshot", "--out", "a.png", "--camera", "side"],
            &["screenshot", "--out", "a.png", "--preset", "paper-9"],
            &[
                "screenshot",
                "--out",
                "a.png",
                "--preset",
                "paper-1",
                "--scenario",
                "f.json",
            ],
            &["screenshot", "--out", "a.png", "--out", "b.png"],
            &["screenshot", "--out", "a.png", "--frames", "2"],
            &["screenshot", "--out"],
        ] {
            assert!(parse(&args(bad)).is_err(), "{bad:?} was accepted");
        }
    }

    #[test]
    fn long_arguments_are_shortened_in_errors() {
        let long = "x".repeat(10_000);
        let Err(message) = parse(&[long]) else {
            unreachable!("a 10 000-character argument was accepted");
        };
        assert!(message.len() < 120, "{message}");
    }
}
