//! The app as a student uses it, driven through `egui_kittest` on the wgpu renderer:
//! building a chain of two, switching between twist, wheel and routine modes, and
//! the Jacobian panel following the chain.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

use egui_kittest::kittest::Queryable as _;
use egui_kittest::{Harness, SnapshotOptions};
use omnimod::app::OmnimodApp;
use omnimod::io::saved::Restored;
use omnimod::state::chain_model::ChainModel;
use omnimod::state::world::World;
use omnimod_sim::{ModuleType, Pose};

fn harness(modules: Vec<ModuleType>) -> Harness<'static, OmnimodApp> {
    // egui_kittest's own default frame length.
    harness_stepping(modules, 0.25)
}

/// A harness whose frames last `dt` seconds.
fn harness_stepping(modules: Vec<ModuleType>, dt: f32) -> Harness<'static, OmnimodApp> {
    let robot = ChainModel::new(modules).expect("a chain");
    let restored = Restored {
        world: World::new(robot, Pose::ORIGIN),
        ..Restored::default()
    };
    let mut harness = Harness::builder()
        .with_size([1280.0, 800.0])
        .with_step_dt(dt)
        .wgpu()
        .build_eframe(move |_cc| OmnimodApp::from_restored(restored, None));
    harness.run_steps(3);
    harness
}

#[test]
fn adding_a_second_module_makes_the_chain_holonomic() {
    let mut h = harness(vec![ModuleType::I]);
    assert!(
        h.query_by_label("rank J = 2").is_some(),
        "a lone module has rank 2"
    );
    assert!(
        h.query_by_label_contains("a lone module cannot strafe")
            .is_some()
    );
    h.get_by_label("Add II at rear").click();
    h.run_steps(3);
    assert!(
        h.query_by_label("rank J = 3").is_some(),
        "I + II has rank 3"
    );
    assert!(
        h.query_by_label_contains("holonomic: this chain can move in any direction")
            .is_some()
    );
    assert_eq!(
        h.state().state().world().selected().robot.modules(),
        [ModuleType::I, ModuleType::II]
    );
    h.snapshot_options(
        "ui_chain_of_two",
        &SnapshotOptions::new()
            .threshold(1.5)
            .max_failed_pixels(3000),
    );
}

#[test]
fn switching_between_twist_wheels_and_routine() {
    let mut h = harness(vec![ModuleType::I, ModuleType::II]);
    assert!(
        h.query_by_label("Body twist in the robot frame (x forward, y left):")
            .is_some()
    );
    h.get_by_label("Wheels").click();
    h.run_steps(3);
    assert!(
        h.query_by_label_contains("Wheel speeds (rad/s; positive drives")
            .is_some()
    );
    assert!(
        h.query_by_label_contains("The body's twist (least-squares fit")
            .is_some()
    );
    h.get_by_label("Routine").click();
    h.run_steps(3);
    assert!(h.query_by_label("Play").is_some());
    h.get_by_label("paper-4").click();
    h.run_steps(3);
    assert_eq!(
        h.state().state().world().selected().robot.modules().len(),
        4
    );
    assert!(h.query_by_label_contains("t = 0.00 s of 20.00 s").is_some());
    h.snapshot_options(
        "ui_routine_paper_4",
        &SnapshotOptions::new()
            .threshold(1.5)
            .max_failed_pixels(3000),
    );
}

#[test]
fn a_lone_module_put_on_the_floor_is_refused_from_afar_then_auto_docked() {
    // Frames of 0.1 s (the app's longest) so that the manoeuvre takes few frames.
    let mut h = harness_stepping(vec![ModuleType::I], 0.1);
    h.get_by_label("Lone II").click();
    h.run_steps(3);
    assert_eq!(h.state().state().bodies().len(), 2);
    // Beside the other robot it is far outside capture: refused, naming the measure.
    h.get_by_label("in front of robot 1").click();
    h.run_steps(3);
    assert_eq!(h.state().state().bodies().len(), 2);
    let notice = h.state().state().notice().expect("a notice").clone();
    assert!(
        notice.error && notice.text.contains("at most"),
        "{notice:?}"
    );
    // Auto-dock drives it round behind robot 1, into capture, and the latch locks.
    h.get_by_label("Auto-dock behind robot 1").click();
    for _ in 0..60 {
        h.run_steps(10);
        if h.state().state().bodies().len() == 1 {
            break;
        }
    }
    assert_eq!(
        h.state().state().bodies().len(),
        1,
        "{:?}",
        h.state().state().notice()
    );
    assert_eq!(
        h.state().state().world().selected().robot.modules(),
        [ModuleType::I, ModuleType::II]
    );
    // The panels were drawn before the step that docked: one more frame shows the pair.
    h.run_steps(1);
    assert!(h.query_by_label("Kind: holonomic").is_some());
}

#[test]
fn a_routine_plays_pauses_steps_and_resets() {
    let mut h = harness(vec![ModuleType::I, ModuleType::II]);
    h.get_by_label("Routine").click();
    h.run_steps(2);
    h.get_by_label("paper-2").click();
    h.run_steps(2);
    h.get_by_label("Play").click();
    h.run_steps(30);
    let moved = h.state().state().world().selected().track.pose();
    assert!(
        moved.position().length() > 1.0,
        "playing moved the robot: {moved:?}"
    );
    h.get_by_label("Pause").click();
    h.run_steps(2);
    let paused = h.state().state().world().selected().track.pose();
    h.run_steps(10);
    assert_eq!(
        h.state().state().world().selected().track.pose(),
        paused,
        "paused means still"
    );
    h.get_by_label("Step").click();
    h.run_steps(2);
    assert_ne!(
        h.state().state().world().selected().track.pose(),
        paused,
        "a step moves it"
    );
    h.get_by_label("Reset").click();
    h.run_steps(2);
    assert_eq!(
        h.state().state().world().selected().track.pose(),
        Pose::ORIGIN
    );
}

#[test]
fn holding_w_drives_forward_and_letting_go_stops() {
    let mut h = harness(vec![ModuleType::I, ModuleType::II]);
    h.get_by_label("Stop").click();
    h.run_steps(2);
    let start = h.state().state().world().selected().track.pose();
    h.key_down(egui::Key::W);
    h.run_steps(20);
    h.key_up(egui::Key::W);
    h.run_steps(2);
    let after = h.state().state().world().selected().track.pose();
    assert!(
        after.x - start.x > 5.0,
        "W drove forward: {start:?} -> {after:?}"
    );
    h.run_steps(10);
    assert_eq!(
        h.state().state().world().selected().track.pose(),
        after,
        "letting go stops"
    );
}

#[test]
fn a_shared_link_opens_the_same_robot_and_routine() {
    let mut h = harness(vec![ModuleType::II, ModuleType::I, ModuleType::I]);
    h.get_by_label("Routine").click();
    h.run_steps(2);
    let link = h.state().link();
    let mut other = harness(vec![ModuleType::I]);
    other
        .state_mut()
        .open_link(&format!("https://example.org/omnimod/{link}"));
    other.run_steps(2);
    assert_eq!(
        other.state().state().world().selected().robot.modules(),
        [ModuleType::II, ModuleType::I, ModuleType::I]
    );
    assert_eq!(
        other.state().state().scenario().routine,
        h.state().state().scenario().routine
    );
    // A damaged link says so and changes nothing.
    other.state_mut().open_link("#scenario=%%%not-base64");
    other.run_steps(2);
    assert_eq!(
        other
            .state()
            .state()
            .world()
            .selected()
            .robot
            .modules()
            .len(),
        3
    );
    assert!(
        other.state().state().notice().is_some_and(|n| n.error),
        "a message about the link"
    );
}

#[test]
fn dragging_a_palette_module_onto_the_rear_connector_docks_it() {
    let mut h = harness(vec![ModuleType::I]);
    let from = h.get_by_label("Module II").rect().center();
    let to = h.get_by_label("drop at rear").rect().center();
    h.hover_at(from);
    h.run_steps(1);
    h.drag_at(from);
    h.run_steps(1);
    // Move in steps, as a hand does, so egui sees a drag and not a click.
    for i in 1..=10 {
        let t = i as f32 / 10.0;
        h.hover_at(from + (to - from) * t);
        h.run_steps(1);
    }
    h.drop_at(to);
    h.run_steps(3);
    assert_eq!(
        h.state().state().world().selected().robot.modules(),
        [ModuleType::I, ModuleType::II]
    );
    assert!(h.query_by_label("rank J = 3").is_some());
}

#[test]
fn comparing_the_models_shows_both_paths_and_the_papers_rmse() {
    let mut h = harness(vec![ModuleType::I, ModuleType::II]);
    h.get_by_label("Routine").click();
    h.run_steps(2);
    h.get_by_label("paper-2").click();
    h.run_steps(2);
    h.get_by_label("Compare with the kinematic model").click();
    // The click's command applies at the end of its frame; the window sizes itself over the next ones.
    h.run_steps(4);
    // The comparison runs a slice of steps per frame until the routine is done.
    for _ in 0..2000 {
        if h.state().state().comparing().is_none() {
            break;
        }
        h.run_steps(1);
    }
    h.run_steps(2);
    let rmse = h.state().state().comparison().expect("a comparison").rmse;
    assert!(rmse.y > 5.0 && rmse.y < 150.0, "{rmse:?}");
    assert!(h.query_by_label("Kinematic vs contact model").is_some());
    assert!(
        h.query_by_label("the paper (multibody vs analytical)")
            .is_some()
    );
    // The paper's two-module y RMSE beside ours.
    assert!(h.query_by_label("24.79").is_some());
    h.snapshot_options(
        "ui_compare_paper_2",
        &SnapshotOptions::new()
            .threshold(1.5)
            .max_failed_pixels(3000),
    );
}

#[test]
fn the_contact_model_drives_the_robot_physically() {
    let mut h = harness(vec![ModuleType::I, ModuleType::II]);
    h.get_by_label("Physics: model and parameters").click();
    h.run_steps(2);
    h.get_by_label("Contact").click();
    h.run_steps(2);
    assert_eq!(
        h.state().state().world().model(),
        omnimod_sim::Model::Contact
    );
    h.get_by_label("Stop").click();
    h.run_steps(2);
    h.key_down(egui::Key::W);
    h.run_steps(12);
    h.key_up(egui::Key::W);
    let moved = h.state().state().world().selected().track.pose();
    assert!(moved.x > 10.0, "W drove it forward: {moved:?}");
    // Let go and it coasts to a stop within a few frames, as a body with inertia.
    h.run_steps(12);
    let stopped = h.state().state().world().selected().track.pose();
    h.run_steps(4);
    let later = h.state().state().world().selected().track.pose();
    assert!(
        (later.x - stopped.x).abs() < 0.5,
        "{stopped:?} then {later:?}"
    );
}

#[test]
fn a_chain_change_in_the_drive_tab_showed_a_false_wheel_count_error() {
    let mut h = harness(vec![ModuleType::I, ModuleType::II]);
    for button in ["Add II at rear", "Lone II", "Remove", "Add I at front"] {
        h.get_by_label(button).click();
        h.run_steps(3);
        assert_eq!(
            h.state().state().notice(),
            None,
            "after {button}: the drive's wheel speeds follow the chain"
        );
    }
}
