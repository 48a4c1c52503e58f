//! `omnimod screenshot`: the scene at a moment of a scenario, rendered off-screen to a PNG.

use std::io::Read as _;
use std::path::Path;

use omnimod_sim::{PAPER_SEGMENT_S, Scenario, limits};

use crate::cli::{ScreenshotArgs, Source};
pub use omnimod_scene::camera::framed;
use omnimod_scene::offscreen::{Headless, render_image};
use omnimod_scene::{SceneRenderer, replay};

/// Renders the screenshot `args` asks for; the message says what was written, or what went wrong.
pub fn run(args: &ScreenshotArgs) -> Result<String, String> {
    let scenario = load(&args.source)?;
    let end = scenario.duration();
    let t = args.t.unwrap_or(end);
    if t > end + 1e-9 {
        return Err(format!("--t {t} s is after the routine ends, at {end} s"));
    }
    let snapshot = replay::snapshot_at(&scenario, t).map_err(|e| e.to_string())?;
    let gpu = Headless::new().map_err(|e| e.to_string())?;
    let mut renderer = SceneRenderer::new(&gpu.device, &gpu.adapter);
    let aspect = f64::from(args.width) / f64::from(args.height);
    let camera = framed(&snapshot, args.camera, aspect);
    let (image, stats) = render_image(
        &gpu,
        &mut renderer,
        &camera,
        &snapshot,
        args.width,
        args.height,
    )
    .map_err(|e| e.to_string())?;
    image
        .save_with_format(&args.out, image::ImageFormat::Png)
        .map_err(|e| format!("could not write {}: {e}", args.out.display()))?;
    Ok(format!(
        "wrote {} ({} x {}, t = {t} s, {} draw calls, {} instances, {} samples, on {})",
        args.out.display(),
        args.width,
        args.height,
        stats.draw_calls,
        stats.instances,
        renderer.samples(),
        gpu.adapter_name()
    ))
}

/// The scenario a preset names or a file holds.
pub fn load(source: &Source) -> Result<Scenario, String> {
    match source {
        Source::Preset(p) => Ok(Scenario::preset(*p, PAPER_SEGMENT_S)),
        Source::File(path) => read_scenario(path),
    }
}

pub fn read_scenario(path: &Path) -> Result<Scenario, String> {
    let file =
        std::fs::File::open(path).map_err(|e| format!("could not open {}: {e}", path.display()))?;
    let mut text = String::new();
    // One byte past the limit is enough to know the file is too large.
    file.take(limits::FILE_BYTES as u64 + 1)
        .read_to_string(&mut text)
        .map_err(|e| format!("could not read {}: {e}", path.display()))?;
    Scenario::from_json(&text).map_err(|e| format!("{}: {e}", path.display()))
}
