//! A dock refused for a sideways offset says what manoeuvre fixes it, and following
//! the advice as written docks.
#![allow(clippy::expect_used, clippy::unwrap_used)]

use omnimod_sim::{
    Command, DockRefusal, Floor, FloorEventKind, FloorParams, Model, ModuleType, Pose, Twist,
};

const P: f64 = 132.0;

/// A lone module of type I at the origin and `rear` behind it, its male tip `gap` mm
/// behind the socket and `lateral` mm to the left, turned `heading` deg.
fn floor_with(rear: &[ModuleType], gap: f64, heading: f64, lateral: f64) -> Floor {
    let mut f = Floor::new(FloorParams::default(), Model::Kinematic).expect("floor");
    f.add_robot(&[ModuleType::I], Pose::ORIGIN).expect("front");
    let h = heading.to_radians();
    let tip = glam::DVec2::new(-P / 2.0 - gap, lateral);
    // R of the rear robot sits behind its head module's axle.
    let back = P / 2.0 + (rear.len() as f64 - 1.0) * P / 2.0;
    let r = tip - glam::DVec2::from_angle(h) * back;
    f.add_robot(rear, Pose::new(r.x, r.y, h)).expect("rear");
    f
}

fn drive(f: &mut Floor, twist: Twist, seconds: f64) {
    f.set_command(1, Command::Twist(twist)).expect("rear");
    let steps = (seconds / 0.001).round() as usize;
    for _ in 0..steps {
        f.step(0.001);
    }
}

const SPEED: f64 = 40.0;
const TURN: f64 = 0.4;

fn turn(f: &mut Floor, deg: f64, side: &str) {
    let sign = if side == "left" { 1.0 } else { -1.0 };
    drive(
        f,
        Twist::new(0.0, 0.0, sign * TURN),
        deg.to_radians() / TURN,
    );
}

#[test]
fn a_lone_module_refused_for_its_offset_is_told_a_manoeuvre_that_docks() {
    for (gap, heading, lateral) in [
        (5.0, 0.0, 40.0),
        (5.0, 3.0, -25.0),
        (20.0, -4.0, 12.0),
        (80.0, 2.0, 60.0),
        (30.0, -1.0, -300.0),
        // Turned so its corner is 1 mm from the front module's body.
        (4.0, 4.5, 7.0),
    ] {
        let mut f = floor_with(&[ModuleType::II], gap, heading, lateral);
        let Err(e) = f.dock(0, 1) else {
            panic!("{lateral} mm accepted");
        };
        assert!(
            matches!(e, DockRefusal::Lateral { fix: Some(_), .. }),
            "{e:?}"
        );
        let text = e.to_string();
        let head = format!(
            "the connectors are {:.1} mm apart sideways; at most 6 mm. \
             A lone module cannot strafe: ",
            lateral.abs()
        );
        let Some(advice) = text.strip_prefix(&head) else {
            panic!("{text}");
        };
        // Follow the advice as a student reads it: its rounded numbers and its words.
        let mut numbers = Vec::new();
        let mut sides = Vec::new();
        for word in advice.split([' ', ',']) {
            if let Ok(x) = word.parse::<f64>() {
                numbers.push(x);
            } else if word == "left" || word == "right" {
                sides.push(word);
            }
        }
        if advice.starts_with("back up about ") {
            let back = numbers.remove(0);
            drive(&mut f, Twist::new(-SPEED, 0.0, 0.0), back / SPEED);
        }
        let ([turn_by, across, turn_back, drive_in], [first, second]) =
            (numbers.as_slice(), sides.as_slice())
        else {
            panic!("cannot read {advice}");
        };
        assert_ne!(first, second, "{advice}");
        turn(&mut f, *turn_by, first);
        drive(&mut f, Twist::new(SPEED, 0.0, 0.0), across / SPEED);
        turn(&mut f, *turn_back, second);
        drive(
            &mut f,
            Twist::new(SPEED / 2.0, 0.0, 0.0),
            drive_in / (SPEED / 2.0),
        );
        drive(&mut f, Twist::ZERO, 0.01);
        let c = f.capture(0, 1).expect("capture");
        assert_eq!(f.dock(0, 1), Ok(()), "{text}: ended at {c:?}");
        assert!(
            !f.events().iter().any(|e| e.kind == FloorEventKind::Bumped),
            "{text}: the manoeuvre ran into the front module"
        );
    }
}

#[test]
fn the_advice_reads_as_a_sequence_of_moves_with_their_numbers() {
    let mut f = floor_with(&[ModuleType::II], 5.0, 0.0, 40.0);
    assert_eq!(
        f.dock(0, 1).map_err(|e| e.to_string()),
        Err(
            "the connectors are 40.0 mm apart sideways; at most 6 mm. A lone module cannot \
             strafe: back up about 175 mm, turn 15 deg right towards the socket's axis, drive \
             about 155 mm, turn 15 deg left, then drive in about 30 mm"
                .to_owned()
        )
    );
    // The same advice on its own, for a guide drawn before any dock is asked.
    let Ok(omnimod_sim::floor::Manoeuvre::TurnDriveTurn { turn, drive, .. }) =
        f.lateral_manoeuvre(0, 1)
    else {
        panic!("no turn-drive-turn");
    };
    // 40 mm across at 15 deg is 40 / sin 15 deg of driving.
    assert!((turn + 15.0).abs() < 1e-9 && (drive - 40.0 / 15f64.to_radians().sin()).abs() < 1e-9);
}

#[test]
fn a_chain_refused_for_its_offset_is_told_to_strafe() {
    let mut f = floor_with(&[ModuleType::I, ModuleType::II], 5.0, 0.0, 20.0);
    let Err(e) = f.dock(0, 1) else {
        panic!("accepted");
    };
    assert_eq!(
        e.to_string(),
        "the connectors are 20.0 mm apart sideways; at most 6 mm. Strafe 20.0 mm right, then drive in"
    );
    drive(&mut f, Twist::new(0.0, -SPEED, 0.0), 20.0 / SPEED);
    drive(&mut f, Twist::ZERO, 0.01);
    assert_eq!(f.dock(0, 1), Ok(()), "{:?}", f.capture(0, 1));
}

#[test]
fn the_socket_axis_points_back_out_of_the_rear_socket() {
    let mut f = Floor::new(FloorParams::default(), Model::Kinematic).expect("floor");
    let (x, y, theta) = (100.0, 50.0, 0.4);
    f.add_robot(&[ModuleType::I, ModuleType::II], Pose::new(x, y, theta))
        .expect("chain");
    let lone = f
        .add_robot(&[ModuleType::I], Pose::new(-300.0, 0.0, 0.3))
        .expect("lone");
    assert_eq!(f.socket_axis(7), None);
    // Either module names the robot; the socket is the tail's, one pitch behind R.
    for m in [0, 1] {
        let axis = f.socket_axis(m).expect("axis");
        let heading = glam::DVec2::from_angle(theta);
        assert!((axis.origin - (glam::DVec2::new(x, y) - P * heading)).length() < 1e-9);
        assert!((axis.direction + heading).length() < 1e-12);
    }
    // The capture's sideways offset is the male tip's distance from that axis, to the
    // front robot's left (the right of the axis' direction) positive.
    let axis = f.socket_axis(0).expect("axis");
    let tip = f.modules()[lone]
        .pose
        .transform_point(glam::DVec2::new(P / 2.0, 0.0));
    let c = f.capture(0, lone).expect("capture");
    assert!(((-axis.direction).perp_dot(tip - axis.origin) - c.lateral).abs() < 1e-9);
    assert!((axis.direction.dot(tip - axis.origin) - c.gap).abs() < 1e-9);
}
