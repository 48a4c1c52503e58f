//! The desktop command line, parsed by clap's derive: `--help` for every command,
//! `--version` anywhere, exit code 2 with a usage line on a bad flag, and paths
//! kept as the system gave them (not necessarily UTF-8).

use std::ffi::OsString;
use std::path::PathBuf;

use clap::{Args, CommandFactory as _, Parser, Subcommand};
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
        /// The student's name for the Exercises tab (it picks their variants).
        student: Option<String>,
    },
    /// Render the scene at a moment to a PNG, with no window.
    Screenshot(ScreenshotArgs),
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
    /// How much closer than the framing of the whole path (1 frames it; 3 comes three
    /// times as close, near enough to see a wheel's rollers).
    pub zoom: f64,
}

/// The largest screenshot side (pixels); the GPU may allow less.
pub const MAX_SIZE: u32 = 8192;

/// Where parsing stopped short of a command: the help or the version (exit 0, on
/// stdout), or a refusal with the usage line (exit 2, on stderr).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Stop {
    pub text: String,
    pub code: u8,
    pub to_stderr: bool,
}

/// Parses the arguments after the program name.
pub fn parse<I, T>(args: I) -> Result<Cli, Stop>
where
    I: IntoIterator<Item = T>,
    T: Into<OsString>,
{
    let args: Vec<OsString> = args.into_iter().map(Into::into).collect();
    let argv = std::iter::once(OsString::from("omnimod")).chain(args.iter().cloned());
    match Line::try_parse_from(argv) {
        Ok(line) => Ok(line.into_cli()),
        Err(e) => Err(stop(&e, &args)),
    }
}

fn stop(error: &clap::Error, args: &[OsString]) -> Stop {
    // clap quotes a bad argument as given: one holding a line break, or a whole
    // pasted file, would break the error line. The refusal shown is that of the
    // arguments shortened and escaped, which clap refuses for the same reason.
    let shown = args.iter().map(|a| shorten(&a.to_string_lossy()));
    let again = Line::try_parse_from(std::iter::once("omnimod".to_owned()).chain(shown));
    let rendered = error.render().to_string();
    let mut text = match again {
        Err(e) if error.use_stderr() => e.render().to_string(),
        // Arguments that escaping made acceptable: the first refusal, blanked.
        Ok(_) if error.use_stderr() => rendered
            .chars()
            .map(|c| if c.is_control() && c != '\n' { ' ' } else { c })
            .collect(),
        // The help or the version.
        _ => rendered,
    };
    // Some refusals (a bad value, a missing one) come without the usage: add it.
    if error.use_stderr() && !text.contains("\nUsage: ") {
        let usage = usage(args.first().is_some_and(|a| a == "screenshot"));
        text = match text.split_once("\nFor more information") {
            Some((error, more)) => format!("{error}\n{usage}\n\nFor more information{more}"),
            None => format!("{text}\n{usage}\n"),
        };
    }
    Stop {
        text,
        code: u8::try_from(error.exit_code()).unwrap_or(2),
        to_stderr: error.use_stderr(),
    }
}

/// "Usage: omnimod ...", of the screenshot command or of the window.
fn usage(screenshot: bool) -> String {
    let mut command = Line::command();
    command.build();
    let sub = screenshot
        .then(|| command.find_subcommand_mut("screenshot"))
        .flatten();
    match sub {
        Some(sub) => sub.render_usage().to_string(),
        None => command.render_usage().to_string(),
    }
}

/// omnimod: a sandbox for the kinematics of modular omnidirectional robots.
///
/// With no command it opens the window, on the last session unless told otherwise.
#[derive(Debug, Parser)]
#[command(
    name = "omnimod",
    version,
    propagate_version = true,
    args_conflicts_with_subcommands = true
)]
struct Line {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    window: Window,
}

#[derive(Debug, Args)]
struct Window {
    /// Open one of the paper's routines (paper-1 ... paper-4)
    #[arg(long, value_name = "NAME", value_parser = preset, conflicts_with_all = ["scenario", "link"])]
    preset: Option<Preset>,
    /// Open a scenario file instead of the last session
    #[arg(long, value_name = "FILE", conflicts_with = "link")]
    scenario: Option<PathBuf>,
    /// Open a shared link (or its #scenario=... or #exercise=... part)
    #[arg(long, value_name = "LINK")]
    link: Option<String>,
    /// Start playing the routine at once
    #[arg(long)]
    play: bool,
    /// Run the routine in the kinematic and the contact model and show both
    #[arg(long)]
    compare: bool,
    /// Render N frames, then close the window (a smoke test for CI)
    #[arg(long, value_name = "N", value_parser = frames, allow_negative_numbers = true)]
    frames: Option<u64>,
    /// Open these built-in exercises as the teacher's set (comma-separated;
    /// `omnimod-sim exercise list` names them)
    #[arg(long, value_name = "IDS")]
    exercises: Option<String>,
    /// Open an exercise file in the Exercises tab
    #[arg(long, value_name = "FILE")]
    exercise: Option<PathBuf>,
    /// The student's name in the Exercises tab (it picks their own numbers), as on a
    /// classroom computer set up for one student
    #[arg(long, value_name = "NAME", value_parser = student)]
    student: Option<String>,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Render the 3D scene at simulated time t to a PNG, with no window
    Screenshot(Shot),
}

#[derive(Debug, Args)]
struct Shot {
    /// The PNG to write
    #[arg(long, value_name = "FILE.png")]
    out: PathBuf,
    /// One of the paper's routines: paper-1, paper-2, paper-3, paper-4 (the default is paper-2)
    #[arg(long, value_name = "NAME", value_parser = preset, conflicts_with = "scenario")]
    preset: Option<Preset>,
    /// A scenario file (JSON, as omnimod-sim reads)
    #[arg(long, value_name = "FILE")]
    scenario: Option<PathBuf>,
    /// The moment to show (default: the end of the routine)
    #[arg(long, value_name = "SECONDS", value_parser = time, allow_negative_numbers = true)]
    t: Option<f64>,
    /// Image size in pixels
    #[arg(long, value_name = "WxH", value_parser = size, default_value = "1280x720")]
    size: (u32, u32),
    /// orbit, or top: a top-down orthographic view
    #[arg(long, value_name = "VIEW", value_parser = camera, default_value = "orbit")]
    camera: Projection,
    /// Come this many times closer than the view of the whole path (e.g. 3 to see rollers)
    #[arg(long, value_name = "FACTOR", value_parser = zoom, default_value = "1")]
    zoom: f64,
}

impl Line {
    fn into_cli(self) -> Cli {
        match self.command {
            Some(Command::Screenshot(shot)) => Cli::Screenshot(ScreenshotArgs {
                source: match (shot.preset, shot.scenario) {
                    (_, Some(file)) => Source::File(file),
                    (preset, None) => Source::Preset(preset.unwrap_or(Preset::Paper2)),
                },
                t: shot.t,
                width: shot.size.0,
                height: shot.size.1,
                out: shot.out,
                camera: shot.camera,
                zoom: shot.zoom,
            }),
            None => {
                let w = self.window;
                let open = match (w.preset, w.scenario, w.link) {
                    (Some(p), _, _) => Some(Opening::Source(Source::Preset(p))),
                    (None, Some(file), _) => Some(Opening::Source(Source::File(file))),
                    (None, None, Some(link)) => Some(Opening::Link(link)),
                    (None, None, None) => None,
                };
                Cli::Run {
                    frames: w.frames,
                    open,
                    play: w.play,
                    compare: w.compare,
                    exercises: w.exercises,
                    exercise: w.exercise,
                    student: w.student,
                }
            }
        }
    }
}

// The value checks: clap prefixes each message with the value and the flag.

fn student(value: &str) -> Result<String, String> {
    let most = crate::state::exercises::progress::MAX_NAME;
    if value.trim().is_empty() {
        Err("must be the student's name".to_owned())
    } else if value.chars().count() > most {
        Err(format!("must be at most {most} characters"))
    } else {
        Ok(value.to_owned())
    }
}

fn preset(value: &str) -> Result<Preset, String> {
    Preset::parse(value).ok_or_else(|| "must be paper-1, paper-2, paper-3 or paper-4".to_owned())
}

fn time(value: &str) -> Result<f64, String> {
    match value.parse::<f64>() {
        Ok(t) if t.is_finite() && t >= 0.0 => Ok(t),
        _ => Err("needs a time in seconds, 0 or more".to_owned()),
    }
}

fn size(value: &str) -> Result<(u32, u32), String> {
    let bad = || format!("needs WIDTHxHEIGHT in pixels, each 1 to {MAX_SIZE}");
    let (w, h) = value.split_once(['x', 'X']).ok_or_else(bad)?;
    let side = |s: &str| match s.trim().parse::<u32>() {
        Ok(n) if (1..=MAX_SIZE).contains(&n) => Ok(n),
        _ => Err(bad()),
    };
    Ok((side(w)?, side(h)?))
}

fn camera(value: &str) -> Result<Projection, String> {
    Projection::parse(value).ok_or_else(|| "must be orbit or top".to_owned())
}

fn zoom(value: &str) -> Result<f64, String> {
    match value.parse::<f64>() {
        Ok(z) if (0.1..=20.0).contains(&z) => Ok(z),
        _ => Err("needs a factor from 0.1 to 20".to_owned()),
    }
}

fn frames(value: &str) -> Result<u64, String> {
    match value.parse::<u64>() {
        Ok(n) if n > 0 => Ok(n),
        _ => Err("needs a whole number above 0".to_owned()),
    }
}

/// An argument as an error quotes it: at most 40 characters, control characters
/// escaped, so the error stays one line.
fn shorten(s: &str) -> String {
    omnimod_sim::text::one_line_within(s, 40)
}

#[cfg(test)]
#[path = "cli_tests.rs"]
mod tests;
