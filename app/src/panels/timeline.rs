//! The recorded run: a scrubber over it, and plots of x, y and heading against time
//! and of the wheel speeds, with a line at the moment the scene shows.

use egui::Ui;
use egui_plot::{Legend, Line, Plot, PlotPoints, VLine};

use super::view::View;
use crate::command::Command;
use crate::state::AppState;
use crate::state::player::{Recording, RunSample};

const PLOT_HEIGHT: f32 = 150.0;

#[derive(Debug, Default)]
pub struct TimelinePanel;

impl View for TimelinePanel {
    fn ui(&mut self, ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
        scrubber(ui, state, commands);
        let recording = state.recording();
        show(
            ui,
            recording,
            state.scrub().unwrap_or_else(|| recording.end()),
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

/// Shows both plots side by side; `cursor` is the time the scene shows (s).
fn show(ui: &mut Ui, recording: &Recording, cursor: f64) {
    ui.columns(2, |cols| {
        pose(&mut cols[0], recording, cursor);
        wheels(&mut cols[1], recording, cursor);
    });
}

fn pose(ui: &mut Ui, recording: &Recording, cursor: f64) {
    let records = recording.records();
    // A fixed height: the bottom panel sizes itself to its contents, so a plot that
    // filled the available height would grow it every frame.
    let height = PLOT_HEIGHT;
    ui.label("Pose of R (x, y in mm; θ in degrees ×10 to share the axis):");
    Plot::new("pose_plot")
        .height(height)
        .legend(Legend::default())
        .x_axis_label("t (s)")
        .allow_scroll(false)
        .show(ui, |plot| {
            let series = |f: &dyn Fn(&RunSample) -> f64| {
                PlotPoints::from_iter(records.iter().map(|r| [r.t, f(r)]))
            };
            plot.line(Line::new("x (mm)", series(&|r| r.pose.x)));
            plot.line(Line::new("y (mm)", series(&|r| r.pose.y)));
            plot.line(Line::new(
                "θ (deg ×10)",
                series(&|r| r.pose.theta.to_degrees() * 10.0),
            ));
            plot.vline(VLine::new("now", cursor));
        });
}

fn wheels(ui: &mut Ui, recording: &Recording, cursor: f64) {
    let records = recording.records();
    // A fixed height: the bottom panel sizes itself to its contents, so a plot that
    // filled the available height would grow it every frame.
    let height = PLOT_HEIGHT;
    ui.label("Wheel speeds (rad/s):");
    let wheels = records.last().map_or(0, |r| r.wheel_speeds.len());
    Plot::new("wheel_plot")
        .height(height)
        .legend(Legend::default())
        .x_axis_label("t (s)")
        .allow_scroll(false)
        .show(ui, |plot| {
            // Sixteen lines are already hard to tell apart; a long chain shows its first sixteen.
            for k in 0..wheels.min(16) {
                let points = PlotPoints::from_iter(
                    records
                        .iter()
                        .filter_map(|r| r.wheel_speeds.get(k).map(|s| [r.t, *s])),
                );
                plot.line(Line::new(format!("wheel {}", k + 1), points));
            }
            plot.vline(VLine::new("now", cursor));
        });
}
