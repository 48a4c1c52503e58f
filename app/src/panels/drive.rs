//! The "Drive" section: a body twist (sliders, keys, joystick) or a speed per
//! wheel, and the other side: the wheel speeds a twist needs, or the twist a set of
//! wheel speeds gives and how much the wheels fight (hidden while an exercise asks for
//! them); and the wheel encoders, always.

use egui::{DragValue, RichText, Slider, Ui};
use omnimod_sim::exercise::Panel;
use omnimod_sim::{Motion, Twist};

use super::view::View;
use crate::command::Command;
use crate::state::AppState;
use crate::state::chain_model::{ChainModel, LIMIT, wheel_label};
use crate::state::drive::{DriveInput, InputMode, OMEGA_RANGE, TWIST_SPEED_RANGE, WHEEL_RANGE};
use crate::widgets::format::{self, hidden_line, num};
use crate::widgets::joystick;
use crate::widgets::palette::Palette;

/// Residual wheel speeds below this (rad/s) are rounding, not wheels fighting.
const FIGHT: f64 = 1e-6;

/// The Drive tab: the controls edit a copy of the drive input, pushed back when it changes.
#[derive(Debug, Default)]
pub struct DrivePanel;

impl View for DrivePanel {
    fn ui(&mut self, ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
        let mut input = state.input().clone();
        let hide = Hide {
            speeds: state.hidden(Panel::WheelSpeeds),
            mobility: state.hidden(Panel::Mobility),
        };
        show(ui, state.robot(), &mut input, hide);
        super::run_status::show(ui, state);
        encoders(ui, state);
        if input != *state.input() {
            commands.push(Command::SetDrive(input));
        }
    }
}

/// What the picked exercise hides here.
#[derive(Clone, Copy)]
struct Hide {
    /// The wheel-speed table and the twist read-outs.
    speeds: bool,
    /// The lost direction of motion (null(J)) in the words under the twist.
    mobility: bool,
}

/// The selected robot's wheel encoders, live: the rad each wheel turned since the
/// floor started, what odometry is worked out from. Never hidden.
pub fn encoders(ui: &mut Ui, state: &AppState) {
    let readings = state.encoders();
    ui.add_space(6.0);
    ui.strong("Wheel encoders (rad turned since the start)");
    egui::ScrollArea::vertical()
        .id_salt("encoders_scroll")
        .max_height(200.0)
        .show(ui, |ui| {
            egui::Grid::new("encoders")
                .num_columns(2)
                .striped(true)
                .show(ui, |ui| {
                    for (wheel, turned) in state.robot().wheels().iter().zip(&readings) {
                        ui.label(wheel_label(wheel, false));
                        ui.monospace(format::signed(*turned, 2));
                        ui.end_row();
                    }
                });
        });
}

/// Edits `input` and shows what it commands.
fn show(ui: &mut Ui, robot: &ChainModel, input: &mut DriveInput, hide: Hide) {
    ui.horizontal(|ui| {
        ui.selectable_value(&mut input.mode, InputMode::Twist, "Twist")
            .on_hover_text("Set the body's velocity; the wheels follow (inverse kinematics)");
        ui.selectable_value(&mut input.mode, InputMode::Wheels, "Wheels")
            .on_hover_text(
                "Set each wheel's speed; the body does what it can (forward kinematics)",
            );
    });
    match input.mode {
        InputMode::Twist => twist_controls(ui, input),
        InputMode::Wheels => wheel_controls(ui, robot, input),
    }
    ui.checkbox(&mut input.enforce_limit, "Enforce the 30 rpm motor limit")
        .on_hover_text(
            "Scale every wheel down together when one would pass the limit, as real motors would",
        );
    let command = input.command(robot.wheels().len());
    let motion = match robot.command(&command, &input.limit()) {
        Ok(m) => m,
        Err(err) => {
            ui.colored_label(Palette::current(ui.ctx()).over_limit, err.to_string());
            return;
        }
    };
    ui.add_space(6.0);
    saturation(ui, &motion);
    if hide.speeds {
        ui.label(hidden_line(Panel::WheelSpeeds));
        return;
    }
    match input.mode {
        InputMode::Twist => {
            wheel_table(ui, robot, &motion);
            ui.add_space(6.0);
            achieved(ui, robot, input.twist, &motion, hide.mobility);
        }
        InputMode::Wheels => fitted(ui, robot, &motion),
    }
}

fn twist_controls(ui: &mut Ui, input: &mut DriveInput) {
    ui.label("Body twist in the robot frame (x forward, y left):");
    let twist = &mut input.twist;
    egui::Grid::new("twist").num_columns(3).show(ui, |ui| {
        let rows = [
            ("vx (mm/s)", &mut twist.vx, TWIST_SPEED_RANGE, 1.0),
            ("vy (mm/s)", &mut twist.vy, TWIST_SPEED_RANGE, 1.0),
            ("ω (rad/s)", &mut twist.omega, OMEGA_RANGE, 0.01),
        ];
        for (name, value, range, speed) in rows {
            // A screen reader names the slider and the number box by the row's label.
            let label = ui.label(name);
            ui.add(Slider::new(value, range.clone()).show_value(false))
                .labelled_by(label.id);
            ui.add(DragValue::new(value).range(range).speed(speed))
                .labelled_by(label.id);
            ui.end_row();
        }
    });
    ui.horizontal(|ui| {
        if let Some((forward, left)) = joystick::show(ui) {
            input.joystick(forward, left);
        }
        ui.vertical(|ui| {
            if ui.button("Stop").clicked() {
                input.twist = Twist::ZERO;
            }
            ui.small(
                "Keys: W/S forward and back,\nA/D left and right, Q/E turn;\nhold Shift to go slowly (docking).",
            );
            ui.small("Drag the stick to drive.");
        });
    });
}

fn wheel_controls(ui: &mut Ui, robot: &ChainModel, input: &mut DriveInput) {
    ui.label("Wheel speeds (rad/s; positive drives a left wheel forward, a right wheel backward):");
    input.wheels.resize(robot.wheels().len(), 0.0);
    egui::ScrollArea::vertical()
        .id_salt("wheel_sliders")
        .max_height(260.0)
        .show(ui, |ui| {
            egui::Grid::new("wheel_sliders_grid")
                .num_columns(3)
                .show(ui, |ui| {
                    for (wheel, speed) in robot.wheels().iter().zip(&mut input.wheels) {
                        let label = ui.label(wheel_label(wheel, false));
                        ui.add(Slider::new(speed, WHEEL_RANGE).show_value(false))
                            .labelled_by(label.id);
                        ui.add(DragValue::new(speed).range(WHEEL_RANGE).speed(0.05))
                            .labelled_by(label.id);
                        ui.end_row();
                    }
                });
        });
    if ui.button("All wheels to 0").clicked() {
        input.wheels.iter_mut().for_each(|w| *w = 0.0);
    }
}

fn saturation(ui: &mut Ui, motion: &Motion) {
    let over = motion.saturation.over_limit.iter().filter(|o| **o).count();
    let scale = motion.saturation.scale;
    if scale < 1.0 - 1e-9 {
        ui.colored_label(
            Palette::current(ui.ctx()).over_limit,
            format!(
                "Motor limit: every wheel scaled to {} % so the fastest turns at {} rpm.",
                num(scale * 100.0, 1),
                num(LIMIT.max_rpm, 0)
            ),
        );
    } else if over > 0 {
        ui.colored_label(
            Palette::current(ui.ctx()).over_limit,
            format!(
                "{over} wheel{} over the {} rpm motor limit ({} rad/s, red): \
                 the real motors cannot turn that fast.",
                if over == 1 { " is" } else { "s are" },
                num(LIMIT.max_rpm, 0),
                num(LIMIT.max_wheel_speed(), 2),
            ),
        );
    }
}

fn wheel_table(ui: &mut Ui, robot: &ChainModel, motion: &Motion) {
    ui.strong("Wheel speeds");
    egui::ScrollArea::vertical()
        .id_salt("wheel_speeds_scroll")
        .max_height(260.0)
        .show(ui, |ui| {
            egui::Grid::new("wheel_speeds")
                .num_columns(3)
                .striped(true)
                .show(ui, |ui| {
                    ui.strong("wheel");
                    ui.strong("rad/s");
                    ui.strong("rpm");
                    ui.end_row();
                    let rows = robot
                        .wheels()
                        .iter()
                        .zip(&motion.wheel_speeds)
                        .zip(&motion.saturation.over_limit);
                    let over_limit = Palette::current(ui.ctx()).over_limit;
                    for ((wheel, speed), over) in rows {
                        let cell = |text: String| {
                            let text = RichText::new(text).monospace();
                            if *over { text.color(over_limit) } else { text }
                        };
                        ui.label(cell(wheel_label(wheel, false)));
                        ui.label(cell(format::signed(*speed, 3)));
                        ui.label(cell(format::signed(format::rpm(*speed), 1)));
                        ui.end_row();
                    }
                });
        });
    ui.small(
        "Sign: a positive speed drives a left wheel forward and a right wheel \
         backward (the two motors of a module are mirrored).",
    );
}

/// The twist the wheel speeds give; `mobility: false` leaves out the lost direction,
/// which an exercise on the chain's mobility asks for.
fn achieved(ui: &mut Ui, robot: &ChainModel, commanded: Twist, motion: &Motion, mobility: bool) {
    let achieved = motion.twist;
    ui.label("Twist achieved (forward kinematics of these wheel speeds):");
    ui.monospace(format::twist(achieved));
    let off = (achieved.vx - commanded.vx).abs() > 0.05
        || (achieved.vy - commanded.vy).abs() > 0.05
        || (achieved.omega - commanded.omega).abs() > 5e-4;
    if !off {
        ui.label("This is the twist commanded: the wheels can produce it.");
        return;
    }
    let why = if motion.saturation.scale < 1.0 - 1e-9 {
        "The motor limit slows the whole robot down by the same factor.".to_owned()
    } else if robot.chain().is_lone() {
        format!(
            "A lone module cannot strafe: the wheel speeds for a sideways move \
             make it turn instead (ω = {} rad/s).",
            num(achieved.omega, 3)
        )
    } else {
        let lost = robot
            .mobility()
            .null_j
            .first()
            .filter(|_| mobility)
            .map(|v| {
                format!(
                    " (the part along null(J) = {} is lost)",
                    format::tuple(v, 3)
                )
            })
            .unwrap_or_default();
        format!("This chain cannot produce the commanded twist{lost}.")
    };
    ui.colored_label(ui.visuals().warn_fg_color, why);
}

fn fitted(ui: &mut Ui, robot: &ChainModel, motion: &Motion) {
    ui.label("The body's twist (least-squares fit of these wheel speeds):");
    ui.monospace(format::twist(motion.twist));
    let worst = motion.residual.iter().fold(0.0f64, |m, r| m.max(r.abs()));
    if worst < FIGHT {
        ui.label("Every wheel agrees: these speeds are a rigid motion of the chain.");
        return;
    }
    ui.colored_label(
        ui.visuals().warn_fg_color,
        format!(
            "The wheels fight: no rigid motion gives these speeds. The part no motion explains \
             (up to {} rad/s, below) lies in null(J^T); the rollers slip to absorb it.",
            num(worst, 3)
        ),
    );
    egui::Grid::new("residual")
        .num_columns(2)
        .striped(true)
        .show(ui, |ui| {
            ui.strong("wheel");
            ui.strong("fights by (rad/s)");
            ui.end_row();
            for (wheel, r) in robot.wheels().iter().zip(&motion.residual) {
                ui.label(wheel_label(wheel, false));
                ui.monospace(format::signed(*r, 3));
                ui.end_row();
            }
        });
}
