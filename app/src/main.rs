//! Omnimod: a teaching sandbox for the modular robot of Lucio-Reyna et al.
//! Each module is a differential-drive robot with two Mecanum wheels; docked
//! into a chain of n modules it becomes a 2n-wheel robot that can be holonomic.

#[cfg(not(target_arch = "wasm32"))]
use omnimod::app;
#[cfg(not(target_arch = "wasm32"))]
use omnimod::command::Command;
#[cfg(not(target_arch = "wasm32"))]
use omnimod::platform::{cli, screenshot};
#[cfg(not(target_arch = "wasm32"))]
use omnimod::state::{Playback, Tab};

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    use std::io::Write as _;
    use std::process::ExitCode;

    let parsed = match cli::parse(std::env::args_os().skip(1)) {
        Ok(parsed) => parsed,
        Err(stop) => {
            // The help, the version, or a refusal with the usage line.
            let written = if stop.to_stderr {
                std::io::stderr().write_all(stop.text.as_bytes())
            } else {
                std::io::stdout().write_all(stop.text.as_bytes())
            };
            return match written {
                Ok(()) => ExitCode::from(stop.code),
                Err(_) => ExitCode::FAILURE,
            };
        }
    };
    match parsed {
        cli::Cli::Run {
            frames,
            open,
            play,
            compare,
            exercises,
            exercise,
            student,
        } => {
            // A file or link that cannot be read is refused here, before a window opens.
            let mut linked = None;
            let scenario = match open {
                Some(cli::Opening::Source(source)) => match screenshot::load(&source) {
                    Ok(s) => Some(s),
                    Err(message) => {
                        eprintln!("omnimod: {message}");
                        return ExitCode::from(2);
                    }
                },
                Some(cli::Opening::Link(link)) => match omnimod::io::teacher::from_link(&link) {
                    Ok(Some(e)) => {
                        linked = Some(e);
                        None
                    }
                    Ok(None) => match omnimod::io::share::from_link(&link) {
                        Ok(Some(s)) => Some(s),
                        Ok(None) => {
                            eprintln!("omnimod: the link carries no scenario or exercise");
                            return ExitCode::from(2);
                        }
                        Err(e) => {
                            eprintln!("omnimod: {e}");
                            return ExitCode::from(2);
                        }
                    },
                    Err(e) => {
                        eprintln!("omnimod: {e}");
                        return ExitCode::from(2);
                    }
                },
                None => None,
            };
            let set = match teacher_set(exercises.as_deref(), exercise.as_deref()) {
                Ok(mut set) => {
                    set.extend(linked);
                    set
                }
                Err(message) => {
                    eprintln!("omnimod: {message}");
                    return ExitCode::from(2);
                }
            };
            run_native(
                frames,
                Opened {
                    scenario,
                    play,
                    compare,
                    set,
                    student,
                },
            )
        }
        cli::Cli::Screenshot(args) => match screenshot::run(&args) {
            Ok(report) => {
                eprintln!("omnimod: {report}");
                ExitCode::SUCCESS
            }
            Err(message) => {
                eprintln!("omnimod: {message}");
                ExitCode::FAILURE
            }
        },
    }
}

/// The teacher's set the command line names: built-ins by id and an exercise file.
/// On the command line an unknown id is refused, before a window opens.
#[cfg(not(target_arch = "wasm32"))]
fn teacher_set(
    ids: Option<&str>,
    file: Option<&std::path::Path>,
) -> Result<Vec<omnimod_sim::Exercise>, String> {
    use omnimod::io::teacher;
    let mut set = Vec::new();
    if let Some(ids) = ids {
        let named = teacher::named(ids);
        if let Some(names) = named.unknown_names() {
            return Err(format!(
                "--exercises: no built-in exercise is called {names}; `omnimod-sim exercise list` names them"
            ));
        }
        if named.ignored > 0 {
            return Err(format!(
                "--exercises names more than {} exercises",
                teacher::MAX_IDS
            ));
        }
        if named.exercises.is_empty() {
            return Err("--exercises needs ids, such as lone-drive,order-matters".to_owned());
        }
        set = named.exercises;
    }
    if let Some(path) = file {
        set.push(teacher::read_file(path)?);
    }
    Ok(set)
}

/// What the window opens with.
#[cfg(not(target_arch = "wasm32"))]
struct Opened {
    scenario: Option<omnimod_sim::Scenario>,
    play: bool,
    compare: bool,
    set: Vec<omnimod_sim::Exercise>,
    student: Option<String>,
}

#[cfg(not(target_arch = "wasm32"))]
fn run_native(frames: Option<u64>, opened: Opened) -> std::process::ExitCode {
    let Opened {
        scenario,
        play,
        compare,
        set,
        student,
    } = opened;
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("Omnimod")
            .with_inner_size([1280.0, 800.0])
            .with_min_inner_size([800.0, 500.0]),
        ..Default::default()
    };
    // Our records go to a file of their own, written atomically (eframe's is not).
    let state_file = omnimod::io::persist::StateFile::desktop("Omnimod");
    let started = eframe::run_native(
        "Omnimod",
        options,
        Box::new(move |cc| {
            let mut app = app::OmnimodApp::new_desktop(cc, frames, state_file);
            app.use_clock(omnimod::platform::clock::now);
            if let Some(s) = scenario {
                app.command(Command::LoadScenario(Box::new(s)));
            }
            if play {
                app.command(Command::SetTab(Tab::Routine));
                app.command(Command::Playback(Playback::Play));
            }
            if compare {
                app.command(Command::Compare);
            }
            if let Some(name) = student {
                app.command(Command::SetStudentName(name));
            }
            app.command(Command::OpenTeacherSet(set));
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
    omnimod::platform::web::start();
}
