//! The comparison window (the paper's Figs 7-10 as a student reproduces them): which
//! model is set against the kinematic one, the segment length the paper leaves open,
//! the RMSE in the world and the robot frame next to the paper's (hidden while an
//! exercise asks for it), and both runs plotted over each other.

use egui::{Color32, Ui};
use egui_plot::{HoverPosition, Line, Plot, PlotPoints};
use omnimod_sim::exercise::Panel;
use omnimod_sim::{Model, segment_note};

use super::view::View;
use crate::command::Command;
use crate::state::AppState;
use crate::state::comparison::{ComparisonView, Point};
use crate::widgets::format::{hidden_line, num};
use crate::widgets::run_plot;

const PLOT_HEIGHT: f32 = 150.0;
const KINEMATIC: Color32 = Color32::from_rgb(60, 150, 90);
const COMPARED: Color32 = Color32::from_rgb(200, 70, 160);

/// The models a student may set against the kinematic one.
const COMPARED_MODELS: [Model; 2] = [Model::Contact, Model::Multibody];

/// The window, open while the state holds a comparison; closing it drops the comparison.
#[derive(Debug, Default)]
pub struct ComparisonPanel {
    /// The segment length being typed (s).
    segment_text: String,
    /// The comparison's segment length the text was last set from: a new comparison
    /// resets the text, a refused one leaves what was typed.
    shown_for: Option<Option<f64>>,
}

impl View for ComparisonPanel {
    fn ui(&mut self, ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
        let Some(view) = state.comparison() else {
            self.shown_for = None;
            if let Some((model, done)) = state.comparing() {
                running_window(ui, model, done, commands);
            }
            return;
        };
        if self.shown_for != Some(view.segment_s) {
            self.segment_text = view.segment_s.map(|s| s.to_string()).unwrap_or_default();
            self.shown_for = Some(view.segment_s);
        }
        let mut open = true;
        let rmse = !state.hidden(Panel::Comparison);
        egui::Window::new(format!("Kinematic vs {} model", view.model.name()))
            .id(egui::Id::unique("comparison_window"))
            .open(&mut open)
            .default_width(620.0)
            .default_height(600.0)
            .show(ui.ctx(), |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    if let Some((model, done)) = state.comparing() {
                        running(ui, model, done);
                    }
                    self.setup(ui, view, commands);
                    show(ui, view, rmse);
                });
            });
        if !open {
            commands.push(Command::CloseComparison);
        }
    }
}

impl ComparisonPanel {
    /// The model choice and the segment length, each rerunning the comparison.
    fn setup(&mut self, ui: &mut Ui, view: &ComparisonView, commands: &mut Vec<Command>) {
        ui.horizontal_wrapped(|ui| {
            ui.label("Set against the kinematic model:");
            for model in COMPARED_MODELS {
                let label = format!("{} model", model.name());
                if ui.radio(view.model == model, label).clicked() && view.model != model {
                    commands.push(Command::CompareModel(model));
                }
            }
        });
        if view.segment_s.is_some() {
            ui.horizontal(|ui| {
                let label = ui.label("Every segment lasts (s)");
                let field = ui
                    .add(
                        egui::TextEdit::singleline(&mut self.segment_text)
                            .desired_width(60.0)
                            .char_limit(24),
                    )
                    .labelled_by(label.id);
                let entered = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
                if ui.button("Compare again").clicked() || entered {
                    commands.push(Command::CompareSegments(self.segment_text.clone()));
                }
            });
        }
        ui.label(segment_note(view.segment_s, view.segment_assumed));
        ui.add_space(4.0);
    }
}

/// (name, unit, decimals, world-frame value, robot-frame value if the frame matters)
/// of each compared quantity.
type Row = (&'static str, &'static str, usize, f64, Option<f64>);

fn rows(view: &ComparisonView) -> [Row; 6] {
    let (r, b) = (&view.rmse, &view.rmse_body);
    [
        ("x", "mm", 2, r.x, None),
        ("y", "mm", 2, r.y, None),
        ("theta", "rad", 4, r.theta, None),
        ("vx", "mm/s", 2, r.vx, Some(b.vx)),
        ("vy", "mm/s", 2, r.vy, Some(b.vy)),
        // A turn rate is the same in either frame.
        ("omega", "rad/s", 4, r.omega, Some(r.omega)),
    ]
}

/// The plots, and with `rmse` the table of RMSE.
/// The line a comparison under way shows: which model, and how far it is.
fn running(ui: &mut Ui, model: Model, done: f64) {
    let text = format!(
        "Running the {} model beside the kinematic one: {:.0} %",
        model.name(),
        100.0 * done
    );
    ui.label(text);
    ui.add(egui::ProgressBar::new(done as f32));
}

/// The window of a first comparison under way, with a button that stops it.
fn running_window(ui: &mut Ui, model: Model, done: f64, commands: &mut Vec<Command>) {
    let mut open = true;
    egui::Window::new("Comparing the models")
        .id(egui::Id::unique("comparison_window"))
        .open(&mut open)
        .default_width(420.0)
        .show(ui.ctx(), |ui| {
            running(ui, model, done);
            if ui.button("Stop").clicked() {
                commands.push(Command::CloseComparison);
            }
        });
    if !open {
        commands.push(Command::CloseComparison);
    }
}

fn show(ui: &mut Ui, view: &ComparisonView, rmse: bool) {
    if rmse {
        ui.label(format!(
            "RMSE over {} s ({} samples at the {} model's step):",
            num(view.duration, 1),
            view.samples,
            view.model.name()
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
    let paper = view
        .preset
        .map(|p| p.reported_rmse().to_vec())
        .unwrap_or_default();
    egui::Grid::new("compare_rmse")
        .num_columns(4)
        .striped(true)
        .show(ui, |ui| {
            ui.strong("quantity");
            ui.strong("world frame (X_I, Y_I)");
            ui.strong("robot frame (x_R, y_R)");
            ui.strong("the paper (multibody vs analytical)");
            ui.end_row();
            for (name, unit, decimals, world, body) in rows(view) {
                ui.label(format!("{name} ({unit})"));
                ui.monospace(num(world, decimals));
                ui.monospace(body.map_or_else(|| "-".to_owned(), |v| num(v, decimals)));
                // The paper's values as it prints them, digits and all.
                let reported = paper.iter().find(|(n, _)| *n == name);
                ui.monospace(reported.map_or_else(|| "-".to_owned(), |(_, v)| v.to_string()));
                ui.end_row();
            }
        });
    ui.label(
        "The paper compares velocities in the world frame, as its X_I, Y_I rates; the robot \
         frame is what the robot's own odometry sees. Pose errors are the world's.",
    );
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
        (view.model.name(), COMPARED, view.compared()),
    ]
}
