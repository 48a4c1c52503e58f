//! The desktop flow with the platform's dialog replaced by a scripted one.
#![allow(clippy::unwrap_used)]

use std::collections::VecDeque;
use std::fs;
use std::pin::Pin;
use std::sync::Mutex;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use omnimod_sim::limits;

use super::*;
use crate::io::files::Answer;
use crate::io::files::disk::TempFolder;

/// Answers each ask with the next scripted path (`None`: the user cancelled).
#[derive(Debug, Default)]
struct Scripted {
    available: bool,
    answers: VecDeque<Option<PathBuf>>,
    asked: Arc<Mutex<Vec<Ask>>>,
}

impl Dialog for Scripted {
    fn available(&self) -> bool {
        self.available
    }

    fn ask(&mut self, ask: Ask) -> Answer {
        self.asked.lock().unwrap().push(ask);
        Box::pin(std::future::ready(self.answers.pop_front().flatten()))
    }
}

fn scripted(answers: Vec<Option<PathBuf>>) -> (Desktop, Arc<Mutex<Vec<Ask>>>) {
    let dialog = Scripted {
        available: true,
        answers: answers.into(),
        ..Scripted::default()
    };
    let asked = Arc::clone(&dialog.asked);
    (Desktop::new(Box::new(dialog)), asked)
}

fn frame(desktop: &mut Desktop, ctx: &egui::Context) -> Option<FileEvent> {
    let mut event = None;
    ctx.run_pass(egui::RawInput::default(), |ctx| event = desktop.show(ctx))
        .drop_without_applying_deltas();
    event
}

#[test]
fn opening_reads_the_chosen_file_and_the_next_dialog_starts_beside_it() {
    let dir = TempFolder::new("open");
    let file = dir.file("lesson.json", b"{\"version\": 2}");
    let (mut desktop, asked) = scripted(vec![Some(file.clone()), None]);
    let ctx = egui::Context::default();
    desktop.open("Open a scenario", ".json");
    assert!(desktop.is_open());
    assert_eq!(
        frame(&mut desktop, &ctx),
        Some(FileEvent::Opened {
            name: "lesson.json".to_owned(),
            text: "{\"version\": 2}".to_owned()
        })
    );
    assert!(!desktop.is_open());
    desktop.save("omnimod-run.csv", b"t_s\n".to_vec(), "text/csv");
    assert_eq!(frame(&mut desktop, &ctx), None, "cancelled");
    let asked = asked.lock().unwrap();
    assert_eq!(
        asked[0],
        Ask {
            kind: AskKind::Open,
            title: "Open a scenario".to_owned(),
            extension: "json".to_owned(),
            file_name: String::new(),
            folder: None,
        }
    );
    assert_eq!(asked[1].kind, AskKind::Save);
    assert_eq!(asked[1].file_name, "omnimod-run.csv");
    assert_eq!(asked[1].extension, "csv");
    assert_eq!(asked[1].folder.as_deref(), Some(dir.0.as_path()));
}

#[test]
fn saving_writes_the_file_whole_and_a_cancel_writes_nothing() {
    let dir = TempFolder::new("save");
    let path = dir.0.join("mine.json");
    let (mut desktop, _) = scripted(vec![Some(path.clone()), None]);
    let ctx = egui::Context::default();
    desktop.save("omnimod-scenario.json", b"{}".to_vec(), "application/json");
    assert_eq!(
        frame(&mut desktop, &ctx),
        Some(FileEvent::Saved {
            name: "mine.json".to_owned()
        })
    );
    assert_eq!(fs::read(&path).unwrap(), b"{}");
    desktop.save(
        "omnimod-scenario.json",
        b"changed".to_vec(),
        "application/json",
    );
    assert_eq!(frame(&mut desktop, &ctx), None);
    assert_eq!(fs::read(&path).unwrap(), b"{}");
    assert_eq!(fs::read_dir(&dir.0).unwrap().count(), 1);
    assert!(!desktop.is_open());
}

#[test]
fn bad_files_give_a_message_naming_them() {
    let dir = TempFolder::new("bad");
    let big = dir.file("big.json", &vec![b' '; limits::FILE_BYTES + 1]);
    let binary = dir.file("binary.json", &[0xff, 0xfe]);
    let (mut desktop, _) = scripted(vec![
        Some(big),
        Some(binary),
        Some(dir.0.join("gone.json")),
        Some(dir.0.join("nowhere").join("out.json")),
    ]);
    let ctx = egui::Context::default();
    for expected in ["big.json", "binary.json", "gone.json"] {
        desktop.open("Open", "json");
        let Some(FileEvent::Failed(message)) = frame(&mut desktop, &ctx) else {
            panic!("{expected} was not refused");
        };
        assert!(message.contains(expected), "{message}");
        assert!(!message.contains('\n'), "{message}");
    }
    desktop.save("out.json", b"x".to_vec(), "application/json");
    let Some(FileEvent::Failed(message)) = frame(&mut desktop, &ctx) else {
        panic!("a save into a missing folder succeeded");
    };
    assert!(message.starts_with("cannot save out.json"), "{message}");
}

/// An answer the test gives when it likes, as a user who takes their time.
#[derive(Debug, Default)]
struct Later {
    answer: Mutex<Option<Option<PathBuf>>>,
    waker: Mutex<Option<Waker>>,
}

struct Waiting(Arc<Later>);

impl Future for Waiting {
    type Output = Option<PathBuf>;

    fn poll(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<Self::Output> {
        if let Some(answer) = self.0.answer.lock().unwrap().take() {
            return Poll::Ready(answer);
        }
        *self.0.waker.lock().unwrap() = Some(cx.waker().clone());
        Poll::Pending
    }
}

#[derive(Debug)]
struct Slow(Arc<Later>);

impl Dialog for Slow {
    fn available(&self) -> bool {
        true
    }

    fn ask(&mut self, _ask: Ask) -> Answer {
        Box::pin(Waiting(Arc::clone(&self.0)))
    }
}

#[test]
fn frames_go_on_while_the_dialog_is_open_and_its_answer_wakes_the_app() {
    let dir = TempFolder::new("slow");
    let file = dir.file("a.json", b"{}");
    let later = Arc::new(Later::default());
    let mut desktop = Desktop::new(Box::new(Slow(Arc::clone(&later))));
    let ctx = egui::Context::default();
    desktop.open("Open", "json");
    for _ in 0..5 {
        assert_eq!(frame(&mut desktop, &ctx), None);
        assert!(desktop.is_open());
    }
    assert!(!ctx.has_requested_repaint(), "waiting costs no frames");
    *later.answer.lock().unwrap() = Some(Some(file));
    later.waker.lock().unwrap().take().unwrap().wake();
    assert!(ctx.has_requested_repaint(), "the answer wakes the app");
    assert!(matches!(
        frame(&mut desktop, &ctx),
        Some(FileEvent::Opened { name, .. }) if name == "a.json"
    ));
}

/// The desktop as the app shows it, with no dialog service, driven by typing and clicks.
fn without_dialog(folder: &Path) -> Harness<'static, (Desktop, Vec<FileEvent>)> {
    let mut desktop = Desktop::new(Box::new(Scripted::default()));
    desktop.last_folder = Some(folder.to_path_buf());
    Harness::builder().with_size([800.0, 600.0]).build_ui_state(
        |ui, (desktop, events): &mut (Desktop, Vec<FileEvent>)| {
            events.extend(desktop.show(ui.ctx()));
        },
        (desktop, Vec::new()),
    )
}

#[test]
fn with_no_dialog_service_a_path_field_opens_the_file() {
    let dir = TempFolder::new("typed-open");
    dir.file("lesson.json", b"{\"version\": 2}");
    let mut h = without_dialog(&dir.0);
    h.state_mut().0.open("Open a scenario", "json");
    h.run_steps(2);
    assert!(
        h.query_by_label_contains("No file dialog on this desktop: type a path")
            .is_some()
    );
    let field = h.get_by_role(egui::accesskit::Role::TextInput);
    assert_eq!(
        field.value().as_deref(),
        Some(format!("{}{}", dir.0.display(), std::path::MAIN_SEPARATOR).as_str())
    );
    field.set_text_value_accesskit(&dir.0.join("lesson.json").display().to_string());
    h.run_steps(1);
    h.get_by_label("Open").click();
    h.run_steps(2);
    let (desktop, events) = h.state();
    assert!(!desktop.is_open());
    assert_eq!(
        events,
        &[FileEvent::Opened {
            name: "lesson.json".to_owned(),
            text: "{\"version\": 2}".to_owned()
        }]
    );
}

#[test]
fn with_no_dialog_service_a_save_adds_the_extension_and_asks_before_replacing() {
    let dir = TempFolder::new("typed-save");
    let mut h = without_dialog(&dir.0);
    h.state_mut()
        .0
        .save("run.json", b"one".to_vec(), "application/json");
    h.run_steps(2);
    h.get_by_label("Save").click();
    h.run_steps(2);
    assert_eq!(fs::read(dir.0.join("run.json")).unwrap(), b"one");

    h.state_mut()
        .0
        .save("run.json", b"two".to_vec(), "application/json");
    h.run_steps(2);
    h.get_by_label("Save").click();
    h.run_steps(2);
    assert!(h.query_by_label_contains("already exists").is_some());
    assert_eq!(fs::read(dir.0.join("run.json")).unwrap(), b"one");
    h.get_by_label("Replace").click();
    h.run_steps(2);
    assert_eq!(fs::read(dir.0.join("run.json")).unwrap(), b"two");

    h.state_mut().0.open("Open a scenario", "json");
    h.run_steps(2);
    h.get_by_label("Cancel").click();
    h.run_steps(2);
    let (desktop, events) = h.state();
    assert!(!desktop.is_open());
    let names: Vec<&FileEvent> = events.iter().collect();
    assert_eq!(names.len(), 2, "a cancel is no event: {events:?}");
}

#[test]
fn a_typed_folder_or_nothing_is_a_problem_not_an_event() {
    let dir = TempFolder::new("typed-folder");
    let mut h = without_dialog(&dir.0);
    h.state_mut().0.open("Open a scenario", "json");
    h.run_steps(2);
    h.get_by_label("Open").click();
    h.run_steps(2);
    assert!(h.query_by_label_contains("is a folder").is_some());
    assert!(h.state().0.is_open() && h.state().1.is_empty());
}

/// Picks every one of its paths at once, as the platform's multi-file dialog does.
#[derive(Debug)]
struct Many(Vec<PathBuf>);

impl Dialog for Many {
    fn available(&self) -> bool {
        true
    }

    fn ask(&mut self, _ask: Ask) -> Answer {
        Box::pin(std::future::ready(self.0.first().cloned()))
    }

    fn ask_many(&mut self, _ask: Ask) -> Answers {
        Box::pin(std::future::ready(self.0.clone()))
    }
}

#[test]
fn opening_many_reads_each_file_and_names_those_that_cannot_be_read() {
    let dir = TempFolder::new("many");
    let a = dir.file("a.json", b"{}");
    let bad = dir.file("bad.json", &[0xff, 0xfe]);
    let paths = vec![a, bad, dir.0.join("gone.json")];
    let mut desktop = Desktop::new(Box::new(Many(paths)));
    let ctx = egui::Context::default();
    desktop.open_many("Open hand-ins", "json");
    let Some(FileEvent::OpenedMany(files)) = frame(&mut desktop, &ctx) else {
        panic!("no files came back");
    };
    assert_eq!(files.len(), 3);
    assert_eq!(
        files[0],
        OpenedFile {
            name: "a.json".to_owned(),
            text: Ok("{}".to_owned())
        }
    );
    assert!(
        files[1]
            .text
            .as_ref()
            .is_err_and(|e| e.contains("bad.json"))
    );
    assert!(
        files[2]
            .text
            .as_ref()
            .is_err_and(|e| e.contains("gone.json"))
    );
    // None picked is a cancel: no event.
    let mut desktop = Desktop::new(Box::new(Many(Vec::new())));
    desktop.open_many("Open hand-ins", "json");
    assert_eq!(frame(&mut desktop, &ctx), None);
    assert!(!desktop.is_open());
}
