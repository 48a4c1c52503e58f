//! The "Teacher's guide" window: docs/teaching/ as the app carries it, so a teacher
//! has it on the web page and offline. Markdown is shown plainly: each section folded
//! under its heading, table rows in a fixed-width font, the rest as wrapped text.

use egui::{RichText, Ui};

use super::view::View;
use crate::command::Command;
use crate::state::AppState;

/// The guide and its page on each exercise, embedded at build time.
const GUIDE: &str = include_str!("../../../docs/teaching/README.md");
const EXERCISES: &str = include_str!("../../../docs/teaching/exercises.md");

/// Whether the window is open, and which page it shows.
#[derive(Debug, Default)]
pub struct GuidePanel {
    open: bool,
    exercises: bool,
}

impl GuidePanel {
    pub fn open(&mut self) {
        self.open = true;
    }
}

impl View for GuidePanel {
    fn ui(&mut self, ui: &mut Ui, _state: &AppState, _commands: &mut Vec<Command>) {
        if !self.open {
            return;
        }
        let mut open = self.open;
        egui::Window::new("Teacher's guide")
            .open(&mut open)
            .default_width(620.0)
            .default_height(700.0)
            .show(ui.ctx(), |ui| {
                ui.horizontal(|ui| {
                    ui.selectable_value(&mut self.exercises, false, "Lessons and grading");
                    ui.selectable_value(&mut self.exercises, true, "The exercises, one by one");
                });
                ui.separator();
                egui::ScrollArea::vertical()
                    .id_salt("guide_scroll")
                    .show(ui, |ui| {
                        page(ui, if self.exercises { EXERCISES } else { GUIDE });
                    });
            });
        self.open = open;
    }
}

/// A page: what comes before its first section, then each `## ` section folded under
/// its heading, so the whole list is in view and a reader opens what they need.
fn page(ui: &mut Ui, text: &str) {
    let mut sections = text.split("\n## ");
    lines(ui, sections.next().unwrap_or_default());
    for section in sections {
        let (heading, body) = section.split_once('\n').unwrap_or((section, ""));
        egui::CollapsingHeader::new(RichText::new(heading.replace('`', "")).strong())
            .id_salt(heading)
            .show(ui, |ui| lines(ui, body));
    }
}

fn lines(ui: &mut Ui, text: &str) {
    for line in text.lines() {
        if let Some(h) = line.strip_prefix("# ") {
            ui.heading(h);
        } else if line.starts_with('|') {
            // The separator row of a table says nothing to a reader.
            if !line.contains("---") {
                ui.monospace(line);
            }
        } else if !line.trim().is_empty() {
            ui.label(line.replace("**", "").replace('`', ""));
        }
    }
}
