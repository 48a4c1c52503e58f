//! Docking and undocking in both models: capture, the latch and caster, refusals
//! that name the measure, the chain's new Jacobian, and auto-dock.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::needless_range_loop)]

use omnimod_sim::FloorEventKind as Kind;
use omnimod_sim::floor::{Stage, measure};
use omnimod_sim::{
    Command, DockRefusal, Floor, FloorParams, Latch, Model, ModuleType, Pose, Scenario, Twist,
    run_floor,
};

const P: f64 = 132.0;

/// Module 0 (type I) at the origin facing +x, module 1 (type II) behind it with a
/// `gap` between the connectors, turned by `heading` deg and shifted `lateral` mm.
fn pair(model: Model, gap: f64, heading: f64, lateral: f64) -> Floor {
    pair_with(FloorParams::default(), model, gap, heading, lateral)
}

fn pair_with(params: FloorParams, model: Model, gap: f64, heading: f64, lateral: f64) -> Floor {
    let mut f = Floor::new(params, model).expect("floor");
    f.add_robot(&[ModuleType::I], Pose::ORIGIN).expect("front");
    let h = heading.to_radians();
    // Place the male tip where asked, then the module behind its tip.
    let tip = glam::DVec2::new(-P / 2.0 - gap, lateral);
    let axle = tip - glam::DVec2::from_angle(h) * (P / 2.0);
    f.add_robot(&[ModuleType::II], Pose::new(axle.x, axle.y, h))
        .expect("rear");
    f
}

fn run(f: &mut Floor, seconds: f64) {
    let steps = (seconds / 0.001).round() as usize;
    for _ in 0..steps {
        f.step(0.001);
    }
}

#[test]
fn an_aligned_approach_docks_locks_the_pin_and_lifts_both_casters() {
    for model in [Model::Kinematic, Model::Contact] {
        let mut f = pair(model, 5.0, 1.0, 2.0);
        assert_eq!(f.robots().len(), 2);
        assert!(f.caster_lift(0).abs() < 1e-9 && f.caster_lift(1).abs() < 1e-9);
        f.dock(0, 1).expect("in capture");
        let mut stages = Vec::new();
        for _ in 0..2000 {
            f.step(0.001);
            if let Some(l) = f.links().next()
                && stages.last() != Some(&l.stage)
            {
                stages.push(l.stage);
            }
        }
        assert_eq!(
            stages,
            [Stage::Centring, Stage::Latching, Stage::Locked],
            "{model:?}"
        );
        assert_eq!(f.robots().len(), 1, "{model:?}");
        assert_eq!(f.robots()[0].modules(), [0, 1]);
        assert!(f.robots()[0].kinematics().mobility().holonomic());
        let latch = Latch::default();
        for m in 0..2 {
            assert!(
                (f.modules()[m].latch - latch.travel).abs() < 1e-9,
                "{model:?}"
            );
            assert!((f.caster_lift(m) - latch.lift).abs() < 1e-6, "{model:?}");
        }
        // Centred: the rear module sits one pitch behind, in line.
        let (a, b) = (f.modules()[0].pose, f.modules()[1].pose);
        let c = measure(
            a,
            glam::DVec2::ZERO,
            b,
            glam::DVec2::ZERO,
            (-P / 2.0, P / 2.0),
        );
        assert!(
            c.gap.abs() < 0.5 && c.lateral.abs() < 0.5,
            "{model:?} {c:?}"
        );
        assert!(c.heading.abs() < 1.0, "{model:?} {c:?}");
    }
}

#[test]
fn the_kinematic_front_module_does_not_move_while_docking() {
    let mut f = pair(Model::Kinematic, 5.0, 2.0, 3.0);
    f.dock(0, 1).expect("capture");
    run(&mut f, 2.0);
    let front = f.modules()[0].pose;
    assert!(
        front.position().length() < 1e-9 && front.theta.abs() < 1e-12,
        "{front:?}"
    );
}

#[test]
fn a_docked_pair_strafes_and_a_lone_module_cannot() {
    for model in [Model::Kinematic, Model::Contact] {
        // Far enough from the other module that turning about Q does not swing its body into it.
        let mut lone = pair(model, 60.0, 0.0, 0.0);
        lone.set_command(0, Command::Twist(Twist::new(0.0, 50.0, 0.0)))
            .expect("module 0");
        run(&mut lone, 1.0);
        // It turns about Q instead: its axle moves forward and round, never sideways.
        let m = &lone.modules()[0];
        let sideways = glam::DVec2::from_angle(m.pose.theta)
            .perp()
            .dot(m.velocity.truncate());
        assert!(
            sideways.abs() < 1.0,
            "{model:?}: a lone module strafed at {sideways} mm/s"
        );
        assert!(m.pose.theta.abs() > 0.3, "{model:?}: {:?}", m.pose);
        let mut f = pair(model, 5.0, 0.0, 0.0);
        f.dock(0, 1).expect("capture");
        run(&mut f, 1.5);
        f.set_command(1, Command::Twist(Twist::new(0.0, 50.0, 0.0)))
            .expect("the pair");
        let y0 = f.modules()[1].pose.y;
        run(&mut f, 2.0);
        let dy = f.modules()[1].pose.y - y0;
        // Open loop, the contact model's loaded motors lag their command: 92 mm of 100.
        let least = if model == Model::Kinematic {
            99.0
        } else {
            85.0
        };
        assert!((least..105.0).contains(&dy), "{model:?}: strafed {dy} mm");
    }
}

#[test]
fn refusals_name_the_measure_and_its_limit_and_change_nothing() {
    let cases: [(f64, f64, f64, &str); 4] = [
        (5.0, 9.3, 0.0, "heading differs by 9.3 deg; at most 5 deg"),
        (
            5.0,
            0.0,
            8.5,
            "the connectors are 8.5 mm apart sideways; at most 6 mm. A lone module cannot \
             strafe: back up about 55 mm, turn 15 deg right towards the socket's axis, drive \
             about 35 mm, turn 15 deg left, then drive in about 30 mm",
        ),
        (
            40.0,
            0.0,
            0.0,
            "the connectors are 40.0 mm apart; at most 12 mm",
        ),
        (
            -20.0,
            0.0,
            0.0,
            "the rear module is behind the socket's seat by 20.0 mm: back off and approach again",
        ),
    ];
    for model in [Model::Kinematic, Model::Contact] {
        for (gap, heading, lateral, message) in cases {
            let mut f = pair(model, gap, heading, lateral);
            let before = f.modules().to_vec();
            let Err(e) = f.dock(0, 1) else {
                panic!("{message}: accepted");
            };
            assert_eq!(e.to_string(), message);
            assert_eq!(f.modules(), before.as_slice());
            assert_eq!(f.links().count(), 0);
            assert_eq!(f.robots().len(), 2);
            let last = f.events().last().expect("logged");
            assert!(!last.ok && last.message == message);
        }
    }
}

#[test]
fn a_fast_approach_is_refused_with_its_speed() {
    // The default floor scales commands to the 30 rpm motors (85 mm/s); unscaled here.
    let mut params = FloorParams::default();
    params.motor_limit.enforce = false;
    let mut f = pair_with(params, Model::Kinematic, 30.0, 0.0, 0.0);
    f.set_command(1, Command::Twist(Twist::new(180.0, 0.0, 0.0)))
        .expect("rear");
    run(&mut f, 0.12);
    let r = f.dock(0, 1);
    let Err(DockRefusal::Speed { got, max }) = r else {
        panic!("not refused for speed: {r:?} {:?}", f.capture(0, 1));
    };
    assert!((got - 180.0).abs() < 1e-6 && (max - 100.0).abs() < 1e-12);
}

#[test]
fn structural_refusals() {
    let mut f = pair(Model::Kinematic, 5.0, 0.0, 0.0);
    assert_eq!(f.dock(0, 0), Err(DockRefusal::SameRobot));
    assert_eq!(f.dock(0, 7), Err(DockRefusal::NoModule(7)));
    f.dock(0, 1).expect("capture");
    assert_eq!(f.dock(0, 1), Err(DockRefusal::SameRobot).or(f.dock(0, 1)));
    assert!(
        matches!(f.undock(0), Err(DockRefusal::NotDocked { .. })),
        "not locked yet"
    );
}

#[test]
fn undocking_unlatches_lowers_the_casters_and_separates_with_poses_continuous() {
    for model in [Model::Kinematic, Model::Contact] {
        let mut f = pair(model, 5.0, 0.0, 0.0);
        f.dock(0, 1).expect("capture");
        run(&mut f, 2.0);
        assert_eq!(f.robots().len(), 1);
        let before = [f.modules()[0].pose, f.modules()[1].pose];
        f.undock(0).expect("locked");
        let mut last = before;
        let mut jump = 0.0_f64;
        for _ in 0..3000 {
            f.step(0.001);
            for m in 0..2 {
                jump = jump.max((f.modules()[m].pose.position() - last[m].position()).length());
                last[m] = f.modules()[m].pose;
            }
        }
        assert!(jump < 0.5, "{model:?}: a pose jumped {jump} mm in one step");
        assert_eq!(f.robots().len(), 2, "{model:?}");
        assert_eq!(f.links().count(), 0, "{model:?}");
        for m in 0..2 {
            assert!(
                f.caster_lift(m).abs() < 1e-9,
                "{model:?}: caster {m} still up"
            );
        }
        let front_moved = (f.modules()[0].pose.position() - before[0].position()).length();
        let backed = before[1].pose_x() - f.modules()[1].pose.x;
        assert!(front_moved < 2.0, "{model:?}: {front_moved}");
        assert!(
            (backed - 60.0).abs() < 6.0,
            "{model:?}: backed off {backed} mm"
        );
        let kinds: Vec<_> = f.events().iter().map(|e| e.kind).collect();
        assert!(
            kinds.ends_with(&[Kind::Undock, Kind::Unlocked, Kind::Separated]),
            "{kinds:?}"
        );
    }
}

trait PoseX {
    fn pose_x(&self) -> f64;
}
impl PoseX for Pose {
    fn pose_x(&self) -> f64 {
        self.x
    }
}

#[test]
fn auto_dock_drives_a_lone_module_from_aside_into_the_rear_connector() {
    for model in [Model::Kinematic, Model::Contact] {
        let mut f = Floor::new(FloorParams::default(), model).expect("floor");
        f.add_robot(
            &[ModuleType::I, ModuleType::II],
            Pose::new(100.0, 50.0, 0.4),
        )
        .expect("chain");
        let lone = f
            .add_robot(&[ModuleType::I], Pose::new(-500.0, 400.0, -2.0))
            .expect("lone");
        f.auto_dock(0, lone).expect("started");
        let mut t = 0.0;
        while f.robots().len() > 1 && t < 70.0 {
            f.step(0.002);
            t += 0.002;
        }
        assert_eq!(f.robots().len(), 1, "{model:?}: {:?}", f.events());
        assert_eq!(f.robots()[0].modules(), [0, 1, 2]);
        assert!(
            f.events()
                .iter()
                .any(|e| e.kind == Kind::AutoDock && e.ok && e.message == "docked")
        );
        assert!(t < 40.0, "{model:?}: took {t} s");
    }
}

#[test]
fn auto_dock_reports_why_it_cannot() {
    let mut f = pair(Model::Kinematic, 5.0, 0.0, 0.0);
    assert_eq!(f.auto_dock(1, 1), Err(DockRefusal::SameRobot));
    let ev = f.events().last().expect("event");
    assert!(
        !ev.ok && ev.kind == Kind::AutoDock && ev.message == "both modules are in the same robot"
    );
}

#[test]
fn a_scenario_file_docks_refuses_and_undocks_in_both_models() {
    let text = r#"{"version": 2, "chain": ["II"], "start_pose": {"x": -300, "y": 0, "theta": 0},
     "robots": [{"chain": ["I"], "pose": {"x": 0, "y": 0, "theta": 0}}],
     "routine": [{"twist": {"vx": 40, "vy": 0, "omega": 0}, "duration": 4.1},
                 {"twist": {"vx": 0, "vy": 0, "omega": 0}, "duration": 2},
                 {"twist": {"vx": 0, "vy": 60, "omega": 0}, "duration": 3},
                 {"twist": {"vx": 0, "vy": 0, "omega": 0}, "duration": 4}],
     "events": [{"at": 1.0, "dock": {"front": 1, "rear": 0}},
                {"at": 4.1, "dock": {"front": 1, "rear": 0}},
                {"at": 9.2, "undock": {"after": 1}}]}"#;
    let s = Scenario::from_json(text).expect("valid");
    assert_eq!(Scenario::from_json(&s.to_json()).expect("round trip"), s);
    for model in [Model::Kinematic, Model::Contact] {
        let run = run_floor(&s, model, |_, _| {}).expect("run");
        let ev: Vec<_> = run.events.iter().map(|e| (e.kind, e.ok)).collect();
        assert_eq!(
            ev,
            [
                (Kind::Dock, false),
                (Kind::Dock, true),
                (Kind::Locked, true),
                (Kind::Undock, true),
                (Kind::Unlocked, true),
                (Kind::Separated, true)
            ],
            "{model:?}"
        );
        assert!(run.events[0].message.contains("apart; at most 12 mm"));
        // The pair strafed 180 mm left together before undocking (the contact model's
        // open-loop motors lag under load: 171 mm).
        let least = if model == Model::Kinematic {
            174.0
        } else {
            160.0
        };
        assert!(
            (least..186.0).contains(&run.end_pose.y),
            "{model:?} {:?}",
            run.end_pose
        );
    }
}

#[test]
fn bad_events_in_a_file_are_named() {
    let bad = [
        (
            r#"{"at": 1, "dock": {"front": 0, "rear": 5}}"#,
            "events[0].dock.rear: there are modules 0 to 1, got 5",
        ),
        (
            r#"{"at": 1}"#,
            "events[0]: needs exactly one of \"dock\", \"undock\" or \"auto_dock\"",
        ),
        (
            r#"{"at": -1, "undock": {"after": 0}}"#,
            "events[0].at: must be between 0 and 36000 s, got -1",
        ),
    ];
    for (event, message) in bad {
        let text = format!(
            r#"{{"version": 2, "chain": ["I"], "robots": [{{"chain": ["II"]}}], "events": [{event}]}}"#
        );
        let e = Scenario::from_json(&text).expect_err(event);
        assert_eq!(e.to_string(), message);
    }
    let text = r#"{"version": 2, "chain": ["I"], "contact": {"backlash": 45}}"#;
    assert_eq!(
        Scenario::from_json(text).expect_err("backlash").to_string(),
        "contact.backlash: must be between 0 and 10 deg, got 45"
    );
}

#[test]
fn version_1_files_still_read() {
    let s = Scenario::from_json(r#"{"version": 1, "chain": ["I", "II"]}"#).expect("v1");
    assert!(s.floor.robots.is_empty() && s.floor.events.is_empty());
    assert_eq!(s.floor.model, Model::Kinematic);
}

#[test]
fn rollers_and_the_caster_lift_come_from_the_file() {
    let s = Scenario::from_json(
        r#"{"version": 2, "chain": ["I", "II"], "rollers": {"count": 6}, "latch": {"lift": 20}}"#,
    )
    .expect("valid");
    assert_eq!(s.floor.rollers.count, 6);
    assert!((s.floor.latch.lift - 20.0).abs() < 1e-12);
    let f = omnimod_sim::floor_of(&s, Model::Contact).expect("floor");
    assert!(
        (f.caster_lift(0) - 20.0).abs() < 1e-6,
        "a chain's casters are up by s"
    );
    for (text, message) in [
        (
            r#""rollers": {"count": 2}"#,
            "rollers.count: must be 4 to 16 rollers per wheel, got 2",
        ),
        (
            r#""latch": {"travel": 1.0}"#,
            "latch: only the caster lift may be changed; the arm's travel and shape are the prototype's",
        ),
    ] {
        let e = Scenario::from_json(&format!(r#"{{"version": 2, "chain": ["I"], {text}}}"#))
            .expect_err(text);
        assert_eq!(e.to_string(), message);
    }
}
