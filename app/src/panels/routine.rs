//! The "Routine" section: a table of segments (a twist or wheel speeds, held for
//! a duration), the paper's four routines as presets, and the playback controls.

use egui::{Button, DragValue, Slider, Ui};
use omnimod_sim::exercise::Allowed;
use omnimod_sim::{Command as Drive, Preset, Segment, Twist, limits};

use super::view::View;
use crate::command::Command;
use crate::state::drive::{OMEGA_RANGE, TWIST_SPEED_RANGE, WHEEL_RANGE};
use crate::state::player::{PLAYBACK_SPEEDS, Player};
use crate::state::{AppState, Playback};
use crate::widgets::format;

/// The Routine tab: the paper's presets, the comparison, the playback controls and the table.
#[derive(Debug, Default)]
pub struct RoutinePanel;

impl View for RoutinePanel {
    fn ui(&mut self, ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
        let compare = ui
            .button("Compare with the kinematic model")
            .on_hover_text(
                "Run the routine in the kinematic model and in the contact one (the \
                 multibody one when the floor runs it); show both paths and their RMSE, \
                 as the paper's Figs 7-10",
            )
            .clicked();
        if compare {
            commands.push(Command::Compare);
        }
        presets(ui, commands);
        ui.add_space(4.0);
        controls(ui, state.player(), commands);
        super::run_status::show(ui, state);
        ui.add_space(4.0);
        let wheels = state.robot().wheels().len();
        segments(ui, state.player(), wheels, Modes::ANY, commands);
    }
}

/// Which segments the table offers: both modes and up to the routine's limit, or what
/// an exercise allows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Modes {
    pub twist: bool,
    pub wheels: bool,
    pub max_segments: usize,
    /// Whether the most is an exercise's rule (said when reached) or the app's bound.
    pub exercise: bool,
}

impl Modes {
    pub const ANY: Self = Self {
        twist: true,
        wheels: true,
        max_segments: limits::SEGMENTS,
        exercise: false,
    };

    /// What an exercise allowing `a` offers.
    pub fn of(a: &Allowed) -> Self {
        Self {
            twist: a.twist,
            wheels: a.wheels,
            max_segments: a.max_segments.min(limits::SEGMENTS),
            exercise: true,
        }
    }
}

fn presets(ui: &mut Ui, commands: &mut Vec<Command>) {
    ui.horizontal_wrapped(|ui| {
        ui.label("The paper's routines:");
        for preset in Preset::ALL {
            let button = ui.button(preset.name()).on_hover_text(format!(
                "{} module{}, four segments of 5 s (section IV of the paper)",
                preset.modules(),
                if preset.modules() == 1 { "" } else { "s" }
            ));
            if button.clicked() {
                commands.push(Command::LoadPreset(preset));
            }
        }
    });
}

/// Play or Pause, Step, Reset, the speed and the clock.
pub fn controls(ui: &mut Ui, player: &Player, commands: &mut Vec<Command>) {
    ui.horizontal_wrapped(|ui| {
        let empty = player.routine.is_empty();
        if player.playing {
            if ui
                .add(Button::new("Pause").min_size(egui::vec2(72.0, 0.0)))
                .clicked()
            {
                commands.push(Command::Playback(Playback::Pause));
            }
        } else {
            let play = ui
                .add_enabled(!empty, Button::new("Play").min_size(egui::vec2(72.0, 0.0)))
                .on_disabled_hover_text("Add a segment first");
            if play.clicked() {
                commands.push(Command::Playback(Playback::Play));
            }
        }
        if ui
            .add_enabled(!empty, Button::new("Step"))
            .on_hover_text("0.1 s of the routine")
            .clicked()
        {
            commands.push(Command::Playback(Playback::Step));
        }
        if ui
            .button("Reset")
            .on_hover_text("Back to the start of the routine")
            .clicked()
        {
            commands.push(Command::Playback(Playback::Reset));
        }
    });
    ui.horizontal(|ui| {
        let label = ui.label("Speed");
        let mut speed = player.speed;
        let changed = ui
            .add(
                Slider::new(&mut speed, PLAYBACK_SPEEDS)
                    .logarithmic(true)
                    .suffix("×")
                    .fixed_decimals(1),
            )
            .labelled_by(label.id)
            .changed();
        if changed {
            commands.push(Command::SetPlaybackSpeed(speed));
        }
    });
    if player.routine.is_empty() {
        ui.label("t = 0.00 s: the routine is empty; add a segment below (+ Twist segment) or pick a preset.");
    } else {
        ui.label(format!(
            "t = {} s of {} s{}",
            format::num(player.time, 2),
            format::num(player.duration(), 2),
            match player.command_at(player.time) {
                Some((i, _)) => format!(", segment {}", i + 1),
                None if player.finished() => ", finished".to_owned(),
                None => String::new(),
            }
        ));
    }
}

/// The table of segments, edited in a copy pushed back when it changes.
pub fn segments(
    ui: &mut Ui,
    player: &Player,
    wheels: usize,
    modes: Modes,
    commands: &mut Vec<Command>,
) {
    let mut routine = player.routine.clone();
    table(ui, player, &mut routine, wheels, modes);
    if routine != player.routine {
        commands.push(Command::SetRoutine(routine));
    }
}

fn table(ui: &mut Ui, player: &Player, routine: &mut Vec<Segment>, wheels: usize, modes: Modes) {
    ui.strong("Segments");
    let mut remove = None;
    let mut move_up = None;
    let current = player.command_at(player.time).map(|(i, _)| i);
    egui::ScrollArea::vertical()
        .id_salt("segments_scroll")
        .max_height(320.0)
        .show(ui, |ui| {
            for (i, segment) in routine.iter_mut().enumerate() {
                ui.push_id(i, |ui| {
                    let frame = egui::Frame::group(ui.style());
                    let frame = if current == Some(i) && player.playing {
                        frame.stroke(egui::Stroke::new(2.0, ui.visuals().selection.bg_fill))
                    } else {
                        frame
                    };
                    frame.show(ui, |ui| {
                        segment_row(ui, i, segment, wheels, modes);
                        ui.horizontal(|ui| {
                            if ui.add_enabled(i > 0, Button::new("Move up")).clicked() {
                                move_up = Some(i);
                            }
                            if ui.button("Remove").clicked() {
                                remove = Some(i);
                            }
                        });
                    });
                });
            }
        });
    if let Some(i) = move_up {
        routine.swap(i - 1, i);
    }
    if let Some(i) = remove {
        routine.remove(i);
    }
    let room = routine.len() < modes.max_segments;
    ui.horizontal(|ui| {
        if modes.twist
            && ui
                .add_enabled(room, Button::new("+ Twist segment"))
                .clicked()
        {
            routine.push(Segment {
                command: Drive::Twist(Twist::new(100.0, 0.0, 0.0)),
                duration: 2.0,
            });
        }
        if modes.wheels
            && ui
                .add_enabled(room, Button::new("+ Wheels segment"))
                .clicked()
        {
            routine.push(Segment {
                command: Drive::Wheels(vec![1.0; wheels]),
                duration: 2.0,
            });
        }
    });
    if !room && modes.exercise {
        ui.label(format!(
            "This exercise allows at most {} segment{}: edit or remove one to change the routine.",
            modes.max_segments,
            if modes.max_segments == 1 { "" } else { "s" }
        ));
    }
}

fn segment_row(ui: &mut Ui, i: usize, segment: &mut Segment, wheels: usize, modes: Modes) {
    ui.horizontal(|ui| {
        ui.strong(format!("{}.", i + 1));
        let mut is_twist = matches!(segment.command, Drive::Twist(_));
        let before = is_twist;
        // Only the modes allowed are offered; a segment of another mode (from a file)
        // still shows its own, so it can be switched to an allowed one.
        if modes.twist || is_twist {
            ui.selectable_value(&mut is_twist, true, "Twist");
        }
        if modes.wheels || !is_twist {
            ui.selectable_value(&mut is_twist, false, "Wheels");
        }
        if is_twist != before {
            segment.command = if is_twist {
                Drive::Twist(Twist::ZERO)
            } else {
                Drive::Wheels(vec![0.0; wheels])
            };
        }
        ui.label("for");
        let duration = ui.add(
            DragValue::new(&mut segment.duration)
                .range(0.1..=limits::SEGMENT_S)
                .speed(0.1)
                .suffix(" s"),
        );
        named(&duration, &format!("segment {} duration (s)", i + 1));
    });
    match &mut segment.command {
        Drive::Twist(t) => {
            ui.horizontal_wrapped(|ui| {
                ui.label("vx");
                let vx = ui.add(
                    DragValue::new(&mut t.vx)
                        .range(TWIST_SPEED_RANGE)
                        .speed(1.0),
                );
                named(&vx, &format!("segment {} vx (mm/s)", i + 1));
                ui.label("vy");
                let vy = ui.add(
                    DragValue::new(&mut t.vy)
                        .range(TWIST_SPEED_RANGE)
                        .speed(1.0),
                );
                named(&vy, &format!("segment {} vy (mm/s)", i + 1));
                ui.label("ω");
                let omega = ui.add(DragValue::new(&mut t.omega).range(OMEGA_RANGE).speed(0.01));
                named(&omega, &format!("segment {} omega (rad/s)", i + 1));
            });
        }
        Drive::Wheels(w) => {
            // A chain edited since the segment was made: give it one speed per wheel.
            w.resize(wheels, 0.0);
            ui.horizontal_wrapped(|ui| {
                for (k, speed) in w.iter_mut().enumerate() {
                    ui.label(format!("{}:", k + 1));
                    let box_ = ui.add(DragValue::new(speed).range(WHEEL_RANGE).speed(0.05));
                    named(&box_, &format!("segment {} wheel {} (rad/s)", i + 1, k + 1));
                }
            });
        }
    }
}

/// A number box's name for a screen reader (and the browser test): which segment and
/// which quantity, since the row's short labels ("vx", "for") do not say.
fn named(response: &egui::Response, name: &str) {
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::SpinButton, true, name));
}
