//! Auto-dock from starting poses on all sides: it docks, never runs into the front
//! robot, and never turns much more than it must (no full spins on the way).
#![allow(clippy::expect_used, clippy::unwrap_used)]

use std::f64::consts::PI;

use glam::DVec2;
use omnimod_sim::floor::collide::{distance_to, separation};
use omnimod_sim::{Floor, FloorEventKind, FloorParams, Model, ModuleType, Pose};

const P: f64 = 132.0;
/// The front chain's R and heading.
const FRONT: (f64, f64, f64) = (100.0, 50.0, 0.4);

fn wrap(a: f64) -> f64 {
    (a + PI).rem_euclid(2.0 * PI) - PI
}

struct Run {
    docked: bool,
    /// Sum of the lone module's absolute heading changes until the dock was accepted (rad).
    turned: f64,
    deepest: f64,
    bumped: bool,
    t: f64,
}

fn auto_dock(model: Model, start: Pose, dt: f64) -> Run {
    let mut f = Floor::new(FloorParams::default(), model).expect("floor");
    let (x, y, theta) = FRONT;
    f.add_robot(&[ModuleType::I, ModuleType::II], Pose::new(x, y, theta))
        .expect("chain");
    let lone = f.add_robot(&[ModuleType::I], start).expect("lone");
    f.auto_dock(0, lone).expect("started");
    let (mut turned, mut deepest, mut t) = (0.0, 0.0_f64, 0.0);
    let mut last = start.theta;
    while f.robots().len() > 1 && t < 65.0 {
        f.step(dt);
        t += dt;
        let free = !f.links().any(|l| l.rear == lone);
        if free {
            let theta = f.modules()[lone].pose.theta;
            turned += wrap(theta - last).abs();
            last = theta;
        }
        for m in [0, 1] {
            let (Some(a), Some(b)) = (f.footprint(lone), f.footprint(m)) else {
                panic!("no module");
            };
            if free {
                deepest = deepest.max(separation(&a, &b).map_or(0.0, |s| -s.distance));
            }
        }
    }
    Run {
        docked: f.robots().len() == 1
            && f.events()
                .iter()
                .any(|e| e.kind == FloorEventKind::AutoDock && e.ok && e.message == "docked"),
        turned,
        deepest,
        bumped: f.events().iter().any(|e| e.kind == FloorEventKind::Bumped),
        t,
    }
}

/// The least a turn-drive-turn needs to reach the staging point from `start` and face
/// along the socket's axis, driving whichever way turns less; half a turn more when the
/// straight line there passes too close to the chain to take.
fn needed(start: Pose) -> f64 {
    let (x, y, theta) = FRONT;
    let heading = DVec2::from_angle(theta);
    let centre = DVec2::new(x, y);
    let staging = centre - heading * (P / 2.0 + P / 2.0 + 200.0 + P / 2.0);
    let to = staging - start.position();
    let bearing = to.y.atan2(to.x);
    let direct = [bearing, bearing + PI]
        .map(|facing| wrap(facing - start.theta).abs() + wrap(theta - facing).abs())
        .into_iter()
        .fold(f64::INFINITY, f64::min);
    let bodies = [centre + heading * (P / 2.0), centre - heading * (P / 2.0)]
        .map(|c| omnimod_sim::floor::collide::rectangle(c, theta, 64.0, 88.0));
    let reach = 64.0_f64.hypot(88.0);
    let blocked = (0..=200).any(|k| {
        let p = start.position() + to * (f64::from(k) / 200.0);
        bodies.iter().any(|b| distance_to(b, p) < reach)
    });
    direct + if blocked { PI } else { 0.0 }
}

/// Starts on all sides of the chain, near and far, and some pressed up against it.
fn starts() -> Vec<Pose> {
    let (x, y, theta) = FRONT;
    let mut v = Vec::new();
    for r in [450.0, 800.0] {
        for k in 0..8 {
            let a = f64::from(k) * PI / 4.0;
            for h in [0.0, 2.0, -2.5] {
                v.push(Pose::new(x + r * a.cos(), y + r * a.sin(), h));
            }
        }
    }
    let local = |lx: f64, ly: f64, lh: f64| {
        let p = Pose::new(x, y, theta).transform_point(DVec2::new(lx, ly));
        Pose::new(p.x, p.y, theta + lh)
    };
    // Alongside, 10 mm off its left; square on to its right side; just ahead facing away.
    v.push(local(0.0, 186.0, 0.0));
    v.push(local(-40.0, -88.0 - 64.0 - 10.0, PI / 2.0));
    v.push(local(130.0 + 64.0 + 10.0, 30.0, 0.0));
    // Just behind the socket but far off its axis and turned away.
    v.push(local(-130.0 - 120.0, 60.0, 2.5));
    v
}

#[test]
fn auto_dock_spun_a_module_round_and_ran_through_the_chain() {
    for start in starts() {
        let run = auto_dock(Model::Kinematic, start, 1.0 / 60.0);
        let need = needed(start);
        assert!(run.docked, "from {start:?}: not docked after {} s", run.t);
        assert!(
            !run.bumped && run.deepest < 1e-6,
            "from {start:?}: ran into the chain"
        );
        assert!(
            run.turned <= need + PI / 2.0,
            "from {start:?}: turned {:.0} deg, needs {:.0}",
            run.turned.to_degrees(),
            need.to_degrees()
        );
    }
}

#[test]
fn auto_dock_goes_round_the_chain_in_the_contact_model() {
    let (x, y, _) = FRONT;
    for start in [
        Pose::new(x + 600.0, y + 100.0, 3.0),
        Pose::new(x - 100.0, y + 450.0, -1.0),
        Pose::new(-500.0, 400.0, -2.0),
    ] {
        let run = auto_dock(Model::Contact, start, 0.002);
        assert!(run.docked, "from {start:?}: not docked after {} s", run.t);
        assert!(
            run.deepest < 0.5,
            "from {start:?}: sank {} mm into the chain",
            run.deepest
        );
        assert!(run.turned <= needed(start) + PI / 2.0, "from {start:?}");
    }
}
