//! Two lines beside the play controls: how fast the simulation keeps up when it
//! cannot run in real time ("Running at 0.6x real time"), and the battery energy the
//! selected robot has used in the run.

use egui::Ui;
use omnimod_sim::Model;

use crate::state::{AppState, Tab};
use crate::widgets::format;

/// The status lines, for the Routine and Drive tabs and an exercise's player.
pub fn show(ui: &mut Ui, state: &AppState) {
    if let Some(text) = pace_line(state) {
        ui.colored_label(ui.visuals().warn_fg_color, text);
    }
    ui.label(energy_line(state));
}

/// What the status line says while the simulation runs slower than asked; `None`
/// while it keeps up or nothing moves.
pub fn pace_line(state: &AppState) -> Option<String> {
    let pace = state.pace();
    // Paused, a routine's arrows still show its motion; nothing is simulated.
    let running = match state.tab() {
        Tab::Drive => state.moving(),
        Tab::Routine | Tab::Exercises => state.player().playing || state.world().busy(),
    };
    if !(running && pace.behind()) {
        return None;
    }
    let scale = state.time_scale();
    let rate = pace.ratio() * scale;
    let asked = if (scale - 1.0).abs() > 1e-9 {
        format!(" (asked for {}x)", format::num(scale, 1))
    } else {
        String::new()
    };
    let model = state.world().model().name();
    Some(format!(
        "Running at {}x real time{asked}: the {model} model takes longer to compute \
         than the frames allow.",
        format::num(rate, 1)
    ))
}

/// "Battery energy used: 12.3 J", or why there is none.
pub fn energy_line(state: &AppState) -> String {
    match (state.world().model(), state.energy_used()) {
        (Model::Kinematic, _) | (_, None) => {
            "Battery energy used: no motors in the kinematic model.".to_owned()
        }
        (_, Some(j)) => format!("Battery energy used: {} J", format::num(j, 1)),
    }
}

#[cfg(test)]
mod tests {
    use omnimod_sim::{Command, Segment, Twist};

    use super::*;
    use crate::state::Playback;

    /// A wall clock that a frame's stepping advances by `per_call` s each time it is read.
    fn slow_clock(per_call: f64) -> impl Fn() -> f64 {
        let t = std::cell::Cell::new(0.0);
        move || {
            t.set(t.get() + per_call);
            t.get()
        }
    }

    fn playing(model: Model) -> AppState {
        let mut s = AppState::default();
        s.set_routine(vec![Segment {
            command: Command::Twist(Twist::new(60.0, 0.0, 0.0)),
            duration: 10.0,
        }]);
        s.set_physics(model, *s.world().params());
        s.set_tab(Tab::Routine);
        s.playback(Playback::Play);
        s
    }

    #[test]
    fn a_model_slower_than_real_time_runs_slower_and_says_by_how_much() {
        let mut s = playing(Model::Contact);
        // Every frame's stepping takes 20 ms of a 16.7 ms frame, whatever it simulates:
        // the pace gives it less and less of each frame.
        let clock = slow_clock(0.02);
        for _ in 0..60 {
            s.frame_paced(1.0 / 60.0, &clock);
        }
        let played = s.player().time;
        assert!(played < 0.9, "a second of frames played {played} s");
        assert!(played >= 0.059, "each frame still took a step: {played} s");
        let Some(line) = pace_line(&s) else {
            panic!("the status line is silent at {}x", s.pace().ratio());
        };
        assert!(line.starts_with("Running at 0."), "{line}");
        assert!(line.contains("contact model"), "{line}");
        // Back at the start and at rest, nothing runs late.
        s.playback(Playback::Reset);
        s.frame_paced(1.0 / 60.0, &clock);
        assert_eq!(pace_line(&s), None);
    }

    #[test]
    fn a_model_that_keeps_up_plays_in_real_time_and_says_nothing() {
        let mut s = playing(Model::Contact);
        let clock = slow_clock(0.0005);
        for _ in 0..60 {
            s.frame_paced(1.0 / 60.0, &clock);
        }
        // All but the first frame, the probe of a quarter frame.
        let whole = 1.0 - 0.75 / 60.0;
        assert!(
            (s.player().time - whole).abs() < 1e-9,
            "{}",
            s.player().time
        );
        assert_eq!(pace_line(&s), None);
    }

    #[test]
    fn the_energy_line_names_the_joules_or_that_there_are_no_motors() {
        let mut s = playing(Model::Kinematic);
        s.frame(0.5);
        assert_eq!(
            energy_line(&s),
            "Battery energy used: no motors in the kinematic model."
        );
        let mut s = playing(Model::Contact);
        assert_eq!(energy_line(&s), "Battery energy used: 0.0 J");
        for _ in 0..20 {
            s.frame(0.1);
        }
        let Some(j) = s.energy_used() else {
            panic!("the contact model has motors");
        };
        assert!(j > 0.0, "{j} J");
        assert_eq!(
            energy_line(&s),
            format!("Battery energy used: {} J", format::num(j, 1))
        );
    }
}
