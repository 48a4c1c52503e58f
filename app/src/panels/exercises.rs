//! The Exercises tab: level choice, the level's exercises with their stars, and the
//! picked one's task, routine or answer, Check / Try again / Show answer and hints.

use egui::{Button, RichText, Ui};
use omnimod_sim::Exercise;
use omnimod_sim::exercise::{Goal, Question};

use super::drive::encoders;
use super::routine::{self, Modes};
use super::view::View;
use crate::command::Command;
use crate::state::exercises::events::EventKind;
use crate::state::exercises::progress::{ExerciseRecord, MAX_NAME};
use crate::state::exercises::{Exercises, Level, NAME_NEEDED, Pick};
use crate::state::{AppState, ExerciseStep};
use crate::widgets::palette::Palette;

mod answer;
mod events;
mod task;
mod verdict;

use answer::answer;
use events::events;
use task::{details, heading, rules};
use verdict::{feedback, hints};
/// The exercise list's most height (points): about six exercises.
const LIST_HEIGHT: f32 = 140.0;

/// The Exercises tab: the student's name, level choice, the level's exercises with
/// their stars, and the picked one's task, rules, routine or answer, Check / Try again
/// / Show answer and hints.
#[derive(Debug, Default)]
pub struct ExercisesPanel;

impl View for ExercisesPanel {
    fn ui(&mut self, ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
        let x = state.exercises();
        student_name(ui, x, commands);
        levels(ui, x, commands);
        ui.add_space(4.0);
        list(ui, x, commands);
        ui.separator();
        match x.selected_pick().and_then(|p| Some((p, x.selected()?))) {
            Some((pick, exercise)) => picked(ui, state, pick, exercise, commands),
            None => {
                ui.label("Pick an exercise.");
            }
        }
        ui.separator();
        hand_ins(ui, commands);
    }
}

/// The student's hand-in, and the teacher's grading of them.
fn hand_ins(ui: &mut Ui, commands: &mut Vec<Command>) {
    ui.horizontal_wrapped(|ui| {
        if ui
            .button("Hand in…")
            .on_hover_text(
                "Save your last checked attempt at each exercise as a file for your teacher",
            )
            .clicked()
        {
            commands.push(Command::HandIn);
        }
        if ui
            .button("Grade hand-ins…")
            .on_hover_text("For teachers: open the students' hand-in files and grade them again")
            .clicked()
        {
            commands.push(Command::ShowGrading);
        }
        if ui
            .button("Teacher's guide")
            .on_hover_text("Lessons, a lab, and each exercise's goal, misconception and answer key")
            .clicked()
        {
            commands.push(Command::ShowGuide);
        }
    });
}

/// The picked exercise: its task, the answer and Check, then the longer material.
fn picked(
    ui: &mut Ui,
    state: &AppState,
    pick: Pick,
    exercise: &Exercise,
    commands: &mut Vec<Command>,
) {
    let x = state.exercises();
    // The task, the answer and Check come first, so that they are in view
    // together; the longer material follows.
    heading(ui, pick, exercise);
    if x.needs_name() {
        ui.colored_label(Palette::current(ui.ctx()).over_limit, NAME_NEEDED);
    }
    if let Some(why) = x.variant_problem() {
        ui.label(format!(
            "Your own numbers for this exercise could not be made ({why}); this is the exercise as written."
        ));
    }
    if let Goal::Question(q) = &exercise.goal {
        answer(ui, x, q, commands);
    }
    buttons(ui, x, exercise, commands);
    feedback(ui, x, exercise, state.check_speed(), commands);
    hints(ui, x, exercise, commands);
    rules(ui, exercise);
    routine_work(ui, state, exercise, commands);
    details(ui, x, exercise);
}

/// "Your name", asked once and kept with the progress: it picks the student's variants.
fn student_name(ui: &mut Ui, x: &Exercises, commands: &mut Vec<Command>) {
    let mut name = x.name().to_owned();
    ui.horizontal(|ui| {
        let label = ui.label("Your name");
        ui.add(
            egui::TextEdit::singleline(&mut name)
                .desired_width(200.0)
                .char_limit(MAX_NAME)
                .hint_text("first and last name"),
        )
        .labelled_by(label.id)
        .on_hover_text(
            "Exercises with variants give each student their own numbers, from the name",
        );
    });
    if name != x.name() {
        commands.push(Command::SetStudentName(name));
    }
}

pub(super) fn check_button(ui: &mut Ui, enabled: bool) -> egui::Response {
    ui.add_enabled(enabled, Button::new(RichText::new("Check").strong()))
        .on_hover_text("Simulate your attempt and say what is right or wrong")
        .on_disabled_hover_text("Press Start first (and type your name where the exercise asks)")
}

/// The student's routine (and docking events) for a goal to reach; for a question
/// about a routine, the player to run it and the encoders to read.
fn routine_work(ui: &mut Ui, state: &AppState, exercise: &Exercise, commands: &mut Vec<Command>) {
    let x = state.exercises();
    let allowed = &exercise.allowed;
    match &exercise.goal {
        Goal::Reach(_) if x.is_active() => {
            ui.add_space(4.0);
            ui.strong("Your routine");
            let player = state.player();
            routine::controls(ui, player, commands);
            super::run_status::show(ui, state);
            // The table's own scroll area takes the height left in the panel's view,
            // which is little this far down: give it room of its own.
            let room = egui::vec2(ui.available_width(), 400.0);
            let wheels = state.robot().wheels().len();
            let modes = Modes::of(allowed);
            ui.allocate_ui(room, |ui| {
                routine::segments(ui, player, wheels, modes, commands);
            });
            let kinds = EventKind::offered(allowed);
            if !kinds.is_empty() {
                let mut rows = x.events.clone();
                events(ui, &mut rows, &kinds, state.world().floor().modules().len());
                if rows != x.events {
                    commands.push(Command::SetEvents(rows));
                }
            }
        }
        Goal::Reach(_) => {
            ui.label("Press Start to put the robot where the exercise begins, then build your routine here.");
        }
        Goal::Question(Question::Odometry { .. }) if x.is_active() => {
            ui.add_space(4.0);
            ui.strong("The routine to run");
            routine::controls(ui, state.player(), commands);
            encoders(ui, state);
        }
        Goal::Question(Question::Odometry { .. }) => {
            ui.label("Press Start to put the robot where the exercise begins, with its routine ready to play.");
        }
        Goal::Question(_) => {}
    }
}

fn levels(ui: &mut Ui, x: &Exercises, commands: &mut Vec<Command>) {
    ui.horizontal_wrapped(|ui| {
        for level in x.levels() {
            if ui
                .selectable_label(x.level == level, level.name())
                .clicked()
                && x.level != level
            {
                commands.push(Command::SetLevel(level));
            }
        }
    });
    let (stars, most, solved, count) = x.builtin_totals();
    ui.label(format!(
        "Built-in exercises: {stars} of {most} stars, {solved} of {count} solved"
    ));
}

fn list(ui: &mut Ui, x: &Exercises, commands: &mut Vec<Command>) {
    let level = x.level;
    let items: Vec<(Pick, String, String)> = x
        .list(level)
        .into_iter()
        .map(|(p, e)| (p, e.id.clone(), e.title.clone()))
        .collect();
    if level == Level::Teacher {
        let entries = x.list(level);
        let (stars, most) = x.stars_of(&entries);
        ui.label(format!("Teacher's set: {stars} of {most} stars"));
    }
    let mut picked = None;
    // A teacher's long set scrolls on its own rather than push the task out of view.
    egui::ScrollArea::vertical()
        .id_salt("exercise_list")
        .max_height(LIST_HEIGHT)
        .show(ui, |ui| {
            egui::Grid::new("exercise_list")
                .num_columns(3)
                .spacing([8.0, 2.0])
                .show(ui, |ui| {
                    for (pick, id, title) in &items {
                        let r = x.progress.record(id);
                        ui.monospace(stars_text(r.stars));
                        if ui
                            .selectable_label(x.selected_pick() == Some(*pick), title)
                            .clicked()
                        {
                            picked = Some(*pick);
                        }
                        ui.label(mark(&r));
                        ui.end_row();
                    }
                });
        });
    if let Some(p) = picked {
        commands.push(Command::SelectExercise(p));
    }
}

/// "* * -" for two stars of three.
pub fn stars_text(stars: u8) -> String {
    (0..3)
        .map(|i| if i < stars { "*" } else { "-" })
        .collect::<Vec<_>>()
        .join(" ")
}

fn mark(r: &ExerciseRecord) -> String {
    match (r.solved, r.answer_shown, r.attempts) {
        (true, _, _) => "solved".to_owned(),
        (false, true, _) => "answer shown".to_owned(),
        (false, false, 0) => String::new(),
        (false, false, 1) => "1 try".to_owned(),
        (false, false, n) => format!("{n} tries"),
    }
}

fn buttons(ui: &mut Ui, x: &Exercises, e: &Exercise, commands: &mut Vec<Command>) {
    let reach = matches!(e.goal, Goal::Reach(_));
    // An exercise with variants waits for the name that picks the student's numbers.
    let named = !x.needs_name();
    ui.horizontal_wrapped(|ui| {
        if ui
            .add_enabled(named, Button::new("Start"))
            .on_hover_text("Put the robot where the exercise begins, with an empty routine")
            .on_disabled_hover_text(NAME_NEEDED)
            .clicked()
        {
            commands.push(Command::Exercise(ExerciseStep::Start));
        }
        if reach {
            if ui
                .add_enabled(named && x.is_active(), Button::new("Try again"))
                .on_hover_text("Back to the start; your routine stays to be edited")
                .clicked()
            {
                commands.push(Command::Exercise(ExerciseStep::TryAgain));
            }
            if check_button(ui, named && x.is_active() && !x.is_checking()).clicked() {
                commands.push(Command::Exercise(ExerciseStep::Check));
            }
        }
        if ui
            .add_enabled(named, Button::new("Show answer"))
            .on_hover_text("Puts in the reference solution; this exercise then earns no stars")
            .on_disabled_hover_text(NAME_NEEDED)
            .clicked()
        {
            commands.push(Command::Exercise(ExerciseStep::ShowAnswer));
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stars_are_ascii() {
        assert_eq!(stars_text(0), "- - -");
        assert_eq!(stars_text(2), "* * -");
        assert_eq!(stars_text(3), "* * *");
    }
}
