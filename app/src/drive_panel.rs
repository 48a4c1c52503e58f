//! The "Drive" section: the commanded body twist, the wheel speeds it needs,
//! and the twist those wheels really give.

use egui::{DragValue, RichText, Slider, Ui};
use omnimod_sim::Twist;

use crate::format::{self, num};
use crate::palette;
use crate::robot::{Drive, LIMIT, Robot, wheel_label};
use crate::saved::{OMEGA_RANGE, SPEED_RANGE};

/// Edits `twist` and returns what the wheels make of it (`None` only for a
/// twist the model refuses, which the sliders cannot produce).
pub fn show(ui: &mut Ui, robot: &Robot, twist: &mut Twist) -> Option<Drive> {
    twist_controls(ui, twist);
    let drive = match robot.drive(*twist) {
        Ok(drive) => drive,
        Err(err) => {
            ui.colored_label(palette::OVER_LIMIT, err.to_string());
            return None;
        }
    };
    ui.add_space(6.0);
    wheel_table(ui, robot, &drive);
    ui.add_space(6.0);
    let over = drive.over_limit.iter().any(|o| *o);
    achieved(ui, robot, *twist, drive.achieved, over);
    Some(drive)
}

fn twist_controls(ui: &mut Ui, twist: &mut Twist) {
    ui.label("Body twist in the robot frame (x forward, y left):");
    egui::Grid::new("twist").num_columns(3).show(ui, |ui| {
        let rows = [
            ("vx (mm/s)", &mut twist.vx, SPEED_RANGE, 1.0),
            ("vy (mm/s)", &mut twist.vy, SPEED_RANGE, 1.0),
            ("ω (rad/s)", &mut twist.omega, OMEGA_RANGE, 0.01),
        ];
        for (name, value, range, speed) in rows {
            ui.label(name);
            ui.add(Slider::new(value, range.clone()).show_value(false));
            ui.add(DragValue::new(value).range(range).speed(speed));
            ui.end_row();
        }
    });
    if ui.button("Stop").clicked() {
        *twist = Twist::ZERO;
    }
}

fn wheel_table(ui: &mut Ui, robot: &Robot, drive: &Drive) {
    ui.strong("Wheel speeds");
    // The verdict goes above the table: with a long chain the table scrolls.
    let over = drive.over_limit.iter().filter(|o| **o).count();
    if over > 0 {
        ui.colored_label(
            palette::OVER_LIMIT,
            format!(
                "{over} wheel{} over the {} rpm motor limit ({} rad/s, red): \
                 the real motors cannot turn that fast, so the robot would fall short of this twist.",
                if over == 1 { " is" } else { "s are" },
                num(LIMIT.max_rpm, 0),
                num(LIMIT.max_wheel_speed(), 2),
            ),
        );
    }
    egui::ScrollArea::vertical()
        .id_salt("wheel_speeds_scroll")
        .max_height(260.0)
        .show(ui, |ui| {
            egui::Grid::new("wheel_speeds")
                .num_columns(3)
                .striped(true)
                .show(ui, |ui| wheel_rows(ui, robot, drive));
        });
    ui.small(
        "Sign: a positive speed drives a left wheel forward and a right wheel \
         backward (the two motors of a module are mirrored).",
    );
}

fn wheel_rows(ui: &mut Ui, robot: &Robot, drive: &Drive) {
    ui.strong("wheel");
    ui.strong("rad/s");
    ui.strong("rpm");
    ui.end_row();
    let rows = robot
        .wheels()
        .iter()
        .zip(&drive.speeds)
        .zip(&drive.over_limit);
    for ((wheel, speed), over) in rows {
        let cell = |text: String| {
            let text = RichText::new(text).monospace();
            if *over {
                text.color(palette::OVER_LIMIT)
            } else {
                text
            }
        };
        ui.label(cell(wheel_label(wheel, false)));
        ui.label(cell(format::signed(*speed, 3)));
        ui.label(cell(format::signed(format::rpm(*speed), 1)));
        ui.end_row();
    }
}

fn achieved(ui: &mut Ui, robot: &Robot, commanded: Twist, achieved: Twist, over_limit: bool) {
    ui.label("Twist achieved (forward kinematics of these wheel speeds):");
    ui.monospace(format::twist(achieved));
    let off = (achieved.vx - commanded.vx).abs() > 0.05
        || (achieved.vy - commanded.vy).abs() > 0.05
        || (achieved.omega - commanded.omega).abs() > 5e-4;
    if !off {
        ui.label(if over_limit {
            "This is the twist commanded, but only with the red wheels beyond the motor limit."
        } else {
            "This is the twist commanded: the wheels can produce it."
        });
        return;
    }
    let why = if robot.chain().is_lone() {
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
