//! Classroom exercises in the app, in the spirit of the `PhET` simulations' challenge screens: levels,
//! a task, Check / Try again / Show answer, hints, stars and progress.
//!
//! sim-core holds the exercises and the checker, which simulates the attempt; this
//! module turns what the student built in the app (the routine table, docking
//! events, a typed answer) into an attempt and keeps the progress. Teachers' links
//! and files are read in `io`.

pub mod answer;
pub mod attempt;
pub mod events;
pub mod export;
pub mod grading;
pub mod hand_in;
pub mod progress;
pub mod tab;

pub use grading::Grading;
pub use hand_in::HandInFile;
pub use progress::Progress;
pub use tab::{Exercises, Feedback, Level, MAX_SET, NAME_NEEDED, Pick};
