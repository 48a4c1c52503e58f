//! The one place commands are applied (rerun's `command_handling`): state changes go
//! to the state's methods; files, links, the clipboard and exports are done here.

use omnimod_sim::{Exercise, Scenario};

use super::{FilePurpose, OmnimodApp};
use crate::command::Command;
use crate::io::files::{FileEvent, OpenedFile};
use crate::io::{export, share, teacher};
use crate::state::Notice;

impl OmnimodApp {
    pub(super) fn handle(&mut self, command: Command) {
        let state = &mut self.state;
        if command.is_action() {
            state.acted();
        }
        match command {
            Command::LoadScenario(scenario) => state.load(*scenario),
            Command::Edit(edit) => state.edit(edit),
            Command::ResetPose => state.reset_pose(),
            Command::SetPhysics(physics) => state.set_physics(physics.0, physics.1),
            Command::ShowDesigner => self.panels.designer.open(),
            Command::Designer(edit) => state.designer_edit(edit),
            Command::SaveDesign => state.save_design(),
            Command::SetTab(tab) => state.set_tab(tab),
            Command::SetDrive(input) => state.set_input(input),
            Command::Keys(held) => state.keys(held),
            Command::SetRoutine(routine) => state.set_routine(routine),
            Command::Playback(button) => state.playback(button),
            Command::SetPlaybackSpeed(speed) => state.set_playback_speed(speed),
            Command::LoadPreset(preset) => state.load_preset(preset),
            Command::Scrub(t) => state.scrub_to(t),
            Command::Compare => state.compare(),
            Command::CompareModel(model) => state.compare_model(model),
            Command::CompareSegments(text) => state.compare_segments(&text),
            Command::CloseComparison => state.close_comparison(),
            Command::OpenTeacherSet(set) => state.open_teacher_set(set),
            Command::SetLevel(level) => state.exercises_mut().set_level(level),
            Command::SelectExercise(pick) => state.exercises_mut().select(pick),
            Command::SetAnswer(answer) => state.exercises_mut().answer = answer,
            Command::SetStudentName(name) => state.set_student_name(&name),
            Command::SetEvents(rows) => state.set_events(rows),
            Command::RevealHint => state.exercises_mut().reveal_hint(),
            Command::Exercise(step) => state.exercise_step(step),
            Command::SetSettings(settings) => state.set_settings(settings.checked()),
            Command::DismissNotice => state.dismiss_notice(),
            Command::Undo => state.undo(),
            Command::Redo => state.redo(),
            Command::OpenScenarioFile => {
                self.file_purpose = Some(FilePurpose::OpenScenario);
                self.files.open("Open a scenario", "json");
            }
            Command::SaveScenarioFile => {
                let bytes = state.scenario().to_json().into_bytes();
                self.save("omnimod-scenario.json", bytes, "application/json");
            }
            Command::OpenExerciseFile => {
                self.file_purpose = Some(FilePurpose::OpenExercise);
                self.files.open("Open an exercise", "json");
            }
            Command::ExportCsv => match export::csv(state.recording(), state.robot().wheels()) {
                Ok(csv) => self.save("omnimod-run.csv", csv, "text/csv"),
                Err(e) => state.tell(e, true),
            },
            Command::HandIn => match state.hand_in() {
                Ok(file) => {
                    let bytes = file.hand_in.to_json().into_bytes();
                    self.save(&file.file_name, bytes, "application/json");
                    self.file_purpose = Some(FilePurpose::HandIn {
                        count: file.hand_in.exercises.len(),
                        left_out: file.left_out,
                    });
                }
                Err(why) => state.tell(why, true),
            },
            Command::ShowGrading => self.panels.grading.open(),
            Command::ShowGuide => self.panels.guide.open(),
            Command::OpenHandIns => {
                self.file_purpose = Some(FilePurpose::OpenHandIns);
                self.files.open_many("Open hand-ins", "json");
            }
            Command::ClearHandIns => state.exercises_mut().grading.clear(),
            Command::ExportGradesCsv => match export::grades_csv(&state.exercises().grading) {
                Ok(csv) => self.save("hand-in-grades.csv", csv, "text/csv"),
                Err(e) => state.tell(e, true),
            },
            Command::ReplayHandIn { sheet, id } => state.replay_hand_in(sheet, &id),
            Command::ExportPng => self.request_png(),
            Command::CopyLink => {
                let link = crate::io::page::page_url(&self.link());
                self.copy_text(link);
                self.state.tell(
                    "Link copied: paste it to share this robot and its routine.",
                    false,
                );
            }
            Command::ShowOpenLink => self.panels.open_link.open(),
            Command::OpenLink(text) => {
                let empty = matches!(teacher::from_link(&text), Ok(None))
                    && matches!(share::from_link(&text), Ok(None));
                if empty {
                    self.state.tell(
                        "That link carries no scenario or exercise; nothing was loaded.",
                        true,
                    );
                } else {
                    self.open_link(&text);
                }
            }
            Command::ShowExportExercise => self.panels.export_exercise.open(),
            Command::SaveExercise { title } => match state.export_exercise(&title) {
                Ok(e) => self.save(
                    &format!("{}.json", e.id),
                    e.to_json().into_bytes(),
                    "application/json",
                ),
                Err(why) => state.tell(why, true),
            },
            Command::CopyExerciseLink { title } => match state.export_exercise(&title) {
                Ok(e) => {
                    let link = crate::io::page::page_url(&teacher::fragment(&e));
                    self.copy_text(link);
                    self.state.tell(
                        "Link copied: it opens this exercise in the Exercises tab.",
                        false,
                    );
                }
                Err(why) => state.tell(why, true),
            },
        }
    }

    /// Offers a file to save. A hand-in's save still waiting is replaced, so its
    /// notice does not go with this file.
    fn save(&mut self, name: &str, bytes: Vec<u8>, mime: &str) {
        if matches!(self.file_purpose, Some(FilePurpose::HandIn { .. })) {
            self.file_purpose = None;
        }
        self.files.save(name, bytes, mime);
    }

    /// Grades the hand-in files opened, says how many, and shows the grading window.
    fn grade_files(&mut self, files: Vec<OpenedFile>) {
        let (mut graded, mut broken, mut refused) = (0, 0, 0);
        for file in files {
            let text = file.text.as_deref().map_err(String::as_str);
            match self.state.exercises_mut().grade(&file.name, text) {
                Some(true) => graded += 1,
                Some(false) => broken += 1,
                None => refused += 1,
            }
        }
        let plural =
            |n: usize, one: &str, many: &str| format!("{n} {}", if n == 1 { one } else { many });
        let mut text = format!("Graded {}", plural(graded, "hand-in", "hand-ins"));
        if broken > 0 {
            text.push_str(&format!(
                "; {} could not be read (the window says why)",
                plural(broken, "file", "files")
            ));
        }
        if refused > 0 {
            text.push_str(&format!(
                "; {} left out: the grading holds {} files",
                plural(refused, "file was", "files were"),
                crate::state::exercises::grading::MAX_FILES
            ));
        }
        text.push('.');
        self.state.tell(text, broken + refused > 0);
        self.panels.grading.open();
    }

    /// Loads a shared link's scenario or exercise; a broken link changes nothing and says
    /// why in a plain sentence, the parser's words behind "details".
    pub fn open_link(&mut self, link: &str) {
        match teacher::from_link(link) {
            Ok(Some(e)) => {
                let title = e.title.clone();
                let id = e.id.clone();
                self.state.open_teacher_set(vec![e]);
                // A hand-in of a linked exercise is named after it.
                self.state.exercises_mut().name_set(&id);
                self.state.tell(
                    format!("Opened the exercise \"{title}\" from the link."),
                    false,
                );
                return;
            }
            Ok(None) => {}
            Err(problem) => {
                self.tell_problem(problem);
                return;
            }
        }
        match share::from_link(link) {
            // A link opens at the start of its routine, paused: Play is one click away.
            Ok(Some(scenario)) => self
                .state
                .replace_with(scenario, "the scenario from the link"),
            Ok(None) => {}
            Err(e) => self.tell_problem(e.into()),
        }
    }

    fn tell_problem(&mut self, problem: share::LinkProblem) {
        self.state
            .notify(Notice::new(problem.headline, true).with_details(problem.detail));
    }

    /// The page's query: `?exercises=id1,id2` opens those built-ins as the teacher's set;
    /// unknown ids are named, the rest still open.
    pub fn open_exercises_query(&mut self, query: &str) {
        let Some(named) = teacher::from_query(query) else {
            return;
        };
        let message = named.message();
        let count = named.exercises.len();
        self.open_teacher_set(named.exercises);
        match message {
            Some(m) => self.state.tell(m, true),
            None if count > 0 => self.state.tell(
                format!(
                    "Opened the teacher's set of {count} exercise{}.",
                    if count == 1 { "" } else { "s" }
                ),
                false,
            ),
            None => self.state.tell("the link names no exercises", true),
        }
    }

    /// Adds exercises to the teacher's set and opens it in the Exercises tab.
    pub fn open_teacher_set(&mut self, set: Vec<Exercise>) {
        self.state.open_teacher_set(set);
    }

    /// Opens an exercise file's text (from a file or a link); a bad one changes nothing and says why.
    pub fn open_exercise_text(&mut self, name: &str, text: &str) {
        match Exercise::from_json(text) {
            Ok(e) => {
                let title = e.title.clone();
                self.state.open_teacher_set(vec![e]);
                // A hand-in of the set is named after its file: "lesson.json" gives "lesson".
                self.state.exercises_mut().name_set(name);
                self.state.tell(
                    format!("Opened the exercise \"{title}\" from {name}."),
                    false,
                );
            }
            Err(e) => self
                .state
                .tell(format!("{name}: {e}; nothing was loaded"), true),
        }
    }

    /// What the file dialogs finished since the last frame.
    pub(super) fn file_events(&mut self, ctx: &egui::Context) {
        let Some(event) = self.files.show(ctx) else {
            return;
        };
        match event {
            FileEvent::Opened { name, text } => match self.file_purpose.take() {
                Some(FilePurpose::OpenScenario) => match Scenario::from_json(&text) {
                    Ok(s) => self.state.replace_with(s, &name),
                    Err(e) => self
                        .state
                        .tell(format!("{name}: {e}; nothing was loaded"), true),
                },
                Some(FilePurpose::OpenExercise) => self.open_exercise_text(&name, &text),
                Some(FilePurpose::OpenHandIns) => self.grade_files(vec![OpenedFile {
                    name,
                    text: Ok(text),
                }]),
                Some(FilePurpose::HandIn { .. }) | None => {}
            },
            FileEvent::OpenedMany(files) => {
                if self.file_purpose.take() == Some(FilePurpose::OpenHandIns) {
                    self.grade_files(files);
                }
            }
            FileEvent::Saved { name } => match self.file_purpose {
                Some(FilePurpose::HandIn { count, left_out }) => {
                    self.file_purpose = None;
                    let mut text = format!(
                        "Handed in {count} exercise{} as {name}.",
                        if count == 1 { "" } else { "s" }
                    );
                    if left_out > 0 {
                        text.push_str(&format!(
                            " {left_out} made under another name (other numbers) were left out."
                        ));
                    }
                    self.state.tell(text, false);
                }
                _ => self.state.tell(format!("Saved {name}."), false),
            },
            FileEvent::Failed(why) => {
                self.file_purpose = None;
                self.state.tell(why, true);
            }
        }
    }

    fn request_png(&mut self) {
        self.png_request = Some(self.panels.scene.view.rect());
        let Some(ctx) = self.ctx.clone() else {
            return;
        };
        let slot = std::sync::Arc::clone(&self.shot);
        let repaint = ctx.clone();
        ctx.request_screenshot(move |image| {
            // A poisoned slot means an earlier export panicked; this one is dropped.
            if let Ok(mut s) = slot.lock() {
                *s = Some(image);
            }
            repaint.request_repaint();
        });
    }

    /// The PNG of the view, once the screenshot asked for has arrived.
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
            Err(e) => self.state.tell(e, true),
        }
    }

    fn copy_text(&self, text: String) {
        if let Some(ctx) = &self.ctx {
            ctx.copy_text(text);
        }
    }
}
