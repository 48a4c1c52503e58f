//! The menu bar and what it opens: files, links, exports, view settings; and the
//! read-only summary the browser test reads.

use omnimod_sim::Scenario;

use super::{FilePurpose, OmnimodApp};
use crate::files::FileEvent;
use crate::{export, share};

impl OmnimodApp {
    pub(super) fn menu(&mut self, ui: &mut egui::Ui) {
        egui::MenuBar::new().ui(ui, |ui| {
            ui.menu_button("File", |ui| {
                if ui.button("Open scenario…").clicked() {
                    self.file_purpose = Some(FilePurpose::OpenScenario);
                    self.files.open("Open a scenario", "json");
                }
                if ui.button("Save scenario…").clicked() {
                    self.files.save(
                        "omnimod-scenario.json",
                        self.scenario().to_json().into_bytes(),
                        "application/json",
                    );
                }
                ui.separator();
                if ui
                    .button("Open exercise…")
                    .on_hover_text("An exercise file from a teacher: it opens in the Exercises tab")
                    .clicked()
                {
                    self.file_purpose = Some(FilePurpose::OpenExercise);
                    self.files.open("Open an exercise", "json");
                }
                if ui
                    .button("Export as exercise…")
                    .on_hover_text(
                        "For teachers: the robot's start and this routine become an exercise \
                         to save or share as a link",
                    )
                    .clicked()
                {
                    self.exercises.export_title = Some("My exercise".to_owned());
                }
                ui.separator();
                if ui.button("Export run as CSV…").clicked() {
                    match export::csv(&self.recording, self.world.selected().robot.wheels()) {
                        Ok(csv) => self.files.save("omnimod-run.csv", csv, "text/csv"),
                        Err(e) => self.tell(e, true),
                    }
                }
                if ui.button("Export view as PNG…").clicked() {
                    self.png_request = Some(self.view.rect());
                    let slot = std::sync::Arc::clone(&self.shot);
                    let ctx = ui.ctx().clone();
                    ui.ctx().request_screenshot(move |image| {
                        // A poisoned slot means an earlier export panicked; this one is dropped.
                        if let Ok(mut s) = slot.lock() {
                            *s = Some(image);
                        }
                        ctx.request_repaint();
                    });
                }
                ui.separator();
                if ui
                    .button("Copy link")
                    .on_hover_text("A link that opens this robot and routine")
                    .clicked()
                {
                    let link = crate::platform::page_url(&self.link());
                    ui.ctx().copy_text(link);
                    self.tell(
                        "Link copied: paste it to share this robot and its routine.",
                        false,
                    );
                }
                if ui.button("Open link…").clicked() {
                    self.link_text = Some(String::new());
                }
            });
            ui.menu_button("View", |ui| self.settings.menu(ui));
            if let Some(notice) = &self.notice {
                let colour = if notice.error {
                    crate::palette::OVER_LIMIT
                } else {
                    ui.visuals().text_color()
                };
                ui.colored_label(colour, &notice.text);
                if ui
                    .small_button("Dismiss")
                    .on_hover_text("Dismiss")
                    .clicked()
                {
                    self.notice = None;
                }
            }
        });
    }

    pub(super) fn link_window(&mut self, ctx: &egui::Context) {
        let Some(mut text) = self.link_text.take() else {
            return;
        };
        let mut open = true;
        let mut go = false;
        egui::Window::new("Open link")
            .open(&mut open)
            .collapsible(false)
            .show(ctx, |ui| {
                ui.label("Paste a link someone shared:");
                ui.add(
                    egui::TextEdit::singleline(&mut text)
                        .desired_width(360.0)
                        .char_limit(omnimod_sim::limits::FILE_BYTES * 2),
                );
                go = ui.button("Open").clicked();
            });
        if go {
            let empty = matches!(crate::exercises::teacher::from_link(&text), Ok(None))
                && matches!(share::from_link(&text), Ok(None));
            if empty {
                self.tell(
                    "That link carries no scenario or exercise; nothing was loaded.",
                    true,
                );
            } else {
                self.open_link(&text);
            }
        } else if open {
            self.link_text = Some(text);
        }
    }

    pub(super) fn file_events(&mut self, ctx: &egui::Context) {
        let Some(event) = self.files.show(ctx) else {
            return;
        };
        match event {
            FileEvent::Opened { name, text } => match self.file_purpose.take() {
                Some(FilePurpose::OpenScenario) => match Scenario::from_json(&text) {
                    Ok(s) => {
                        self.load(s);
                        self.tell(format!("Opened {name}."), false);
                    }
                    Err(e) => self.tell(format!("{name}: {e}; nothing was loaded"), true),
                },
                Some(FilePurpose::OpenExercise) => self.open_exercise_text(&name, &text),
                None => {}
            },
            FileEvent::Saved { name } => self.tell(format!("Saved {name}."), false),
            FileEvent::Failed(why) => {
                self.file_purpose = None;
                self.tell(why, true);
            }
        }
    }

    pub(super) fn screenshot_events(&mut self, ctx: &egui::Context) {
        let Some(rect) = self.png_request else {
            return;
        };
        let Some(image) = self.shot.lock().ok().and_then(|mut s| s.take()) else {
            return;
        };
        self.png_request = None;
        match export::png(&image, rect, ctx.pixels_per_point()) {
            Ok(bytes) => self.files.save("omnimod-view.png", bytes, "image/png"),
            Err(e) => self.tell(e, true),
        }
    }

    /// A short JSON summary for the browser test: read-only, it changes nothing in the app.
    pub fn summary(&self) -> String {
        let body = self.world.selected();
        let pose = body.motion.pose();
        let modules: Vec<&str> = body.robot.modules().iter().map(|m| m.name()).collect();
        let error = self
            .notice
            .as_ref()
            .filter(|n| n.error)
            .map(|n| n.text.clone());
        let (exercise, exercise_progress) = self.exercise_summary();
        serde_json::json!({
            "frame": self.frames,
            "modules": modules,
            "robots": self.world.bodies.len(),
            "rank": body.robot.mobility().rank,
            "model": self.world.model().name(),
            "comparison": self.comparison.as_ref().map(|c| c.rmse),
            "contact_bench": self.contact_bench,
            "pose": [pose.x, pose.y, pose.theta],
            "tab": format!("{:?}", self.tab),
            "backend": self.backend,
            "link": self.link(),
            "error": error,
            "exercise": exercise,
            "exercise_progress": exercise_progress,
        })
        .to_string()
    }
}
