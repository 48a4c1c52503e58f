//! The recorded run: a scrubber over it, and plots of x, y and heading against time
//! and of the wheel speeds (hidden while an exercise asks for them), with a line at
//! the moment the scene shows.

use egui::Ui;
use omnimod_sim::exercise::Panel;

use super::view::View;
use crate::command::Command;
use crate::state::AppState;
use crate::state::chain_model::{ChainModel, wheel_label};
use crate::state::player::Recording;
use crate::widgets::format::{self, hidden_line};
use crate::widgets::run_plot::{self, Series, Spec};

const PLOT_HEIGHT: f32 = 150.0;
/// Narrower than this (points) a plot's ticks and key crowd: the two plots stack.
const MIN_PLOT_WIDTH: f32 = 240.0;
/// Sixteen lines are already hard to tell apart; a long chain shows its first sixteen.
const MAX_WHEEL_LINES: usize = 16;

#[derive(Debug, Default)]
pub struct TimelinePanel;

impl View for TimelinePanel {
    fn ui(&mut self, ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
        scrubber(ui, state, commands);
        let recording = state.recording();
        // The recorded wheel speeds would show what an exercise hiding them asks for.
        let speeds = !state.hidden(Panel::WheelSpeeds);
        show(
            ui,
            recording,
            state.robot(),
            state.scrub().unwrap_or_else(|| recording.end()),
            speeds,
        );
    }
}

fn scrubber(ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
    let end = state.recording().end();
    ui.horizontal(|ui| {
        let label = ui.label("Recorded run:");
        let mut t = state.scrub().unwrap_or(end);
        let slider = ui
            .add_enabled(
                end > 0.0,
                egui::Slider::new(&mut t, 0.0..=end.max(1e-3))
                    .suffix(" s")
                    .fixed_decimals(2),
            )
            .labelled_by(label.id);
        // Only the student's hand scrubs: the slider also reports a change when the run grows.
        let touched = slider.dragged() || slider.clicked() || slider.has_focus();
        if slider.changed() && touched {
            commands.push(Command::Scrub(Some(t)));
        }
        if state.scrub().is_some() && ui.button("Back to now").clicked() {
            commands.push(Command::Scrub(None));
        }
    });
}

/// Shows both plots, side by side where they fit; `cursor` is the time the scene shows
/// (s); without `speeds`, a line in place of the wheel speeds' plot.
fn show(ui: &mut Ui, recording: &Recording, robot: &ChainModel, cursor: f64, speeds: bool) {
    let right = |ui: &mut Ui| {
        if speeds {
            wheels(ui, recording, robot, cursor);
        } else {
            ui.strong("Wheel speeds");
            ui.label(hidden_line(Panel::WheelSpeeds));
        }
    };
    if ui.available_width() >= 2.0 * MIN_PLOT_WIDTH {
        ui.columns(2, |cols| {
            pose(&mut cols[0], recording, cursor);
            right(&mut cols[1]);
        });
    } else {
        pose(ui, recording, cursor);
        ui.separator();
        right(ui);
    }
}

fn pose(ui: &mut Ui, recording: &Recording, cursor: f64) {
    ui.strong("Pose of R (x, y in mm; θ in tenths of a degree)");
    let mm = |v: f64| format!("{} mm", format::num(v, 0));
    let series = [
        Series {
            name: "x".to_owned(),
            value: Box::new(|r| Some(r.pose.x)),
            text: mm,
        },
        Series {
            name: "y".to_owned(),
            value: Box::new(|r| Some(r.pose.y)),
            text: mm,
        },
        Series {
            // Tenths of a degree share the millimetres' axis; the read-out says degrees.
            name: "θ".to_owned(),
            value: Box::new(|r| Some(r.pose.theta.to_degrees() * 10.0)),
            text: |v| format!("{}°", format::num(v / 10.0, 1)),
        },
    ];
    let spec = Spec {
        id: "pose_plot",
        name: "Pose plot",
        y_label: "mm, 0.1°",
        y_floor: 10.0,
        // A fixed height: the bottom panel sizes itself to its contents, so a plot that
        // filled the available height would grow it every frame.
        height: PLOT_HEIGHT,
    };
    run_plot::show(ui, recording, cursor, &spec, &series);
}

fn wheels(ui: &mut Ui, recording: &Recording, robot: &ChainModel, cursor: f64) {
    ui.strong("Wheel speeds");
    let count = recording
        .records()
        .last()
        .map_or(0, |r| r.wheel_speeds.len())
        .min(MAX_WHEEL_LINES);
    let series: Vec<Series<'_>> = (0..count)
        .map(|k| Series {
            // The tables' names; a recording of a longer chain than the one now on
            // the floor numbers the wheels it cannot name.
            name: robot
                .wheels()
                .get(k)
                .map_or_else(|| format!("wheel {}", k + 1), |w| wheel_label(w, true)),
            value: Box::new(move |r| r.wheel_speeds.get(k).copied()),
            text: |v| format!("{} rad/s", format::num(v, 2)),
        })
        .collect();
    let spec = Spec {
        id: "wheel_plot",
        name: "Wheel speed plot",
        y_label: "wheel speed (rad/s)",
        y_floor: 1.0,
        height: PLOT_HEIGHT,
    };
    run_plot::show(ui, recording, cursor, &spec, &series);
}
