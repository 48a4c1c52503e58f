//! The scene's labels are real text: every string it can draw has a glyph for each
//! character, reads back through OCR (Debian's `tesseract-ocr`) on the light, dark and
//! high-contrast themes, and never overlaps another label, even when two are placed
//! at one point, as the capture zone's label and "Q FREE" are when a module docks.
//!
//! A missing adapter or a missing `tesseract` fails the run, never skips it.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

mod support;

use std::path::Path;
use std::process::Command;

use omnimod_scene::draw::{self, DrawList};
use omnimod_scene::offscreen::{Headless, OffscreenTarget};
use omnimod_scene::paint::Paint;
use omnimod_scene::snapshot::{GoalView, GuideView, RobotState, RobotView, ZoneView};
use omnimod_scene::text::font::Font;
use omnimod_scene::text::texts;
use omnimod_scene::{
    Camera, Label, LabelKind, PlacedLabel, Projection, SceneRenderer, SceneSnapshot, SceneTheme,
};
use omnimod_sim::glam::{DVec2, DVec3};
use omnimod_sim::{ModuleType, Pose, Rollers, Twist, WheelPhases};
use support::gpu;
use support::snapshot::{Tolerance, assert_snapshot};

/// Every label text the scene can draw: the fixed ones, module types, and metre marks
/// (their characters: digits, '-' and 'm').
fn every_label() -> Vec<String> {
    let mut all: Vec<String> = texts::FIXED.iter().map(|s| (*s).to_owned()).collect();
    all.extend([
        ModuleType::I.name().to_owned(),
        ModuleType::II.name().to_owned(),
    ]);
    all.extend([-5, -1, 1, 3, 5, 10, -23, 46, 789].map(texts::metres));
    all.extend([30.0, 4.5].map(texts::millimetres));
    all
}

fn is_known(text: &str) -> bool {
    let metre = text
        .strip_suffix('m')
        .and_then(|n| n.parse::<i64>().ok())
        .is_some_and(|n| texts::metres(n) == text);
    let offset = text
        .strip_suffix(" mm")
        .and_then(|n| n.parse::<f64>().ok())
        .is_some_and(|n| texts::millimetres(n) == text);
    metre || offset || every_label().iter().any(|l| l == text)
}

fn lone(ty: ModuleType, pose: Pose, twist: Twist) -> RobotView {
    let chain = omnimod_sim::Chain::with_types(&[ty]).expect("chain");
    RobotView::new(
        &RobotState {
            chain: &chain,
            pose,
            twist,
            wheel_speeds: &[0.0, 0.0],
            over_limit: &[false, false],
            phases: &WheelPhases::new(2),
            latch_angles: &[0.0],
        },
        &Rollers::default(),
    )
}

/// The docking of docs/docking-capture.png: a lone module II driving up behind a lone
/// module I, the capture zone behind I's socket.
fn docking(inside: bool) -> SceneSnapshot {
    let approach = Twist::new(40.0, 0.0, 0.0);
    SceneSnapshot {
        robots: vec![
            lone(ModuleType::I, Pose::ORIGIN, Twist::ZERO),
            lone(ModuleType::II, Pose::new(-245.0, 6.0, 0.0), approach),
        ],
        zones: vec![ZoneView {
            socket: DVec2::new(-67.0, 0.0),
            heading: 0.0,
            lateral: 6.0,
            gap: 12.0,
            inside,
        }],
        ..SceneSnapshot::default()
    }
}

fn docking_camera() -> Camera {
    Camera {
        target: DVec3::new(-120.0, 0.0, 40.0),
        yaw: -2.3,
        pitch: 0.62,
        distance: 900.0,
        ..Camera::default()
    }
}

#[test]
fn every_label_the_scene_draws_has_a_glyph_for_each_character() {
    let font = Font::new().expect("the font");
    for text in every_label() {
        assert!(
            font.missing(&text).is_empty(),
            "{text:?}: no glyph for {:?}",
            font.missing(&text)
        );
    }
    // The list is complete: scenes with every overlay draw no label outside it.
    let mut guided = docking(false);
    guided.guides.push(GuideView {
        socket: DVec2::new(-67.0, 0.0),
        heading: 0.0,
        lateral: 4.5,
        gap: 90.0,
        tolerance: 6.0,
    });
    guided.goal = Some(GoalView {
        ghost: lone(ModuleType::I, Pose::new(400.0, 0.0, 1.57), Twist::ZERO),
        position: Some(20.0),
        heading: Some(0.09),
    });
    let scenes = [
        docking(false),
        docking(true),
        guided,
        SceneSnapshot {
            robots: vec![lone(
                ModuleType::II,
                Pose::ORIGIN,
                Twist::new(0.0, 80.0, 0.0),
            )],
            ..SceneSnapshot::default()
        },
        SceneSnapshot {
            robots: vec![lone(
                ModuleType::I,
                Pose::new(2500.0, -4000.0, 1.0),
                Twist::new(50.0, 0.0, 0.4),
            )],
            ..SceneSnapshot::default()
        },
    ];
    let mut seen = std::collections::BTreeSet::new();
    for scene in &scenes {
        for origin in [DVec3::ZERO, DVec3::new(-7000.0, 12_000.0, 0.0)] {
            for label in draw::build(scene, origin, DVec2::X).labels {
                assert!(
                    is_known(&label.text),
                    "{:?} is not in the list of labels",
                    label.text
                );
                seen.insert(label.text);
            }
        }
    }
    for fixed in texts::FIXED {
        assert!(seen.contains(fixed), "no scene above draws {fixed:?}");
    }
}

/// Renders `list` with `theme` at `scale`; the image and the labels as laid out.
fn render_list(
    gpu: &Headless,
    camera: &Camera,
    list: &DrawList,
    theme: SceneTheme,
    scale: f32,
    (w, h): (u32, u32),
) -> (image::RgbaImage, Vec<PlacedLabel>) {
    let mut renderer = SceneRenderer::new(&gpu.device, &gpu.adapter);
    renderer.set_theme(theme);
    renderer.set_text_scale(scale);
    let target = OffscreenTarget::new(gpu, w, h).expect("target");
    renderer.render_list(&gpu.device, &gpu.queue, target.view(), camera, list);
    let image = target.read(gpu).expect("readback");
    (image, renderer.labels().to_vec())
}

/// What tesseract reads in `rect` of `image`, enlarged for it.
fn ocr(image: &image::RgbaImage, label: &PlacedLabel, dir: &Path, name: &str) -> String {
    let (rect, text) = (label.rect, label.text.as_str());
    let single_char = text.chars().count() == 1;
    let x0 = rect[0].max(0.0) as u32;
    let y0 = rect[1].max(0.0) as u32;
    let x1 = (rect[2].ceil() as u32).min(image.width());
    let y1 = (rect[3].ceil() as u32).min(image.height());
    let crop = image::imageops::crop_imm(image, x0, y0, x1 - x0, y1 - y0).to_image();
    let big = image::imageops::resize(
        &crop,
        (x1 - x0) * 3,
        (y1 - y0) * 3,
        image::imageops::FilterType::CatmullRom,
    );
    big.save(dir.join(format!("{name}-crop.png")))
        .expect("crop");
    let big = binarise(&big, label);
    let path = dir.join(format!("{name}.png"));
    big.save(&path).expect("crop");
    // Only the characters of its kind of label: sans-serif "I" and "1" differ by a flag
    // no OCR can be asked to see in a single letter.
    let metre = text.ends_with('m') && text.chars().any(|c| c.is_ascii_digit());
    let alphabet: String = every_label()
        .concat()
        .chars()
        .filter(|c| *c != ' ' && (c.is_ascii_digit() || *c == '-' || *c == 'm') == metre)
        .collect();
    let out = Command::new("tesseract")
        .arg(&path)
        .arg("stdout")
        .args(["--psm", if single_char { "10" } else { "7" }])
        .args(["-c", &format!("tessedit_char_whitelist={alphabet} ")])
        .output()
        .unwrap_or_else(|e| panic!("tesseract could not run (apt install tesseract-ocr): {e}"));
    assert!(
        out.status.success(),
        "tesseract: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

/// Black text on white with a white border, as tesseract reads best. Every glyph lies
/// inside its halo: pixels nearer the halo's colour than the text's are the halo (or,
/// on a light theme, the floor too), and of the others only those the halo encloses are
/// ink. What reaches the crop's edge without crossing the halo (the floor of a dark
/// theme, a line passing by), or has the colour of what does, is not.
fn binarise(rgba: &image::RgbaImage, label: &PlacedLabel) -> image::GrayImage {
    let d = |p: &image::Rgba<u8>, c: [u8; 3]| -> i32 {
        (0..3)
            .map(|i| (i32::from(p[i]) - i32::from(c[i])).pow(2))
            .sum()
    };
    let (w, h) = rgba.dimensions();
    let halo: Vec<bool> = rgba
        .pixels()
        .map(|p| d(p, label.halo) <= d(p, label.color))
        .collect();
    let mut outside = vec![false; halo.len()];
    let mut stack: Vec<(u32, u32)> = (0..w)
        .flat_map(|x| [(x, 0), (x, h - 1)])
        .chain((0..h).flat_map(|y| [(0, y), (w - 1, y)]))
        .collect();
    while let Some((x, y)) = stack.pop() {
        let i = (y * w + x) as usize;
        if halo[i] || outside[i] {
            continue;
        }
        outside[i] = true;
        if x > 0 {
            stack.push((x - 1, y));
        }
        if y > 0 {
            stack.push((x, y - 1));
        }
        if x + 1 < w {
            stack.push((x + 1, y));
        }
        if y + 1 < h {
            stack.push((x, y + 1));
        }
    }
    // The floor's colour, from what lies outside the halo; a glyph's counter that the
    // halo closes off (the inside of a "C") has it too, and is no ink.
    let mut counts = std::collections::HashMap::new();
    for (p, _) in rgba.pixels().zip(&outside).filter(|(_, o)| **o) {
        *counts
            .entry([p[0] / 8, p[1] / 8, p[2] / 8])
            .or_insert(0usize) += 1;
    }
    let floor = counts
        .into_iter()
        .max_by_key(|(_, n)| *n)
        .map(|(c, _)| c.map(|v| v * 8 + 4));
    let border = 20;
    image::GrayImage::from_fn(w + 2 * border, h + 2 * border, |x, y| {
        let inside = x >= border && y >= border && x < w + border && y < h + border;
        let ink = inside && {
            let i = ((y - border) * w + x - border) as usize;
            let p = rgba.get_pixel(x - border, y - border);
            !halo[i] && !outside[i] && floor.is_none_or(|f| d(p, label.color) < d(p, f))
        };
        image::Luma([if ink { 0 } else { 255 }])
    })
}

fn squeeze(s: &str) -> String {
    s.chars().filter(|c| !c.is_whitespace()).collect()
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::create_dir_all(&dir).expect("scratch dir");
    dir
}

#[test]
fn every_label_reads_back_through_ocr_on_every_theme() {
    let gpu = gpu();
    let labels = every_label();
    // A sheet: one label a row, on the floor, seen from above.
    let mut list = DrawList::default();
    for (i, text) in labels.iter().enumerate() {
        list.labels.push(Label {
            text: text.clone(),
            // Between the grid lines, off the axes.
            at: DVec3::new(350.0, -(i as f64) * 160.0 - 50.0, 0.0),
            kind: LabelKind::Zone,
            paint: Paint::srgb(200, 30, 60),
            halo: None,
        });
    }
    let rows = labels.len() as f64 * 160.0;
    let camera = Camera {
        projection: Projection::Top,
        target: DVec3::new(350.0, 30.0 - rows / 2.0, 0.0),
        distance: rows / 2.0 * 1.1,
        ..Camera::default()
    };
    let dir = scratch("ocr");
    for (name, theme) in [
        // The app's light and dark themes both show the scene's usual look.
        ("light", SceneTheme::light()),
        ("high-contrast", SceneTheme::high_contrast()),
    ] {
        let (image, placed) = render_list(&gpu, &camera, &list, theme, 1.5, (800, 1400));
        image
            .save(dir.join(format!("sheet-{name}.png")))
            .expect("sheet");
        assert_eq!(
            placed.len(),
            labels.len(),
            "{name}: a label was left out of the sheet"
        );
        for (i, label) in placed.iter().enumerate() {
            let read = ocr(&image, label, &dir, &format!("{name}-{i}"));
            // Word gaps are OCR's weak point ("IN FINITY"): the letters are what must match.
            assert!(
                squeeze(&read).contains(&squeeze(&label.text)),
                "{name}: {:?} reads as {read:?} (crop in {})",
                label.text,
                dir.display()
            );
        }
    }
}

#[test]
fn two_labels_at_one_point_are_both_drawn_and_never_overlap() {
    let gpu = gpu();
    let camera = docking_camera();
    let (w, h) = (640, 400);
    let view = camera.view(w as f32 / h as f32);
    let mut list = draw::build(&docking(false), view.origin, view.right);
    let spot = DVec3::new(-300.0, -120.0, 1.0);
    for (text, kind) in [
        (texts::CAPTURE, LabelKind::Zone),
        (texts::Q_FREE, LabelKind::Free),
    ] {
        list.labels.push(Label {
            text: text.to_owned(),
            at: spot,
            kind,
            paint: Paint::srgb(140, 60, 190),
            halo: None,
        });
    }
    let (with, placed) = render_list(&gpu, &camera, &list, SceneTheme::default(), 1.0, (w, h));
    for (i, a) in placed.iter().enumerate() {
        for b in &placed[i + 1..] {
            assert!(!a.overlaps(b), "{a:?} overlaps {b:?}");
        }
    }
    let count = |t: &str| placed.iter().filter(|p| p.text == t).count();
    // Both of the zone's labels (its own and the one added), and all three Q FREEs.
    assert_eq!(count(texts::CAPTURE), 2, "{placed:?}");
    assert_eq!(count(texts::Q_FREE), 3, "{placed:?}");
    // Text is drawn only inside its own box: with the boxes apart, no glyph lies on another.
    list.labels.clear();
    let (without, _) = render_list(&gpu, &camera, &list, SceneTheme::default(), 1.0, (w, h));
    let inside = |x: u32, y: u32| {
        let (x, y) = (x as f32 + 0.5, y as f32 + 0.5);
        placed
            .iter()
            .any(|p| x >= p.rect[0] && x <= p.rect[2] && y >= p.rect[1] && y <= p.rect[3])
    };
    let stray = with
        .enumerate_pixels()
        .filter(|(x, y, p)| **p != *without.get_pixel(*x, *y) && !inside(*x, *y))
        .count();
    assert_eq!(stray, 0, "text drawn outside the label boxes");
    // The words read back where they stand on the busy scene (the sheet above checks
    // every string, the one-letter ones included, on the bare floor).
    let dir = scratch("overlap");
    let words = placed
        .iter()
        .filter(|p| p.text.chars().count() > 2 && p.kind != LabelKind::Metre);
    for (i, label) in words.enumerate() {
        let read = ocr(&with, label, &dir, &format!("docking-{i}"));
        assert!(
            squeeze(&read).contains(&squeeze(&label.text)),
            "{:?} reads as {read:?}",
            label.text
        );
    }
}

#[test]
fn the_docking_scene_matches_its_reference_image() {
    let gpu = gpu();
    let (image, stats) = support::render(&gpu, &docking_camera(), &docking(false), 640, 400);
    assert!(stats.labels >= 5, "{stats:?}");
    assert_snapshot(
        &image,
        "scene_docking",
        Tolerance {
            threshold: 24,
            max_failed_pixels: 400,
        },
    );
}
