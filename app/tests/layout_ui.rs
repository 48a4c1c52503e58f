//! The layout at any window size and UI scale, the header above the scene (its pose
//! while scrubbing, its size as the pose grows) and the routine's clock, driven
//! through `egui_kittest` on the wgpu renderer as in `ui.rs`.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

mod support;

use egui_kittest::kittest::Queryable as _;
use omnimod::command::Command;
use omnimod::state::Tab;
use omnimod::state::settings::{Settings, Theme};
use omnimod_sim::{Pose, Twist};
use support::{MIN_SCENE, Setup, driven, harness, keep_png, screen, scroll_into_view};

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
