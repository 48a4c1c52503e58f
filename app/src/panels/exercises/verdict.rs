//! Under Check: "checking" while the attempt plays, then the checker's verdict with
//! its reasons; and the hints, one at a time.

use egui::{RichText, Ui};
use omnimod_sim::Exercise;

use crate::command::Command;
use crate::state::ExerciseStep;
use crate::state::exercises::{Exercises, Feedback};
use crate::widgets::format::num;
use crate::widgets::palette::Palette;

/// `speed`: how fast the checked attempt plays.
pub(super) fn feedback(
    ui: &mut Ui,
    x: &Exercises,
    e: &Exercise,
    speed: f64,
    commands: &mut Vec<Command>,
) {
    if x.is_checking() {
        ui.horizontal_wrapped(|ui| {
            ui.label(
                RichText::new(format!(
                    "Checking: your attempt plays at {}×…",
                    num(speed, 1)
                ))
                .strong(),
            );
            if ui
                .button("Skip")
                .on_hover_text("Show the verdict now, the robot where the attempt ends")
                .clicked()
            {
                commands.push(Command::Exercise(ExerciseStep::Skip));
            }
        });
        return;
    }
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
            stars,
        }) => {
            if verdict.passed {
                let text = if *answer_shown {
                    "Passed, but the answer was shown: no stars".to_owned()
                } else {
                    match stars {
                        1 => "Passed: 1 star".to_owned(),
                        n => format!("Passed: {n} stars"),
                    }
                };
                ui.colored_label(
                    Palette::current(ui.ctx()).passed,
                    RichText::new(text).strong(),
                );
                if !*answer_shown {
                    if verdict.stars < 3 {
                        ui.label("A shorter routine earns more stars.");
                    }
                    if *stars < verdict.stars {
                        ui.label("The hints shown and the earlier tries cost stars.");
                    }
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

pub(super) fn hints(ui: &mut Ui, x: &Exercises, e: &Exercise, commands: &mut Vec<Command>) {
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
