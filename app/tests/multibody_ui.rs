//! The multibody model as a student picks it: the paper's four routines, each opened
//! from the Routine tab, the model switched to Multibody in the physics panel, and
//! played for 1.5 s. The robot moves, the battery energy used grows and is shown, and
//! the run's CSV carries it. Driven through `egui_kittest` on the wgpu renderer.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use omnimod::app::OmnimodApp;
use omnimod::io::saved::Restored;
use omnimod::state::chain_model::ChainModel;
use omnimod::state::world::World;
use omnimod_sim::{Model, ModuleType, Pose, Preset};

/// Each frame lasts this long (s): 15 frames are 1.5 s of the routine.
const FRAME_S: f32 = 0.1;

fn harness() -> Harness<'static, OmnimodApp> {
    let robot = ChainModel::new(vec![ModuleType::I]).expect("a chain");
    let restored = Restored {
        world: World::new(robot, Pose::ORIGIN),
        ..Restored::default()
    };
    let mut harness = Harness::builder()
        .with_size([1280.0, 800.0])
        .with_step_dt(FRAME_S)
        .wgpu()
        .build_eframe(move |_cc| OmnimodApp::from_restored(restored, None));
    harness.run_steps(3);
    harness
}

/// Keeps the window under `target/multibody_ui/` to look at.
fn keep_png(h: &mut Harness<'_, OmnimodApp>, name: &str) {
    let image = h.render().expect("a frame");
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/multibody_ui");
    std::fs::create_dir_all(&dir).expect("the folder");
    image
        .save(dir.join(format!("{name}.png")))
        .expect("the PNG");
}

fn pose(h: &Harness<'_, OmnimodApp>) -> Pose {
    h.state().state().world().selected().track.pose()
}

fn energy(h: &Harness<'_, OmnimodApp>) -> f64 {
    h.state()
        .state()
        .energy_used()
        .expect("the multibody model has motors")
}

#[test]
fn each_paper_routine_plays_in_the_multibody_model_and_uses_energy() {
    let mut h = harness();
    h.get_by_label("Routine").click();
    h.run_steps(2);
    for preset in Preset::ALL {
        let name = preset.name();
        h.get_by_label(name).click();
        h.run_steps(2);
        assert_eq!(
            h.state().state().world().selected().robot.modules().len(),
            preset.modules(),
            "{name}"
        );
        // A preset opens in the kinematic model: the student picks the multibody one
        // in the physics panel, and closes it again to see the player.
        h.get_by_label("Physics: model and parameters").click();
        h.run_steps(2);
        h.get_by_label("Multibody").click();
        h.run_steps(2);
        assert_eq!(
            h.state().state().world().model(),
            Model::Multibody,
            "{name}"
        );
        assert!(
            h.query_by_label_contains("every chassis, wheel and roller is a body")
                .is_some()
        );
        assert!(
            h.query_by_role_and_label(Role::Slider, "Solver iterations")
                .is_some()
        );
        keep_png(&mut h, &format!("{name}-physics"));
        h.get_by_label("Physics: model and parameters").click();
        h.run_steps(2);
        assert!(
            h.query_by_label("Battery energy used: 0.0 J").is_some(),
            "{name}"
        );

        let start = pose(&h);
        h.get_by_label("Play").click();
        h.run_steps(7);
        let halfway = energy(&h);
        h.run_steps(8);
        keep_png(&mut h, &format!("{name}-played"));
        let time = h.state().state().player().time;
        assert!((time - 1.5).abs() < 0.11, "{name}: played {time} s");
        let end = pose(&h);
        let moved =
            (end.x - start.x).hypot(end.y - start.y) + 150.0 * (end.theta - start.theta).abs();
        assert!(moved > 20.0, "{name}: {start:?} -> {end:?}");
        let used = energy(&h);
        assert!(
            halfway > 0.0 && used > halfway,
            "{name}: {halfway} J then {used} J"
        );
        // The scene draws each chassis as the multibody model holds it: on its rollers
        // it is never exactly level and at rest height.
        let state = h.state().state();
        let drawn: Vec<_> = state.snapshot().robots[0]
            .modules
            .iter()
            .map(|m| m.tilt)
            .collect();
        assert_eq!(drawn, state.world().tilts(0), "{name}");
        assert!(drawn.iter().any(|t| !t.is_level()), "{name}: {drawn:?}");
        // The panel says it, to a tenth of a joule.
        let said = format!("Battery energy used: {used:.1} J");
        assert!(h.query_by_label(&said).is_some(), "{name}: no \"{said}\"");
        // Without a wall clock (tests) every frame is simulated whole: nothing runs late.
        assert!(h.query_by_label_contains("Running at").is_none());
        assert!((h.state().state().pace().ratio() - 1.0).abs() < 1e-12);

        // The run's CSV ends with the energy used.
        let state = h.state().state();
        let csv =
            omnimod::io::export::csv(state.recording(), state.robot().wheels()).expect("the CSV");
        let text = String::from_utf8(csv).expect("UTF-8");
        let header = text.lines().next().unwrap_or_default();
        assert!(header.ends_with(",energy_j"), "{header}");
        let last: f64 = text
            .lines()
            .last()
            .and_then(|l| l.rsplit(',').next())
            .and_then(|v| v.parse().ok())
            .expect("an energy in the last row");
        assert!(
            (last - used).abs() < 1e-9,
            "{name}: {last} J in the CSV, {used} J shown"
        );

        h.get_by_label("Pause").click();
        h.run_steps(2);
    }
}

#[test]
fn the_kinematic_model_says_it_has_no_motors() {
    let mut h = harness();
    h.get_by_label("Routine").click();
    h.run_steps(2);
    h.get_by_label("paper-1").click();
    h.run_steps(2);
    h.get_by_label("Play").click();
    h.run_steps(5);
    assert_eq!(h.state().state().world().model(), Model::Kinematic);
    assert!(
        h.query_by_label("Battery energy used: no motors in the kinematic model.")
            .is_some()
    );
    assert_eq!(h.state().state().energy_used(), None);
}
