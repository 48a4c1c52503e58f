//! The Exercises tab: level choice, the level's exercises with their stars, and the
//! picked one's task, routine or answer, Check / Try again / Show answer and hints.

use egui::{Button, DragValue, RichText, Ui};
use omnimod_sim::exercise::{Goal, Question, Reach};
use omnimod_sim::{Exercise, limits};

use super::routine;
use super::view::View;
use crate::command::Command;
use crate::state::exercises::events::{EventKind, EventRow, MAX_EVENT_ROWS};
use crate::state::exercises::progress::ExerciseRecord;
use crate::state::exercises::{Exercises, Feedback, Level, Pick};
use crate::state::{AppState, ExerciseStep};
use crate::widgets::format::num;
use crate::widgets::palette::Palette;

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
        details(ui, x, pick, exercise);
        buttons(ui, x, exercise, commands);
        task(ui, state, exercise, commands);
        let can_check = matches!(exercise.goal, Goal::Question(_)) || x.is_active();
        let check = ui
            .add_enabled(can_check, Button::new(RichText::new("Check").strong()))
            .on_hover_text("Simulate your attempt and say what is right or wrong")
            .on_disabled_hover_text("Press Start first");
        if check.clicked() {
            commands.push(Command::Exercise(ExerciseStep::Check));
        }
        feedback(ui, x, exercise);
        hints(ui, x, exercise, commands);
    }
}

/// The student's work: the routine (and docking events) for a goal to reach, or the answer.
fn task(ui: &mut Ui, state: &AppState, exercise: &Exercise, commands: &mut Vec<Command>) {
    let x = state.exercises();
    match &exercise.goal {
        Goal::Reach(_) if x.is_active() => {
            ui.add_space(4.0);
            ui.strong("Your routine");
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
        }
        Goal::Question(q) => {
            let mut answer = x.answer.clone();
            ui.horizontal(|ui| {
                ui.label("Your answer:");
                ui.add(
                    egui::TextEdit::singleline(&mut answer)
                        .desired_width(200.0)
                        .char_limit(2000)
                        .hint_text(answer_hint(q)),
                );
            });
            if answer != x.answer {
                commands.push(Command::SetAnswer(answer));
            }
        }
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

fn details(ui: &mut Ui, x: &Exercises, pick: Pick, e: &Exercise) {
    let place = if pick.teacher {
        "Teacher's set".to_owned()
    } else {
        format!("Level {}", e.level)
    };
    ui.label(RichText::new(format!("{place}: {}", e.title)).heading());
    ui.label(format!("Idea: {}", e.concept));
    ui.label(RichText::new(format!("Task: {}", e.task)).strong());
    if let Goal::Reach(reach) = &e.goal {
        ui.label(target(reach));
        ui.label(allowed(e));
    }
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
    let a = e.allowed;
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
        if ui
            .add_enabled(reach && x.is_active(), Button::new("Try again"))
            .on_hover_text("Back to the start; your routine stays to be edited")
            .clicked()
        {
            commands.push(Command::Exercise(ExerciseStep::TryAgain));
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
    }
}

fn events(ui: &mut Ui, events: &mut Vec<EventRow>, modules: usize) {
    ui.add_space(4.0);
    ui.strong("Docking events");
    ui.label(
        "Modules are numbered from 0: the start robot's, front to rear, then each other robot's.",
    );
    let top = modules.saturating_sub(1);
    let mut remove = None;
    for (i, e) in events.iter_mut().enumerate() {
        ui.push_id(("event", i), |ui| {
            ui.horizontal_wrapped(|ui| {
                egui::ComboBox::from_id_salt("kind")
                    .selected_text(e.kind.label())
                    .show_ui(ui, |ui| {
                        for k in EventKind::ALL {
                            ui.selectable_value(&mut e.kind, k, k.label());
                        }
                    });
                ui.label("at t =");
                ui.add(
                    DragValue::new(&mut e.at)
                        .range(0.0..=limits::ROUTINE_S)
                        .speed(0.1)
                        .suffix(" s"),
                );
                if e.kind == EventKind::Undock {
                    ui.label("after module");
                    ui.add(DragValue::new(&mut e.front).range(0..=top));
                } else {
                    ui.label("module");
                    ui.add(DragValue::new(&mut e.rear).range(0..=top));
                    ui.label("behind module");
                    ui.add(DragValue::new(&mut e.front).range(0..=top));
                }
                if ui.button("Remove").clicked() {
                    remove = Some(i);
                }
            });
        });
    }
    if let Some(i) = remove {
        events.remove(i);
    }
    if ui
        .add_enabled(events.len() < MAX_EVENT_ROWS, Button::new("+ Event"))
        .clicked()
    {
        events.push(EventRow {
            kind: EventKind::Dock,
            at: 0.0,
            front: 0,
            rear: 1.min(top),
        });
    }
}

fn feedback(ui: &mut Ui, x: &Exercises, e: &Exercise) {
    match x.feedback() {
        None => {}
        Some(Feedback::Unreadable(why)) => {
            ui.colored_label(
                Palette::current(ui.ctx()).over_limit,
                format!("Your answer: {why}"),
            );
        }
        Some(Feedback::Checked {
            verdict,
            answer_shown,
        }) => {
            if verdict.passed {
                let text = if *answer_shown {
                    "Passed, but the answer was shown: no stars".to_owned()
                } else {
                    match verdict.stars {
                        1 => "Passed: 1 star".to_owned(),
                        n => format!("Passed: {n} stars"),
                    }
                };
                ui.colored_label(
                    Palette::current(ui.ctx()).passed,
                    RichText::new(text).strong(),
                );
                if verdict.stars < 3 && !*answer_shown {
                    ui.label("A shorter routine earns more stars.");
                }
                ui.label(format!("Why it works: {}", e.explanation));
            } else {
                ui.colored_label(
                    Palette::current(ui.ctx()).over_limit,
                    RichText::new("Not yet:").strong(),
                );
                for reason in &verdict.reasons {
                    ui.label(format!("- {reason}"));
                }
            }
            if let Some(p) = verdict.end_pose {
                ui.label(format!(
                    "The robot ended at x = {} mm, y = {} mm, heading {}°.",
                    num(p.x, 0),
                    num(p.y, 0),
                    num(p.theta.to_degrees(), 0)
                ));
            }
        }
    }
}

fn hints(ui: &mut Ui, x: &Exercises, e: &Exercise, commands: &mut Vec<Command>) {
    let n = e.hints.len();
    if n == 0 {
        return;
    }
    for (i, hint) in e.hints.iter().take(x.hints).enumerate() {
        ui.label(format!("Hint {} of {n}: {hint}", i + 1));
    }
    if x.hints < n
        && ui
            .button(format!("Show hint {} of {n}", x.hints + 1))
            .clicked()
    {
        commands.push(Command::RevealHint);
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
