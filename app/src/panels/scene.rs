//! The central panel: the pose of R above the 3D scene, the camera's buttons, and
//! the scene itself, drawn from the state's snapshot.

use egui::Ui;

use super::scene_view::SceneView;
use super::view::View;
use crate::command::Command;
use crate::state::AppState;
use crate::widgets::format;

#[derive(Default)]
pub struct ScenePanel {
    pub view: SceneView,
    /// eframe's wgpu device, queue and renderer, set by the shell every frame (a lost
    /// device comes back as a new one).
    render_state: Option<eframe::egui_wgpu::RenderState>,
}

impl std::fmt::Debug for ScenePanel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ScenePanel")
            .field("view", &self.view)
            .field("render_state", &self.render_state.is_some())
            .finish()
    }
}

impl ScenePanel {
    pub fn set_render_state(&mut self, state: Option<&eframe::egui_wgpu::RenderState>) {
        self.render_state = state.cloned();
    }
}

impl View for ScenePanel {
    fn ui(&mut self, ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
        ui.horizontal_wrapped(|ui| {
            if ui
                .button("Reset pose")
                .on_hover_text("Put the robot back at the origin")
                .clicked()
            {
                commands.push(Command::ResetPose);
                self.view.reset();
            }
            let pose = state.world().selected().track.pose();
            let heading = (pose.theta.to_degrees() + 180.0).rem_euclid(360.0) - 180.0;
            ui.label(format!(
                "R at x = {} mm, y = {} mm, heading {}°",
                format::num(pose.x, 0),
                format::num(pose.y, 0),
                format::num(heading, 0)
            ));
            ui.separator();
            self.view.toolbar(ui);
        });
        let robot = state.world().selected().track.pose().position();
        let snapshot = state.snapshot();
        self.view
            .show(ui, self.render_state.as_ref(), &snapshot, robot);
    }
}
