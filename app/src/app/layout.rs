//! Where each panel sits. The layout only places panels; they push this frame's
//! commands, which the shell applies afterwards.

use super::OmnimodApp;
use crate::command::Command;
use crate::panels::View as _;
use crate::state::Tab;
use crate::state::drive::KeysHeld;

impl OmnimodApp {
    pub(super) fn layout(&mut self, ui: &mut egui::Ui) {
        let state = &self.state;
        let panels = &mut self.panels;
        let commands = &mut self.commands;
        egui::Panel::top("menu").show(ui, |ui| panels.menu.ui(ui, state, commands));
        egui::Panel::left("robot")
            .default_size(360.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical()
                    .id_salt("robot_scroll")
                    .show(ui, |ui| {
                        ui.heading("Robot");
                        panels.robot.ui(ui, state, commands);
                        ui.separator();
                        panels.physics.ui(ui, state, commands);
                        ui.separator();
                        tabs(ui, state.tab(), commands);
                        match state.tab() {
                            Tab::Drive => panels.drive.ui(ui, state, commands),
                            Tab::Routine => panels.routine.ui(ui, state, commands),
                            Tab::Exercises => panels.exercises.ui(ui, state, commands),
                        }
                    });
            });
        egui::Panel::right("jacobian")
            .default_size(360.0)
            .show(ui, |ui| panels.jacobian.ui(ui, state, commands));
        egui::Panel::bottom("plots")
            .resizable(true)
            .default_size(200.0)
            .show(ui, |ui| panels.timeline.ui(ui, state, commands));
        egui::CentralPanel::default().show(ui, |ui| panels.scene.ui(ui, state, commands));
        panels.open_link.ui(ui, state, commands);
        panels.export_exercise.ui(ui, state, commands);
        panels.comparison.ui(ui, state, commands);
        // Last, so the keys win over the drive panel's copy of the input.
        if state.tab() == Tab::Drive {
            commands.push(Command::Keys(keys_held(ui.ctx())));
        }
    }
}

fn tabs(ui: &mut egui::Ui, current: Tab, commands: &mut Vec<Command>) {
    ui.horizontal(|ui| {
        for (tab, name) in [
            (Tab::Drive, "Drive"),
            (Tab::Routine, "Routine"),
            (Tab::Exercises, "Exercises"),
        ] {
            let picked = ui.selectable_label(current == tab, egui::RichText::new(name).heading());
            if picked.clicked() && current != tab {
                commands.push(Command::SetTab(tab));
            }
        }
    });
}

/// W A S D Q E held this frame, unless a text field has the keyboard.
fn keys_held(ctx: &egui::Context) -> KeysHeld {
    if ctx.egui_wants_keyboard_input() {
        return KeysHeld::default();
    }
    ctx.input(|i| KeysHeld {
        forward: i.key_down(egui::Key::W),
        back: i.key_down(egui::Key::S),
        left: i.key_down(egui::Key::A),
        right: i.key_down(egui::Key::D),
        turn_left: i.key_down(egui::Key::Q),
        turn_right: i.key_down(egui::Key::E),
        fine: i.modifiers.shift,
    })
}
