//! The module designer as a student uses it, through `egui_kittest` on the wgpu
//! renderer: opened from the Robot panel, started from the gallery's omni module, a
//! wheel dragged with the pointer (J follows), a roller turned from the keyboard
//! (the rank and the kind change), gamma typed at 90 deg (clamped, said, nothing
//! broken), the design saved to the palette and put on the chain (its rows join J),
//! and the palette and the robot kept across a restart, a link and a file.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

mod support;

use std::collections::VecDeque;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use omnimod::app::OmnimodApp;
use omnimod::io::files::{Answer, Ask, Dialog};
use omnimod::io::memory_storage::MemoryStorage;
use omnimod::panels::designer::{TOP_VIEW, screen_point};
use omnimod_sim::glam::{DVec2, DVec3};
use omnimod_sim::{Design, RobotKind};
use support::student::{click, type_into};

/// Answers each file dialog with the next path.
#[derive(Debug)]
struct Scripted(Arc<Mutex<VecDeque<PathBuf>>>);

impl Dialog for Scripted {
    fn available(&self) -> bool {
        true
    }

    fn ask(&mut self, _ask: Ask) -> Answer {
        let next = self.0.lock().expect("the answers").pop_front();
        Box::pin(std::future::ready(next))
    }
}

/// The app from `storage` (a fresh start without it) in a 1280 x 1000 window, its
/// file dialogs answered with `answers`.
fn harness(storage: Option<MemoryStorage>, answers: Vec<PathBuf>) -> Harness<'static, OmnimodApp> {
    let dialog = Scripted(Arc::new(Mutex::new(answers.into())));
    let mut h = Harness::builder()
        .with_size([1280.0, 1000.0])
        .wgpu()
        .build_eframe(move |_cc| {
            let mut app =
                OmnimodApp::from_storage(storage.as_ref().map(|s| s as &dyn eframe::Storage), None);
            app.use_file_dialog(Box::new(dialog));
            app
        });
    h.run_steps(3);
    h
}

fn design(h: &Harness<'static, OmnimodApp>) -> Design {
    h.state().state().designer().design().clone()
}

fn rows(h: &Harness<'static, OmnimodApp>) -> Vec<DVec3> {
    let designer = h.state().state().designer();
    let analysis = designer.analysis().expect("the design has a J");
    analysis.kinematics().jacobian().rows().to_vec()
}

fn kind(h: &Harness<'static, OmnimodApp>) -> RobotKind {
    let designer = h.state().state().designer();
    designer.analysis().expect("a J").mobility().kind()
}

/// The designer open on a copy of the gallery's omni module.
fn designing_omni() -> Harness<'static, OmnimodApp> {
    let mut h = harness(None, Vec::new());
    click(&mut h, "Module designer…");
    // The window measures itself in its first frame.
    h.run_steps(2);
    assert!(
        h.query_by_label("Module designer").is_some(),
        "the window opened"
    );
    click(&mut h, "Start from omni");
    assert_eq!(design(&h).name, "my omni");
    assert!(h.query_by_label("This design: rank J = 2").is_some());
    assert!(
        h.query_by_label("A lone module of this design is underactuated")
            .is_some()
    );
    assert!(
        h.query_by_label_contains("closure: vy = 0 (no lateral slip at R)")
            .is_some()
    );
    h
}

/// Drags with the pointer from `from` to `to`, in steps as a hand does.
fn drag(h: &mut Harness<'static, OmnimodApp>, from: egui::Pos2, to: egui::Pos2) {
    h.hover_at(from);
    h.run_steps(1);
    h.drag_at(from);
    h.run_steps(1);
    for i in 1..=10 {
        h.hover_at(from + (to - from) * (i as f32 / 10.0));
        h.run_steps(1);
    }
    h.drop_at(to);
    h.run_steps(2);
}

#[test]
fn a_wheel_dragged_in_the_top_view_moves_and_j_follows() {
    let mut h = designing_omni();
    let before = design(&h);
    let j_before = rows(&h);
    let view = h.get_by_label(TOP_VIEW).rect();
    let wheel = before.wheels[0].position();
    let target = wheel + DVec2::new(40.0, -20.0);
    let from = screen_point(view, &before, wheel);
    let to = screen_point(view, &before, target);
    assert!(
        view.contains(from) && view.contains(to),
        "{view:?} {from:?} {to:?}"
    );
    drag(&mut h, from, to);
    let after = design(&h).wheels[0].position();
    assert!(
        after.distance(target) <= 1.5,
        "the wheel went to {after:?}, not {target:?}"
    );
    assert_eq!(after, after.round(), "snapped to 1 mm");
    assert_eq!(
        design(&h).wheels[1],
        before.wheels[1],
        "the other wheel stayed"
    );
    let j_after = rows(&h);
    assert_ne!(j_after[0], j_before[0], "J's first row follows the wheel");
    assert_eq!(j_after[1], j_before[1]);
    // The x field shows where the wheel went.
    let x = h.get_by_label("Wheel x (mm)").value().unwrap_or_default();
    assert_eq!(x.trim_end_matches(" mm"), format!("{}", after.x), "{x}");
    support::keep_png(&mut h, "designer_omni_dragged");
}

#[test]
fn a_third_wheels_rollers_turned_from_the_keyboard_make_it_holonomic() {
    let mut h = designing_omni();
    click(&mut h, "Add a wheel");
    assert_eq!(design(&h).wheels.len(), 3);
    assert_eq!(h.state().state().designer().selected(), 2);
    // Every omni wheel still drives along x: no strafe.
    assert!(h.query_by_label("This design: rank J = 2").is_some());
    type_into(&mut h, "Roller angle gamma (deg)", "45");
    h.key_press(egui::Key::Enter);
    h.run_steps(2);
    let gamma = design(&h).wheels[2].gamma().to_degrees();
    assert!((gamma - 45.0).abs() < 1e-9, "gamma {gamma}");
    assert!(h.query_by_label("This design: rank J = 3").is_some());
    assert_eq!(kind(&h), RobotKind::Holonomic);
    assert!(
        h.query_by_label("A lone module of this design is holonomic")
            .is_some()
    );
    let designer = h.state().state().designer();
    assert!(designer.analysis().is_ok_and(|a| a.closure().is_empty()));
    // A screen reader's decrement turns it back a degree at a time.
    for _ in 0..5 {
        h.get_by_label("Roller angle gamma (deg)")
            .decrement_accesskit();
        h.run_steps(1);
    }
    h.run_steps(1);
    let gamma = design(&h).wheels[2].gamma().to_degrees();
    assert!((gamma - 40.0).abs() < 1e-9, "gamma {gamma}");
    click(&mut h, "Wheel 2");
    click(&mut h, "Fixed");
    click(&mut h, "Wheel 1");
    click(&mut h, "Castor");
    support::keep_png(&mut h, "designer_kinds");
}

#[test]
fn gamma_typed_at_90_degrees_is_clamped_with_a_message() {
    let mut h = designing_omni();
    type_into(&mut h, "Roller angle gamma (deg)", "90");
    h.key_press(egui::Key::Enter);
    h.run_steps(2);
    let gamma = design(&h).wheels[0].gamma().to_degrees();
    assert!((gamma - 89.0).abs() < 1e-9, "gamma {gamma}");
    assert!(
        h.query_by_label_contains("gamma must lie strictly between -90 and 90 deg")
            .is_some(),
        "the designer says why"
    );
    assert!(design(&h).validate().is_ok());
    assert!(rows(&h).iter().all(|r| r.is_finite()), "J is finite");
    assert!(h.query_by_label("This design: rank J = 2").is_some());
}

#[test]
fn a_saved_design_goes_on_the_chain_and_survives_a_restart_a_link_and_a_file() {
    let dir = tempfile::tempdir().expect("a scratch folder");
    let file = dir.path().join("tri.json");
    let mut h = harness(None, vec![file.clone(), file.clone()]);
    click(&mut h, "Module designer…");
    h.run_steps(2);
    click(&mut h, "Start from omni-3");
    // A built-in name is refused, and nothing changes.
    type_into(&mut h, "Design name", "omni");
    click(&mut h, "Save to palette");
    assert!(h.state().state().saved_designs().is_empty());
    assert!(
        h.query_by_label_contains("The design was not saved: \"omni\" is a built-in design")
            .is_some()
    );
    type_into(&mut h, "Design name", "my tri");
    click(&mut h, "Save to palette");
    let tri = design(&h);
    assert_eq!(tri.name, "my tri");
    assert_eq!(
        h.state().state().saved_designs(),
        std::slice::from_ref(&tri)
    );

    // The palette offers it; on the chain its three rows join J.
    click(&mut h, "More modules: the gallery and your designs");
    assert!(
        h.query_by_label("Module my tri").is_some(),
        "its chip to drag"
    );
    let before = h
        .state()
        .state()
        .robot()
        .kinematics()
        .jacobian()
        .rows()
        .len();
    click(&mut h, "Add my tri at rear");
    let robot = h.state().state().robot();
    assert_eq!(
        robot.modules().last().map(omnimod_sim::ModuleKind::name),
        Some("my tri")
    );
    assert_eq!(robot.kinematics().jacobian().rows().len(), before + 3);
    assert_eq!(robot.mobility().kind(), RobotKind::Holonomic);
    // Its rows in the Jacobian panel (and its wheel in the Drive tab).
    assert!(h.query_all_by_label("M3 w3").count() >= 1);
    assert!(
        h.query_by_label("my tri").is_some(),
        "its chip in the chain"
    );
    let chain = robot.chain().clone();

    // A restart keeps the palette and the robot.
    let mut storage = MemoryStorage::default();
    eframe::App::save(h.state_mut(), &mut storage);
    let again = harness(Some(storage), Vec::new());
    assert_eq!(
        again.state().state().saved_designs(),
        std::slice::from_ref(&tri)
    );
    assert_eq!(again.state().state().robot().chain(), &chain);

    // A link opened in a fresh app brings the robot and puts its design in the palette.
    let link = h.state().link();
    let mut other = harness(None, Vec::new());
    other.state_mut().open_link(&link);
    other.run_steps(2);
    assert_eq!(other.state().state().robot().chain(), &chain);
    assert_eq!(
        other.state().state().saved_designs(),
        std::slice::from_ref(&tri)
    );

    // So does a file saved and opened again.
    h.get_by_label("File").click();
    h.run_steps(2);
    h.get_by_label("Save scenario…").click();
    h.run_steps(3);
    let written = std::fs::read_to_string(&file).expect("the saved file");
    assert!(written.contains("\"my tri\""), "{written}");
    let mut fresh = harness(None, vec![file]);
    fresh.get_by_label("File").click();
    fresh.run_steps(2);
    fresh.get_by_label("Open scenario…").click();
    fresh.run_steps(3);
    assert_eq!(fresh.state().state().robot().chain(), &chain);
    assert_eq!(fresh.state().state().saved_designs(), [tri]);
}

#[test]
fn the_designer_fits_a_small_window() {
    let mut h = support::harness(support::Setup {
        size: [1024.0, 600.0],
        scale: 1.45,
        ..support::Setup::default()
    });
    h.get_by_label("File").click();
    h.run_steps(2);
    h.get_by_label("Open the module designer…").click();
    h.run_steps(3);
    let screen = h.ctx.content_rect();
    let view = h.get_by_label(TOP_VIEW).rect();
    assert!(screen.contains_rect(view), "{view:?} off {screen:?}");
    // What does not fit scrolls into view, the wheel turned over the window.
    for _ in 0..40 {
        if screen.contains_rect(h.get_by_label("Save to palette").rect()) {
            break;
        }
        h.hover_at(view.center());
        h.event(egui::Event::MouseWheel {
            unit: egui::MouseWheelUnit::Point,
            delta: egui::vec2(0.0, -60.0),
            phase: egui::TouchPhase::Move,
            source: egui::MouseWheelSource::Wheel,
            modifiers: egui::Modifiers::NONE,
        });
        h.run_steps(1);
    }
    let save = h.get_by_label("Save to palette").rect();
    assert!(screen.contains_rect(save), "{save:?} off {screen:?}");
    support::keep_png(&mut h, "designer_1024x600_at_1.45");
}

#[test]
fn an_exercise_that_hides_the_rank_hides_it_in_the_designer_too() {
    let mut h = designing_omni();
    click(&mut h, "Exercises");
    type_into(&mut h, "Your name", "Ana");
    click(&mut h, "Why a lone module cannot strafe");
    h.run_steps(2);
    assert!(h.query_by_label("This design: rank J = 2").is_none());
    assert!(
        h.query_by_label("A lone module of this design is underactuated")
            .is_none()
    );
    // J's entries stay, as in the Jacobian panel.
    assert!(h.query_by_label("wheel 1").is_some());
}

/// A tap with the pointer at `at`: press and release without moving.
fn tap(h: &mut Harness<'static, OmnimodApp>, at: egui::Pos2) {
    h.hover_at(at);
    h.run_steps(1);
    h.drag_at(at);
    h.run_steps(1);
    h.drop_at(at);
    h.run_steps(2);
}

/// Where a dial's needle points at `deg` from x (up) towards y (left), `reach` points out.
fn on_dial(h: &mut Harness<'static, OmnimodApp>, name: &str, deg: f64, reach: f32) -> egui::Pos2 {
    // The dial must be in view to take the pointer: the wheel scrolls the window to it.
    let window = h.get_by_label(TOP_VIEW).rect().center();
    for _ in 0..20 {
        let dial = h.get_by_label(name).rect();
        if dial.bottom() < window.y + 300.0 {
            break;
        }
        h.hover_at(window);
        h.event(egui::Event::MouseWheel {
            unit: egui::MouseWheelUnit::Point,
            delta: egui::vec2(0.0, -60.0),
            phase: egui::TouchPhase::Move,
            source: egui::MouseWheelSource::Unknown,
            modifiers: egui::Modifiers::NONE,
        });
        h.run_steps(2);
    }
    // egui scrolls smoothly: wait until the dial stands still.
    let mut last = h.get_by_label(name).rect();
    for _ in 0..60 {
        h.run_steps(1);
        let now = h.get_by_label(name).rect();
        if now == last {
            break;
        }
        last = now;
    }
    let c = last.center();
    let (s, co) = deg.to_radians().sin_cos();
    c + egui::vec2(-s as f32, -co as f32) * reach
}

#[test]
fn the_rollers_turned_on_the_dial_make_a_third_omni_wheel_holonomic() {
    let mut h = designing_omni();
    click(&mut h, "Add a wheel");
    assert!(h.query_by_label("This design: rank J = 2").is_some());
    let third = design(&h).wheels[2];
    // The gamma dial turns with the wheel: its 0 lies along the wheel's plane.
    let plane = third.beta().to_degrees() + 90.0;
    let at = on_dial(&mut h, "Roller angle gamma dial", plane + 45.0, 15.0);
    tap(&mut h, at);
    let gamma = design(&h).wheels[2].gamma().to_degrees();
    assert!((gamma - 45.0).abs() < 1.5, "gamma {gamma}");
    assert!(h.query_by_label("This design: rank J = 3").is_some());
    assert_eq!(kind(&h), RobotKind::Holonomic);
    // Dragged round to the other side of the wheel's plane: the rollers lean the other way.
    let from = on_dial(&mut h, "Roller angle gamma dial", plane + 45.0, 15.0);
    let to = on_dial(&mut h, "Roller angle gamma dial", plane - 30.0, 15.0);
    drag(&mut h, from, to);
    let gamma = design(&h).wheels[2].gamma().to_degrees();
    assert!((gamma + 30.0).abs() < 1.5, "gamma {gamma}");
    // Pointing behind the wheel is the same roller line, not a roller across it.
    let behind = on_dial(
        &mut h,
        "Roller angle gamma dial",
        plane + 180.0 + 20.0,
        15.0,
    );
    tap(&mut h, behind);
    let gamma = design(&h).wheels[2].gamma().to_degrees();
    assert!((gamma - 20.0).abs() < 1.5, "gamma {gamma}");
    // The wheel angle's dial points along the wheel's plane: to the left is beta = 0.
    let left = on_dial(&mut h, "Wheel angle beta dial", 90.0, 15.0);
    tap(&mut h, left);
    let beta = design(&h).wheels[2].beta().to_degrees();
    assert!(beta.abs() < 1.5, "beta {beta}");
    let number = h
        .get_by_label("Wheel angle beta (deg)")
        .value()
        .unwrap_or_default();
    assert!(
        number.starts_with('0') || number.starts_with("-0"),
        "{number}"
    );
}
