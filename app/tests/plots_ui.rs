//! The plots of a run and of the models' comparison: their keys off the data, the
//! wheels' names, labelled ticks and the read-out under the pointer, driven through
//! `egui_kittest` on the wgpu renderer as in `ui.rs`.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

mod support;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use omnimod::app::OmnimodApp;
use omnimod::state::Tab;
use omnimod_sim::{ModuleType, Twist};
use support::{
    Setup, driven, harness, has_text, keep_png, keys, scroll_into_view, text_of, visit_shapes,
};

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
fn a_six_wheel_key_pushed_the_wheel_plot_under_the_jacobian() {
    // The walk-through's window: a chain of three docked in the browser at 1280 x 800.
    let mut h = harness(Setup {
        size: [1280.0, 800.0],
        twist: Twist::new(60.0, 0.0, 0.4),
        ..Setup::default()
    });
    h.run_steps(10);
    let plot = h.get_by_label("Wheel speed plot").rect();
    let jacobian = h.get_by_label("Jacobian").rect();
    assert!(
        plot.right() <= jacobian.left(),
        "the plot {plot:?} runs under the Jacobian panel at {jacobian:?}"
    );
    for name in ["M1 L", "M3 R"] {
        let keyed = h.query_all_by_label(name).any(|n| keys(n.rect(), plot));
        assert!(keyed, "{name} in the key above the plot");
    }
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

#[test]
fn the_comparisons_legends_covered_its_paths() {
    let mut h = harness(Setup {
        modules: vec![ModuleType::I, ModuleType::II],
        tab: Tab::Routine,
        ..Setup::default()
    });
    h.get_by_label("paper-2").click();
    h.run_steps(2);
    h.get_by_label("Compare with the kinematic model").click();
    h.run_steps(4);
    // The comparison runs a slice of steps per frame until the routine is done.
    for _ in 0..2000 {
        if h.state().state().comparing().is_none() {
            break;
        }
        h.run_steps(1);
    }
    h.run_steps(2);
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
