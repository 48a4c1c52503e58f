//! The central panel: the camera's buttons and the pose of R above the 3D scene,
//! and the scene itself, drawn from the state's snapshot.

use egui::{Align, Layout, RichText, TextWrapMode, Ui, UiBuilder};
use omnimod_sim::Pose;

use super::scene_view::SceneView;
use super::view::View;
use crate::command::Command;
use crate::state::AppState;
use crate::widgets::format;

/// The widest read-out the header keeps room for: a pose far out on the floor, while
/// scrubbing. The room depends on this and the panel's width only, so the scene
/// below does not move as the numbers grow.
const WIDEST_READOUT: &str = "at t = 8888.88 s: R at x = -88888 mm, y = -88888 mm, heading -188°";

#[derive(Default)]
pub struct ScenePanel {
    pub view: SceneView,
    /// How tall the buttons and the read-out above the scene were last frame (points),
    /// for the layout to leave the scene its room.
    header_height: Option<f32>,
    /// eframe's wgpu device, queue and renderer, set by the shell every frame (a lost
    /// device comes back as a new one).
    render_state: Option<eframe::egui_wgpu::RenderState>,
}

impl std::fmt::Debug for ScenePanel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ScenePanel")
            .field("view", &self.view)
            .field("render_state", &self.render_state.is_some())
            .field("header_height", &self.header_height)
            .finish()
    }
}

impl ScenePanel {
    pub fn set_render_state(&mut self, state: Option<&eframe::egui_wgpu::RenderState>) {
        self.render_state = state.cloned();
    }

    pub fn header_height(&self) -> Option<f32> {
        self.header_height
    }
}

impl View for ScenePanel {
    fn ui(&mut self, ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
        let top = ui.cursor().top();
        ui.horizontal_wrapped(|ui| {
            // Whole buttons go to the next row; a button's words never break.
            ui.style_mut().wrap_mode = Some(TextWrapMode::Extend);
            if ui
                .button("Reset pose")
                .on_hover_text("Put the robot back at the origin")
                .clicked()
            {
                commands.push(Command::ResetPose);
                self.view.reset();
            }
            ui.separator();
            self.view.toolbar(ui);
        });
        // While scrubbing, the scene shows the recorded pose at the scrubbed time: so
        // does the header, saying so.
        let scrubbed = state
            .scrub()
            .and_then(|t| state.recording().at(t).map(|r| (t, r.pose)));
        let (text, pose) = match scrubbed {
            Some((t, pose)) => (
                format!("at t = {} s: {}", format::num(t, 2), pose_text(pose)),
                pose,
            ),
            None => {
                let pose = state.world().selected().track.pose();
                (pose_text(pose), pose)
            }
        };
        readout(ui, &text);
        self.header_height = Some(ui.cursor().top() - top);
        let snapshot = state.snapshot();
        self.view
            .show(ui, self.render_state.as_ref(), &snapshot, pose.position());
    }
}

fn pose_text(pose: Pose) -> String {
    let heading = (pose.theta.to_degrees() + 180.0).rem_euclid(360.0) - 180.0;
    format!(
        "R at x = {} mm, y = {} mm, heading {}°",
        format::num(pose.x, 0),
        format::num(pose.y, 0),
        format::num(heading, 0)
    )
}

/// The pose in a box as tall as the widest read-out needs at this width.
fn readout(ui: &mut Ui, text: &str) {
    let font = egui::TextStyle::Body.resolve(ui.style());
    let width = ui.available_width().max(1.0);
    let widest = ui
        .painter()
        .layout(
            WIDEST_READOUT.to_owned(),
            font,
            ui.visuals().text_color(),
            width,
        )
        .size();
    let (rect, _) = ui.allocate_exact_size(egui::vec2(width, widest.y), egui::Sense::hover());
    ui.scope_builder(
        UiBuilder::new()
            .max_rect(rect)
            .layout(Layout::left_to_right(Align::Min).with_main_wrap(true)),
        |ui| {
            ui.set_clip_rect(rect.intersect(ui.clip_rect()));
            ui.label(RichText::new(text));
        },
    );
}
