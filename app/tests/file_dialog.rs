//! The app's file flow with the platform's dialog answered by the test: a scenario
//! opened, saved, a cancelled dialog, a bad file; and the path field that stands in
//! where the desktop has no dialog service.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

use std::collections::VecDeque;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use omnimod::app::OmnimodApp;
use omnimod::io::files::{Answer, Ask, Dialog};
use omnimod::io::saved::Restored;
use omnimod::state::chain_model::ChainModel;
use omnimod::state::world::World;
use omnimod_sim::{ModuleType, PAPER_SEGMENT_S, Pose, Preset, Scenario};

/// Answers each dialog with the next path (`None`: the user cancelled).
#[derive(Debug)]
struct Scripted {
    available: bool,
    answers: Arc<Mutex<VecDeque<Option<PathBuf>>>>,
}

impl Dialog for Scripted {
    fn available(&self) -> bool {
        self.available
    }

    fn ask(&mut self, _ask: Ask) -> Answer {
        let answer = self
            .answers
            .lock()
            .expect("the answers")
            .pop_front()
            .expect("a scripted answer for every dialog");
        Box::pin(std::future::ready(answer))
    }
}

fn harness(available: bool, answers: Vec<Option<PathBuf>>) -> Harness<'static, OmnimodApp> {
    let robot = ChainModel::new(vec![ModuleType::I]).expect("a chain");
    let restored = Restored {
        world: World::new(robot, Pose::ORIGIN),
        ..Restored::default()
    };
    let dialog = Scripted {
        available,
        answers: Arc::new(Mutex::new(answers.into())),
    };
    let mut harness = Harness::builder()
        .with_size([1280.0, 800.0])
        .wgpu()
        .build_eframe(move |_cc| {
            let mut app = OmnimodApp::from_restored(restored, None);
            app.use_file_dialog(Box::new(dialog));
            app
        });
    harness.run_steps(3);
    harness
}

fn menu(h: &mut Harness<'static, OmnimodApp>, item: &str) {
    h.get_by_label("File").click();
    h.run_steps(2);
    h.get_by_label(item).click();
    h.run_steps(3);
}

fn notice(h: &Harness<'static, OmnimodApp>) -> (String, bool) {
    let notice = h.state().state().notice().expect("a notice");
    (notice.text.clone(), notice.error)
}

#[test]
fn a_scenario_is_opened_saved_a_cancel_changes_nothing_and_a_bad_file_is_named() {
    let dir = tempfile::tempdir().expect("a scratch folder");
    let paper_3 = Scenario::preset(Preset::Paper3, PAPER_SEGMENT_S);
    let lesson = dir.path().join("lesson.json");
    std::fs::write(&lesson, paper_3.to_json()).expect("write");
    let bad = dir.path().join("bad.json");
    std::fs::write(&bad, r#"{"version": 2, "chain": ["I", "III"]}"#).expect("write");
    let saved = dir.path().join("saved.json");
    let mut h = harness(
        true,
        vec![Some(lesson), Some(saved.clone()), None, Some(bad)],
    );

    menu(&mut h, "Open scenario…");
    assert_eq!(
        notice(&h),
        (
            "Opened lesson.json; it replaced your lone module.".to_owned(),
            false
        )
    );
    assert_eq!(
        h.state().state().world().selected().robot.modules(),
        [ModuleType::I, ModuleType::I, ModuleType::II]
    );
    assert_eq!(h.state().state().scenario().routine, paper_3.routine);

    menu(&mut h, "Save scenario…");
    assert_eq!(notice(&h), ("Saved saved.json.".to_owned(), false));
    let written = std::fs::read_to_string(&saved).expect("the saved file");
    assert_eq!(
        Scenario::from_json(&written).expect("a scenario"),
        h.state().state().scenario()
    );

    let before = h.state().state().scenario();
    menu(&mut h, "Open scenario…");
    assert_eq!(
        h.state().state().scenario(),
        before,
        "a cancel changes nothing"
    );
    // The save's message went with the next action, and a cancel says nothing.
    assert_eq!(h.state().state().notice(), None);

    menu(&mut h, "Open scenario…");
    let (text, error) = notice(&h);
    assert!(error && text.starts_with("bad.json: "), "{text}");
    assert!(text.ends_with("nothing was loaded"), "{text}");
    assert_eq!(h.state().state().scenario(), before, "nothing was lost");
    assert_eq!(std::fs::read_dir(dir.path()).expect("list").count(), 3);
}

#[test]
fn with_no_dialog_service_the_app_offers_a_path_field() {
    let dir = tempfile::tempdir().expect("a scratch folder");
    let lesson = dir.path().join("lesson.json");
    let paper_2 = Scenario::preset(Preset::Paper2, PAPER_SEGMENT_S);
    std::fs::write(&lesson, paper_2.to_json()).expect("write");
    let mut h = harness(false, Vec::new());

    menu(&mut h, "Open scenario…");
    assert!(
        h.query_by_label_contains("No file dialog on this desktop: type a path")
            .is_some()
    );
    h.get_by_role(Role::TextInput)
        .set_text_value_accesskit(&lesson.display().to_string());
    h.run_steps(1);
    h.get_by_label("Open").click();
    h.run_steps(3);
    assert_eq!(
        notice(&h),
        (
            "Opened lesson.json; it replaced your lone module.".to_owned(),
            false
        )
    );
    assert_eq!(h.state().state().scenario().routine, paper_2.routine);

    // The run as CSV, to a typed name: the extension is added.
    menu(&mut h, "Export run as CSV…");
    let run = dir.path().join("run");
    h.get_by_role(Role::TextInput)
        .set_text_value_accesskit(&run.display().to_string());
    h.run_steps(1);
    h.get_by_label("Save").click();
    h.run_steps(3);
    assert_eq!(notice(&h), ("Saved run.csv.".to_owned(), false));
    let csv = std::fs::read_to_string(dir.path().join("run.csv")).expect("the CSV");
    assert!(csv.starts_with("t_s,x_mm,y_mm,"), "{csv}");

    // Cancelling closes the field and changes nothing.
    menu(&mut h, "Save scenario…");
    assert!(
        h.query_by_label("Cancel").is_some(),
        "the path field opened"
    );
    h.get_by_label("Cancel").click();
    h.run_steps(2);
    assert!(h.query_by_label("Cancel").is_none(), "cancelling closes it");
    assert_eq!(std::fs::read_dir(dir.path()).expect("list").count(), 2);
}
