//! The comparison window as a student uses it: the model set against the kinematic
//! one, both frames' RMSE beside the paper's, and the segment length the paper leaves
//! open, said in the window and changed there (a bad length is refused and says why).
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

mod support;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use omnimod::app::OmnimodApp;
use omnimod::state::Tab;
use omnimod::state::comparison::ComparisonView;
use omnimod_sim::{Model, ModuleType};
use support::{Setup, harness};

fn click(h: &mut Harness<'_, OmnimodApp>, label: &str) {
    h.get_by_label(label).click();
    // The click's command applies at the end of its frame; the window sizes itself over the next ones.
    h.run_steps(4);
    settle(h);
}

/// Lets a comparison under way finish: it runs a slice of steps per frame.
fn settle(h: &mut Harness<'_, OmnimodApp>) {
    for _ in 0..2000 {
        if h.state().state().comparing().is_none() {
            break;
        }
        h.run_steps(1);
    }
    assert!(
        h.state().state().comparing().is_none(),
        "the comparison ran to its end"
    );
    h.run_steps(2);
}

fn view(h: &Harness<'_, OmnimodApp>) -> ComparisonView {
    h.state()
        .state()
        .comparison()
        .expect("the comparison is open")
        .clone()
}

/// Types `text` over the segment length field's and presses Enter.
fn type_segment(h: &mut Harness<'_, OmnimodApp>, text: &str) {
    h.get_by_label("Every segment lasts (s)").focus();
    h.run_steps(1);
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.run_steps(1);
    h.get_by_label("Every segment lasts (s)").type_text(text);
    h.run_steps(1);
    h.key_press(egui::Key::Enter);
    h.run_steps(4);
    settle(h);
}

fn notice(h: &Harness<'_, OmnimodApp>) -> String {
    h.state()
        .state()
        .notice()
        .map(|n| n.text.clone())
        .unwrap_or_default()
}

#[test]
fn the_window_compares_either_model_in_both_frames_at_a_segment_length_it_says() {
    let mut h = harness(Setup {
        modules: vec![ModuleType::I, ModuleType::II],
        size: [1600.0, 1000.0],
        tab: Tab::Routine,
        ..Setup::default()
    });
    click(&mut h, "paper-2");
    click(&mut h, "Compare with the kinematic model");
    let first = view(&h);
    assert_eq!(first.model, Model::Contact);
    assert!(h.query_by_label("Kinematic vs contact model").is_some());
    // Both frames side by side, and the paper's table beside them.
    for header in [
        "world frame (X_I, Y_I)",
        "robot frame (x_R, y_R)",
        "the paper (multibody vs analytical)",
    ] {
        assert!(h.query_by_label(header).is_some(), "{header}");
    }
    let shown = |v: f64| format!("{v:.2}");
    assert!(
        h.query_by_label(&shown(first.rmse.vx)).is_some(),
        "world vx"
    );
    assert!(
        h.query_by_label(&shown(first.rmse_body.vx)).is_some(),
        "body vx"
    );
    assert!(h.query_by_label("24.79").is_some(), "the paper's y");
    // The paper gives no segment durations: the window says the 5 s are ours.
    assert!(first.segment_assumed);
    assert!(
        h.query_by_label_contains("5 s per segment is this simulator's assumption")
            .is_some()
    );

    // The multibody model, against the same kinematic run.
    click(&mut h, "multibody model");
    let multibody = view(&h);
    assert_eq!(multibody.model, Model::Multibody);
    assert!(h.query_by_label("Kinematic vs multibody model").is_some());
    assert_eq!(multibody.segment_s, Some(5.0));

    // Another segment length reruns it, in the model chosen, and is no longer an assumption.
    type_segment(&mut h, "3");
    let three = view(&h);
    assert_eq!(three.model, Model::Multibody);
    assert_eq!(three.segment_s, Some(3.0));
    assert!(!three.segment_assumed);
    let dt = omnimod_sim::MultibodyParams::default().dt;
    let samples = (12.0 / dt).round() as usize + 1;
    assert_eq!(
        three.samples, samples,
        "12 s at the multibody step and t = 0"
    );
    assert!((three.duration - 12.0).abs() < 1e-9);
    assert!(
        h.query_by_label_contains("3 s per segment, as chosen")
            .is_some()
    );
    // The paper's routine at any length is still the paper's: its values stay.
    assert!(h.query_by_label("24.79").is_some());
    // The chosen length stays when the model changes back.
    click(&mut h, "contact model");
    assert_eq!(view(&h).segment_s, Some(3.0));
    assert_eq!(view(&h).model, Model::Contact);
    let before = view(&h);

    // Bad lengths are refused with their reason and change nothing.
    for (text, says) in [
        ("0", "a segment must last more than 0 s"),
        ("NaN", "'NaN' is not a finite number of seconds"),
        ("1e300", "at most 150 s per segment"),
        ("soon", "'soon' is not a number of seconds"),
    ] {
        type_segment(&mut h, text);
        let said = notice(&h);
        assert!(said.contains(says), "{text}: {said}");
        assert_eq!(view(&h), before, "{text} changed the comparison");
    }
    // The routine itself keeps the presets' lengths: the window times only the comparison.
    let routine = &h.state().state().player().routine;
    assert!(routine.iter().all(|s| (s.duration - 5.0).abs() < 1e-12));
}

#[test]
fn a_comparison_under_way_shows_how_far_it_is_and_can_be_stopped() {
    let mut h = harness(Setup {
        modules: vec![ModuleType::I, ModuleType::II],
        size: [1600.0, 1000.0],
        tab: Tab::Routine,
        ..Setup::default()
    });
    h.get_by_label("paper-2").click();
    h.run_steps(4);
    h.get_by_label("Compare with the kinematic model").click();
    // The click's frame starts it; the window's first frame only sizes it; the third shows it.
    h.run_steps(3);
    let Some((model, done)) = h.state().state().comparing() else {
        panic!("the comparison finished in two frames");
    };
    assert_eq!(model, Model::Contact);
    assert!(done > 0.0 && done < 1.0, "{done}");
    assert!(
        h.query_by_label_contains("Running the contact model beside the kinematic one")
            .is_some()
    );
    h.get_by_label("Stop").click();
    h.run_steps(2);
    assert!(h.state().state().comparing().is_none());
    assert!(h.state().state().comparison().is_none());
}
