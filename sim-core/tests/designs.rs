//! Module designs through the model: the paper's chains keep their Jacobian, the
//! gallery's designs are the kind of robot the textbooks say, the closure, forward
//! kinematics and the motor limit for any design, the contact model's fixed wheels,
//! omni wheels and castors, docking between designs, scenario files with designs, and
//! determinism.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::float_cmp)]

use ModuleType::{I, II};
use omnimod_sim::design::{RobotFile, gallery, gallery_design};
use omnimod_sim::floor::Stage;
use omnimod_sim::glam::{DVec2, DVec3};
use omnimod_sim::{
    Chain, Closure, Command, Design, Floor, FloorParams, Geometry, Kinematics, Model, ModuleKind,
    ModuleType, MotorLimit, Pose, Preset, RobotKind, Scenario, Twist, WheelSpec,
};

const DT: f64 = 0.001;

fn design(name: &str) -> Design {
    gallery_design(name, &Geometry::default()).expect("a gallery design")
}

fn kind(name: &str) -> ModuleKind {
    ModuleKind::from(design(name))
}

fn kinematics(kinds: Vec<ModuleKind>) -> Kinematics {
    Kinematics::new(Chain::new(kinds, Geometry::default()).expect("a chain"))
}

/// The paper's J (MODEL.md, the paper's (10)-(14)) for a chain of I and II in closed
/// form: module k at `x_k = ((n+1)/2 - (k+1)) p` has the rows
/// `-1/r [-1, 1, w + x_k], -1/r [1, 1, w + x_k]` if it is I and
/// `-1/r [-1, -1, w - x_k], -1/r [1, -1, w - x_k]` if it is II.
fn paper_rows(types: &[ModuleType], g: Geometry) -> Vec<DVec3> {
    let n = types.len() as f64;
    let s = -1.0 / g.r;
    types
        .iter()
        .enumerate()
        .flat_map(|(k, ty)| {
            let x = ((n + 1.0) / 2.0 - (k as f64 + 1.0)) * g.p;
            let (vy, z) = match ty {
                I => (1.0, g.w + x),
                II => (-1.0, g.w - x),
            };
            [DVec3::new(-1.0, vy, z) * s, DVec3::new(1.0, vy, z) * s]
        })
        .collect()
}

/// Every chain of I and II with 1 to `max` modules.
fn paper_chains(max: usize) -> Vec<Vec<ModuleType>> {
    (1..=max)
        .flat_map(|n| {
            (0..1_u32 << n).map(move |bits| {
                (0..n)
                    .map(|k| if bits >> k & 1 == 0 { I } else { II })
                    .collect()
            })
        })
        .collect()
}

fn assert_rows(got: &[DVec3], want: &[DVec3], what: &str) {
    assert_eq!(got.len(), want.len(), "{what}");
    for (i, (a, b)) in got.iter().zip(want).enumerate() {
        assert!(
            (*a - *b).abs().max_element() < 1e-9,
            "{what}, row {i}: {a} vs {b}"
        );
    }
}

#[test]
fn the_papers_chains_keep_the_closed_form_jacobian_at_p_2w_and_another_geometry() {
    let geometries = [
        Geometry::default(),
        Geometry {
            r: 20.0,
            w: 50.0,
            p: 140.0,
        },
    ];
    for g in geometries {
        for types in paper_chains(5) {
            let k = Kinematics::new(Chain::new(types.clone(), g).unwrap());
            let what = format!("{types:?} at {g:?}");
            assert_rows(k.jacobian().rows(), &paper_rows(&types, g), &what);
            let m = k.mobility();
            assert!(m.sliding_rows.is_empty(), "{what}");
            assert_eq!(m.degree_of_mobility(), 3, "{what}");
            if types.len() == 1 {
                assert_eq!(m.kind(), RobotKind::Underactuated, "{what}");
                assert_eq!(k.closure(), [Closure::NoLateralSlip], "{what}");
            }
        }
        for preset in Preset::ALL {
            let chain = preset.chain();
            let types = chain.paper_types().unwrap();
            let g = Geometry::default();
            assert_rows(
                Kinematics::new(chain).jacobian().rows(),
                &paper_rows(&types, g),
                preset.name(),
            );
        }
    }
    // II,I drops rank only because the default geometry has p = 2w.
    let rank = |g: Geometry| {
        Kinematics::new(Chain::new([II, I], g).unwrap())
            .mobility()
            .rank
    };
    assert_eq!(rank(geometries[0]), 2);
    assert_eq!(rank(geometries[1]), 3);
    let pair = Kinematics::new(Chain::new([I, II], geometries[0]).unwrap());
    assert_eq!(pair.mobility().kind(), RobotKind::Holonomic);
    assert!(pair.closure().is_empty());
}

#[test]
fn the_gallery_designs_are_the_kinds_the_textbooks_say() {
    // Omni wheels on the paper's axle all drive along x: nothing drives vy.
    let omni = kinematics(vec![kind("omni"), kind("omni")]).mobility();
    assert_eq!(omni.kind(), RobotKind::Underactuated);
    assert_eq!((omni.rank, omni.degree_of_mobility()), (2, 3));
    let null = omni.null_j[0];
    assert!((null[1].abs() - 1.0).abs() < 1e-9, "vy is free: {null:?}");
    // Turned 45 deg on the axle they make an X-drive.
    let x = kinematics(vec![kind("omni-x"), kind("omni-x")]).mobility();
    assert_eq!(x.kind(), RobotKind::Holonomic);
    assert!(x.holonomic());
    let diff = kinematics(vec![kind("differential")]).mobility();
    assert_eq!(diff.kind(), RobotKind::Nonholonomic);
    assert_eq!((diff.rank, diff.degree_of_mobility()), (2, 2));
    assert!(!diff.holonomic());
    let three = kinematics(vec![kind("omni-3")]).mobility();
    assert_eq!(three.kind(), RobotKind::Holonomic);
    assert_eq!(three.degree_of_mobility(), 3);
    // Every gallery design builds, alone and behind a module I.
    for d in gallery(&Geometry::default()) {
        let lone = Chain::of_design(d.clone()).unwrap();
        assert_eq!(lone.wheel_count(), d.driven_count(), "{}", d.name);
        let k = kinematics(vec![ModuleKind::Paper(I), ModuleKind::from(d.clone())]);
        assert_eq!(
            k.jacobian().rows().len(),
            2 + d.driven_count(),
            "{}",
            d.name
        );
    }
}

/// Where the lines through two wheels' contact points along their roller axes,
/// `(sin(beta+gamma), -cos(beta+gamma))`, cross: the point about which no roller
/// resists a turn and no wheel drives one.
fn roller_lines_cross(d: &Design) -> DVec2 {
    let [a, b] = [&d.wheels[0], &d.wheels[1]].map(|w| {
        let t = w.beta() + w.gamma();
        (w.position(), DVec2::new(t.sin(), -t.cos()))
    });
    // a.0 + s a.1 = b.0 + u b.1, by Cramer's rule.
    let (d0, rhs) = (a.1.perp_dot(-b.1), b.0 - a.0);
    let s = rhs.perp_dot(-b.1) / d0;
    a.0 + a.1 * s
}

#[test]
fn a_lone_mecanum_module_turns_freely_about_the_point_where_its_roller_lines_cross() {
    let w = Geometry::default().w;
    for (name, gamma) in [("mecanum-60", 60.0_f64), ("mecanum-30", 30.0), ("I", 45.0)] {
        let d = design(name);
        let k = Kinematics::new(Chain::of_design(d.clone()).unwrap());
        assert_eq!(k.mobility().kind(), RobotKind::Underactuated, "{name}");
        assert_eq!(k.closure(), [Closure::NoLateralSlip], "{name}");
        let (q, free) = k.free_motion().expect("a free turn");
        let cross = roller_lines_cross(&d);
        // On the axle's normal through the midpoint, w / tan(gamma) ahead of it.
        let hand = DVec2::new(w / gamma.to_radians().tan(), 0.0);
        assert!((cross - hand).length() < 1e-9, "{name}: {cross} vs {hand}");
        assert!(
            (q - hand).length() < 1e-9,
            "{name}: Q = {q}, expected {hand}"
        );
        // Turning about Q turns no wheel.
        let speeds = k.jacobian().apply(free.to_vec());
        assert!(speeds.iter().all(|s| s.abs() < 1e-9), "{name}: {speeds:?}");
    }
}

#[test]
fn the_closure_is_vy_0_for_a_lone_module_and_none_for_a_differential_drive() {
    let lone = kinematics(vec![ModuleKind::Paper(I)]);
    assert_eq!(lone.closure(), [Closure::NoLateralSlip]);
    assert_eq!(
        lone.closure()[0].equation(),
        "vy = 0 (no lateral slip at R)"
    );
    assert_eq!(lone.closure()[0].row(), DVec3::Y);
    assert_eq!(
        kinematics(vec![kind("omni")]).closure(),
        [Closure::NoLateralSlip]
    );
    assert_eq!(
        kinematics(vec![kind("omni"), kind("omni")]).closure(),
        [Closure::NoLateralSlip]
    );
    assert!(kinematics(vec![kind("differential")]).closure().is_empty());
    assert!(kinematics(vec![kind("omni-3")]).closure().is_empty());
    // Under the closure a lone module drives forward and turns, as the paper's does.
    let f = lone.forward(&[1.0, -1.0]).unwrap();
    assert!(f.twist.vy.abs() < 1e-12, "{f:?}");
}

#[test]
fn forward_kinematics_of_a_differential_drive_never_strafes() {
    let lone = kinematics(vec![kind("differential")]);
    // A differential drive behind a module I: no sideways motion at its own axle.
    let coupled = kinematics(vec![ModuleKind::Paper(I), kind("differential")]);
    let axle = coupled.chain().axle_x(1);
    for a in [-3.0, -0.5, 0.0, 0.7, 2.0] {
        for b in [-2.0, 0.0, 0.4, 3.0] {
            let f = lone.forward(&[a, b]).unwrap();
            assert!(f.twist.vy.abs() < 1e-9, "({a}, {b}): {:?}", f.twist);
            assert!(f.residual.iter().all(|r| r.abs() < 1e-9), "{f:?}");
            let f = coupled.forward(&[a, b, b, a]).unwrap();
            let t = f.twist;
            let sideways = t.vy + t.omega * axle;
            assert!(sideways.abs() < 1e-9, "({a}, {b}): {t:?}");
        }
    }
    // Commanded to strafe it turns no wheel; the achieved twist has no vy.
    let (achieved, cmd) = lone
        .achieved(Twist::new(30.0, 80.0, 0.2), &MotorLimit::default())
        .unwrap();
    assert!(achieved.vy.abs() < 1e-9, "{achieved:?}");
    assert!((achieved.vx - 30.0).abs() < 1e-9 && (achieved.omega - 0.2).abs() < 1e-9);
    assert_eq!(cmd.wheel_speeds.len(), 2);
}

/// A robot file's differential drive: two fixed wheels 80 mm each side and a castor.
fn castor_drive() -> Design {
    RobotFile::parse(
        r#"{"version": 1, "wheels": [
            {"kind": "fixed", "x": 0, "y": 80, "beta": -1.5707963267948966, "radius": 30},
            {"kind": "castor", "x": -90, "y": 0},
            {"kind": "fixed", "x": 0, "y": -80, "beta": 1.5707963267948966, "radius": 30},
            {"kind": "castor", "x": 90, "y": 0}]}"#,
    )
    .unwrap()
    .design("castor drive")
}

#[test]
fn the_motor_limit_scales_any_designs_wheels_keeping_their_ratios() {
    let limit = MotorLimit::new(30.0, true).unwrap();
    let max = limit.max_wheel_speed();
    let mut designs = gallery(&Geometry::default());
    designs.push(castor_drive());
    for d in designs {
        let k = Kinematics::new(Chain::of_design(d.clone()).unwrap());
        let twist = Twist::new(400.0, 300.0, 3.0);
        let free = k
            .inverse(twist, &MotorLimit::new(30.0, false).unwrap())
            .unwrap();
        let capped = k.inverse(twist, &limit).unwrap();
        assert_eq!(capped.wheel_speeds.len(), d.driven_count(), "{}", d.name);
        let top = free
            .wheel_speeds
            .iter()
            .fold(0.0_f64, |m, w| m.max(w.abs()));
        assert!(
            top > max,
            "{}: the test asks for more than the limit",
            d.name
        );
        let scale = capped.saturation.scale;
        assert!((scale - max / top).abs() < 1e-12, "{}: {scale}", d.name);
        for (c, f) in capped.wheel_speeds.iter().zip(&free.wheel_speeds) {
            assert!(c.abs() <= max + 1e-12, "{}: {c}", d.name);
            assert!((c - f * scale).abs() < 1e-12, "{}: {c} vs {f}", d.name);
        }
    }
}

fn run(f: &mut Floor, seconds: f64) {
    for _ in 0..(seconds / DT).round() as usize {
        f.step(DT);
    }
}

fn lone_on_floor(model: Model, d: Design) -> Floor {
    let mut f = Floor::new(FloorParams::default(), model).unwrap();
    f.add_robot(&[d], Pose::ORIGIN).unwrap();
    f
}

#[test]
fn in_the_contact_model_a_differential_drive_cannot_strafe_and_an_omni_3_can() {
    let strafe = Command::Twist(Twist::new(0.0, 50.0, 0.0));
    let mut diff = lone_on_floor(Model::Contact, design("differential"));
    diff.set_command(0, strafe.clone()).unwrap();
    run(&mut diff, 2.0);
    let p = diff.modules()[0].pose;
    assert!(p.position().length() < 1.0, "it moved {p:?}");
    // Driven forward, sideways and round at once, its axle never slips sideways.
    let mut diff = lone_on_floor(Model::Contact, design("differential"));
    diff.set_command(0, Command::Twist(Twist::new(40.0, 50.0, 0.3)))
        .unwrap();
    let mut slid = 0.0;
    for _ in 0..2000 {
        diff.step(DT);
        let m = &diff.modules()[0];
        slid += DVec2::from_angle(m.pose.theta)
            .perp()
            .dot(m.velocity.truncate())
            .abs()
            * DT;
    }
    assert!(slid < 1.0, "slid {slid} mm sideways");
    let m = &diff.modules()[0];
    assert!(m.pose.position().length() > 50.0, "{:?}", m.pose);
    assert!(m.pose.theta > 0.3, "{:?}", m.pose);
    let mut omni = lone_on_floor(Model::Contact, design("omni-3"));
    omni.set_command(0, strafe).unwrap();
    run(&mut omni, 2.0);
    let p = omni.modules()[0].pose;
    assert!(p.y > 80.0 && p.y < 105.0, "{p:?}");
    assert!(p.x.abs() < 10.0 && p.theta.abs() < 0.05, "{p:?}");
}

/// A module I at the origin and `rear` behind it, its front connector `gap` mm from I's rear.
fn behind_an_i(model: Model, rear: Design, gap: f64) -> Floor {
    let mut f = Floor::new(FloorParams::default(), model).unwrap();
    f.add_robot(&[I], Pose::ORIGIN).unwrap();
    let socket = design("I").connectors.rear;
    let x = socket - gap - rear.connectors.front;
    f.add_robot(&[rear], Pose::new(x, 0.0, 0.0)).unwrap();
    f
}

#[test]
fn a_lone_mecanum_60_docks_behind_an_i_and_the_pair_is_holonomic() {
    for model in [Model::Kinematic, Model::Contact] {
        let mut f = behind_an_i(model, design("mecanum-60"), 5.0);
        assert_eq!(
            f.robots()[1].kinematics().mobility().kind(),
            RobotKind::Underactuated
        );
        f.dock(0, 1).expect("in capture");
        run(&mut f, 2.0);
        assert_eq!(f.robots().len(), 1, "{model:?}");
        assert!(
            f.links().any(|l| l.stage == Stage::Locked),
            "{model:?}: {:?}",
            f.links().collect::<Vec<_>>()
        );
        let k = f.robots()[0].kinematics();
        assert_eq!(k.chain().modules()[1].name(), "mecanum-60");
        assert!(k.mobility().holonomic(), "{model:?}");
        assert_eq!(k.mobility().kind(), RobotKind::Holonomic);
        // The pair strafes, which neither module could alone.
        f.set_command(0, Command::Twist(Twist::new(0.0, 40.0, 0.0)))
            .unwrap();
        let y0 = f.modules()[0].pose.y;
        run(&mut f, 2.0);
        let dy = f.modules()[0].pose.y - y0;
        assert!((dy - 80.0).abs() < 8.0, "{model:?}: strafed {dy} mm");
    }
}

#[test]
fn castors_carry_the_robot_still_when_its_wheels_stop_and_let_it_move_as_commanded() {
    for model in [Model::Kinematic, Model::Contact] {
        let mut f = lone_on_floor(model, castor_drive());
        assert_eq!(f.modules()[0].wheel_speed.len(), 2, "castors have no motor");
        f.set_command(0, Command::Wheels(vec![0.0, 0.0])).unwrap();
        run(&mut f, 1.0);
        let p = f.modules()[0].pose;
        assert!(
            p.position().length() < 1e-3 && p.theta.abs() < 1e-6,
            "{model:?}: {p:?}"
        );
        f.set_command(0, Command::Twist(Twist::new(50.0, 0.0, 0.0)))
            .unwrap();
        run(&mut f, 2.0);
        let p = f.modules()[0].pose;
        assert!(p.x > 90.0 && p.x < 101.0, "{model:?}: {p:?}");
        assert!(p.y.abs() < 1.0 && p.theta.abs() < 0.01, "{model:?}: {p:?}");
        f.set_command(0, Command::Twist(Twist::new(0.0, 0.0, 0.5)))
            .unwrap();
        run(&mut f, 2.0);
        let q = f.modules()[0].pose;
        assert!(q.theta > 0.9 && q.theta < 1.01, "{model:?}: {q:?}");
        assert!(
            (q.position() - p.position()).length() < 2.0,
            "{model:?}: {q:?}"
        );
    }
}

/// A design of the file's own: 60 deg Mecanum wheels on a longer axle.
fn own_design() -> Design {
    let mut d = design("mecanum-60");
    d.name = "wide 60".to_owned();
    for w in &mut d.wheels {
        let p = w.position();
        w.set_position(DVec2::new(p.x, p.y * 1.2));
    }
    d
}

#[test]
fn a_scenario_file_carries_its_designs_and_reads_back_the_same() {
    let g = Geometry::default();
    let mut s = Scenario::preset(Preset::Paper2, 1.0);
    s.chain = Chain::new(
        [ModuleKind::Paper(I), kind("omni-x"), own_design().into()],
        g,
    )
    .unwrap();
    s.floor.robots = vec![(
        Chain::new([own_design().into(), kind("differential")], g).unwrap(),
        Pose::new(-1500.0, 0.0, 0.0),
    )];
    let text = s.to_json();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["version"], 3);
    assert_eq!(v["chain"], serde_json::json!(["I", "omni-x", "wide 60"]));
    let names: Vec<&str> = v["designs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["omni-x", "wide 60", "differential"]);
    let again = Scenario::from_json(&text).unwrap();
    assert_eq!(again, s);
    assert_eq!(
        Kinematics::new(again.chain.clone()).jacobian().rows(),
        Kinematics::new(s.chain.clone()).jacobian().rows()
    );
    // Gallery names need no table.
    let short = Scenario::from_json(
        r#"{"version": 3, "chain": ["omni-3"], "robots": [{"chain": ["I", "mecanum-60"],
            "pose": {"x": -800, "y": 0, "theta": 0}}]}"#,
    )
    .unwrap();
    assert_eq!(short.chain.modules()[0].name(), "omni-3");
    assert_eq!(short.floor.robots[0].0.modules()[1].name(), "mecanum-60");
}

#[test]
fn a_version_2_scenario_still_loads() {
    let s = Scenario::from_json(
        r#"{"version": 2, "chain": ["I", "II"], "robots": [{"chain": ["II"],
            "pose": {"x": -600, "y": 0, "theta": 0}}],
            "routine": [{"twist": {"vx": 0, "vy": 50, "omega": 0}, "duration": 1}]}"#,
    )
    .unwrap();
    assert_eq!(s.chain.paper_types(), Some(vec![I, II]));
    assert_eq!(s.floor.robots[0].0.paper_types(), Some(vec![II]));
    assert_rows(
        Kinematics::new(s.chain).jacobian().rows(),
        &paper_rows(&[I, II], Geometry::default()),
        "I,II",
    );
}

#[test]
fn a_scenario_naming_an_unknown_design_a_design_called_i_or_a_bad_design_is_refused() {
    let wheel = r#"{"kind": "swedish", "x": 0, "y": 66, "beta": -1.5707963267948966, "gamma": 0, "radius": 27.3}"#;
    let across = r#"{"kind": "swedish", "x": 0, "y": -66, "beta": 1.5707963267948966, "gamma": 1.5707963267948966, "radius": 27.3}"#;
    let cases = [
        (
            r#"{"version": 3, "chain": ["I", "tank"]}"#.to_owned(),
            "chain[1]: no module called \"tank\"",
        ),
        (
            r#"{"version": 3, "chain": ["I"], "robots": [{"chain": ["II", "hover"], "pose": {"x": -600, "y": 0, "theta": 0}}]}"#.to_owned(),
            "robots[0].chain[1]: no module called \"hover\"",
        ),
        (
            format!(r#"{{"version": 3, "chain": ["I"], "designs": [{{"name": "I", "wheels": [{wheel}]}}]}}"#),
            "designs[0].name: \"I\" is the paper's module",
        ),
        (
            format!(r#"{{"version": 3, "chain": ["I"], "designs": [{{"name": "ok", "wheels": [{wheel}]}}, {{"name": "bad", "wheels": [{wheel}, {across}]}}]}}"#),
            "designs[1].wheels[1].gamma: must lie strictly between -90 and 90 deg",
        ),
    ];
    for (text, expected) in cases {
        let err = Scenario::from_json(&text).unwrap_err().to_string();
        assert!(err.starts_with(expected), "{expected:?} in {err:?}");
    }
}

/// Every module's pose and velocity, as bits.
fn state_bits(f: &Floor) -> Vec<u64> {
    f.modules()
        .iter()
        .flat_map(|m| {
            let p = m.pose;
            [p.x, p.y, p.theta, m.velocity.x, m.velocity.y, m.velocity.z]
        })
        .chain(f.modules().iter().flat_map(|m| m.wheel_speed.clone()))
        .map(f64::to_bits)
        .collect()
}

fn mixed_floor() -> Floor {
    let mut f = Floor::new(FloorParams::default(), Model::Contact).unwrap();
    let i = ModuleKind::Paper(I);
    f.add_robot(&[i, kind("mecanum-60")], Pose::ORIGIN).unwrap();
    f.add_robot(&[kind("omni-3")], Pose::new(0.0, 400.0, 0.3))
        .unwrap();
    f.add_robot(
        &[ModuleKind::from(castor_drive())],
        Pose::new(0.0, -400.0, -0.2),
    )
    .unwrap();
    f.set_command(0, Command::Twist(Twist::new(60.0, 40.0, 0.2)))
        .unwrap();
    f.set_command(2, Command::Twist(Twist::new(-30.0, 50.0, -0.4)))
        .unwrap();
    f.set_command(3, Command::Twist(Twist::new(50.0, 0.0, 0.5)))
        .unwrap();
    f
}

#[test]
fn two_runs_of_a_mixed_design_contact_floor_are_bit_identical() {
    let (mut a, mut b) = (mixed_floor(), mixed_floor());
    for step in 0..1500 {
        a.step(DT);
        b.step(DT);
        if step % 100 == 0 {
            assert_eq!(state_bits(&a), state_bits(&b), "step {step}");
        }
    }
    assert_eq!(state_bits(&a), state_bits(&b));
    assert!(a.modules().iter().all(|m| m.pose.position().is_finite()));
    assert!(a.modules()[3].pose.position().length() > 10.0, "it moved");
}

#[test]
fn a_robot_files_body_spans_its_wheels_and_its_wheels_keep_their_order() {
    let d = castor_drive();
    assert_eq!(d.driven_count(), 2);
    assert_eq!(d.castors().count(), 2);
    let chain = Chain::of_design(d.clone()).unwrap();
    let wheels = chain.wheels();
    assert_eq!(wheels[0].position, DVec2::new(0.0, 80.0));
    assert_eq!(wheels[1].position, DVec2::new(0.0, -80.0));
    assert_eq!(
        chain.castors(),
        [DVec2::new(-90.0, 0.0), DVec2::new(90.0, 0.0)]
    );
    assert!(d.body.length >= 2.0 * 90.0 && d.body.width >= 2.0 * 80.0);
    // A huge wheel still makes a body the model admits.
    let big = RobotFile::parse(
        r#"{"version": 1, "wheels": [{"kind": "fixed", "x": 0, "y": 0, "beta": 0, "radius": 4000}]}"#,
    )
    .unwrap()
    .design("big");
    assert!(Chain::of_design(big).is_ok());
    assert!(matches!(d.wheels[1], WheelSpec::Castor { .. }));
}
