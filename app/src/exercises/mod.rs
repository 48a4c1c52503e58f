//! Classroom exercises in the app, in the spirit of the `PhET` simulations' challenge screens: levels,
//! a task, Check / Try again / Show answer, hints, stars and progress.
//!
//! sim-core holds the exercises and the checker, which simulates the attempt; this
//! module turns what the student built in the app (the routine table, docking
//! events, a typed answer) into an attempt, keeps the progress, and reads a
//! teacher's links and files.

pub mod answer;
pub mod attempt;
pub mod events;
pub mod export;
pub mod panel;
pub mod progress;
pub mod state;
pub mod teacher;

pub use panel::Action;
pub use progress::Progress;
pub use state::{Exercises, Feedback, Level, Pick};
