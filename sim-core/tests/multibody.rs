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

#[test]
fn paper() {
    use omnimod_sim::{Preset, Runner, Scenario};
    for preset in Preset::ALL {
        let s = Scenario::preset(preset, 5.0);
        let dt = s.floor.multibody.dt;
        let mut kin = Runner::with_step(&s, Model::Kinematic, dt).unwrap();
        let mut mb = Runner::with_step(&s, Model::Multibody, dt).unwrap();
        let t0 = std::time::Instant::now();
        let mut sum = [0.0; 6];
        let mut n = 0.0;
        loop {
            let (a, b) = (kin.sample(), mb.sample());
            let d = [
                a.pose.x - b.pose.x,
                a.pose.y - b.pose.y,
                a.pose.theta - b.pose.theta,
                a.twist.vx - b.twist.vx,
                a.twist.vy - b.twist.vy,
                a.twist.omega - b.twist.omega,
            ];
            for (s, d) in sum.iter_mut().zip(d) {
                *s += d * d;
            }
            n += 1.0;
            if !(kin.advance() && mb.advance()) {
                break;
            }
        }
        let r = sum.map(|s| (s / n).sqrt());
        let e: f64 = mb.floor().modules().iter().map(|m| m.energy).sum();
        println!(
            "{} rmse x {:.2} y {:.2} th {:.4} vx {:.2} vy {:.2} om {:.4}  E {:.2} J  {:?}",
            preset.name(),
            r[0],
            r[1],
            r[2],
            r[3],
            r[4],
            r[5],
            e,
            t0.elapsed()
        );
    }
}

#[test]
fn motions() {
    for (types, twist) in [
        (vec![ModuleType::I], Twist::new(80.0, 0.0, 0.0)),
        (vec![ModuleType::I], Twist::new(0.0, 0.0, 0.3)),
        (
            vec![ModuleType::I, ModuleType::II],
            Twist::new(80.0, 0.0, 0.0),
        ),
        (
            vec![ModuleType::I, ModuleType::II],
            Twist::new(0.0, 80.0, 0.0),
        ),
        (
            vec![ModuleType::I, ModuleType::II],
            Twist::new(0.0, 0.0, 0.3),
        ),
    ] {
        let mut p = FloorParams::default();
        p.contact = omnimod_sim::ContactParams::paper_comparison();
        p.multibody.roller_bearing_friction = std::env::var("MB_BF")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(0.5);
        let model = if std::env::var("MB_CONTACT").is_ok() {
            Model::Contact
        } else {
            Model::Multibody
        };
        let mut f = Floor::new(p, model).unwrap();
        f.add_robot(&types, Pose::ORIGIN).unwrap();
        f.set_command(0, Command::Twist(twist)).unwrap();
        let mut acc = [0.0; 3];
        for i in 0..1000 {
            f.step(0.002);
            if i >= 500 {
                let (_, t) = f.robot_state(0).unwrap();
                acc[0] += t.vx / 500.0;
                acc[1] += t.vy / 500.0;
                acc[2] += t.omega / 500.0;
            }
        }
        let s = &f.modules()[0];
        println!(
            "{:?} {:?} -> {:.2} {:.2} {:.4}  ws {:?} cmd {:?} rr {:?} slip {:?} load {:?} pitch {:.4} heave {:.3}",
            types,
            twist,
            acc[0],
            acc[1],
            acc[2],
            s.wheel_speed,
            s.wheel_command,
            s.roller_rate,
            s.axle_slip,
            s.wheel_load,
            s.pitch,
            s.heave
        );
    }
}

#[test]
fn pair_debug() {
    let mut p = FloorParams::default();
    p.contact = omnimod_sim::ContactParams::paper_comparison();
    p.multibody.roller_bearing_friction = std::env::var("MB_BF")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0.5);
    p.contact.backlash = std::env::var("MB_BL")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1.5);
    p.contact.joint_torsion = std::env::var("MB_JT")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(2.0);
    let mut f = Floor::new(p, Model::Multibody).unwrap();
    f.add_robot(&[ModuleType::I, ModuleType::II], Pose::ORIGIN)
        .unwrap();
    f.set_command(0, Command::Twist(Twist::new(0.0, 80.0, 0.0)))
        .unwrap();
    for i in 0..1000 {
        f.step(0.002);
        if i % 100 == 99 {
            for s in f.modules() {
                println!("pose {:.2?}", s.pose);
                println!(
                    "t {:.1} v {:.2?} ws {:.3?} rr {:.2?} slip {:.2?} load {:.2?} caster {:.2} latch {:.3} pitch {:.4} roll {:.4} heave {:.3}",
                    f.time(),
                    s.velocity,
                    s.wheel_speed,
                    s.roller_rate,
                    s.axle_slip,
                    s.wheel_load,
                    s.caster_load,
                    s.latch,
                    s.pitch,
                    s.roll,
                    s.heave
                );
            }
        }
    }
}

#[test]
fn pair_avg() {
    let mut p = FloorParams::default();
    p.contact = omnimod_sim::ContactParams::paper_comparison();
    let vx: f64 = std::env::var("MB_VX")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0.0);
    let mut f = Floor::new(p, Model::Multibody).unwrap();
    f.add_robot(&[ModuleType::I, ModuleType::II], Pose::ORIGIN)
        .unwrap();
    f.set_command(0, Command::Twist(Twist::new(vx, 80.0 - vx, 0.0)))
        .unwrap();
    let mut load = [[0.0; 2]; 2];
    let mut slip = [[0.0; 2]; 2];
    let mut ws = [[0.0; 2]; 2];
    let mut rr = [[0.0; 2]; 2];
    let mut vy = 0.0;
    let mut zmin: f64 = 0.0;
    let mut zmax: f64 = 0.0;
    for i in 0..1500 {
        f.step(0.002);
        if i >= 500 {
            for m in 0..2 {
                let s = &f.modules()[m];
                for w in 0..2 {
                    load[m][w] += s.wheel_load[w] / 1000.0;
                    slip[m][w] += s.axle_slip[w].abs() / 1000.0;
                    ws[m][w] += s.wheel_speed[w] / 1000.0;
                    rr[m][w] += s.roller_rate[w] / 1000.0;
                }
                zmin = zmin.min(s.heave);
                zmax = zmax.max(s.heave);
            }
            vy += f.robot_state(0).unwrap().1.vy / 1000.0;
        }
    }
    println!(
        "vy {vy:.2} load {load:.2?} |slip| {slip:.2?} ws {ws:.3?} rr {rr:.2?} heave {zmin:.3}..{zmax:.3}"
    );
}

#[test]
fn paper1_trace() {
    use omnimod_sim::{Preset, Runner, Scenario};
    let s = Scenario::preset(Preset::Paper1, 5.0);
    let dt = s.floor.multibody.dt;
    let mut mb = Runner::with_step(&s, Model::Multibody, dt).unwrap();
    let mut i = 0;
    loop {
        let tt = mb.floor().time();
        if (tt > 2.55 && tt < 2.80) || i % 125 == 0 {
            let m = &mb.floor().modules()[0];
            let (p, t) = mb.floor().robot_state(0).unwrap();
            println!(
                "t {:.2} pose {:.1} {:.1} {:.3} twist {:.1} {:.1} {:.3} ws {:.2?} cmd {:.2?} load {:.2?} caster {:.2} pitch {:.4} roll {:.4} heave {:.3}",
                mb.floor().time(),
                p.x,
                p.y,
                p.theta,
                t.vx,
                t.vy,
                t.omega,
                m.wheel_speed,
                m.wheel_command,
                m.wheel_load,
                m.caster_load,
                m.pitch,
                m.roll,
                m.heave
            );
        }
        i += 1;
        if !mb.advance() {
            break;
        }
    }
}

#[test]
fn heading_trace() {
    for (theta, twist) in [
        (0.8, Twist::new(80.0, 0.0, 0.0)),
        (0.0, Twist::new(80.0, 0.0, 0.3)),
        (0.0, Twist::new(0.0, 0.0, 0.3)),
    ] {
        let mut p = FloorParams::default();
        p.contact = omnimod_sim::ContactParams::paper_comparison();
        p.motor_limit.enforce = false;
        let mut f = Floor::new(p, Model::Multibody).unwrap();
        f.add_robot(&[ModuleType::I], Pose::new(0.0, 0.0, theta))
            .unwrap();
        f.set_command(0, Command::Twist(twist)).unwrap();
        let mut hmax: f64 = 0.0;
        let mut at = 0.0;
        for _ in 0..4000 {
            f.step(0.002);
            let h = f.modules()[0].heave.abs();
            if (f.time() - 1.0).abs() < 1e-9 || (f.time() - 2.5).abs() < 1e-9 {
                let (p, t) = f.robot_state(0).unwrap();
                println!(
                    "\nat {:.2} {:.1} {:.1} {:.3} {:.1} {:.1} {:.3}",
                    f.time(),
                    p.x,
                    p.y,
                    p.theta,
                    t.vx,
                    t.vy,
                    t.omega
                );
            }
            if h > hmax {
                hmax = h;
                at = f.time();
            }
        }
        let (p, t) = f.robot_state(0).unwrap();
        println!("\nstart {theta} {twist:?}: max heave {hmax:.3} at {at:.2} end {p:?} {t:?}");
    }
}
