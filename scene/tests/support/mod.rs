//! What the scene's integration tests share: the headless device, one-shot renders,
//! reference images, and a replay of the paper's routines.
#![allow(
    dead_code,
    reason = "every test binary includes the support, and each uses part of it"
)]

pub mod pixels;
pub mod replay;
pub mod snapshot;

use omnimod_scene::gpu::FrameStats;
use omnimod_scene::offscreen::{Headless, render_image};
use omnimod_scene::{Camera, SceneRenderer, SceneSnapshot};

/// The headless device. No adapter is a failure, never a skip: the test command installs
/// lavapipe, so a machine without one is set up wrong.
pub fn gpu() -> Headless {
    match Headless::new() {
        Ok(gpu) => gpu,
        Err(e) => panic!("no GPU adapter: {e}"),
    }
}

/// `snapshot` drawn once by a new renderer into a `w` x `h` image.
pub fn render(
    gpu: &Headless,
    camera: &Camera,
    snapshot: &SceneSnapshot,
    w: u32,
    h: u32,
) -> (image::RgbaImage, FrameStats) {
    let mut renderer = SceneRenderer::new(&gpu.device, &gpu.adapter);
    match render_image(gpu, &mut renderer, camera, snapshot, w, h) {
        Ok(out) => out,
        Err(e) => panic!("render failed: {e}"),
    }
}
