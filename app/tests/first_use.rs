//! What a first-time student tripped over (issue 19), each a regression test named
//! after what went wrong: the robot drove itself, a preset replaced the robot without
//! a word and nothing undid it, messages counted modules from 0 and stayed after the
//! state they described was gone, and a damaged link spoke the parser's language.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use omnimod::app::OmnimodApp;
use omnimod::command::Command;
use omnimod::io::share;
use omnimod::state::world::WorldEdit;
use omnimod::state::{Playback, Tab};
use omnimod_sim::{ModuleType, Pose, Preset, Scenario};

use ModuleType::{I, II};

mod support;

fn harness(modules: Vec<ModuleType>, dt: f32) -> Harness<'static, OmnimodApp> {
    support::harness(support::Setup {
        modules,
        size: [1280.0, 800.0],
        dt,
        ..support::Setup::default()
    })
}

fn pose(h: &Harness<'_, OmnimodApp>) -> Pose {
    h.state().state().world().selected().track.pose()
}

fn notice_text(h: &Harness<'_, OmnimodApp>) -> String {
    h.state()
        .state()
        .notice()
        .map(|n| n.text.clone())
        .unwrap_or_default()
}

fn modules(h: &Harness<'_, OmnimodApp>) -> Vec<ModuleType> {
    h.state()
        .state()
        .world()
        .selected()
        .robot
        .modules()
        .iter()
        .filter_map(omnimod_sim::ModuleKind::paper)
        .collect()
}

#[test]
fn the_robot_drove_itself_when_the_page_first_opened() {
    // A first visit (no saved session) and a default restore both open at rest.
    let mut h = Harness::builder()
        .with_size([1280.0, 800.0])
        .wgpu()
        .build_eframe(|_cc| OmnimodApp::from_storage(None, None));
    h.run_steps(20);
    assert_eq!(pose(&h), Pose::ORIGIN, "nothing touched, nothing moves");
    assert_eq!(h.state().state().tab(), Tab::Drive);
    let mut h = harness(vec![I, II], 0.25);
    h.run_steps(20);
    assert_eq!(pose(&h), Pose::ORIGIN);
}

#[test]
fn a_shared_link_drove_the_robot_off_when_it_opened() {
    // The student was driving when the link came in; a link with no routine opens
    // in the Drive tab, at rest.
    let mut h = harness(vec![I, II], 0.25);
    let mut input = h.state().state().input().clone();
    input.twist = omnimod_sim::Twist::new(0.0, 50.0, 0.2);
    h.state_mut().command(Command::SetDrive(input));
    h.run_steps(4);
    assert_ne!(pose(&h), Pose::ORIGIN, "the student's twist drives");
    let mut still = Scenario::preset(Preset::Paper2, 5.0);
    still.routine.clear();
    still.start_pose = Pose::new(100.0, 50.0, 0.3);
    h.state_mut().open_link(&share::fragment(&still));
    h.run_steps(20);
    assert_eq!(pose(&h), still.start_pose, "a link opens at rest");

    // A link with a routine opens at its start, paused, with Play one click away.
    let routine = Scenario::preset(Preset::Paper3, 5.0);
    h.state_mut().open_link(&share::fragment(&routine));
    h.run_steps(20);
    assert_eq!(pose(&h), routine.start_pose);
    let player = h.state().state().player();
    assert!(!player.playing && player.time == 0.0, "{player:?}");
    assert_eq!(h.state().state().tab(), Tab::Routine);
    h.get_by_label("Play").click();
    h.run_steps(8);
    assert_ne!(pose(&h), routine.start_pose, "one click plays it");
}

#[test]
fn loading_a_preset_replaced_the_robot_without_a_word() {
    let mut h = harness(vec![I, II, II, I], 0.25);
    h.state_mut().command(Command::LoadPreset(Preset::Paper3));
    h.run_steps(2);
    let said = notice_text(&h);
    assert!(
        said.contains("paper-3") && said.contains("replaced your 4-module robot"),
        "{said}"
    );
    assert_eq!(modules(&h).len(), 3);
    // Undo on the notice line itself (the menu bar has one too).
    let undos: Vec<_> = h.get_all_by_label("Undo").collect();
    assert_eq!(undos.len(), 2, "the menu's and the notice's");
    undos[1].click();
    h.run_steps(2);
    assert_eq!(modules(&h), [I, II, II, I], "{}", notice_text(&h));
    // Ctrl+Shift+Z redoes, Ctrl+Z undoes again.
    h.key_press_modifiers(
        egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
        egui::Key::Z,
    );
    h.run_steps(2);
    assert_eq!(modules(&h).len(), 3, "{}", notice_text(&h));
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    h.run_steps(2);
    assert_eq!(modules(&h), [I, II, II, I]);
}

#[test]
fn nothing_undid_an_edit_of_the_robots_the_routine_or_the_floor() {
    let mut h = harness(vec![I], 0.25);
    // A chain edit.
    h.get_by_label("Add II at rear").click();
    h.run_steps(2);
    assert_eq!(modules(&h), [I, II]);
    // A robot put on the floor.
    h.state_mut()
        .command(Command::Edit(WorldEdit::AddRobot(I.into())));
    h.run_steps(2);
    assert_eq!(h.state().state().bodies().len(), 2);
    // The routine.
    let routine = Preset::Paper4.routine(2.0);
    h.state_mut().command(Command::SetRoutine(routine.clone()));
    h.run_steps(2);
    assert_eq!(h.state().state().player().routine, routine);
    // The model.
    let params = *h.state().state().world().params();
    h.state_mut().command(Command::SetPhysics(Box::new((
        omnimod_sim::Model::Contact,
        params,
    ))));
    h.run_steps(2);
    assert_eq!(
        h.state().state().world().model(),
        omnimod_sim::Model::Contact
    );

    // Undo, button by button, walks back through all four.
    let undo = |h: &mut Harness<'_, OmnimodApp>| {
        h.get_by_label("Undo").click();
        h.run_steps(2);
    };
    undo(&mut h);
    assert_eq!(
        h.state().state().world().model(),
        omnimod_sim::Model::Kinematic
    );
    undo(&mut h);
    assert_ne!(h.state().state().player().routine, routine);
    undo(&mut h);
    assert_eq!(h.state().state().bodies().len(), 1);
    undo(&mut h);
    assert_eq!(modules(&h), [I]);
    assert!(
        notice_text(&h).contains("Undone: add II at the rear"),
        "{}",
        notice_text(&h)
    );
    // And Redo forward again.
    h.get_by_label("Redo").click();
    h.run_steps(2);
    assert_eq!(modules(&h), [I, II]);
}

#[test]
fn messages_counted_modules_from_zero_while_the_panel_said_m1() {
    // A chain of three and a lone module docked behind it: its modules are M3 and M4
    // in the panel, and so in the message.
    let mut h = harness(vec![I, II, I], 0.1);
    h.state_mut()
        .command(Command::Edit(WorldEdit::AddRobot(II.into())));
    h.run_steps(2);
    h.state_mut()
        .command(Command::Edit(WorldEdit::AutoDock { front: 0, rear: 1 }));
    let mut heard = Vec::new();
    for _ in 0..600 {
        h.run_steps(1);
        heard.push(notice_text(&h));
        if heard.last().is_some_and(|t| t.starts_with("Locked")) {
            break;
        }
    }
    let locked = heard.last().cloned().unwrap_or_default();
    assert_eq!(locked, "Locked: M3 and M4 are one robot now.", "{heard:?}");
    assert!(
        heard
            .iter()
            .all(|t| !t.contains("module 2") && !t.contains("modules 2")),
        "{heard:?}"
    );
}

#[test]
fn an_old_refusal_stayed_up_during_the_auto_dock() {
    let mut h = harness(vec![I], 0.1);
    h.state_mut()
        .command(Command::Edit(WorldEdit::AddRobot(II.into())));
    h.run_steps(2);
    h.state_mut()
        .command(Command::Edit(WorldEdit::Dock { front: 0, rear: 1 }));
    h.run_steps(2);
    let refused = h.state().state().notice().cloned().expect("a refusal");
    assert!(refused.error, "{refused:?}");
    h.state_mut()
        .command(Command::Edit(WorldEdit::AutoDock { front: 0, rear: 1 }));
    for _ in 0..20 {
        h.run_steps(1);
        assert_ne!(
            h.state().state().notice(),
            Some(&refused),
            "the refusal belongs to the refused dock, not the auto-dock"
        );
    }
}

#[test]
fn the_loaded_preset_message_stayed_in_the_exercises_tab() {
    let mut h = harness(vec![I, II], 0.25);
    h.state_mut().command(Command::LoadPreset(Preset::Paper3));
    h.run_steps(2);
    assert!(notice_text(&h).contains("paper-3"));
    h.get_by_label("Exercises").click();
    h.run_steps(2);
    assert_eq!(h.state().state().notice(), None);
    // Playing is an action too.
    h.state_mut().command(Command::LoadPreset(Preset::Paper3));
    h.run_steps(2);
    h.state_mut().command(Command::Playback(Playback::Play));
    h.run_steps(2);
    assert_eq!(h.state().state().notice(), None);
}

#[test]
fn a_damaged_link_spoke_the_parsers_language() {
    let mut h = harness(vec![I, II], 0.25);
    let whole = share::fragment(&Scenario::preset(Preset::Paper3, 5.0));
    // Cut short as a chat program might: in the deflated format and in the first
    // (plain base64 JSON) format, whose JSON then ends mid-string.
    let json = share::compact(&Scenario::preset(Preset::Paper3, 5.0).to_json());
    let first_format = base64_url(&json.as_bytes()[..62]);
    for cut in [
        whole[..whole.len() / 2].to_owned(),
        format!("#scenario={first_format}"),
    ] {
        h.state_mut().open_link(&cut);
        h.run_steps(2);
        let notice = h.state().state().notice().cloned().expect("a notice");
        assert!(notice.error);
        assert_eq!(notice.text, share::CUT_SHORT, "{cut}");
        assert_eq!(modules(&h), [I, II], "nothing was loaded");
        let details = notice.details.expect("the detail is kept");
        assert!(h.query_by_label(&details).is_none(), "behind the toggle");
        h.get_by_label("details").click();
        h.run_steps(2);
        assert!(h.query_by_label(&details).is_some(), "shown on request");
        h.get_by_label("Dismiss").click();
        h.run_steps(2);
    }
}

/// The link's first format: base64url of the JSON, no padding.
fn base64_url(bytes: &[u8]) -> String {
    use base64::Engine as _;
    base64::engine::general_purpose::URL_SAFE_NO_PAD.encode(bytes)
}

#[test]
fn holding_w_drove_a_lone_module_through_the_chain() {
    let mut h = harness(vec![I], 0.05);
    let mut lesson = Scenario::preset(Preset::Paper2, 5.0);
    lesson.chain =
        omnimod_sim::Chain::new(vec![I], omnimod_sim::Geometry::default()).expect("a lone module");
    lesson.routine.clear();
    lesson.start_pose = Pose::new(-400.0, 0.0, 0.0);
    lesson.floor.robots = vec![(
        omnimod_sim::Chain::new(vec![I, II], omnimod_sim::Geometry::default()).expect("a pair"),
        Pose::ORIGIN,
    )];
    h.state_mut()
        .command(Command::LoadScenario(Box::new(lesson)));
    h.run_steps(2);
    h.key_down(egui::Key::W);
    let mut xs = Vec::new();
    for _ in 0..120 {
        h.run_steps(1);
        xs.push(pose(&h).x);
    }
    h.key_up(egui::Key::W);
    h.run_steps(2);
    // 6 s of W at 120 mm/s would carry it 720 mm, through the pair; it stops at contact.
    let stop = xs[xs.len() - 1];
    assert!(stop < -150.0 && stop > -300.0, "stopped at x = {stop}");
    assert!(
        (xs[xs.len() - 20] - stop).abs() < 1e-3,
        "stays stopped while W is held"
    );
    assert_eq!(
        notice_text(&h),
        "M1 of robot 1 bumped into M2 of robot 2 and stopped: robots are solid. Back off, or steer round."
    );
    // Driving on does not unsay it; backing off does.
    h.key_down(egui::Key::S);
    h.run_steps(20);
    h.key_up(egui::Key::S);
    h.run_steps(2);
    assert!(pose(&h).x < stop - 10.0);
    assert_eq!(h.state().state().notice(), None);
}
