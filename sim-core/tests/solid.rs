//! Robots are solid: in the kinematic model one stops at contact and says what it
//! bumped into; in the contact model they push each other.
#![allow(clippy::expect_used, clippy::unwrap_used)]

use omnimod_sim::floor::collide::separation;
use omnimod_sim::{Command, Floor, FloorEventKind, FloorParams, Model, ModuleType, Pose, Twist};

/// The paper's pair (modules 0, 1) at the origin and a lone module (2) behind it.
fn chain_and_lone(model: Model, lone: Pose) -> Floor {
    let mut f = Floor::new(FloorParams::default(), model).expect("floor");
    f.add_robot(&[ModuleType::I, ModuleType::II], Pose::ORIGIN)
        .expect("chain");
    f.add_robot(&[ModuleType::I], lone).expect("lone");
    f
}

/// How deep module `a`'s body is in module `b`'s (mm, 0 when apart).
fn depth(f: &Floor, a: usize, b: usize) -> f64 {
    let (Some(pa), Some(pb)) = (f.footprint(a), f.footprint(b)) else {
        panic!("no module");
    };
    separation(&pa, &pb).map_or(0.0, |s| (-s.distance).max(0.0))
}

fn bumps(f: &Floor) -> Vec<(usize, usize)> {
    f.events()
        .iter()
        .filter(|e| e.kind == FloorEventKind::Bumped)
        .map(|e| (e.front, e.rear))
        .collect()
}

#[test]
fn a_lone_module_drove_through_the_chain() {
    let mut f = chain_and_lone(Model::Kinematic, Pose::new(-600.0, 30.0, 0.0));
    f.set_command(2, Command::Twist(Twist::new(80.0, 0.0, 0.0)))
        .expect("lone");
    let mut deepest = 0.0_f64;
    // Held for 10 s at the app's frame rate: it arrives after about 5 s and keeps pushing.
    for _ in 0..600 {
        f.step(1.0 / 60.0);
        deepest = deepest.max(depth(&f, 2, 1));
    }
    assert!(deepest < 1e-6, "the bodies overlapped by {deepest} mm");
    // The chain's rear body ends 66 + 64 mm behind its R; the lone body starts 64 mm ahead.
    let x = f.modules()[2].pose.x;
    assert!((x + 194.0).abs() < 0.01, "stopped at {x}");
    assert!(f.modules()[1].pose.position().distance(glam_v(-66.0, 0.0)) < 1e-9);
    assert_eq!(bumps(&f), [(2, 1)], "one event for one contact");
    let e = f
        .events()
        .iter()
        .find(|e| e.kind == FloorEventKind::Bumped)
        .expect("bumped");
    assert_eq!(e.message, "module 2 bumped into module 1");
    // Backed off and driven in again, it is a second contact.
    f.set_command(2, Command::Twist(Twist::new(-80.0, 0.0, 0.0)))
        .expect("lone");
    for _ in 0..30 {
        f.step(1.0 / 60.0);
    }
    f.set_command(2, Command::Twist(Twist::new(80.0, 0.0, 0.0)))
        .expect("lone");
    for _ in 0..120 {
        f.step(1.0 / 60.0);
    }
    assert_eq!(bumps(&f), [(2, 1), (2, 1)]);
}

fn glam_v(x: f64, y: f64) -> glam::DVec2 {
    glam::DVec2::new(x, y)
}

#[test]
fn a_turning_module_stops_where_its_corner_meets_the_chain() {
    // Beside the chain and turning on the spot, its corner swings into the chain's side.
    let mut f = chain_and_lone(Model::Kinematic, Pose::new(0.0, 190.0, 0.0));
    f.set_command(2, Command::Twist(Twist::new(0.0, 0.0, 0.5)))
        .expect("lone");
    for _ in 0..240 {
        f.step(1.0 / 60.0);
    }
    let theta = f.modules()[2].pose.theta;
    assert!(theta > 0.05 && theta < 1.0, "turned {theta} rad");
    assert!(depth(&f, 2, 0) < 1e-6 && depth(&f, 2, 1) < 1e-6);
    assert_eq!(bumps(&f).len(), 1, "{:?}", f.events());
}

#[test]
fn bodies_placed_overlapping_may_part_but_not_sink() {
    // Placed 10 mm into the chain's rear body.
    let start = Pose::new(-184.0, 0.0, 0.0);
    let mut f = chain_and_lone(Model::Kinematic, start);
    let d0 = depth(&f, 2, 1);
    assert!((d0 - 10.0).abs() < 1e-9, "{d0}");
    f.set_command(2, Command::Twist(Twist::new(50.0, 0.0, 0.0)))
        .expect("lone");
    for _ in 0..60 {
        f.step(1.0 / 60.0);
    }
    assert!(depth(&f, 2, 1) <= d0 + 1e-6);
    f.set_command(2, Command::Twist(Twist::new(-50.0, 0.0, 0.0)))
        .expect("lone");
    for _ in 0..60 {
        f.step(1.0 / 60.0);
    }
    assert!(
        f.modules()[2].pose.x < start.x - 40.0,
        "{:?}",
        f.modules()[2]
    );
    assert!(depth(&f, 2, 1) < 1e-9);
}

#[test]
fn a_driven_module_shoves_a_resting_one_in_the_contact_model() {
    let mut f = Floor::new(FloorParams::default(), Model::Contact).expect("floor");
    f.add_robot(&[ModuleType::II], Pose::ORIGIN)
        .expect("resting");
    f.add_robot(&[ModuleType::I], Pose::new(-200.0, 20.0, 0.0))
        .expect("driven");
    f.set_command(1, Command::Twist(Twist::new(60.0, 0.0, 0.0)))
        .expect("driven");
    let mut deepest = 0.0_f64;
    for _ in 0..8000 {
        f.step(0.001);
        deepest = deepest.max(depth(&f, 1, 0));
    }
    assert!(
        deepest < 0.5,
        "the bodies sank {deepest} mm into each other"
    );
    let shoved = f.modules()[0].pose.x;
    assert!(shoved > 100.0, "the resting module moved only {shoved} mm");
    assert!(f.modules()[1].pose.x < shoved - 120.0);
    assert_eq!(bumps(&f).first(), Some(&(1, 0)), "{:?}", f.events());
}
