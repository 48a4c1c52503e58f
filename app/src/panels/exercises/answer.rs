//! The student's answer to a question: typed, or one of a choice question's choices,
//! with Check beside it.

use egui::Ui;
use omnimod_sim::exercise::{Choice, Question};

use super::check_button;
use crate::command::Command;
use crate::state::ExerciseStep;
use crate::state::exercises::Exercises;

/// The answer, with Check beside it; Enter in the box checks it too.
pub(super) fn answer(ui: &mut Ui, x: &Exercises, q: &Question, commands: &mut Vec<Command>) {
    let named = !x.needs_name();
    if let Question::Choice { choices } = q {
        pick(ui, x, choices, commands);
        if check_button(ui, named).clicked() {
            commands.push(Command::Exercise(ExerciseStep::Check));
        }
        return;
    }
    let mut answer = x.answer.clone();
    ui.horizontal(|ui| {
        let label = ui.label("Your answer");
        let field = ui
            .add(
                egui::TextEdit::singleline(&mut answer)
                    .desired_width(200.0)
                    .char_limit(2000)
                    .hint_text(answer_hint(q)),
            )
            .labelled_by(label.id);
        if answer != x.answer {
            commands.push(Command::SetAnswer(answer.clone()));
        }
        let entered = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
        if check_button(ui, named).clicked() || (entered && named) {
            commands.push(Command::Exercise(ExerciseStep::Check));
        }
    });
}

/// The choices as radio buttons (each named by its text); the answer is the number of
/// the one picked, from 1, as the checker reads it.
fn pick(ui: &mut Ui, x: &Exercises, choices: &[Choice], commands: &mut Vec<Command>) {
    let picked = x.answer.trim().parse::<usize>().ok();
    ui.label("Your answer:");
    for (i, choice) in choices.iter().enumerate() {
        let number = i + 1;
        if ui.radio(picked == Some(number), &choice.text).clicked() && picked != Some(number) {
            commands.push(Command::SetAnswer(number.to_string()));
        }
    }
}

fn answer_hint(q: &Question) -> &'static str {
    match q {
        Question::Rank { .. }
        | Question::FreePoint { .. }
        | Question::Rmse { .. }
        | Question::TopSpeed { .. }
        | Question::SingularPitch { .. }
        | Question::Mobility { .. } => "a number",
        Question::SingularRollerAngle { .. } => "an angle (deg)",
        Question::BacklashWorse { .. } => "a number of modules",
        Question::WheelSpeeds { .. } | Question::FightingWheels { .. } => {
            "wheel speeds: 1, -1, ..."
        }
        Question::Icr { .. } => "vx, vy, omega",
        Question::NotHolonomic { .. } => "module types, front first: I, ...",
        Question::OmniHolonomic { .. } => "module names, front first",
        Question::Choice { .. } => "the number of your choice",
        Question::Constraint { .. } => "a, b, c",
        Question::IcrOfWheels { .. } | Question::Odometry { .. } => "x, y",
    }
}
