//! Random input against the whole app: clicks, drags, keys, text, scrolls and window
//! resizes (including to zero), checking after each event that nothing panicked, poses are
//! finite, the recorded histories stay bounded and the Jacobian panel matches the chain.
//! `OMNIMOD_UI_FUZZ_EVENTS` sets how many events (default 1000, about 40 s on lavapipe).
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

use egui::{Event, Key, Modifiers, PointerButton, Pos2, Vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use omnimod::app::OmnimodApp;
use omnimod::saved::Restored;

/// A small deterministic generator: the same run every time, so a failure reproduces.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n.max(1)
    }
    fn unit(&mut self) -> f32 {
        (self.below(10_000) as f32) / 10_000.0
    }
}

const KEYS: [Key; 12] = [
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
    Key::ArrowUp,
    Key::Num5,
];

#[test]
fn random_input_keeps_the_app_consistent() {
    let events: usize = std::env::var("OMNIMOD_UI_FUZZ_EVENTS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1000);
    let mut h = Harness::builder()
        .with_size([900.0, 640.0])
        .wgpu()
        .build_eframe(|_cc| OmnimodApp::from_restored(Restored::default(), None));
    h.run_steps(2);
    let mut rng = Rng(0x5eed_0f0a_11ed);
    let mut size = Vec2::new(900.0, 640.0);
    let mut pointer = Pos2::new(100.0, 100.0);
    for i in 0..events {
        match rng.below(10) {
            0..=2 => {
                pointer = Pos2::new(rng.unit() * size.x, rng.unit() * size.y);
                h.hover_at(pointer);
                h.drag_at(pointer);
                h.drop_at(pointer);
            }
            3 => {
                h.drag_at(pointer);
                for _ in 0..3 {
                    pointer += Vec2::new(rng.unit() * 80.0 - 40.0, rng.unit() * 80.0 - 40.0);
                    h.hover_at(pointer);
                    h.run_steps(1);
                }
                h.drop_at(pointer);
            }
            4 => {
                let key = KEYS[rng.below(KEYS.len() as u64) as usize];
                h.key_press(key);
            }
            5 => {
                let key = KEYS[rng.below(6) as usize];
                h.key_down(key);
                h.run_steps(2);
                h.key_up(key);
            }
            6 => {
                let text = ["7", "-", "1e309", "NaN", "é", "0.5", "abc"][rng.below(7) as usize];
                h.event(Event::Text(text.to_owned()));
            }
            7 => h.event(Event::MouseWheel {
                unit: egui::MouseWheelUnit::Point,
                delta: Vec2::new(0.0, rng.unit() * 400.0 - 200.0),
                modifiers: Modifiers::NONE,
                phase: egui::TouchPhase::Move,
                source: egui::MouseWheelSource::Wheel,
            }),
            8 => {
                // Now and then a tiny or zero-size window, as a minimised one.
                size = if rng.below(8) == 0 {
                    Vec2::ZERO
                } else {
                    Vec2::new(200.0 + rng.unit() * 1200.0, 150.0 + rng.unit() * 800.0)
                };
                h.set_size(size);
                if size == Vec2::ZERO {
                    h.run_steps(1);
                    size = Vec2::new(900.0, 640.0);
                    h.set_size(size);
                }
            }
            _ => h.event(Event::PointerButton {
                pos: pointer,
                button: PointerButton::Secondary,
                pressed: rng.below(2) == 0,
                modifiers: Modifiers::NONE,
            }),
        }
        h.run_steps(1);
        check(&h, i);
    }
    // What the run reached, so a reader can see it explored more than the first screen.
    eprintln!("after {events} events: {}", h.state().summary());
}

fn check(h: &Harness<'_, OmnimodApp>, step: usize) {
    let app = h.state();
    for body in app.bodies() {
        let pose = body.motion.pose();
        assert!(
            pose.is_finite(),
            "step {step}: a pose is not finite: {pose:?}"
        );
    }
    let records = app.recording_len();
    assert!(
        records <= omnimod::player::RECORD_CAPACITY,
        "step {step}: {records} recorded samples"
    );
    for view in app
        .bodies()
        .iter()
        .flat_map(|b| b.motion.trail_views(b.robot.chain()))
    {
        assert!(
            view.points.len() <= omnimod::scene::trail::TRAIL_CAPACITY,
            "step {step}: a trail grew"
        );
    }
    let rank = app.world().selected().robot.mobility().rank;
    // The panel may be scrolled or squeezed out of a tiny window; when shown it must agree.
    for other in (1..=3).filter(|r| *r != rank) {
        assert!(
            h.query_by_label(&format!("rank J = {other}")).is_none(),
            "step {step}: the Jacobian panel shows rank {other}, the chain has rank {rank}"
        );
    }
}
