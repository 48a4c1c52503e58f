//! The multibody model: what a student relies on.
#![allow(clippy::expect_used, clippy::unwrap_used)]

use omnimod_sim::glam;
use omnimod_sim::{Command, Floor, FloorParams, Model, ModuleType, Pose, Twist};

fn lone(twist: Twist) -> Floor {
    let n: usize = std::env::var("MB_N")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1);
    let types = [ModuleType::I, ModuleType::I, ModuleType::II, ModuleType::II];
    let types: Vec<ModuleType> = if n == 1 {
        vec![ModuleType::I]
    } else if n == 2 {
        vec![ModuleType::I, ModuleType::II]
    } else {
        types[..n].to_vec()
    };
    let mut p = FloorParams::default();
    p.multibody.dt = dt();
    let mut f = Floor::new(p, Model::Multibody).unwrap();
    f.add_robot(&types, Pose::ORIGIN).unwrap();
    f.set_command(0, Command::Twist(twist)).unwrap();
    f
}

fn dt() -> f64 {
    std::env::var("MB_DT")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0.001)
}

#[test]
fn explore() {
    let mut f = lone(Twist::new(80.0, 0.0, 0.0));
    let t0 = std::time::Instant::now();
    let (mut vy2, mut heave2, mut n, mut lmin, mut lmax) = (0.0, 0.0, 0.0, f64::MAX, 0.0f64);
    let steps = (3.0 / dt()).round() as usize;
    for i in 0..steps {
        f.step(dt());
        let s = &f.modules()[0];
        if i > steps / 6 {
            let local = glam::DVec2::from_angle(-s.pose.theta).rotate(s.velocity.truncate());
            vy2 += local.y * local.y;
            heave2 += s.heave * s.heave;
            n += 1.0;
            lmin = lmin.min(s.wheel_load[0]);
            lmax = lmax.max(s.wheel_load[0]);
        }
    }
    let s = &f.modules()[0];
    println!(
        "pose {:?} rms vy {:.3} heave {:.4} load {:.3}..{:.3} caster {:.3} E {:.3} {:?}",
        s.pose,
        (vy2 / n as f64).sqrt(),
        (heave2 / n).sqrt(),
        lmin,
        lmax,
        s.caster_load,
        s.energy,
        t0.elapsed()
    );
}

#[test]
fn rest() {
    let mut f = lone(Twist::new(0.0, 0.0, 0.0));
    for _ in 0..500 {
        f.step(0.001);
    }
    let s = &f.modules()[0];
    println!(
        "rest heave {:.5} pitch {:.6} loads {:?} caster {:.4}",
        s.heave, s.pitch, s.wheel_load, s.caster_load
    );
}
