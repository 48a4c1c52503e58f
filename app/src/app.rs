//! The app: the panels around the top view, and what persists between runs.

use omnimod_sim::{Latch, Rollers, Twist};

use crate::motion::Motion;
use crate::robot::{ChainEdit, Drive, End, Robot};
use crate::saved::Saved;
use crate::scene::SceneSnapshot;
use crate::scene::snapshot::{RobotState, RobotView};
use crate::scene_view::SceneView;
use crate::{chain_panel, drive_panel, format, jacobian_panel};

#[derive(Debug)]
pub struct OmnimodApp {
    robot: Robot,
    twist: Twist,
    /// The module the swap and remove buttons act on.
    selected: usize,
    motion: Motion,
    view: SceneView,
    frames: u64,
    /// Close the window after this many frames (the CI smoke test).
    frame_limit: Option<u64>,
}

impl OmnimodApp {
    pub fn new(cc: &eframe::CreationContext<'_>, frame_limit: Option<u64>) -> Self {
        let (robot, twist) = Saved::restore(cc.storage);
        Self {
            robot,
            twist,
            selected: 0,
            motion: Motion::default(),
            view: SceneView::default(),
            frames: 0,
            frame_limit,
        }
    }

    fn apply(&mut self, edit: ChainEdit) {
        if !self.robot.edit(edit) {
            return;
        }
        // Keep the same module selected when the ones in front of it shift.
        if let ChainEdit::Add(End::Front, _) = edit {
            self.selected += 1;
        }
        self.selected = self
            .selected
            .min(self.robot.modules().len().saturating_sub(1));
    }

    fn reset_pose(&mut self) {
        self.motion.reset();
        self.view.reset();
    }

    /// What the scene shows this frame: sim state only, read by the renderer.
    fn snapshot(&self, drive: Option<&Drive>) -> SceneSnapshot {
        let chain = self.robot.chain();
        let latch = Latch::default();
        let (twist, speeds, over) = match drive {
            Some(d) => (d.achieved, &d.speeds[..], &d.over_limit[..]),
            None => (Twist::ZERO, &[][..], &[][..]),
        };
        let robot = RobotView::new(
            &RobotState {
                chain,
                pose: self.motion.pose(),
                twist,
                wheel_speeds: speeds,
                over_limit: over,
                phases: self.motion.phases(),
                // Until docking is modelled, a chain's modules are latched and a lone module's caster is down.
                latch_angle: if chain.len() > 1 { latch.travel } else { 0.0 },
            },
            &Rollers::default(),
        );
        SceneSnapshot {
            robots: vec![robot],
            trails: self.motion.trail_views(chain),
            rollers: Rollers::default(),
            latch,
            time: self.motion.time(),
        }
    }

    fn count_frame(&mut self, ctx: &egui::Context) {
        self.frames += 1;
        if let Some(limit) = self.frame_limit {
            if self.frames >= limit {
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            }
            // Frames must keep coming even when nothing moves, or the count stalls.
            ctx.request_repaint();
        }
    }
}

impl eframe::App for OmnimodApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let mut drive = None;
        egui::Panel::left("robot")
            .default_size(340.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical()
                    .id_salt("robot_scroll")
                    .show(ui, |ui| {
                        ui.heading("Robot");
                        if let Some(edit) = chain_panel::show(ui, &self.robot, &mut self.selected) {
                            self.apply(edit);
                        }
                        ui.separator();
                        ui.heading("Drive");
                        drive = drive_panel::show(ui, &self.robot, &mut self.twist);
                    });
            });
        egui::Panel::right("jacobian")
            .default_size(360.0)
            .show(ui, |ui| {
                ui.heading("Jacobian");
                egui::ScrollArea::vertical()
                    .id_salt("jacobian_scroll")
                    .show(ui, |ui| {
                        jacobian_panel::show(ui, &self.robot);
                    });
            });

        let achieved = drive.as_ref().map_or(Twist::ZERO, |d| d.achieved);
        let dt = f64::from(ui.input(|i| i.stable_dt));
        let speeds = drive.as_ref().map_or(&[][..], |d| &d.speeds[..]);
        self.motion.step(self.robot.chain(), achieved, speeds, dt);
        let snapshot = self.snapshot(drive.as_ref());

        egui::CentralPanel::default().show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                if ui.button("Reset pose").clicked() {
                    self.reset_pose();
                }
                let pose = self.motion.pose();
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
            let robot = self.motion.pose().position();
            self.view.show(ui, frame, &snapshot, robot);
        });

        if achieved != Twist::ZERO {
            ui.ctx().request_repaint();
        }
        self.count_frame(ui.ctx());
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        Saved::store(storage, &self.robot, self.twist);
    }
}
