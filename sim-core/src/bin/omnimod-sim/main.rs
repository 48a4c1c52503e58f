//! `omnimod-sim`: the kinematic and contact models on the command line, for teachers and scripts.
//! Prints one JSON object on stdout; on bad input, one line on stderr and exit code 2.

mod args;
mod commands;
mod exercise_cmd;

use std::io::Write;
use std::process::ExitCode;

const HELP: &str = "\
omnimod-sim: kinematics of chains of coupled Mecanum-wheel modules (units mm, s, rad)

USAGE
  omnimod-sim jacobian --chain I,II,II
  omnimod-sim ik  --chain I,II --twist VX,VY,OMEGA [--max-rpm R]
  omnimod-sim fk  --chain I,II --wheels W1,W2,W3,W4
  omnimod-sim run (--scenario FILE | --preset paper-1|paper-2|paper-3|paper-4)
                  [--segment-s T] [--dt DT] [--integrator rk4|exact] [--max-rpm R] [--csv FILE]
                  [--model kinematic|contact] [--compare]
  omnimod-sim exercise list
  omnimod-sim exercise check FILE_OR_ID --attempt ATTEMPT.json

`run --model contact` simulates the physical robot (inertia, roller friction, motors, backlash,
docking); `--compare` adds the RMSE of x, y, theta, vx, vy, omega between the two models.
Scenario files may hold other robots and dock, undock and auto_dock events (see README).
`exercise list` prints the built-in exercises; `exercise check` grades an attempt (a JSON
file with \"routine\", \"events\" and \"answer\") and prints the verdict with its reasons.

Every command takes --r R --w W --p P (wheel radius, half-track, pitch; defaults 27.3, 66, 132).
Wheel speeds are rad/s in the order (left, module 1), (right, module 1), (left, module 2), ...;
a positive speed drives a left wheel forward and a right wheel backward (mirrored motors).
`ik` scales commands beyond the motor limit (30 rpm unless --max-rpm) and reports the scale;
`run` flags over-limit wheels of a preset and scales them only when --max-rpm is given.
";

fn main() -> ExitCode {
    let argv: Vec<String> = std::env::args_os()
        .skip(1)
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    if matches!(
        argv.first().map(String::as_str),
        Some("help" | "--help" | "-h")
    ) {
        return emit(&mut std::io::stdout(), HELP);
    }
    if matches!(argv.first().map(String::as_str), Some("--version" | "-V")) {
        return emit(
            &mut std::io::stdout(),
            concat!("omnimod-sim ", env!("CARGO_PKG_VERSION"), "\n"),
        );
    }
    let result = match argv.split_first() {
        Some((first, rest)) if first == "exercise" => exercise_cmd::run(rest),
        _ => args::Args::parse(&argv, commands::flags).and_then(|a| commands::run_command(&a)),
    };
    match result {
        Ok(value) => emit(&mut std::io::stdout(), &format!("{value}\n")),
        Err(message) => {
            let _ = writeln!(std::io::stderr(), "omnimod-sim: error: {message}");
            ExitCode::from(2)
        }
    }
}

/// Writes to stdout; a closed pipe (`| head`) is not worth a panic.
fn emit(out: &mut impl Write, text: &str) -> ExitCode {
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(_) => ExitCode::from(1),
    }
}
