//! Off-screen frame time of the scene renderer at 1280 x 720: building the instances,
//! uploading them, drawing and waiting for the GPU, for 1, 16 and 256 modules
//! (256 as sixteen chains of sixteen). Run with `cargo bench -p omnimod-scene --bench scene`.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use divan::black_box;
use omnimod_scene::draw;
use omnimod_scene::offscreen::{Headless, OffscreenTarget};
use omnimod_scene::snapshot::{RobotState, RobotView};
use omnimod_scene::{Camera, SceneRenderer, SceneSnapshot};
use omnimod_sim::glam::{DVec2, DVec3};
use omnimod_sim::{Chain, Kinematics, ModuleType, MotorLimit, Pose, Rollers, Twist, WheelPhases};

fn main() {
    divan::main();
}

const WIDTH: u32 = 1280;
const HEIGHT: u32 = 720;

/// `modules` modules as chains of at most 16, side by side, strafing and turning.
fn scene(modules: usize) -> SceneSnapshot {
    let twist = Twist::new(60.0, 40.0, 0.2);
    let mut robots = Vec::new();
    let mut left = modules;
    let mut row = 0.0;
    while left > 0 {
        let n = left.min(16);
        left -= n;
        let types: Vec<ModuleType> = (0..n)
            .map(|k| {
                if k % 2 == 0 {
                    ModuleType::I
                } else {
                    ModuleType::II
                }
            })
            .collect();
        let chain = Chain::with_types(&types).unwrap();
        let speeds = Kinematics::new(chain.clone())
            .inverse(twist, &MotorLimit::new(1e4, false).unwrap())
            .unwrap()
            .wheel_speeds;
        let mut phases = WheelPhases::new(chain.wheel_count());
        phases.advance(&speeds, &vec![1.0; speeds.len()], 0.7);
        robots.push(RobotView::new(
            &RobotState {
                chain: &chain,
                pose: Pose::new(0.0, row, 0.0),
                twist,
                wheel_speeds: &speeds,
                over_limit: &vec![false; speeds.len()],
                phases: &phases,
                latch_angles: &vec![0.9; chain.len()],
            },
            &Rollers::default(),
        ));
        row += 400.0;
    }
    SceneSnapshot {
        robots,
        ..SceneSnapshot::default()
    }
}

fn camera_for(snapshot: &SceneSnapshot) -> Camera {
    let mut camera = Camera::default();
    let rows = snapshot.robots.len() as f64;
    camera.frame(
        DVec2::new(-1200.0, -300.0),
        DVec2::new(1200.0, 400.0 * rows),
        f64::from(WIDTH) / f64::from(HEIGHT),
    );
    camera.target = DVec3::new(camera.target.x, camera.target.y, 40.0);
    camera
}

#[divan::bench(args = [1, 16, 256])]
fn frame_1280x720(bencher: divan::Bencher<'_, '_>, modules: usize) {
    let gpu = Headless::new().expect("a GPU adapter (lavapipe: apt install mesa-vulkan-drivers)");
    let mut renderer = SceneRenderer::new(&gpu.device, &gpu.adapter);
    let target = OffscreenTarget::new(&gpu, WIDTH, HEIGHT).unwrap();
    let snapshot = scene(modules);
    let camera = camera_for(&snapshot);
    let stats = renderer.render(&gpu.device, &gpu.queue, target.view(), &camera, &snapshot);
    eprintln!(
        "{modules} modules: {} draw calls, {} instances, {} samples, {}",
        stats.draw_calls,
        stats.instances,
        renderer.samples(),
        gpu.adapter_name()
    );
    bencher.bench_local(|| {
        let stats = renderer.render(
            &gpu.device,
            &gpu.queue,
            target.view(),
            &camera,
            black_box(&snapshot),
        );
        gpu.device
            .poll(wgpu::PollType::wait_indefinitely())
            .unwrap();
        stats
    });
}

/// The CPU part alone: a snapshot to instances.
#[divan::bench(args = [1, 16, 256])]
fn instances_only(bencher: divan::Bencher<'_, '_>, modules: usize) {
    let snapshot = scene(modules);
    bencher.bench_local(|| draw::build(black_box(&snapshot), DVec3::ZERO, DVec2::X).len());
}
