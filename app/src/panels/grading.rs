//! The "Grade hand-ins" window: the students' hand-in files opened, each attempt
//! graded again by re-simulation (in the state's `Grading`); a table of students by
//! exercises with the stars earned, a pass or not and a flag where a claim was edited,
//! a total per student, each exercise's pass rate as a bar chart; a click on a cell
//! replays that attempt in the scene.

use egui::{RichText, Role, Ui, WidgetInfo};
use egui_plot::{Bar, BarChart, Plot};

use super::exercises::stars_text;
use super::view::View;
use crate::command::Command;
use crate::state::AppState;
use crate::state::exercises::Grading;
use crate::state::exercises::grading::Marked;
use crate::widgets::palette::Palette;

const PLOT_HEIGHT: f32 = 140.0;

/// Whether the window is open.
#[derive(Debug, Default)]
pub struct GradingPanel {
    open: bool,
}

impl GradingPanel {
    pub fn open(&mut self) {
        self.open = true;
    }
}

impl View for GradingPanel {
    fn ui(&mut self, ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
        if !self.open {
            return;
        }
        let grading = &state.exercises().grading;
        egui::Window::new("Grade hand-ins")
            .open(&mut self.open)
            .default_width(560.0)
            .default_height(520.0)
            .show(ui.ctx(), |ui| {
                egui::ScrollArea::both().show(ui, |ui| show(ui, grading, commands));
            });
    }
}

fn show(ui: &mut Ui, grading: &Grading, commands: &mut Vec<Command>) {
    ui.label(
        "Each attempt is simulated again against the student's own numbers; a claim the \
         simulation does not bear out is flagged.",
    );
    ui.horizontal_wrapped(|ui| {
        if ui
            .button("Open hand-ins…")
            .on_hover_text("The students' hand-in files (…-hand-in.json): pick several at once")
            .clicked()
        {
            commands.push(Command::OpenHandIns);
        }
        let any = grading.marked().next().is_some();
        if ui
            .add_enabled(any, egui::Button::new("Export CSV…"))
            .on_hover_text("One row per student and exercise, for a spreadsheet")
            .clicked()
        {
            commands.push(Command::ExportGradesCsv);
        }
        if ui
            .add_enabled(!grading.is_empty(), egui::Button::new("Clear"))
            .on_hover_text("Forget the hand-ins opened here")
            .clicked()
        {
            commands.push(Command::ClearHandIns);
        }
    });
    let error = Palette::current(ui.ctx()).over_limit;
    for sheet in grading.sheets() {
        if let Err(why) = &sheet.result {
            ui.colored_label(error, format!("{}: {why}", sheet.file));
        }
    }
    if grading.marked().next().is_none() {
        ui.label("No hand-ins graded yet.");
        return;
    }
    ui.separator();
    let ids = grading.exercise_ids();
    table(ui, grading, &ids, commands);
    ui.separator();
    pass_rates(ui, grading, &ids);
}

/// Students down, exercises across, a total at the end of each row.
fn table(ui: &mut Ui, grading: &Grading, ids: &[String], commands: &mut Vec<Command>) {
    let error = Palette::current(ui.ctx()).over_limit;
    egui::Grid::new("hand_in_grades")
        .striped(true)
        .spacing([12.0, 4.0])
        .show(ui, |ui| {
            ui.strong("Student");
            for id in ids {
                ui.strong(id);
            }
            ui.strong("Total");
            ui.end_row();
            for (sheet, marked) in grading.marked() {
                let student = &marked.hand_in.student;
                ui.label(student)
                    .on_hover_text(format!("from {}", grading.sheets()[sheet].file));
                for id in ids {
                    cell(ui, sheet, marked, id, error, commands);
                }
                let (stars, passed, count) = marked.total();
                ui.label(format!("{stars} stars, {passed} of {count} passed"));
                ui.end_row();
            }
        });
    ui.label("Click a cell to watch that attempt in the scene.");
}

fn cell(
    ui: &mut Ui,
    sheet: usize,
    marked: &Marked,
    id: &str,
    error: egui::Color32,
    commands: &mut Vec<Command>,
) {
    let Some(g) = marked.cell(id) else {
        ui.label("not handed in");
        return;
    };
    let student = &marked.hand_in.student;
    ui.horizontal(|ui| {
        let verdict = if g.passed { "passed" } else { "not passed" };
        let name = format!("{student}, {id}: {} stars, {verdict}", g.stars);
        let button = ui
            .button(format!(
                "{} {}",
                stars_text(g.stars),
                if g.passed { "passed" } else { "failed" }
            ))
            .on_hover_text(hover(g));
        // One name that says it all for a screen reader, and for the many cells apart.
        button.widget_info(|| WidgetInfo::labeled(Role::Button, true, &name));
        if button.clicked() {
            commands.push(Command::ReplayHandIn {
                sheet,
                id: id.to_owned(),
            });
        }
        if g.tampered {
            let why = g.reasons.join(" ");
            let flag = ui
                .label(RichText::new("tampered").color(error).strong())
                .on_hover_text(&why);
            flag.widget_info(|| WidgetInfo::labeled(Role::Label, true, format!("tampered: {why}")));
        }
    });
}

/// What the re-simulation found, and what the file claimed.
fn hover(g: &omnimod_sim::exercise::Graded) -> String {
    let mut text = format!(
        "Re-simulated: {}, {} stars. The file claimed: {}, {} stars.",
        if g.passed { "passed" } else { "not passed" },
        g.stars,
        if g.claimed_passed {
            "passed"
        } else {
            "not passed"
        },
        g.claimed_stars
    );
    for reason in &g.reasons {
        text.push_str("\n- ");
        text.push_str(reason);
    }
    text
}

/// Each exercise's pass rate over the students graded, as text and as bars.
fn pass_rates(ui: &mut Ui, grading: &Grading, ids: &[String]) {
    ui.strong("Pass rate");
    let mut bars = Vec::with_capacity(ids.len());
    for (i, id) in ids.iter().enumerate() {
        let (passed, of) = grading.pass_rate(id);
        let percent = if of == 0 {
            0.0
        } else {
            100.0 * passed as f64 / of as f64
        };
        ui.label(format!("{id}: passed by {passed} of {of} ({percent:.0}%)"));
        bars.push(Bar::new(i as f64, percent).name(id).width(0.6));
    }
    let names: Vec<String> = ids.to_vec();
    Plot::new("hand_in_pass_rate")
        .height(PLOT_HEIGHT)
        .include_y(0.0)
        .include_y(100.0)
        .y_axis_label("passed (%)")
        .x_axis_formatter(move |mark, _| {
            let i = mark.value.round();
            if (mark.value - i).abs() > 1e-6 || i < 0.0 {
                return String::new();
            }
            names.get(i as usize).cloned().unwrap_or_default()
        })
        .allow_scroll(false)
        .allow_zoom(false)
        .allow_drag(false)
        .show(ui, |plot| plot.bar_chart(BarChart::new("pass rate", bars)));
}
