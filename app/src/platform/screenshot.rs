//! `omnimod screenshot`: the scene at a moment of a scenario, rendered off-screen to a PNG.

use std::path::Path;

use omnimod_sim::{PAPER_SEGMENT_S, Scenario};

use crate::platform::cli::{ScreenshotArgs, Source};
use crate::state::{AppState, Playback, Tab};
pub use omnimod_scene::camera::framed;
use omnimod_scene::offscreen::{Headless, render_image};
use omnimod_scene::{SceneRenderer, SceneSnapshot};

/// The frame the screenshot's run is stepped at (s): the app's, at 60 frames a second.
const FRAME_S: f64 = 1.0 / 60.0;

/// Renders the screenshot `args` asks for; the message says what was written, or what went wrong.
pub fn run(args: &ScreenshotArgs) -> Result<String, String> {
    let scenario = load(&args.source)?;
    let end = scenario.duration();
    let t = args.t.unwrap_or(end);
    if t > end + 1e-9 {
        return Err(format!("--t {t} s is after the routine ends, at {end} s"));
    }
    let snapshot = snapshot_at(scenario, t);
    let gpu = Headless::new().map_err(|e| e.to_string())?;
    let mut renderer = SceneRenderer::new(&gpu.device, &gpu.adapter);
    let aspect = f64::from(args.width) / f64::from(args.height);
    let mut camera = framed(&snapshot, args.camera, aspect);
    camera.zoom(args.zoom);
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

/// The scene the app shows `t` seconds into `scenario`'s routine: the app's own state,
/// loaded and played frame by frame as the Play button plays it, so every robot, the
/// docking events and the mechanism, and the chosen model are in the picture.
pub fn snapshot_at(scenario: Scenario, t: f64) -> SceneSnapshot {
    let mut state = AppState::default();
    state.load(scenario);
    state.set_tab(Tab::Routine);
    state.playback(Playback::Play);
    // A frame of no time still works out the motion the arrows show at the start.
    state.frame(0.0);
    while state.player().playing && state.player().time < t - 1e-9 {
        let left = t - state.player().time;
        state.frame(left.min(FRAME_S));
    }
    state.snapshot()
}

/// The scenario a preset names or a file holds.
pub fn load(source: &Source) -> Result<Scenario, String> {
    match source {
        Source::Preset(p) => Ok(Scenario::preset(*p, PAPER_SEGMENT_S)),
        Source::File(path) => read_scenario(path),
    }
}

pub fn read_scenario(path: &Path) -> Result<Scenario, String> {
    let text = omnimod_sim::files::read_capped(path)
        .map_err(|e| format!("could not open {}: {e}", path.display()))?;
    Scenario::from_json(&text).map_err(|e| format!("{}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A lone module II behind module I, told to auto-dock: the scenario the replay of
    /// the main chain alone drew as a lone module I.
    fn auto_dock() -> Scenario {
        let text = r#"{
            "version": 2,
            "chain": ["I"],
            "routine": [{"twist": {"vx": 0.0, "vy": 0.0, "omega": 0.0}, "duration": 25.0}],
            "robots": [{"chain": ["II"], "pose": {"x": -400.0, "y": 30.0, "theta": 0.2}}],
            "events": [{"at": 0.5, "auto_dock": {"front": 0, "rear": 1}}]
        }"#;
        match Scenario::from_json(text) {
            Ok(s) => s,
            Err(e) => panic!("the scenario is refused: {e}"),
        }
    }

    #[test]
    fn the_readmes_omni_3_scenario_shows_three_wheels_whose_rollers_turned() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/scenarios/omni-3.json");
        let scenario = match read_scenario(&path) {
            Ok(s) => s,
            Err(e) => panic!("{e}"),
        };
        let end = scenario.duration();
        let robot = &snapshot_at(scenario, end).robots[0];
        assert_eq!(robot.modules[0].kind.name(), "omni-3");
        assert_eq!(robot.wheels.len(), 3);
        // The strafe turned the rollers, and the picture ends standing still.
        assert!(robot.wheels.iter().any(|w| w.roller_phase.abs() > 0.1));
        assert!(robot.twist.vx.abs() + robot.twist.vy.abs() < 1e-9);
    }

    #[test]
    fn screenshot_of_an_auto_dock_drew_only_the_main_chain() {
        let start = snapshot_at(auto_dock(), 0.0);
        assert_eq!(
            start.robots.len(),
            2,
            "both robots on the floor at the start"
        );
        let end = snapshot_at(auto_dock(), 25.0);
        assert_eq!(end.robots.len(), 1, "the two have docked into one robot");
        let pair = &end.robots[0];
        assert_eq!(pair.modules.len(), 2);
        // The rear module's latch arm has turned its 53 deg: the caster is up.
        let latch = pair.modules[1].latch_angle.to_degrees();
        assert!((latch - 53.0).abs() < 1.0, "latch at {latch} deg");
    }
}
