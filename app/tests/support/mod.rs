//! What the layout and plot tests share: a harness at a window size and UI scale,
//! and ways to look at what it drew.
#![allow(dead_code)] // Each test file uses its own part of it.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

pub mod student;

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use omnimod::app::OmnimodApp;
use omnimod::io::saved::Restored;
use omnimod::state::Tab;
use omnimod::state::chain_model::ChainModel;
use omnimod::state::drive::DriveInput;
use omnimod::state::settings::Settings;
use omnimod::state::world::World;
use omnimod_sim::{ModuleType, Pose, Twist};

/// The smallest scene the layout promises (points), as in `app/layout.rs`.
pub const MIN_SCENE: egui::Vec2 = egui::vec2(320.0, 240.0);

pub struct Setup {
    pub modules: Vec<ModuleType>,
    pub size: [f32; 2],
    pub scale: f32,
    pub pose: Pose,
    pub twist: Twist,
    pub tab: Tab,
    /// How long each frame lasts (s).
    pub dt: f32,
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
            dt: 0.1,
        }
    }
}

/// A window of `size` physical pixels at the app's UI scale: `egui_kittest` holds the
/// window's size in points, so it gets `size / scale` points, which the zoom factor the
/// app sets paints at `size` pixels, as the browser does.
pub fn harness(setup: Setup) -> Harness<'static, OmnimodApp> {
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
        .with_step_dt(setup.dt)
        .wgpu()
        .build_eframe(move |_cc| OmnimodApp::from_restored(restored, None));
    harness.run_steps(4);
    harness
}

pub fn screen(h: &Harness<'_, OmnimodApp>) -> egui::Rect {
    h.ctx.content_rect()
}

/// Keeps a frame under `target/layout_ui/` to look at.
pub fn keep_png(h: &mut Harness<'_, OmnimodApp>, name: &str) {
    let image = h.render().expect("a frame");
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/layout_ui");
    std::fs::create_dir_all(&dir).expect("the folder");
    image
        .save(dir.join(format!("{name}.png")))
        .expect("the PNG");
}

/// Turns the mouse wheel over the panel holding `label` until it is all on screen;
/// its rect then.
pub fn scroll_into_view(h: &mut Harness<'_, OmnimodApp>, label: &str) -> egui::Rect {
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

/// A key entry at `entry` belongs to `plot`: above its data, within its width.
pub fn keys(entry: egui::Rect, plot: egui::Rect) -> bool {
    entry.bottom() <= plot.top() + 1.0
        && entry.top() >= plot.top() - 120.0
        && entry.left() >= plot.left() - 80.0
        && entry.right() <= plot.right() + 1.0
}

pub fn text_of(node: &egui_kittest::Node<'_>) -> String {
    let n = node.accesskit_node();
    n.label().or_else(|| n.value()).unwrap_or_default()
}

pub fn visit_shapes(shape: &egui::Shape, f: &mut impl FnMut(&egui::Shape)) {
    if let egui::Shape::Vec(shapes) = shape {
        for s in shapes {
            visit_shapes(s, f);
        }
    } else {
        f(shape);
    }
}

pub fn has_text(h: &Harness<'_, OmnimodApp>, wanted: &str) -> bool {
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

/// Three modules (six wheels) after driving straight ahead: the wheels at ±π rad/s,
/// whose axis once showed only "0".
pub fn driven(scale: f32) -> Harness<'static, OmnimodApp> {
    let mut h = harness(Setup {
        scale,
        twist: Twist::new(100.0, 0.0, 0.0),
        ..Setup::default()
    });
    h.run_steps(20);
    h
}
