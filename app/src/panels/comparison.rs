//! The comparison window (the paper's Figs 7-10 as a student reproduces them): the
//! RMSE of the two models next to the paper's (hidden while an exercise asks for it),
//! and both runs plotted over each other.

use egui::{Color32, Ui};
use egui_plot::{HoverPosition, Line, Plot, PlotPoints};
use omnimod_sim::Rmse;
use omnimod_sim::exercise::Panel;

use super::view::View;
use crate::command::Command;
use crate::state::AppState;
use crate::state::comparison::{ComparisonView, Point, paper_rmse};
use crate::widgets::format::{hidden_line, num};
use crate::widgets::run_plot;

const PLOT_HEIGHT: f32 = 150.0;
const KINEMATIC: Color32 = Color32::from_rgb(60, 150, 90);
const CONTACT: Color32 = Color32::from_rgb(200, 70, 160);

/// The window, open while the state holds a comparison; closing it drops the comparison.
#[derive(Debug, Default)]
pub struct ComparisonPanel;

impl View for ComparisonPanel {
    fn ui(&mut self, ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
        let Some(view) = state.comparison() else {
            return;
        };
        let mut open = true;
        let rmse = !state.hidden(Panel::Comparison);
        egui::Window::new("Kinematic vs contact model")
            .open(&mut open)
            .default_width(440.0)
            .default_height(560.0)
            .show(ui.ctx(), |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| show(ui, view, rmse));
            });
        if !open {
            commands.push(Command::CloseComparison);
        }
    }
}

/// (name, unit, decimals, this run's value) of each compared quantity.
fn quantities(r: &Rmse) -> [(&'static str, &'static str, usize, f64); 6] {
    [
        ("x", "mm", 2, r.x),
        ("y", "mm", 2, r.y),
        ("theta", "rad", 4, r.theta),
        ("vx", "mm/s", 2, r.vx),
        ("vy", "mm/s", 2, r.vy),
        ("omega", "rad/s", 4, r.omega),
    ]
}

/// The plots, and with `rmse` the table of RMSE.
fn show(ui: &mut Ui, view: &ComparisonView, rmse: bool) {
    if rmse {
        ui.label(format!(
            "RMSE over {} s ({} samples at the contact step):",
            num(view.duration, 1),
            view.samples
        ));
        table(ui, view);
    } else {
        ui.label(hidden_line(Panel::Comparison));
    }
    ui.add_space(6.0);
    ui.columns(2, |cols| {
        xy(&mut cols[0], view);
        against_time(&mut cols[1], view, "compare_theta", ("theta", "deg"), |p| {
            p.theta.to_degrees()
        });
    });
    ui.columns(2, |cols| {
        against_time(&mut cols[0], view, "compare_x", ("x", "mm"), |p| p.x);
        against_time(&mut cols[1], view, "compare_y", ("y", "mm"), |p| p.y);
    });
}

fn table(ui: &mut Ui, view: &ComparisonView) {
    let paper = view.preset.map(paper_rmse).unwrap_or_default();
    egui::Grid::new("compare_rmse")
        .num_columns(3)
        .striped(true)
        .show(ui, |ui| {
            ui.strong("quantity");
            ui.strong("this run (contact vs kinematic)");
            ui.strong("the paper (multibody vs analytical)");
            ui.end_row();
            for (name, unit, decimals, value) in quantities(&view.rmse) {
                ui.label(format!("{name} ({unit})"));
                ui.monospace(num(value, decimals));
                // The paper's values as it prints them, digits and all.
                let reported = paper.iter().find(|(n, _)| *n == name);
                ui.monospace(reported.map_or_else(|| "-".to_owned(), |(_, v)| v.to_string()));
                ui.end_row();
            }
        });
    if view.preset.is_none() {
        ui.label("The paper's values are shown for its four routines (paper-1 to paper-4).");
    }
}

fn xy(ui: &mut Ui, view: &ComparisonView) {
    ui.label("Path of R (mm):");
    key(ui, view);
    run_plot::with_ticks(Plot::new("compare_xy"))
        .height(PLOT_HEIGHT)
        .data_aspect(1.0)
        .x_axis_label("x (mm)")
        .y_axis_label("y (mm)")
        .label_formatter(|pos| Some(hover(pos, ("x", "mm"), ("y", "mm"))))
        .allow_scroll(false)
        .show(ui, |plot| {
            for (name, colour, points) in runs(view) {
                let xy = PlotPoints::from_iter(points.iter().map(|p| [p.x, p.y]));
                plot.line(Line::new(name, xy).color(colour));
            }
        })
        .response
        .widget_info(|| run_plot::named("Path of R plot"));
}

/// `y` (a name and its unit) of both runs against time.
fn against_time(
    ui: &mut Ui,
    view: &ComparisonView,
    id: &str,
    y: (&'static str, &'static str),
    f: fn(&Point) -> f64,
) {
    let label = format!("{} ({})", y.0, y.1);
    ui.label(format!("{label} against time:"));
    key(ui, view);
    run_plot::with_ticks(Plot::new(id))
        .height(PLOT_HEIGHT)
        .x_axis_label("t (s)")
        .y_axis_label(label)
        .label_formatter(move |pos| Some(hover(pos, ("t", "s"), y)))
        .allow_scroll(false)
        .show(ui, |plot| {
            for (name, colour, points) in runs(view) {
                let series = PlotPoints::from_iter(points.iter().map(|p| [p.t, f(p)]));
                plot.line(Line::new(name, series).color(colour));
            }
        })
        .response
        .widget_info(|| run_plot::named(&format!("{} plot", y.0)));
}

/// The runs' colours above a plot, off its data.
fn key(ui: &mut Ui, view: &ComparisonView) {
    let entries = runs(view).map(|(name, colour, _)| (name, colour));
    run_plot::key_row(ui, &entries);
}

/// "contact: t = 1.25 s, x = 120.0 mm" at the pointer.
fn hover(pos: &HoverPosition<'_>, x: (&str, &str), y: (&str, &str)) -> String {
    let (run, p) = match pos {
        HoverPosition::NearDataPoint {
            plot_name,
            position,
            ..
        } => (format!("{plot_name}: "), position),
        HoverPosition::Elsewhere { position } => (String::new(), position),
    };
    format!(
        "{run}{} = {} {}, {} = {} {}",
        x.0,
        num(p.x, 2),
        x.1,
        y.0,
        num(p.y, 1),
        y.1
    )
}

fn runs(view: &ComparisonView) -> [(&'static str, Color32, &[Point]); 2] {
    [
        ("kinematic", KINEMATIC, view.kinematic()),
        ("contact", CONTACT, view.contact()),
    ]
}
