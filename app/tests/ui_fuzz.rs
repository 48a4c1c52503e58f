//! Random input against the whole app: clicks, drags, keys, text, pastes, scrolls,
//! pinches and window resizes (including to zero), checking after each event that
//! nothing panicked, poses are finite, the recorded histories stay bounded and the
//! Jacobian panel matches the chain.
//!
//! `OMNIMOD_UI_FUZZ_EVENTS` sets how many events in all (default 1000; CI runs 10 000).
//! They are split over four apps that start in different states and run as parallel
//! tests. The time goes into egui itself (a debug build) and, where the scene is
//! rendered, into lavapipe drawing it on the CPU, which makes an event 2.5 to 4 times
//! dearer: so one part, a tenth of the events, renders the 3D scene through wgpu at
//! every frame (resizes to zero included), and the others leave the renderer out.
//! Timings: RELIABILITY.md.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

use egui::{Event, Key, Modifiers, PointerButton, Pos2, Vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::NodeT as _;
use omnimod::app::OmnimodApp;
use omnimod::command::Command;
use omnimod::io::saved::Restored;
use omnimod::state::chain_model::ChainModel;
use omnimod::state::world::{MAX_ROBOTS, World, WorldEdit};
use omnimod::state::{Playback, Tab};
use omnimod_sim::rng::Rng;
use omnimod_sim::{MAX_MODULES, ModuleType, Pose, Preset, Scenario};

const KEYS: [Key; 18] = [
    Key::W,
    Key::A,
    Key::S,
    Key::D,
    Key::Q,
    Key::E,
    Key::Enter,
    Key::Escape,
    Key::Tab,
    Key::Backspace,
    Key::Delete,
    Key::Space,
    Key::ArrowUp,
    Key::ArrowDown,
    Key::ArrowLeft,
    Key::PageDown,
    Key::Num5,
    Key::Z,
];

const TEXT: [&str; 10] = [
    "7",
    "-",
    "1e309",
    "NaN",
    "é",
    "0.5",
    "abc",
    "-0",
    "#scenario=Zm9v",
    "🤖",
];

/// A part's share of the events, in tenths: the rendering part takes one, the three
/// others three each.
fn events_for(tenths: usize) -> usize {
    let total: usize = std::env::var("OMNIMOD_UI_FUZZ_EVENTS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1000);
    (total * tenths).div_ceil(10)
}

#[test]
fn the_paper_pair_with_the_scene_rendered() {
    fuzz(0x5eed_0f0a_11ed, 1, true, Restored::default(), |_| {});
}

#[test]
fn a_lone_module() {
    let restored = Restored {
        world: World::new(
            ChainModel::new(vec![ModuleType::II]).expect("a module"),
            Pose::ORIGIN,
        ),
        ..Restored::default()
    };
    fuzz(0x10e_0001, 3, false, restored, |_| {});
}

#[test]
fn the_four_module_routine_playing() {
    fuzz(0x4_0d01e5, 3, false, Restored::default(), |app| {
        app.command(Command::LoadScenario(Box::new(Scenario::preset(
            Preset::Paper4,
            5.0,
        ))));
        app.command(Command::SetTab(Tab::Routine));
        app.command(Command::Playback(Playback::Play));
    });
}

#[test]
fn three_robots_on_the_floor() {
    let mut world = World::default();
    for ty in [ModuleType::I, ModuleType::II] {
        assert_eq!(world.apply(WorldEdit::AddRobot(ty.into())), Ok(()));
    }
    let restored = Restored {
        world,
        ..Restored::default()
    };
    fuzz(0x3_0b075, 3, false, restored, |_| {});
}

/// Runs one part: `tenths` of the events against an app started from `restored`, then
/// `start`; the 3D scene rendered through wgpu when `render`.
fn fuzz(seed: u64, tenths: usize, render: bool, restored: Restored, start: fn(&mut OmnimodApp)) {
    let events = events_for(tenths);
    // A student may type anything; the app draws a box for what its fonts lack, as
    // eframe does by default (the harness's default is to panic, for the app's own text).
    let builder = Harness::builder()
        .with_size([900.0, 640.0])
        .allow_missing_glyphs();
    let builder = if render { builder.wgpu() } else { builder };
    let mut h = builder.build_eframe(move |_cc| {
        let mut app = OmnimodApp::from_restored(restored, None);
        start(&mut app);
        app
    });
    h.run_steps(2);
    let mut rng = Rng::new(seed);
    let mut size = Vec2::new(900.0, 640.0);
    let mut pointer = Pos2::new(100.0, 100.0);
    let started = std::time::Instant::now();
    for i in 0..events {
        let what = event(&mut h, &mut rng, &mut size, &mut pointer);
        h.run_steps(1);
        check(&h, i, what);
    }
    // What the run reached, so a reader can see it explored more than the first screen.
    eprintln!(
        "{events} events (render: {render}) in {:?}: {}",
        started.elapsed(),
        h.state().summary()
    );
}

/// Sends one random event (with the frames a drag or a held key needs); says which.
fn event(
    h: &mut Harness<'_, OmnimodApp>,
    rng: &mut Rng,
    size: &mut Vec2,
    pointer: &mut Pos2,
) -> &'static str {
    match rng.below(12) {
        0..=2 => {
            *pointer = Pos2::new((rng.unit() as f32) * size.x, (rng.unit() as f32) * size.y);
            h.hover_at(*pointer);
            h.drag_at(*pointer);
            h.drop_at(*pointer);
            "click"
        }
        3 => {
            h.drag_at(*pointer);
            for _ in 0..3 {
                *pointer += Vec2::new(
                    (rng.unit() as f32) * 80.0 - 40.0,
                    (rng.unit() as f32) * 80.0 - 40.0,
                );
                h.hover_at(*pointer);
                h.run_steps(1);
            }
            h.drop_at(*pointer);
            "drag"
        }
        4 => {
            let key = KEYS[rng.below(KEYS.len())];
            if rng.below(4) == 0 {
                h.key_press_modifiers(Modifiers::COMMAND, key);
            } else {
                h.key_press(key);
            }
            "key"
        }
        5 => {
            let key = KEYS[rng.below(6)];
            h.key_down(key);
            h.run_steps(2);
            h.key_up(key);
            "held key"
        }
        6 => {
            let text = TEXT[rng.below(TEXT.len())];
            h.event(Event::Text(text.to_owned()));
            "text"
        }
        7 => {
            // A paste as a student makes one: a word, or a whole file by mistake.
            let text = if rng.below(4) == 0 {
                "9".repeat(20_000)
            } else {
                TEXT[rng.below(TEXT.len())].to_owned()
            };
            h.event(Event::Paste(text));
            "paste"
        }
        8 => {
            h.event(Event::MouseWheel {
                unit: egui::MouseWheelUnit::Point,
                delta: Vec2::new(0.0, (rng.unit() as f32) * 400.0 - 200.0),
                modifiers: Modifiers::NONE,
                phase: egui::TouchPhase::Move,
                source: egui::MouseWheelSource::Wheel,
            });
            "scroll"
        }
        9 => {
            h.event(Event::Zoom(0.25 + (rng.unit() as f32) * 3.0));
            "pinch"
        }
        10 => {
            // Now and then a tiny or zero-size window, as a minimised one.
            *size = if rng.below(8) == 0 {
                Vec2::ZERO
            } else {
                Vec2::new(
                    200.0 + (rng.unit() as f32) * 1200.0,
                    150.0 + (rng.unit() as f32) * 800.0,
                )
            };
            h.set_size(*size);
            if *size == Vec2::ZERO {
                h.run_steps(1);
                *size = Vec2::new(900.0, 640.0);
                h.set_size(*size);
            }
            "resize"
        }
        _ => {
            h.event(Event::PointerButton {
                pos: *pointer,
                button: PointerButton::Secondary,
                pressed: rng.below(2) == 0,
                modifiers: Modifiers::NONE,
            });
            "right button"
        }
    }
}

/// The invariants, cheaply: the app's state directly, and one walk of the
/// accessibility tree for what the Jacobian panel shows.
fn check(h: &Harness<'_, OmnimodApp>, step: usize, what: &str) {
    let app = h.state();
    let bodies = app.state().bodies();
    assert!(
        (1..=MAX_ROBOTS).contains(&bodies.len()),
        "step {step} ({what}): {} robots",
        bodies.len()
    );
    for body in bodies {
        let pose = body.track.pose();
        assert!(
            pose.is_finite(),
            "step {step} ({what}): a pose is not finite: {pose:?}"
        );
        assert!(body.robot.modules().len() <= MAX_MODULES);
        for view in body.track.trail_views(body.robot.chain()) {
            assert!(
                view.points.len() <= omnimod_scene::trail::TRAIL_CAPACITY,
                "step {step} ({what}): a trail grew to {}",
                view.points.len()
            );
        }
    }
    let records = app.state().recording_len();
    assert!(
        records <= omnimod::state::player::RECORD_CAPACITY,
        "step {step} ({what}): {records} recorded samples"
    );

    let robot = &app.state().world().selected().robot;
    let (rank, modules) = (robot.mobility().rank, robot.modules().len());
    let mut ranks = Vec::new();
    let mut last_row = 0;
    for node in h.root().children_recursive() {
        let Some(label) = node.accesskit_node().label() else {
            continue;
        };
        if let Some(r) = label.strip_prefix("rank J = ") {
            ranks.push(r.to_owned());
        } else if let Some(m) = label
            .strip_prefix('M')
            .and_then(|rest| rest.strip_suffix(" L").or_else(|| rest.strip_suffix(" R")))
            .and_then(|m| m.parse::<usize>().ok())
        {
            last_row = last_row.max(m);
        }
    }
    // The panel may be on another tab, scrolled or squeezed out of a tiny window;
    // when it is shown it must be this chain's.
    if !ranks.is_empty() {
        assert_eq!(
            ranks,
            [rank.to_string()],
            "step {step} ({what}): the Jacobian panel's rank, the chain has rank {rank}"
        );
        assert_eq!(
            last_row, modules,
            "step {step} ({what}): the Jacobian's rows end at module {last_row}, the chain has {modules}"
        );
    }
}
