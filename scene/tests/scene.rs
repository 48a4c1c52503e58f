//! The scene renderer off-screen, on whatever adapter the machine has (lavapipe in CI):
//! reference images of the paper's four routines, and checks of what a student must
//! see: the caster lifting, rollers spinning only when they should, bounded trails.
//!
//! A missing adapter fails the run (install lavapipe: `apt install mesa-vulkan-drivers`).
//! `UPDATE_SNAPSHOTS=1` rewrites the reference images.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

mod support;

use omnimod_scene::camera::framed;
use omnimod_scene::offscreen::{GpuError, OffscreenTarget, render_image};
use omnimod_scene::snapshot::{RobotState, RobotView};
use omnimod_scene::{Camera, Projection, SceneRenderer, SceneSnapshot};
use omnimod_sim::glam::{DVec2, DVec3};
use omnimod_sim::{
    Chain, Kinematics, Latch, ModuleType, MotorLimit, PAPER_SEGMENT_S, Pose, Preset, Rollers,
    Scenario, Twist, WheelPhases,
};
use support::snapshot::{Tolerance, assert_snapshot};
use support::{gpu, render, replay};

/// Mean absolute difference per channel (0 to 255) inside `rect` (x, y, w, h), or the whole image.
fn difference(
    a: &image::RgbaImage,
    b: &image::RgbaImage,
    rect: Option<(u32, u32, u32, u32)>,
) -> f64 {
    let (x0, y0, w, h) = rect.unwrap_or((0, 0, a.width(), a.height()));
    let mut sum = 0u64;
    for y in y0..(y0 + h).min(a.height()) {
        for x in x0..(x0 + w).min(a.width()) {
            let (p, q) = (a.get_pixel(x, y), b.get_pixel(x, y));
            for c in 0..3 {
                sum += u64::from(p[c].abs_diff(q[c]));
            }
        }
    }
    sum as f64 / (f64::from(w) * f64::from(h) * 3.0)
}

/// How many pixels differ clearly (by more than 24 in some channel).
fn changed_pixels(a: &image::RgbaImage, b: &image::RgbaImage) -> usize {
    a.pixels()
        .zip(b.pixels())
        .filter(|(p, q)| (0..3).any(|c| p[c].abs_diff(q[c]) > 24))
        .count()
}

/// Where a world point lands in a `w` x `h` image.
fn project(camera: &Camera, p: DVec3, w: u32, h: u32) -> (f64, f64) {
    let view = camera.view(w as f32 / h as f32);
    let clip = view.view_proj * (p - view.origin).as_vec3().extend(1.0);
    let ndc = clip.truncate() / clip.w;
    (
        (f64::from(ndc.x) + 1.0) / 2.0 * f64::from(w),
        (1.0 - f64::from(ndc.y)) / 2.0 * f64::from(h),
    )
}

fn robot(types: &[ModuleType], twist: Twist, phases: &WheelPhases, latch_angle: f64) -> RobotView {
    let chain = Chain::with_types(types).expect("chain");
    let speeds = Kinematics::new(chain.clone())
        .inverse(twist, &MotorLimit::new(1e4, false).expect("limit"))
        .expect("ik")
        .wheel_speeds;
    let n = chain.wheel_count();
    RobotView::new(
        &RobotState {
            chain: &chain,
            pose: Pose::ORIGIN,
            twist,
            wheel_speeds: &speeds,
            over_limit: &vec![false; n],
            phases,
            latch_angles: &vec![latch_angle; types.len()],
        },
        &Rollers::default(),
    )
}

fn scene(robot: RobotView) -> SceneSnapshot {
    SceneSnapshot {
        robots: vec![robot],
        ..SceneSnapshot::default()
    }
}

fn close_camera(target: DVec3) -> Camera {
    Camera {
        target,
        distance: 420.0,
        ..Camera::default()
    }
}

#[test]
fn the_four_paper_routines_match_their_reference_images() {
    let gpu = gpu();
    for (preset, t, camera) in [
        (Preset::Paper1, 12.0, Projection::Orbit),
        (Preset::Paper2, 3.0, Projection::Orbit),
        (Preset::Paper3, 12.0, Projection::Top),
        (Preset::Paper4, 17.0, Projection::Orbit),
    ] {
        let scenario = Scenario::preset(preset, PAPER_SEGMENT_S);
        let snapshot = replay::snapshot_at(&scenario, t).expect("replay");
        let camera = framed(&snapshot, camera, 16.0 / 9.0);
        let (image, stats) = render(&gpu, &camera, &snapshot, 640, 360);
        // The floor, one call per mesh kind, one for all the labels.
        assert!(stats.draw_calls <= 8, "{stats:?}");
        // lavapipe renders the same pixels run to run; the tolerance absorbs other drivers' rounding.
        assert_snapshot(
            &image,
            &format!("scene_{}", preset.name()),
            Tolerance {
                threshold: 24,
                max_failed_pixels: 400,
            },
        );
    }
}

#[test]
fn the_caster_region_changes_when_the_latch_locks() {
    let gpu = gpu();
    let latch = Latch::default();
    let phases = WheelPhases::new(2);
    let camera = Camera {
        yaw: -1.75,
        pitch: 0.25,
        ..close_camera(DVec3::new(-20.0, 0.0, 30.0))
    };
    let (w, h) = (480, 320);
    let down = scene(robot(&[ModuleType::I], Twist::ZERO, &phases, 0.0));
    let up = scene(robot(&[ModuleType::I], Twist::ZERO, &phases, latch.travel));
    let (a, _) = render(&gpu, &camera, &down, w, h);
    let (b, _) = render(&gpu, &camera, &up, w, h);
    // The ball's centre, down and lifted, seen by the camera: the region around both.
    let pivot_x = omnimod_scene::body::LATCH_PIVOT_X;
    let ball = |angle: f64| {
        let (back, dz) = latch.ball_offset(angle);
        DVec3::new(pivot_x - back, 0.0, latch.pivot_height() + dz)
    };
    let (p0, p1) = (
        project(&camera, ball(0.0), w, h),
        project(&camera, ball(latch.travel), w, h),
    );
    let x = (p0.0.min(p1.0) - 30.0).max(0.0) as u32;
    let y = (p0.1.min(p1.1) - 30.0).max(0.0) as u32;
    let region = (
        x,
        y,
        ((p0.0 - p1.0).abs() + 60.0) as u32,
        ((p0.1 - p1.1).abs() + 60.0) as u32,
    );
    let caster = difference(&a, &b, Some(region));
    assert!(
        caster > 8.0,
        "the caster region barely changed: {caster:.2}"
    );
    // The front of the module does not move.
    let front = project(&camera, DVec3::new(60.0, 0.0, 60.0), w, h);
    let far = ((front.0 - 20.0) as u32, (front.1 - 20.0) as u32, 40, 40);
    assert!(difference(&a, &b, Some(far)) < 0.5, "the front changed too");
}

/// The wheel angles and roller angles after `t` seconds of `twist`, as sim-core computes them.
fn phases_after(types: &[ModuleType], twist: Twist, t: f64) -> WheelPhases {
    let chain = Chain::with_types(types).expect("chain");
    let speeds = Kinematics::new(chain.clone())
        .inverse(twist, &MotorLimit::new(1e4, false).expect("limit"))
        .expect("ik")
        .wheel_speeds;
    let rates = omnimod_sim::roller_rates(&chain, twist, &speeds, &Rollers::default());
    let mut phases = WheelPhases::new(chain.wheel_count());
    phases.advance(&speeds, &rates, t);
    phases
}

#[test]
fn rollers_spin_in_a_strafe_and_stand_still_in_a_forward_drive() {
    let gpu = gpu();
    let pair = [ModuleType::I, ModuleType::II];
    let camera = Camera {
        yaw: -1.2,
        pitch: 0.35,
        ..close_camera(DVec3::new(66.0, -66.0, 27.0))
    };
    // Half a wheel turn looks the same for the wheel itself (10 rollers, 4 hub sectors),
    // so any change comes from the rollers turning about their own axles.
    let r = omnimod_sim::Geometry::default().r;
    let speed = 100.0;
    let half_turn = std::f64::consts::PI * r / speed;
    for (twist, spins) in [
        (Twist::new(speed, 0.0, 0.0), false),
        (Twist::new(0.0, speed, 0.0), true),
    ] {
        let start = scene(robot(&pair, twist, &phases_after(&pair, twist, 0.0), 1.0));
        let later = scene(robot(
            &pair,
            twist,
            &phases_after(&pair, twist, half_turn),
            1.0,
        ));
        let (a, _) = render(&gpu, &camera, &start, 480, 320);
        let (b, _) = render(&gpu, &camera, &later, 480, 320);
        let changed = changed_pixels(&a, &b);
        eprintln!("{twist:?}: {changed} pixels changed");
        if spins {
            assert!(
                changed > 100,
                "{twist:?}: the rollers should have turned; {changed} pixels changed"
            );
        } else {
            assert!(
                changed < 20,
                "{twist:?}: only the wheel's symmetry should show; {changed} pixels changed"
            );
        }
    }
}

#[test]
fn a_longer_run_does_not_grow_the_trail_past_its_bound() {
    let circle = |duration: f64| Scenario {
        routine: vec![omnimod_sim::Segment {
            command: omnimod_sim::Command::Twist(Twist::new(100.0, 0.0, 0.2)),
            duration,
        }],
        ..Scenario::preset(Preset::Paper2, PAPER_SEGMENT_S)
    };
    let trail_points = |s: &SceneSnapshot| s.trails.iter().map(|t| t.points.len()).sum::<usize>();
    let short = replay::snapshot_at(&circle(60.0), 60.0).expect("replay");
    let long = replay::snapshot_at(&circle(3600.0), 3600.0).expect("replay");
    let bound = omnimod_scene::trail::TRAIL_CAPACITY;
    for trail in &long.trails {
        assert!(trail.points.len() <= bound, "{} points", trail.points.len());
    }
    assert!(trail_points(&long) <= 3 * bound);
    // Thinning keeps both ends: the start, and the robot's position now.
    for s in [&short, &long] {
        let reference = s.trails.last().expect("a reference trail");
        assert_eq!(reference.points.first().map(|p| p.1), Some(DVec2::ZERO));
        let here = s.robots[0].pose.position();
        assert!(
            reference
                .points
                .last()
                .is_some_and(|p| p.1.distance(here) < 1e-9)
        );
    }
    let gpu = gpu();
    let camera = framed(&long, Projection::Top, 1.0);
    let (_, stats) = render(&gpu, &camera, &long, 256, 256);
    assert!(stats.instances < 3 * bound as u32 + 2000, "{stats:?}");
}

#[test]
fn draw_calls_do_not_grow_with_the_number_of_modules() {
    let gpu = gpu();
    let mut calls = Vec::new();
    for n in [1usize, 16, 64] {
        let types = vec![ModuleType::I; n];
        let snapshot = scene(robot(
            &types,
            Twist::new(50.0, 0.0, 0.1),
            &WheelPhases::new(2 * n),
            0.0,
        ));
        let mut camera = Camera::default();
        camera.frame(DVec2::splat(-4500.0), DVec2::splat(4500.0), 1.0);
        let (_, stats) = render(&gpu, &camera, &snapshot, 128, 128);
        calls.push(stats.draw_calls);
    }
    assert!(calls.windows(2).all(|w| w[0] == w[1]), "{calls:?}");
}

#[test]
fn impossible_targets_are_refused_with_a_message() {
    let gpu = gpu();
    for (w, h) in [(0, 10), (10, 0), (gpu.max_side() + 1, 4)] {
        match OffscreenTarget::new(&gpu, w, h) {
            Err(GpuError::Size { .. }) => {}
            other => panic!("{w} x {h}: {other:?}"),
        }
    }
    // Without multisampling (an adapter that lacks it) the scene still draws.
    let mut single = SceneRenderer::with_samples(&gpu.device, 1);
    let snapshot = replay::snapshot_at(&Scenario::preset(Preset::Paper2, PAPER_SEGMENT_S), 1.0)
        .expect("replay");
    let camera = framed(&snapshot, Projection::Orbit, 1.0);
    let (image, _) = render_image(&gpu, &mut single, &camera, &snapshot, 96, 96)
        .expect("a single-sample render");
    let mut colours: Vec<[u8; 4]> = image.pixels().map(|p| p.0).collect();
    colours.sort_unstable();
    colours.dedup();
    assert!(colours.len() > 20, "the single-sample image is nearly flat");
    // One pixel is a valid image.
    let (image, _) = render(&gpu, &Camera::default(), &SceneSnapshot::default(), 1, 1);
    assert_eq!(image.dimensions(), (1, 1));
}

#[test]
fn a_lost_device_is_an_error_not_a_panic() {
    let gpu = gpu();
    let mut renderer = SceneRenderer::new(&gpu.device, &gpu.adapter);
    let snapshot = replay::snapshot_at(&Scenario::preset(Preset::Paper2, PAPER_SEGMENT_S), 1.0)
        .expect("replay");
    assert!(render_image(&gpu, &mut renderer, &Camera::default(), &snapshot, 64, 64).is_ok());
    gpu.device.destroy();
    let result = render_image(&gpu, &mut renderer, &Camera::default(), &snapshot, 64, 64);
    assert!(
        result.is_err(),
        "rendering on a destroyed device reported success"
    );
}
