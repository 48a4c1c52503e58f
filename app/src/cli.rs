//! The desktop command line. Plain std, so the app gains no parser dependency.

/// What the user asked for on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cli {
    /// Open the window; with `Some(n)` close it again after `n` frames (for CI).
    Run {
        frames: Option<u64>,
    },
    Help,
}

pub const USAGE: &str = "\
omnimod: a sandbox for the kinematics of modular omnidirectional robots

usage: omnimod [--frames N]

  --frames N   render N frames, then close the window (a smoke test for CI)
  -h, --help   print this help
";

/// Parses the arguments after the program name.
pub fn parse(args: &[String]) -> Result<Cli, String> {
    let mut frames = None;
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        let (flag, inline) = match arg.split_once('=') {
            Some((f, v)) => (f, Some(v)),
            None => (arg.as_str(), None),
        };
        match flag {
            "-h" | "--help" if inline.is_none() => return Ok(Cli::Help),
            "--frames" => {
                if frames.is_some() {
                    return Err("--frames is given twice".to_owned());
                }
                let value = inline
                    .or_else(|| it.next().map(String::as_str))
                    .ok_or("--frames needs a number of frames")?;
                frames = Some(parse_frames(value)?);
            }
            _ => {
                return Err(format!(
                    "unknown argument '{}'; try `omnimod --help`",
                    shorten(arg)
                ));
            }
        }
    }
    Ok(Cli::Run { frames })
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
fn shorten(s: &str) -> String {
    const MAX: usize = 40;
    match s.char_indices().nth(MAX) {
        Some((i, _)) => format!("{}...", &s[..i]),
        None => s.to_owned(),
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
        assert_eq!(parse(&[]), Ok(Cli::Run { frames: None }));
    }

    #[test]
    fn frames_in_both_spellings() {
        let want = Ok(Cli::Run { frames: Some(200) });
        assert_eq!(parse(&args(&["--frames", "200"])), want);
        assert_eq!(parse(&args(&["--frames=200"])), want);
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
    fn long_arguments_are_shortened_in_errors() {
        let long = "x".repeat(10_000);
        let Err(message) = parse(&[long]) else {
            unreachable!("a 10 000-character argument was accepted");
        };
        assert!(message.len() < 120, "{message}");
    }
}
