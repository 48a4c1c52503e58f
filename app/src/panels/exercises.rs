//! The Exercises tab: level choice, the level's exercises with their stars, and the
//! picked one's task, routine or answer, Check / Try again / Show answer and hints.

use egui::{Button, RichText, Ui};
use omnimod_sim::Exercise;
use omnimod_sim::exercise::{Goal, Question, Reach};

use super::routine;
use super::view::View;
use crate::command::Command;
use crate::state::exercises::progress::ExerciseRecord;
use crate::state::exercises::{Exercises, Level, Pick};
use crate::state::{AppState, ExerciseStep};
use crate::widgets::format::num;

mod events;
mod verdict;

use events::events;
use verdict::{feedback, hints};
/// The exercise list's most height (points): about six exercises.
const LIST_HEIGHT: f32 = 140.0;

/// The Exercises tab: level choice, the level's exercises with their stars, and the
/// picked one's task, routine or answer, Check / Try again / Show answer and hints.
#[derive(Debug, Default)]
pub struct ExercisesPanel;

impl View for ExercisesPanel {
    fn ui(&mut self, ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
        let x = state.exercises();
        levels(ui, x, commands);
        ui.add_space(4.0);
        list(ui, x, commands);
        ui.separator();
        let Some(exercise) = x.selected_pick().and_then(|p| Some((p, x.get(p)?))) else {
            ui.label("Pick an exercise.");
            return;
        };
        let (pick, exercise) = exercise;
        // The task, the answer and Check come first, so that they are in view
        // together; the longer material follows.
        heading(ui, pick, exercise);
        if let Goal::Question(q) = &exercise.goal {
            answer(ui, x, q, commands);
        }
        buttons(ui, x, exercise, commands);
        feedback(ui, x, exercise, state.check_speed(), commands);
        hints(ui, x, exercise, commands);
        routine_work(ui, state, exercise, commands);
        details(ui, x, exercise);
    }
}

/// The typed answer, with Check beside it; Enter in the box checks it too.
fn answer(ui: &mut Ui, x: &Exercises, q: &Question, commands: &mut Vec<Command>) {
    let mut answer = x.answer.clone();
    ui.horizontal(|ui| {
        ui.label("Your answer:");
        let field = ui.add(
            egui::TextEdit::singleline(&mut answer)
                .desired_width(200.0)
                .char_limit(2000)
                .hint_text(answer_hint(q)),
        );
        if answer != x.answer {
            commands.push(Command::SetAnswer(answer.clone()));
        }
        let entered = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
        if check_button(ui, true).clicked() || entered {
            commands.push(Command::Exercise(ExerciseStep::Check));
        }
    });
}

fn check_button(ui: &mut Ui, enabled: bool) -> egui::Response {
    ui.add_enabled(enabled, Button::new(RichText::new("Check").strong()))
        .on_hover_text("Simulate your attempt and say what is right or wrong")
        .on_disabled_hover_text("Press Start first")
}

/// The student's routine (and docking events) for a goal to reach.
fn routine_work(ui: &mut Ui, state: &AppState, exercise: &Exercise, commands: &mut Vec<Command>) {
    let x = state.exercises();
    match &exercise.goal {
        Goal::Reach(_) if x.is_active() => {
            ui.add_space(4.0);
            ui.strong("Your routine");
            ui.label(allowed(exercise));
            let player = state.player();
            routine::controls(ui, player, commands);
            // The table's own scroll area takes the height left in the panel's view,
            // which is little this far down: give it room of its own.
            let room = egui::vec2(ui.available_width(), 400.0);
            let wheels = state.robot().wheels().len();
            ui.allocate_ui(room, |ui| routine::segments(ui, player, wheels, commands));
            if exercise.allowed.docking {
                let mut rows = x.events.clone();
                events(ui, &mut rows, state.world().floor().modules().len());
                if rows != x.events {
                    commands.push(Command::SetEvents(rows));
                }
            }
        }
        Goal::Reach(_) => {
            ui.label("Press Start to put the robot where the exercise begins, then build your routine here.");
            ui.label(allowed(exercise));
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

fn heading(ui: &mut Ui, pick: Pick, e: &Exercise) {
    let place = if pick.teacher {
        "Teacher's set".to_owned()
    } else {
        format!("Level {}", e.level)
    };
    ui.label(RichText::new(format!("{place}: {}", e.title)).heading());
    ui.label(RichText::new(format!("Task: {}", e.task)).strong());
    if let Goal::Reach(reach) = &e.goal {
        ui.label(target(reach));
    }
}

fn details(ui: &mut Ui, x: &Exercises, e: &Exercise) {
    ui.add_space(4.0);
    ui.label(format!("Idea: {}", e.concept));
    let r = x.progress.record(&e.id);
    let mut line = format!(
        "Attempts: {}. Best: {}.",
        r.attempts,
        match r.stars {
            1 => "1 star".to_owned(),
            n => format!("{n} stars"),
        }
    );
    if r.answer_shown {
        line.push_str(" The answer was shown: no more stars for this one.");
    }
    ui.label(line);
}

fn target(r: &Reach) -> String {
    let mut s = format!(
        "Target: x = {} mm, y = {} mm, heading {}°, within {} mm and {}°.",
        num(r.pose.x, 0),
        num(r.pose.y, 0),
        num(r.pose.theta.to_degrees(), 0),
        r.position,
        r.heading_deg
    );
    if let Some(k) = r.keep_heading_deg {
        s.push_str(&format!(
            " The heading must stay within {k}° of the start's."
        ));
    }
    if let Some(t) = r.time_limit {
        s.push_str(&format!(" At most {t} s."));
    }
    if let Some(m) = r.modules {
        s.push_str(&format!(" End docked into {m} modules."));
    }
    s
}

fn allowed(e: &Exercise) -> String {
    let a = &e.allowed;
    let kinds = match (a.twist, a.wheels) {
        (true, true) => "twist or wheel-speed segments",
        (true, false) => "twist segments only",
        (false, true) => "wheel-speed segments only",
        (false, false) => "no segments",
    };
    format!(
        "You may use {kinds}, at most {}{}.",
        a.max_segments,
        if a.docking {
            ", and docking events"
        } else {
            ""
        }
    )
}

fn buttons(ui: &mut Ui, x: &Exercises, e: &Exercise, commands: &mut Vec<Command>) {
    let reach = matches!(e.goal, Goal::Reach(_));
    ui.horizontal_wrapped(|ui| {
        if ui
            .button("Start")
            .on_hover_text("Put the robot where the exercise begins, with an empty routine")
            .clicked()
        {
            commands.push(Command::Exercise(ExerciseStep::Start));
        }
        if reach {
            if ui
                .add_enabled(x.is_active(), Button::new("Try again"))
                .on_hover_text("Back to the start; your routine stays to be edited")
                .clicked()
            {
                commands.push(Command::Exercise(ExerciseStep::TryAgain));
            }
            if check_button(ui, x.is_active() && !x.is_checking()).clicked() {
                commands.push(Command::Exercise(ExerciseStep::Check));
            }
        }
        if ui
            .button("Show answer")
            .on_hover_text("Puts in the reference solution; this exercise then earns no stars")
            .clicked()
        {
            commands.push(Command::Exercise(ExerciseStep::ShowAnswer));
        }
    });
}

fn answer_hint(q: &Question) -> &'static str {
    match q {
        Question::Rank { .. } | Question::FreePoint { .. } | Question::Rmse { .. } => "a number",
        Question::BacklashWorse { .. } => "a number of modules",
        Question::WheelSpeeds { .. } | Question::FightingWheels { .. } => {
            "wheel speeds: 1, -1, ..."
        }
        Question::Icr { .. } => "vx, vy, omega",
        Question::NotHolonomic { .. } => "module types: II, I, ...",
        Question::Choice { .. } => "the number of your choice",
        Question::TopSpeed { .. } | Question::SingularPitch { .. } | Question::Mobility { .. } => {
            "a number"
        }
        Question::Constraint { .. } => "a, b, c",
        Question::IcrOfWheels { .. } | Question::Odometry { .. } => "x, y",
    }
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
