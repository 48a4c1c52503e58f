//! Where each panel sits. The layout only places panels; they push this frame's
//! commands, which the shell applies afterwards.
//!
//! It works from the window's size in points (the UI scale divides the pixels), so it
//! holds on any screen: the scene keeps at least [`MIN_SCENE`]; the side panels share
//! what is left across; on a narrow window the Jacobian folds into the robot's panel,
//! and on a short one the plots do too. Every panel scrolls what does not fit.

use egui::Vec2;

use super::OmnimodApp;
use crate::command::Command;
use crate::panels::View as _;
use crate::state::Tab;
use crate::state::drive::KeysHeld;

/// The smallest scene a student can still drive and dock in (points): 320 x 240 shows a
/// chain of four and its neighbour with room to turn. Windows of at least about
/// 700 x 410 points (1366 x 768 pixels at 1.85x, 1024 x 600 at 1.45x) keep it; on
/// smaller ones the side panel keeps [`SIDE_MIN`] / 2 and the scene takes what is left.
pub const MIN_SCENE: Vec2 = egui::vec2(320.0, 240.0);
/// Narrower than this a side panel's tables crowd: below two of them, one holds both.
const SIDE_MIN: f32 = 240.0;
const SIDE_DEFAULT: f32 = 360.0;
/// Below this height the plots are too short to read: they go into the side panel.
const PLOTS_MIN: f32 = 140.0;
/// Room for the scrubber, a plot's key, the plot and its read-out at 1x.
const PLOTS_DEFAULT: f32 = 300.0;
/// The central panel's frame (8 points each side) and the panels' resize handles.
const CENTRAL_MARGIN: f32 = 20.0;
/// Taller than any panel's contents (points).
const UNBOUNDED: f32 = 100_000.0;
/// The buttons and read-out above the scene before they were first measured: three rows.
const HEADER_GUESS: f32 = 72.0;

/// How the panels share a window of `area` points (below the menu bar).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Arrangement {
    /// The Jacobian has its own panel on the right; otherwise it folds into the left one.
    jacobian_beside: bool,
    /// How wide each side panel may grow.
    side_max: f32,
    /// How tall the plots below the scene may grow; `None`: they fold into the side panel.
    plots_max: Option<f32>,
}

impl Arrangement {
    fn new(area: Vec2, header: f32) -> Self {
        let spare = area.x - MIN_SCENE.x - CENTRAL_MARGIN;
        let jacobian_beside = spare >= 2.0 * SIDE_MIN;
        let side_max = if jacobian_beside { spare / 2.0 } else { spare };
        let tall = area.y - MIN_SCENE.y - CENTRAL_MARGIN - header;
        Self {
            jacobian_beside,
            // A window too small for the scene's minimum still shows a usable panel.
            side_max: side_max.max(SIDE_MIN / 2.0),
            plots_max: (tall >= PLOTS_MIN).then_some(tall),
        }
    }
}

impl OmnimodApp {
    /// Where the 3D scene was drawn last frame (points).
    pub fn scene_rect(&self) -> egui::Rect {
        self.panels.scene.view.rect()
    }

    pub(super) fn layout(&mut self, ui: &mut egui::Ui) {
        let state = &self.state;
        let panels = &mut self.panels;
        let commands = &mut self.commands;
        egui::Panel::top("menu").show(ui, |ui| panels.menu.ui(ui, state, commands));
        let header = panels.scene.header_height().unwrap_or(HEADER_GUESS);
        let place = Arrangement::new(ui.available_rect_before_wrap().size(), header);
        let side = |id: &str| {
            egui::Panel::left(id.to_owned())
                .default_size(SIDE_DEFAULT.min(place.side_max))
                .size_range(SIDE_MIN.min(place.side_max)..=place.side_max)
        };
        side("robot").show(ui, |ui| {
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
                    if !place.jacobian_beside {
                        ui.separator();
                        egui::CollapsingHeader::new("Jacobian")
                            .default_open(true)
                            .show(ui, |ui| {
                                // Room for all of it, so its own scroll area shrinks to fit
                                // and this panel's is the only one that scrolls.
                                let room = egui::vec2(ui.available_width(), UNBOUNDED);
                                ui.allocate_ui(room, |ui| panels.jacobian.ui(ui, state, commands));
                            });
                    }
                    if place.plots_max.is_none() {
                        ui.separator();
                        egui::CollapsingHeader::new("Recorded run and plots")
                            .default_open(true)
                            .show(ui, |ui| panels.timeline.ui(ui, state, commands));
                    }
                });
        });
        if place.jacobian_beside {
            egui::Panel::right("jacobian")
                .default_size(SIDE_DEFAULT.min(place.side_max))
                .size_range(SIDE_MIN.min(place.side_max)..=place.side_max)
                .show(ui, |ui| {
                    egui::ScrollArea::horizontal()
                        .id_salt("jacobian_wide")
                        .show(ui, |ui| panels.jacobian.ui(ui, state, commands));
                });
        }
        if let Some(max) = place.plots_max {
            egui::Panel::bottom("plots")
                .resizable(true)
                .default_size(PLOTS_DEFAULT.min(max))
                .size_range(PLOTS_MIN..=max)
                .show(ui, |ui| {
                    // Not shrunk to its contents: the panel keeps its size while a read-out
                    // grows and shrinks under the pointer.
                    egui::ScrollArea::vertical()
                        .id_salt("plots_scroll")
                        .auto_shrink([false, false])
                        .show(ui, |ui| panels.timeline.ui(ui, state, commands));
                });
        }
        egui::CentralPanel::default().show(ui, |ui| panels.scene.ui(ui, state, commands));
        panels.open_link.ui(ui, state, commands);
        panels.export_exercise.ui(ui, state, commands);
        panels.grading.ui(ui, state, commands);
        panels.guide.ui(ui, state, commands);
        panels.designer.ui(ui, state, commands);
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_wide_window_keeps_both_side_panels_and_the_plots_below() {
        let place = Arrangement::new(egui::vec2(1366.0, 744.0), 50.0);
        assert!(place.jacobian_beside);
        assert!(place.side_max * 2.0 + MIN_SCENE.x + CENTRAL_MARGIN <= 1366.0 + 1e-3);
        assert!(place.plots_max.is_some_and(|h| h >= PLOTS_MIN));
    }

    #[test]
    fn a_narrow_short_window_folds_the_jacobian_and_the_plots_into_one_panel() {
        // 1366 x 768 pixels at 1.85x, below the menu bar.
        let place = Arrangement::new(egui::vec2(738.0, 391.0), 70.0);
        assert!(!place.jacobian_beside);
        assert!(place.side_max + MIN_SCENE.x + CENTRAL_MARGIN <= 738.0 + 1e-3);
        assert_eq!(place.plots_max, None);
    }

    #[test]
    fn a_tiny_or_bad_window_still_gives_a_panel() {
        for area in [
            egui::vec2(100.0, 80.0),
            egui::vec2(f32::NAN, f32::NAN),
            Vec2::ZERO,
        ] {
            let place = Arrangement::new(area, 50.0);
            assert!(place.side_max >= SIDE_MIN / 2.0, "{area:?}: {place:?}");
            assert_eq!(place.plots_max, None);
        }
    }
}
