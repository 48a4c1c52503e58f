//! The command line's shape, parsed by clap: every command and flag with its help.
//! Flags take their values as text; what the text means (a chain, a list of numbers,
//! a preset) is read in `args`, whose messages name the flag.

use std::path::PathBuf;

use clap::error::{ContextKind, ContextValue};
use clap::{ArgGroup, Args, CommandFactory, Parser, Subcommand};

/// The robot file's format, which `--help` of every command that reads one ends with.
macro_rules! robot_file_help {
    () => {
        "A robot file (--robot) lists wheels in the robot frame R (mm, rad; x forward, y left):
  {\"version\": 1, \"wheels\": [
    {\"kind\": \"swedish\", \"x\": 0, \"y\": 66, \"beta\": -1.5707963267948966, \"gamma\": 0.7854, \"radius\": 27.3},
    {\"kind\": \"fixed\", \"x\": 0, \"y\": -66, \"beta\": 1.5707963267948966, \"radius\": 27.3},
    {\"kind\": \"castor\", \"x\": -80, \"y\": 0}]}
gamma is the roller angle, strictly inside (-90, 90) deg (0: an omni wheel; a Swedish
wheel may add \"rollers\": 3 to 24); a fixed wheel does not slip along its axle; a
castor only carries load."
    };
}

/// The end of `--help` for the commands that take `--robot`.
const ROBOT_FILE_HELP: &str = robot_file_help!();

/// The examples and conventions `--help` ends with.
const AFTER_HELP: &str = concat!(
    "\
Examples:
  omnimod-sim jacobian --chain I,II,II
  omnimod-sim jacobian --chain omni-x,omni-x
  omnimod-sim jacobian --robot robot.json
  omnimod-sim ik  --chain I,II --twist VX,VY,OMEGA [--max-rpm R]
  omnimod-sim fk  --chain I,II --wheels W1,W2,W3,W4
  omnimod-sim run --preset paper-2 --model contact --compare
  omnimod-sim run --preset paper-4 --model multibody --compare --segment-s 3
  omnimod-sim run --preset paper-1 --robot robot.json --model contact
  omnimod-sim run --scenario dock.json --model contact --csv run.csv
  omnimod-sim exercise list
  omnimod-sim exercise check FILE_OR_ID --attempt ATTEMPT.json
  omnimod-sim exercise grade HAND-IN.json... [--exercise FILE]... [--csv GRADES.csv]
  omnimod-sim exercise scorm --set lone-rank,lone-drive --app dist --out set.zip

Every command prints one JSON object on stdout; bad input prints one line on stderr
and exits 2. Wheel speeds are rad/s in the order (left, module 1), (right, module 1),
(left, module 2), ...; a positive speed drives a left wheel forward and a right wheel
backward (mirrored motors). A design's wheels, or a robot file's, come in their own
order, castors skipped; a positive speed drives a wheel's contact point along
(-sin beta, cos beta). Scenario files may hold other robots and dock, undock and
auto_dock events (see README).\n\n",
    robot_file_help!()
);

/// omnimod-sim: kinematics of chains of coupled wheeled modules, the paper's Mecanum
/// modules and any design of Swedish, fixed and castor wheels (units mm, s, rad).
#[derive(Debug, Parser)]
#[command(
    name = "omnimod-sim",
    version,
    propagate_version = true,
    subcommand_required = true,
    arg_required_else_help = false,
    after_help = AFTER_HELP
)]
pub struct Cli {
    /// What to compute.
    #[command(subcommand)]
    pub command: Cmd,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Cmd {
    /// The robot's inverse Jacobian J, its rank, singular values, null(J) and null(J^T),
    /// the fixed wheels' sliding rows, the degree of mobility, the kind (holonomic,
    /// nonholonomic or underactuated) and the closure the kinematic model adds.
    #[command(after_help = ROBOT_FILE_HELP)]
    Jacobian(ChainArgs),
    /// Wheel speeds for a twist; a command beyond the motor limit is scaled down uniformly.
    #[command(after_help = ROBOT_FILE_HELP)]
    Ik(IkArgs),
    /// The least-squares twist for wheel speeds, and the residual no rigid motion produces.
    #[command(after_help = ROBOT_FILE_HELP)]
    Fk(FkArgs),
    /// Integrates a routine (a scenario file or one of the paper's presets).
    #[command(after_help = ROBOT_FILE_HELP)]
    Run(RunArgs),
    /// The built-in exercises, grading a student's attempt, and grading a class's hand-ins.
    #[command(subcommand)]
    Exercise(ExerciseCmd),
}

/// `--r`, `--w`, `--p`: the geometry, overriding the defaults or the scenario's.
#[derive(Debug, Args)]
pub struct GeometryArgs {
    /// Wheel radius (mm, default 27.3).
    #[arg(long, value_name = "MM", allow_hyphen_values = true)]
    pub r: Option<String>,
    /// Half-track: the wheels' distance from the module's centre line (mm, default 66).
    #[arg(long, value_name = "MM", allow_hyphen_values = true)]
    pub w: Option<String>,
    /// Pitch: the distance between two docked modules' axles (mm, default 132).
    #[arg(long, value_name = "MM", allow_hyphen_values = true)]
    pub p: Option<String>,
}

/// A robot: a chain of modules, or a robot file, and the geometry of the paper's modules.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("robot_source").required(true).args(["chain", "robot"])))]
pub struct ChainArgs {
    /// Modules front to rear, comma-separated: I, II or a design of the gallery (omni,
    /// omni-x, mecanum-30, mecanum-60, differential, omni-3), e.g. I,II,II or omni-x,omni-x.
    #[arg(long, value_name = "TYPES", allow_hyphen_values = true)]
    pub chain: Option<String>,
    /// A robot file (JSON): its wheels in the robot frame R, in J's order (see below).
    #[arg(long, value_name = "FILE")]
    pub robot: Option<PathBuf>,
    /// The geometry of the paper's modules and the gallery's (not a robot file's, which
    /// gives its own lengths).
    #[command(flatten)]
    pub geometry: GeometryArgs,
}

/// `ik`'s flags.
#[derive(Debug, Args)]
pub struct IkArgs {
    /// The chain.
    #[command(flatten)]
    pub chain: ChainArgs,
    /// The body twist: forward and sideways speed (mm/s) and turn rate (rad/s).
    #[arg(long, value_name = "VX,VY,OMEGA", allow_hyphen_values = true)]
    pub twist: String,
    /// The motor limit (rpm, default 30).
    #[arg(long, value_name = "RPM", allow_hyphen_values = true)]
    pub max_rpm: Option<String>,
}

/// `fk`'s flags.
#[derive(Debug, Args)]
pub struct FkArgs {
    /// The chain.
    #[command(flatten)]
    pub chain: ChainArgs,
    /// Wheel speeds (rad/s), one per driven wheel in the Jacobian's order (castors skipped).
    #[arg(long, value_name = "W1,W2,...", allow_hyphen_values = true)]
    pub wheels: String,
}

/// `run`'s flags.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("source").required(true).args(["scenario", "preset"])))]
pub struct RunArgs {
    /// A scenario file (JSON).
    #[arg(long, value_name = "FILE")]
    pub scenario: Option<PathBuf>,
    /// One of the paper's routines: paper-1, paper-2, paper-3 or paper-4.
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
    /// Drives the robot of a robot file (JSON), alone on the floor, through the preset's
    /// twists instead of the paper's chain (a scenario file names its own chains).
    #[arg(long, value_name = "FILE")]
    pub robot: Option<PathBuf>,
    /// Length of each of a preset's segments (s, default 5: the paper gives none, so
    /// 5 s is this simulator's assumption, and --compare says so).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub segment_s: Option<String>,
    /// The kinematic model's fixed step (s).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub dt: Option<String>,
    /// How poses advance: rk4 or exact.
    #[arg(long, value_name = "NAME")]
    pub integrator: Option<String>,
    /// Enforces a motor limit (rpm): over-limit commands are scaled down.
    #[arg(long, value_name = "RPM", allow_hyphen_values = true)]
    pub max_rpm: Option<String>,
    /// Writes every step to a CSV file (see README for its columns).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// The model: kinematic, contact or multibody.
    #[arg(long, value_name = "NAME")]
    pub model: Option<String>,
    /// Adds the RMSE of x, y, theta, vx, vy, omega (velocities in the world frame, as the
    /// paper compares them; the robot frame's vx, vy beside) between the run's model and
    /// the kinematic one, both at the compared model's step. Without --model the contact
    /// model is compared.
    #[arg(long)]
    pub compare: bool,
    /// The geometry, overriding the scenario's.
    #[command(flatten)]
    pub geometry: GeometryArgs,
}

/// `exercise`'s subcommands.
#[derive(Debug, Subcommand)]
pub enum ExerciseCmd {
    /// Lists the built-in exercises with their levels.
    List,
    /// Grades an attempt and prints the verdict with its reasons.
    Check {
        /// A built-in exercise's id, or an exercise file.
        #[arg(value_name = "FILE_OR_ID")]
        exercise: PathBuf,
        /// The attempt: a JSON file with "routine", "events" and "answer".
        #[arg(long, value_name = "FILE")]
        attempt: PathBuf,
        /// Check against this student's variant (without it: the exercise as written).
        #[arg(long, value_name = "NAME")]
        student: Option<String>,
    },
    /// Prints the reference attempt (the answer key) as JSON, the shape `--attempt` takes.
    Solution {
        /// A built-in exercise's id, or an exercise file.
        #[arg(value_name = "FILE_OR_ID")]
        exercise: PathBuf,
        /// This student's variant (without it: the exercise as written).
        #[arg(long, value_name = "NAME")]
        student: Option<String>,
    },
    /// Packages the web app with a set of built-in exercises as a SCORM 1.2 zip for an LMS.
    Scorm {
        /// Built-in exercise ids, comma-separated, in the order the set lists them.
        #[arg(long, value_name = "ID,ID,...", allow_hyphen_values = true)]
        set: String,
        /// The built web app (scripts/web-build.sh writes it to dist/).
        #[arg(long, value_name = "DIR")]
        app: PathBuf,
        /// The package to write (a .zip).
        #[arg(long, value_name = "SET.zip")]
        out: PathBuf,
        /// The title the LMS shows (default: the exercises' titles).
        #[arg(long, value_name = "T", allow_hyphen_values = true)]
        title: Option<String>,
    },
    /// Prints the exercise as a student sees it: task, rules and hints of their variant.
    Show {
        /// A built-in exercise's id, or an exercise file.
        #[arg(value_name = "FILE_OR_ID")]
        exercise: PathBuf,
        /// This student's variant (without it: the exercise as written).
        #[arg(long, value_name = "NAME")]
        student: Option<String>,
    },
    /// Grades students' hand-in files: re-simulates every attempt against the student's
    /// own variant and flags each claim (pass, stars, variant) the re-simulation does not
    /// bear out. A file that cannot be read is listed under "errors" and the others are
    /// still graded; the command fails only when no file could be graded.
    Grade(GradeArgs),
}

/// `exercise grade`'s arguments.
#[derive(Debug, Args)]
pub struct GradeArgs {
    /// The hand-in files, one per student (written by the app).
    #[arg(value_name = "FILE", required = true)]
    pub files: Vec<PathBuf>,
    /// A teacher's exercise file the hand-ins may use, beside the built-ins (repeatable).
    /// Its id wins over a built-in's of the same id.
    #[arg(long = "exercise", value_name = "FILE")]
    pub exercises: Vec<PathBuf>,
    /// Also writes one row per student and exercise to a CSV file.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
}

/// Most characters of an argument an error quotes: enough to recognise it.
const ECHO_CHARS: usize = 40;

/// User text as an error quotes it: one line, at most [`ECHO_CHARS`] characters.
pub fn echo(s: &str) -> String {
    omnimod_sim::text::one_line_within(s, ECHO_CHARS)
}

/// A refusal of the command line's shape (an unknown flag, a missing value) as one
/// line, in clap's words; the user's text in it is quoted as [`echo`] quotes it.
#[must_use]
pub fn reason(e: &clap::Error) -> String {
    let mut text = e.render().to_string();
    for (kind, value) in e.context() {
        let quoted = matches!(
            kind,
            ContextKind::InvalidArg | ContextKind::InvalidValue | ContextKind::InvalidSubcommand
        );
        if let (true, ContextValue::String(s)) = (quoted, value) {
            let short = echo(s);
            if short != *s {
                text = text.replace(s.as_str(), &short);
            }
        }
    }
    let first: Vec<&str> = text
        .lines()
        .take_while(|l| !l.trim().is_empty())
        .map(str::trim)
        .collect();
    let joined = first.join(" ");
    let joined = joined.strip_prefix("error: ").unwrap_or(&joined);
    omnimod_sim::text::one_line(joined)
}

/// The usage line of the deepest subcommand `argv` (without the program's name)
/// names, and the command that shows its help (`omnimod-sim run`).
#[must_use]
pub fn usage(argv: &[std::ffi::OsString]) -> (String, String) {
    let mut cmd = Cli::command();
    // Building gives each subcommand its full name ("omnimod-sim run") for its usage.
    cmd.build();
    let mut shown = vec![cmd.get_name().to_owned()];
    let mut at = &cmd;
    for name in argv.iter().filter_map(|a| a.to_str()) {
        if let Some(sub) = at.find_subcommand(name).filter(|_| !name.starts_with('-')) {
            shown.push(sub.get_name().to_owned());
            at = sub;
        }
    }
    let line = at.clone().render_usage().to_string();
    (omnimod_sim::text::one_line(line.trim()), shown.join(" "))
}
