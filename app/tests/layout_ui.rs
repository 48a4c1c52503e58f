//! The layout at any window size and UI scale, the plots' axes, keys and read-outs,
//! the header while scrubbing, and the themes' text contrast, driven through
//! `egui_kittest` on the wgpu renderer as in `ui.rs`.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use omnimod::app::OmnimodApp;
use omnimod::command::Command;
use omnimod::io::saved::Restored;
use omnimod::state::Tab;
use omnimod::state::chain_model::ChainModel;
use omnimod::state::drive::DriveInput;
use omnimod::state::settings::{Settings, Theme};
use omnimod::state::world::World;
use omnimod_sim::{ModuleType, Pose, Twist};

/// The smallest scene the layout promises (points), as in `app/layout.rs`.
const MIN_SCENE: egui::Vec2 = egui::vec2(320.0, 240.0);

struct Setup {
    modules: Vec<ModuleType>,
    size: [f32; 2],
    scale: f32,
    pose: Pose,
    twist: Twist,
    tab: Tab,
}

impl Default for Setup {
    fn default() -> Self {
        Self {
            modules: vec![ModuleType::I, ModuleType::II, ModuleType::I],
            size: [1366.0, 768.0],
            scale: 1.0,
            pose: Pose::ORIGIN,
            twist: Twist::new(0.0, 0.0, 0.0),
            tab: Tab::Drive,
        }
    }
}

/// A window of `size` physical pixels at the app's UI scale: `egui_kittest` holds the
/// window's size in points, so it gets `size / scale` points, which the zoom factor the
/// app sets paints at `size` pixels, as the browser does.
fn harness(setup: Setup) -> Harness<'static, OmnimodApp> {
    let robot = ChainModel::new(setup.modules).expect("a chain");
    let mut input = DriveInput::default();
    input.twist = setup.twist;
    let restored = Restored {
        world: World::new(robot, setup.pose),
        input,
        settings: Settings {
            scale: setup.scale,
            ..Settings::default()
        },
        tab: setup.tab,
        ..Restored::default()
    };
    let mut harness = Harness::builder()
        .with_size(egui::Vec2::from(setup.size) / setup.scale)
        .with_step_dt(0.1)
        .wgpu()
        .build_eframe(move |_cc| OmnimodApp::from_restored(restored, None));
    harness.run_steps(4);
    harness
}

fn screen(h: &Harness<'_, OmnimodApp>) -> egui::Rect {
    h.ctx.content_rect()
}

/// Keeps a frame under `target/layout_ui/` to look at.
fn keep_png(h: &mut Harness<'_, OmnimodApp>, name: &str) {
    let image = h.render().expect("a frame");
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/layout_ui");
    std::fs::create_dir_all(&dir).expect("the folder");
    image
        .save(dir.join(format!("{name}.png")))
        .expect("the PNG");
}

#[test]
fn ui_scale_squeezed_the_scene_and_stacked_reset_pose_letter_by_letter() {
    // The window in pixels, the UI scale, and the name of a PNG to keep of it.
    let cases = [
        ([1366.0, 768.0], 1.0, None),
        ([1366.0, 768.0], 1.45, Some("layout_1366x768_at_1.45")),
        ([1366.0, 768.0], 1.85, Some("layout_1366x768_at_1.85")),
        ([1024.0, 600.0], 1.0, Some("layout_1024x600_at_1.0")),
        ([1024.0, 600.0], 1.45, None),
        ([1920.0, 1080.0], 2.5, None),
    ];
    for (size, scale, png) in cases {
        let mut h = harness(Setup {
            size,
            scale,
            twist: Twist::new(80.0, 0.0, 0.0),
            ..Setup::default()
        });
        let what = format!("{size:?} at {scale}x");
        let screen = screen(&h);
        assert!(
            (screen.width() - size[0] / scale).abs() < 2.0,
            "{what}: the UI scale makes the window {screen:?} points"
        );
        let scene = h.state().scene_rect();
        assert!(
            scene.width() >= MIN_SCENE.x && scene.height() >= MIN_SCENE.y,
            "{what}: the scene is {:?}, under {MIN_SCENE:?}",
            scene.size()
        );
        assert!(screen.contains_rect(scene), "{what}: {scene:?} off screen");
        let row = h.ctx.global_style().spacing.interact_size.y;
        let reset = h.get_by_label("Reset pose").rect();
        assert!(
            reset.height() < row * 1.5 && reset.width() > reset.height(),
            "{what}: \"Reset pose\" is {:?}, not one row of {row}",
            reset.size()
        );
        // The wheel plot can be reached: on screen, or brought there by scrolling its panel.
        let plot = scroll_into_view(&mut h, "Wheel speed plot");
        assert!(
            screen.contains_rect(plot) && plot.height() > 60.0,
            "{what}: the wheel plot {plot:?} is cut off from {screen:?}"
        );
        if let Some(name) = png {
            keep_png(&mut h, name);
        }
    }
}

/// Turns the mouse wheel over the panel holding `label` until it is all on screen;
/// its rect then.
fn scroll_into_view(h: &mut Harness<'_, OmnimodApp>, label: &str) -> egui::Rect {
    let screen = screen(h);
    for _ in 0..40 {
        let rect = h.get_by_label(label).rect();
        if screen.contains_rect(rect) {
            return rect;
        }
        let x = rect
            .center()
            .x
            .clamp(screen.left() + 5.0, screen.right() - 5.0);
        let (y, dy) = if rect.bottom() > screen.bottom() {
            (screen.bottom() - 5.0, -60.0)
        } else {
            (screen.top() + 40.0, 60.0)
        };
        h.hover_at(egui::pos2(x, y));
        h.event(egui::Event::MouseWheel {
            unit: egui::MouseWheelUnit::Point,
            delta: egui::vec2(0.0, dy),
            phase: egui::TouchPhase::Move,
            source: egui::MouseWheelSource::Wheel,
            modifiers: egui::Modifiers::NONE,
        });
        h.run_steps(1);
    }
    h.get_by_label(label).rect()
}

#[test]
fn the_pose_text_growing_moved_the_scene() {
    for scale in [1.0, 1.85] {
        let at = |pose| {
            let h = harness(Setup {
                scale,
                pose,
                ..Setup::default()
            });
            assert!(h.query_by_label_contains("R at x =").is_some());
            h.state().scene_rect()
        };
        let home = at(Pose::ORIGIN);
        let far = at(Pose::new(-12345.0, -12345.0, -3.0));
        assert_eq!(home, far, "at {scale}x the scene moved with the pose text");
    }
}

#[test]
fn scrubbing_showed_the_live_pose_in_the_header() {
    let mut h = harness(Setup {
        twist: Twist::new(100.0, 0.0, 0.0),
        ..Setup::default()
    });
    h.run_steps(30);
    // A moving robot ends scrubbing: stop, then look back.
    let mut input = h.state().state().input().clone();
    input.twist = Twist::ZERO;
    h.state_mut().command(Command::SetDrive(input));
    h.run_steps(2);
    let recording = h.state().state().recording();
    let t = recording.end() / 2.0;
    let then = recording.at(t).expect("a sample").pose;
    h.state_mut().command(Command::Scrub(Some(t)));
    h.run_steps(2);
    let live = h.state().state().world().selected().track.pose();
    assert!(
        live.x - then.x > 50.0,
        "the robot moved on: {then:?} {live:?}"
    );
    let header = format!("at t = {t:.2} s: R at x = {:.0} mm", then.x);
    assert!(
        h.query_by_label_contains(&header).is_some(),
        "the header says {header:?}"
    );
    h.state_mut().command(Command::Scrub(None));
    h.run_steps(2);
    assert!(h.query_by_label_contains("at t = ").is_none());
}

#[test]
fn an_empty_routine_said_0_00_s_of_minus_0_00_s() {
    let mut h = harness(Setup {
        tab: Tab::Routine,
        ..Setup::default()
    });
    h.state_mut().command(Command::SetRoutine(Vec::new()));
    h.run_steps(3);
    assert!(h.query_by_label_contains("the routine is empty").is_some());
    assert!(h.query_by_label_contains("-0.00").is_none());
}

/// Three modules (six wheels) after driving straight ahead: the wheels at ±π rad/s,
/// whose axis once showed only "0".
fn driven(scale: f32) -> Harness<'static, OmnimodApp> {
    let mut h = harness(Setup {
        scale,
        twist: Twist::new(100.0, 0.0, 0.0),
        ..Setup::default()
    });
    h.run_steps(20);
    h
}

/// A key entry at `entry` belongs to `plot`: above its data, within its width.
fn keys(entry: egui::Rect, plot: egui::Rect) -> bool {
    entry.bottom() <= plot.top() + 1.0
        && entry.top() >= plot.top() - 120.0
        && entry.left() >= plot.left() - 80.0
        && entry.right() <= plot.right() + 1.0
}

#[test]
fn the_wheel_plot_named_its_wheels_wheel_1_to_6_over_the_data() {
    let h = driven(1.0);
    let plot = h.get_by_label("Wheel speed plot").rect();
    for name in ["M1 L", "M1 R", "M2 L", "M2 R", "M3 L", "M3 R"] {
        // The Jacobian's table names them too: the key is the one by the plot.
        let keyed = h.query_all_by_label(name).any(|n| keys(n.rect(), plot));
        assert!(keyed, "{name} in a key above the wheel plot");
    }
    assert!(h.query_by_label_contains("wheel 1").is_none());
}

#[test]
fn an_eight_wheel_key_ran_past_the_plot() {
    let mut h = harness(Setup {
        modules: vec![ModuleType::I, ModuleType::II, ModuleType::I, ModuleType::II],
        scale: 1.45,
        twist: Twist::new(60.0, 0.0, 0.4),
        ..Setup::default()
    });
    h.run_steps(10);
    let plot = h.get_by_label("Wheel speed plot").rect();
    let keyed = h.query_all_by_label("M4 R").any(|n| keys(n.rect(), plot));
    assert!(
        keyed,
        "the last wheel's key entry sits above {plot:?}, off the data"
    );
}

#[test]
fn hovering_a_plot_showed_crosshairs_but_no_values() {
    let mut h = driven(1.0);
    let plot = h.get_by_label("Wheel speed plot").rect();
    h.hover_at(plot.center());
    h.run_steps(2);
    let readout = h
        .query_all_by_label_contains("M1 L = ")
        .map(|n| text_of(&n))
        .find(|text| text.contains("M3 R = "))
        .expect("a read-out of every wheel's speed");
    assert!(
        readout.starts_with("t = ") && readout.contains(" s") && readout.contains("rad/s"),
        "{readout}"
    );
    keep_png(&mut h, "plots_hover_readout");
    let pose = h.get_by_label("Pose plot").rect();
    h.hover_at(pose.center());
    h.run_steps(2);
    let readout = h
        .query_all_by_label_contains("x = ")
        .map(|n| text_of(&n))
        .find(|text| text.starts_with("t = ") && text.contains("θ = "))
        .expect("a read-out of the whole pose");
    let text = readout;
    assert!(text.contains(" mm") && text.contains('°'), "{text}");
}

fn text_of(node: &egui_kittest::Node<'_>) -> String {
    let n = node.accesskit_node();
    n.label().or_else(|| n.value()).unwrap_or_default()
}

/// Numbers painted left of `plot`'s data, level with it: the y axis's tick labels.
fn y_ticks(h: &Harness<'_, OmnimodApp>, plot: egui::Rect) -> Vec<String> {
    let mut ticks = Vec::new();
    for clipped in &h.output().shapes {
        let mut visit = |shape: &egui::Shape| {
            if let egui::Shape::Text(text) = shape {
                let rect = text.visual_bounding_rect();
                let beside = rect.right() <= plot.left() + 2.0
                    && rect.left() >= plot.left() - 80.0
                    && rect.center().y >= plot.top()
                    && rect.center().y <= plot.bottom();
                let s = text.galley.text().trim().to_owned();
                if beside && s.parse::<f64>().is_ok() {
                    ticks.push(s);
                }
            }
        };
        visit_shapes(&clipped.shape, &mut visit);
    }
    ticks
}

fn visit_shapes(shape: &egui::Shape, f: &mut impl FnMut(&egui::Shape)) {
    if let egui::Shape::Vec(shapes) = shape {
        for s in shapes {
            visit_shapes(s, f);
        }
    } else {
        f(shape);
    }
}

#[test]
fn the_wheel_speed_axis_showed_only_zero() {
    for scale in [1.0, 1.45] {
        let mut h = driven(scale);
        let plot = scroll_into_view(&mut h, "Wheel speed plot");
        let ticks = y_ticks(&h, plot);
        assert!(
            ticks.len() >= 3,
            "at {scale}x the y axis has ticks {ticks:?} beside {plot:?}"
        );
        assert!(
            h.query_by_label("wheel speed (rad/s)").is_some()
                || has_text(&h, "wheel speed (rad/s)")
        );
    }
}

fn has_text(h: &Harness<'_, OmnimodApp>, wanted: &str) -> bool {
    let mut found = false;
    for clipped in &h.output().shapes {
        visit_shapes(&clipped.shape, &mut |s| {
            if let egui::Shape::Text(t) = s {
                found |= t.galley.text() == wanted;
            }
        });
    }
    found
}

#[test]
fn high_contrast_keeps_the_layout() {
    let mut h = driven(1.85);
    h.state_mut().command(Command::SetSettings(Settings {
        theme: Theme::HighContrast,
        scale: 1.85,
        touch: false,
    }));
    h.run_steps(3);
    let scene = h.state().scene_rect();
    assert!(scene.width() >= MIN_SCENE.x && scene.height() >= MIN_SCENE.y);
    keep_png(&mut h, "layout_high_contrast_at_1.85");
}

#[test]
fn the_comparisons_legends_covered_its_paths() {
    let mut h = harness(Setup {
        modules: vec![ModuleType::I, ModuleType::II],
        tab: Tab::Routine,
        ..Setup::default()
    });
    h.get_by_label("paper-2").click();
    h.run_steps(2);
    h.get_by_label("Compare kinematic and contact models")
        .click();
    h.run_steps(4);
    for plot in ["Path of R plot", "theta plot", "x plot", "y plot"] {
        let plot = h.get_by_label(plot).rect();
        for run in ["kinematic", "contact"] {
            let keyed = h.query_all_by_label(run).any(|n| keys(n.rect(), plot));
            assert!(keyed, "{run} in a key above {plot:?}");
            let over = h.query_all_by_label(run).any(|n| plot.intersects(n.rect()));
            assert!(!over, "{run}'s name lies on the data of {plot:?}");
        }
    }
}
