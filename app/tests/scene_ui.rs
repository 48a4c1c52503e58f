//! The 3D scene as a student uses it, through `egui_kittest`: the picked exercise's
//! target in the scene's snapshot, and the mouse wheel zooming in even steps.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use omnimod::app::OmnimodApp;
use omnimod::panels::scene_view::SceneView;
use omnimod_scene::{Camera, SceneSnapshot};
use omnimod_sim::glam::DVec2;

fn app() -> Harness<'static, OmnimodApp> {
    let mut harness = Harness::builder()
        .with_size([1280.0, 1000.0])
        .wgpu()
        .build_eframe(move |_cc| OmnimodApp::from_storage(None, None));
    harness.run_steps(3);
    harness
}

fn click(h: &mut Harness<'static, OmnimodApp>, label: &str) {
    h.get_by_label(label).click_accesskit();
    h.run_steps(2);
}

#[test]
fn the_exercises_target_was_not_drawn_in_the_scene() {
    let mut h = app();
    assert!(h.state().state().snapshot().goal.is_none());
    click(&mut h, "Exercises");
    click(&mut h, "Drive a lone module");
    // Picked: the target shows before Start, so the student sees where to go.
    let goal = h.state().state().snapshot().goal.expect("the target");
    assert!((goal.ghost.pose.position() - DVec2::new(400.0, 0.0)).length() < 1e-9);
    assert!((goal.ghost.pose.theta - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
    assert_eq!(goal.ghost.modules.len(), 1);
    assert_eq!(goal.position, Some(20.0));
    assert!(
        goal.heading
            .is_some_and(|h| (h - 5f64.to_radians()).abs() < 1e-12)
    );
    // A question has no pose: no target.
    click(&mut h, "Why a lone module cannot strafe");
    assert!(h.state().state().snapshot().goal.is_none());
    // Named, the student sees their own variant's target; started, it stays while
    // they drive there from the Drive tab.
    click(&mut h, "Drive a lone module");
    h.get_by_label("Your name").focus();
    h.run_steps(1);
    h.get_by_label("Your name").type_text("Ana");
    h.run_steps(2);
    click(&mut h, "Start");
    click(&mut h, "Drive");
    let theirs = omnimod_sim::exercise::builtin("lone-drive")
        .and_then(|e| e.for_student("Ana").ok())
        .expect("Ana's variant");
    let omnimod_sim::exercise::Goal::Reach(reach) = &theirs.goal else {
        panic!("a driving goal")
    };
    let goal = h.state().state().snapshot().goal.expect("the target");
    assert!((goal.ghost.pose.position() - reach.pose.position()).length() < 1e-9);
    // Another scene on the floor leaves the exercise, and its target goes.
    click(&mut h, "Routine");
    click(&mut h, "paper-4");
    assert!(!h.state().state().exercises().is_active());
    assert!(h.state().state().snapshot().goal.is_none());
}

/// Distances of a 16:9 orbit view framing a classroom's 6 m x 4 m floor, and one module.
fn floor_and_module() -> (f64, f64) {
    let aspect = 16.0 / 9.0;
    let mut floor = Camera::default();
    floor.frame(
        DVec2::new(-3000.0, -2000.0),
        DVec2::new(3000.0, 2000.0),
        aspect,
    );
    let mut module = Camera::default();
    module.frame(DVec2::new(-90.0, -90.0), DVec2::new(90.0, 90.0), aspect);
    (floor.distance, module.distance)
}

/// Wheel notches from the whole floor to one module, each `event` a notch.
fn notches(event: &egui::Event) -> usize {
    let (floor, module) = floor_and_module();
    let mut view = SceneView::default();
    view.camera.distance = floor;
    let snapshot = SceneSnapshot::default();
    let mut h = Harness::builder().with_size([800.0, 450.0]).build_ui_state(
        move |ui, view: &mut SceneView| view.show(ui, None, &snapshot, DVec2::ZERO),
        view,
    );
    h.event(egui::Event::PointerMoved(egui::pos2(400.0, 225.0)));
    h.run_steps(2);
    let mut n = 0;
    while h.state().camera.distance > module && n < 100 {
        h.event(event.clone());
        // Long enough for a smoothed scroll to have arrived in full.
        h.run_steps(30);
        n += 1;
    }
    n
}

#[test]
fn zoom_went_from_the_whole_floor_to_one_module_in_five_wheel_clicks() {
    let wheel = |unit, dy| egui::Event::MouseWheel {
        unit,
        delta: egui::vec2(0.0, dy),
        modifiers: egui::Modifiers::NONE,
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Unknown,
    };
    // A browser's notch (Chrome: 100 px, 120 at a 1.2 zoom), and the desktop's (one line).
    for event in [
        wheel(egui::MouseWheelUnit::Point, 100.0),
        wheel(egui::MouseWheelUnit::Point, 120.0),
        wheel(egui::MouseWheelUnit::Line, 1.0),
    ] {
        let n = notches(&event);
        assert!((15..=25).contains(&n), "{n} notches of {event:?}");
    }
}
