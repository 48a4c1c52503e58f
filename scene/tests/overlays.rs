//! What the scene adds for a student working towards something: an exercise's target
//! (a ghost robot with its tolerance circle and heading wedge), the docking guide
//! (the socket's axis and the male tip's offset from it), and the high-contrast theme,
//! whose floor is dark and whose lines and labels are bright. Each is measured in the
//! pixels of an off-screen render, with and without the thing drawn.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

mod support;

use omnimod_scene::offscreen::{Headless, render_image};
use omnimod_scene::snapshot::{GoalView, GuideView, RobotState, RobotView, ZoneView};
use omnimod_scene::text::texts;
use omnimod_scene::{Camera, PlacedLabel, Projection, SceneRenderer, SceneSnapshot, SceneTheme};
use omnimod_sim::glam::{DVec2, DVec3};
use omnimod_sim::{Chain, ModuleType, Pose, Rollers, Twist, WheelPhases};
use support::gpu;
use support::pixels::{contrast, luminance};

const W: u32 = 640;
const H: u32 = 480;

fn robot(types: &[ModuleType], pose: Pose) -> RobotView {
    let chain = Chain::with_types(types).expect("chain");
    let n = chain.wheel_count();
    RobotView::new(
        &RobotState {
            chain: &chain,
            pose,
            twist: Twist::ZERO,
            wheel_speeds: &vec![0.0; n],
            over_limit: &vec![false; n],
            phases: &WheelPhases::new(n),
            latch_angles: &[],
        },
        &Rollers::default(),
    )
}

fn top(target: DVec2, distance: f64) -> Camera {
    Camera {
        projection: Projection::Top,
        target: target.extend(0.0),
        distance,
        ..Camera::default()
    }
}

fn draw(
    gpu: &Headless,
    camera: &Camera,
    snapshot: &SceneSnapshot,
    theme: SceneTheme,
) -> (image::RgbaImage, Vec<PlacedLabel>) {
    let mut renderer = SceneRenderer::new(&gpu.device, &gpu.adapter);
    renderer.set_theme(theme);
    let (image, _) = render_image(gpu, &mut renderer, camera, snapshot, W, H).expect("render");
    (image, renderer.labels().to_vec())
}

/// Where the floor point `p` (world mm) lands in the image.
fn pixel(camera: &Camera, p: DVec2) -> (i64, i64) {
    let view = camera.view(W as f32 / H as f32);
    let clip = view.view_proj * (p.extend(2.0) - view.origin).as_vec3().extend(1.0);
    let ndc = clip.truncate() / clip.w;
    (
        ((f64::from(ndc.x) + 1.0) / 2.0 * f64::from(W)).round() as i64,
        ((1.0 - f64::from(ndc.y)) / 2.0 * f64::from(H)).round() as i64,
    )
}

/// How many pixels within `r` pixels of the floor point `p` pass `test`.
fn count_near(
    image: &image::RgbaImage,
    camera: &Camera,
    p: DVec2,
    r: i64,
    test: impl Fn([u8; 3]) -> bool,
) -> usize {
    let (cx, cy) = pixel(camera, p);
    let mut n = 0;
    for y in cy - r..=cy + r {
        for x in cx - r..=cx + r {
            if x < 0 || y < 0 || x >= i64::from(W) || y >= i64::from(H) {
                continue;
            }
            let px = image.get_pixel(x as u32, y as u32);
            if test([px[0], px[1], px[2]]) {
                n += 1;
            }
        }
    }
    n
}

/// The goal's teal (sRGB 0, 125, 160), blended a little with the pale floor at a line's edge.
fn teal(p: [u8; 3]) -> bool {
    let [r, g, b] = p.map(i32::from);
    r < 150 && b > r + 50 && g > r + 30
}

/// The guide's blue (sRGB 60, 70, 200).
fn blue(p: [u8; 3]) -> bool {
    let [r, g, b] = p.map(i32::from);
    b > r + 60 && b > g + 60
}

/// The over-the-tolerance red (sRGB 220, 50, 50).
fn red(p: [u8; 3]) -> bool {
    let [r, g, b] = p.map(i32::from);
    r > g + 80 && r > b + 80
}

/// Mean relative luminance of the `2r + 1` square around a pixel.
fn mean_luminance(image: &image::RgbaImage, (cx, cy): (i64, i64), r: i64) -> f64 {
    let mut sum = 0.0;
    let mut n = 0.0;
    for y in (cy - r).max(0)..=(cy + r).min(i64::from(H) - 1) {
        for x in (cx - r).max(0)..=(cx + r).min(i64::from(W) - 1) {
            sum += luminance(image.get_pixel(x as u32, y as u32));
            n += 1.0;
        }
    }
    sum / n
}

#[test]
fn the_exercises_target_was_not_drawn_in_the_scene() {
    let gpu = gpu();
    let pose = Pose::new(300.0, 150.0, 0.5);
    let tolerance = 5f64.to_radians();
    let goal = GoalView {
        ghost: robot(&[ModuleType::I], pose),
        position: Some(20.0),
        heading: Some(tolerance),
    };
    let along = DVec2::from_angle(pose.theta);
    let camera = top(pose.position() + along * 100.0, 300.0);
    let with = SceneSnapshot {
        goal: Some(goal),
        ..SceneSnapshot::default()
    };
    let (drawn, labels) = draw(&gpu, &camera, &with, SceneTheme::default());
    let (bare, bare_labels) = draw(
        &gpu,
        &camera,
        &SceneSnapshot::default(),
        SceneTheme::default(),
    );
    let centre = pose.position();
    // Where each part of the target lies on the floor.
    let ring: Vec<DVec2> = (0..8)
        .map(|i| centre + DVec2::from_angle(f64::from(i) * 0.785 + 0.3) * 20.0)
        .collect();
    let wedge: Vec<DVec2> = [tolerance, -tolerance]
        .iter()
        .map(|a| centre + DVec2::from_angle(pose.theta + a) * 250.0)
        .collect();
    let ghost_corner = pose.transform_point(DVec2::new(64.0, 40.0));
    let ghost_rim = pose.transform_point(DVec2::new(27.3, 66.0));
    let places: Vec<(&str, DVec2)> = ring
        .iter()
        .map(|p| ("the tolerance circle", *p))
        .chain(wedge.iter().map(|p| ("the heading wedge", *p)))
        .chain([
            ("the ghost's chassis", ghost_corner),
            ("the ghost's wheel", ghost_rim),
        ])
        .collect();
    for (what, at) in &places {
        let n = count_near(&drawn, &camera, *at, 2, teal);
        assert!(n > 0, "no goal colour at {what} ({at})");
        assert_eq!(
            count_near(&bare, &camera, *at, 2, teal),
            0,
            "{what} without a goal"
        );
    }
    // The ghost is an outline: inside the chassis the floor shows through.
    let inside = pose.transform_point(DVec2::new(-30.0, -20.0));
    assert_eq!(count_near(&drawn, &camera, inside, 2, teal), 0);
    assert!(labels.iter().any(|l| l.text == texts::GOAL), "{labels:?}");
    assert!(!bare_labels.iter().any(|l| l.text == texts::GOAL));
}

/// A lone module II 200 mm behind a lone module I's socket, 30 mm to its left.
fn approach(guide: bool) -> SceneSnapshot {
    let socket = DVec2::new(-66.0, 0.0);
    let rear = Pose::new(-66.0 - 200.0 - 66.0, 30.0, 0.0);
    SceneSnapshot {
        robots: vec![
            robot(&[ModuleType::I], Pose::ORIGIN),
            robot(&[ModuleType::II], rear),
        ],
        guides: if guide {
            vec![GuideView {
                socket,
                heading: 0.0,
                lateral: 30.0,
                gap: 200.0,
                tolerance: 6.0,
            }]
        } else {
            Vec::new()
        },
        ..SceneSnapshot::default()
    }
}

#[test]
fn a_refused_dock_drew_no_sockets_axis_nor_the_modules_offset() {
    let gpu = gpu();
    let camera = top(DVec2::new(-200.0, 0.0), 300.0);
    let (drawn, labels) = draw(&gpu, &camera, &approach(true), SceneTheme::default());
    let (bare, bare_labels) = draw(&gpu, &camera, &approach(false), SceneTheme::default());
    // The axis is dashed: each 40 mm stretch of it holds a dash.
    for x in [-120.0, -180.0, -230.0, -450.0] {
        let at = DVec2::new(x, 0.0);
        assert!(
            count_near(&drawn, &camera, at, 8, blue) > 0,
            "no axis at {at}"
        );
        assert_eq!(count_near(&bare, &camera, at, 8, blue), 0);
    }
    // The offset, from the tip at y = 30 down to the axis: red, as 30 mm is past the 6 mm tolerance.
    let middle = DVec2::new(-256.0, 15.0);
    assert!(
        count_near(&drawn, &camera, middle, 2, red) > 0,
        "no offset segment"
    );
    assert_eq!(count_near(&bare, &camera, middle, 2, red), 0);
    assert!(labels.iter().any(|l| l.text == "30 mm"), "{labels:?}");
    assert!(!bare_labels.iter().any(|l| l.text.ends_with(" mm")));
}

#[test]
fn the_high_contrast_scene_stayed_light() {
    let gpu = gpu();
    let snapshot = SceneSnapshot {
        robots: vec![robot(&[ModuleType::I, ModuleType::II], Pose::ORIGIN)],
        zones: vec![ZoneView {
            socket: DVec2::new(-132.0, 0.0),
            heading: 0.0,
            lateral: 6.0,
            gap: 12.0,
            inside: false,
        }],
        ..SceneSnapshot::default()
    };
    let camera = Camera {
        target: DVec3::new(0.0, 0.0, 40.0),
        distance: 1100.0,
        ..Camera::default()
    };
    let (light, _) = draw(&gpu, &camera, &snapshot, SceneTheme::default());
    let (dark, labels) = draw(&gpu, &camera, &snapshot, SceneTheme::high_contrast());
    // The floor a little way from the robot, and the sky at the top.
    let floor = pixel(&camera, DVec2::new(250.0, -350.0));
    let sky = (i64::from(W) / 2, 4);
    assert!(
        mean_luminance(&light, floor, 6) > 0.5,
        "the usual floor is pale"
    );
    for (what, at) in [("floor", floor), ("background", sky)] {
        let l = mean_luminance(&dark, at, 6);
        assert!(
            l < 0.03,
            "the high-contrast {what} is dark: luminance {l:.3}"
        );
    }
    // The robot's decks stand out from the dark floor.
    let floor_l = mean_luminance(&dark, floor, 6);
    for x in [66.0, -66.0] {
        let deck = pixel(&camera, DVec2::new(x + 35.0, -25.0));
        let c = contrast(mean_luminance(&dark, deck, 2), floor_l);
        assert!(c > 3.0, "the deck at x = {x} against the floor: {c:.1}:1");
    }
    // Every label has white ink on the dark: its box holds near-white pixels.
    assert!(labels.len() >= 3, "{labels:?}");
    for label in &labels {
        let [x0, y0, x1, y1] = label.rect.map(|v| v.max(0.0) as u32);
        let brightest = (y0..y1.min(H))
            .flat_map(|y| (x0..x1.min(W)).map(move |x| (x, y)))
            .map(|(x, y)| luminance(dark.get_pixel(x, y)))
            .fold(0.0, f64::max);
        assert!(
            brightest > 0.8,
            "{:?} has no bright ink: {brightest:.2}",
            label.text
        );
    }
    // The metre lines are bright on the dark floor.
    let line = pixel(&camera, DVec2::new(400.0, 1000.0));
    assert!((0..i64::from(W)).contains(&line.0) && (0..i64::from(H)).contains(&line.1));
    let brightest = (line.0 - 3..=line.0 + 3)
        .flat_map(|x| (line.1 - 6..=line.1 + 6).map(move |y| (x, y)))
        .filter(|&(x, y)| x >= 0 && y >= 0 && x < i64::from(W) && y < i64::from(H))
        .map(|(x, y)| luminance(dark.get_pixel(x as u32, y as u32)))
        .fold(0.0, f64::max);
    assert!(
        brightest > 0.25,
        "the 1 m line on the dark floor: {brightest:.2}"
    );
}
