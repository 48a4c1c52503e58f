//! Omnimod: a teaching sandbox for the modular robot of Lucio-Reyna et al.
//! Each module is a differential-drive robot with two Mecanum wheels; docked
//! into a chain of n modules it becomes a 2n-wheel robot that can be holonomic.

#[cfg(not(target_arch = "wasm32"))]
use omnimod::{app, cli, screenshot};

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    use std::io::Write as _;
    use std::process::ExitCode;

    // args() would panic on an argument that is not UTF-8; refuse it instead.
    let args: Result<Vec<String>, _> = std::env::args_os()
        .skip(1)
        .map(std::ffi::OsString::into_string)
        .collect();
    let parsed = match args {
        Ok(args) => cli::parse(&args),
        Err(_) => Err("an argument is not valid UTF-8".to_owned()),
    };
    match parsed {
        Ok(cli::Cli::Help) => match std::io::stdout().write_all(cli::USAGE.as_bytes()) {
            Ok(()) => ExitCode::SUCCESS,
            Err(_) => ExitCode::FAILURE,
        },
        Ok(cli::Cli::Run {
            frames,
            open,
            play,
            compare,
        }) => {
            // A file or link that cannot be read is refused here, before a window opens.
            let scenario = match open {
                Some(cli::Opening::Source(source)) => match screenshot::load(&source) {
                    Ok(s) => Some(s),
                    Err(message) => {
                        eprintln!("omnimod: {message}");
                        return ExitCode::from(2);
                    }
                },
                Some(cli::Opening::Link(link)) => match omnimod::share::from_link(&link) {
                    Ok(Some(s)) => Some(s),
                    Ok(None) => {
                        eprintln!("omnimod: the link carries no scenario");
                        return ExitCode::from(2);
                    }
                    Err(e) => {
                        eprintln!("omnimod: {e}");
                        return ExitCode::from(2);
                    }
                },
                None => None,
            };
            run_native(frames, scenario, play, compare)
        }
        Ok(cli::Cli::Screenshot(args)) => match screenshot::run(&args) {
            Ok(report) => {
                eprintln!("omnimod: {report}");
                ExitCode::SUCCESS
            }
            Err(message) => {
                eprintln!("omnimod: {message}");
                ExitCode::FAILURE
            }
        },
        Err(message) => {
            eprintln!("omnimod: {message}");
            ExitCode::from(2)
        }
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn run_native(
    frames: Option<u64>,
    scenario: Option<omnimod_sim::Scenario>,
    play: bool,
    compare: bool,
) -> std::process::ExitCode {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("Omnimod")
            .with_inner_size([1280.0, 800.0])
            .with_min_inner_size([800.0, 500.0]),
        ..Default::default()
    };
    let started = eframe::run_native(
        "Omnimod",
        options,
        Box::new(move |cc| {
            let mut app = app::OmnimodApp::new(cc, frames, None);
            if let Some(s) = scenario {
                app.load(s);
            }
            if play {
                app.play();
            }
            if compare {
                app.compare();
            }
            Ok(Box::new(app))
        }),
    );
    match started {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("omnimod: could not open the window: {err}");
            std::process::ExitCode::FAILURE
        }
    }
}

#[cfg(target_arch = "wasm32")]
fn main() {
    omnimod::web::start();
}
