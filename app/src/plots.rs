//! Plots of the recorded run: x, y and heading against time, and the wheel
//! speeds, with a line at the moment the scene shows.

use egui::Ui;
use egui_plot::{Legend, Line, Plot, PlotPoints, VLine};

use crate::player::Recording;

const PLOT_HEIGHT: f32 = 150.0;

/// Shows both plots side by side; `cursor` is the time the scene shows (s).
pub fn show(ui: &mut Ui, recording: &Recording, cursor: f64) {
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
            let series = |f: &dyn Fn(&crate::player::Record) -> f64| {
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
