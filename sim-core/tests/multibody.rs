//! The multibody model: what a student relies on. A lone module drives where its wheels
//! send it, a pair strafes and turns as the kinematic model says, the caster carries what
//! the centre of mass puts on it, docking lifts the caster off the floor, walls stop
//! bodies, runs repeat bit for bit and stay finite.
#![allow(clippy::expect_used, clippy::unwrap_used)]

use omnimod_sim::FloorEventKind as Kind;
use omnimod_sim::floor::Stage;
use omnimod_sim::{
    Command, ContactParams, Floor, FloorParams, Latch, Model, ModuleType, Pose, Preset, Runner,
    Scenario, Twist, Wall,
};

/// The multibody model's step (s).
const DT: f64 = 0.002;
/// Gravity (m/s^2).
const G: f64 = 9.81;

fn floor(params: FloorParams) -> Floor {
    Floor::new(params, Model::Multibody).expect("floor")
}

fn run(f: &mut Floor, seconds: f64) {
    for _ in 0..(seconds / DT).round() as usize {
        f.step(DT);
    }
}

/// Each module's wheel loads and caster load (N) and wheel speeds (rad/s), averaged over
/// `seconds`: contacts on rollers that come and go make single steps jitter.
fn mean_loads(f: &mut Floor, seconds: f64) -> Vec<(Vec<f64>, f64, Vec<f64>)> {
    let n = (seconds / DT).round() as usize;
    let mut out: Vec<(Vec<f64>, f64, Vec<f64>)> = f
        .modules()
        .iter()
        .map(|s| {
            (
                vec![0.0; s.wheel_load.len()],
                0.0,
                vec![0.0; s.wheel_speed.len()],
            )
        })
        .collect();
    for _ in 0..n {
        f.step(DT);
        for (o, s) in out.iter_mut().zip(f.modules()) {
            for (a, b) in o.0.iter_mut().zip(&s.wheel_load) {
                *a += b / n as f64;
            }
            o.1 += s.caster_load / n as f64;
            for (a, b) in o.2.iter_mut().zip(&s.wheel_speed) {
                *a += b / n as f64;
            }
        }
    }
    out
}

/// The body twist of the robot of module 0, averaged over `seconds` (mm/s, rad/s).
fn mean_twist(f: &mut Floor, seconds: f64) -> Twist {
    let n = (seconds / DT).round() as usize;
    let mut t = Twist::ZERO;
    for _ in 0..n {
        f.step(DT);
        let (_, s) = f.robot_state(0).unwrap();
        t = Twist::new(t.vx + s.vx, t.vy + s.vy, t.omega + s.omega);
    }
    let k = n as f64;
    Twist::new(t.vx / k, t.vy / k, t.omega / k)
}

#[test]
fn a_lone_module_drives_straight_at_the_speed_its_wheels_give_and_does_not_strafe() {
    let mut f = floor(FloorParams::default());
    f.add_robot(&[ModuleType::I], Pose::ORIGIN).unwrap();
    f.set_command(0, Command::Twist(Twist::new(80.0, 0.0, 0.0)))
        .unwrap();
    run(&mut f, 0.5);
    let t = mean_twist(&mut f, 1.0);
    let speeds = mean_loads(&mut f, 1.0)[0].2.clone();
    let s = &f.modules()[0];
    // The wheels roll the chassis at r * speed (left forward positive, the right mirrored):
    // stated tolerance 3 %, rollers and contacts give a little.
    let rolled = 27.3 * (speeds[0] - speeds[1]) / 2.0;
    assert!((t.vx - rolled).abs() < 0.03 * rolled, "{t:?} vs {rolled}");
    // Open loop, a loaded motor turns a little slower than told (80 mm/s): within 5 %.
    assert!(t.vx > 76.0 && t.vx <= 80.5, "{t:?}");
    // No sideways drift (under 1 % of the speed) and no turn (under 0.01 rad in 2.5 s).
    assert!(t.vy.abs() < 0.8, "{t:?}");
    assert!(
        s.pose.theta.abs() < 0.01 && s.pose.y.abs() < 2.0,
        "{:?}",
        s.pose
    );
    assert!(s.energy > 0.0, "the battery gave the motors energy");
}

/// The RMSE of the multibody model against the kinematic one over `scenario`:
/// (x, y, theta) in mm and rad.
fn rmse_against_kinematic(scenario: &Scenario) -> [f64; 3] {
    let dt = scenario.floor.multibody.dt;
    let mut kin = Runner::with_step(scenario, Model::Kinematic, dt).unwrap();
    let mut mb = Runner::with_step(scenario, Model::Multibody, dt).unwrap();
    let (mut sum, mut n) = ([0.0; 3], 0.0);
    loop {
        let (a, b) = (kin.sample(), mb.sample());
        let d = [
            a.pose.x - b.pose.x,
            a.pose.y - b.pose.y,
            a.pose.theta - b.pose.theta,
        ];
        for (s, d) in sum.iter_mut().zip(d) {
            *s += d * d;
        }
        n += 1.0;
        if !(kin.advance() && mb.advance()) {
            break;
        }
    }
    sum.map(|s| (s / n).sqrt())
}

#[test]
fn the_pair_strafes_and_turns_in_place_as_the_kinematic_model_says() {
    // Strafe left at 80 mm/s for 2 s, then turn in place at 0.3 rad/s for 2 s.
    let mut s = Scenario::preset(Preset::Paper2, 2.0);
    s.routine.truncate(2);
    s.routine[0].command = Command::Twist(Twist::new(0.0, 80.0, 0.0));
    s.routine[1].command = Command::Twist(Twist::new(0.0, 0.0, 0.3));
    let [x, y, theta] = rmse_against_kinematic(&s);
    // Stated tolerance: the open-loop motors lose some 9 % of the strafe's speed to the
    // rollers' resistance, 15 mm over the 160 mm strafe, which the turn then carries
    // along: y within 30 mm RMS, x within 10 mm, the heading within 0.05 rad.
    assert!(
        x < 10.0 && y < 30.0 && theta < 0.05,
        "x {x} y {y} theta {theta}"
    );
    // And it does move: a pair that did not strafe would lag by 90 mm RMS.
    let mut f = floor(FloorParams {
        contact: ContactParams::paper_comparison(),
        ..FloorParams::default()
    });
    f.add_robot(&[ModuleType::I, ModuleType::II], Pose::ORIGIN)
        .unwrap();
    f.set_command(0, Command::Twist(Twist::new(0.0, 80.0, 0.0)))
        .unwrap();
    run(&mut f, 0.5);
    let t = mean_twist(&mut f, 1.0);
    assert!(
        t.vy > 70.0 && t.vx.abs() < 2.0 && t.omega.abs() < 0.01,
        "{t:?}"
    );
}

#[test]
fn the_chassis_rests_level_and_the_caster_carries_what_the_centre_of_mass_puts_on_it() {
    let latch = Latch::default();
    // The caster is 41.9 mm behind the axle; the axle's wheels carry the rest.
    let caster_x = latch.caster_x(0.0);
    assert!((caster_x + 41.92).abs() < 0.01, "{caster_x}");
    // The module's centre of mass sits where `caster_load` says: 20 % puts it 8.4 mm
    // behind the axle, 40 % at 16.8 mm. Moments about the axle then give the caster
    // 0.2 (0.4) of the 0.625 kg x 9.81 = 6.13 N weight: 1.23 N (2.45 N).
    for share in [0.2, 0.4] {
        let mut f = floor(FloorParams {
            contact: ContactParams {
                caster_load: share,
                ..ContactParams::default()
            },
            ..FloorParams::default()
        });
        f.add_robot(&[ModuleType::I], Pose::ORIGIN).unwrap();
        run(&mut f, 0.3);
        let loads = mean_loads(&mut f, 0.5);
        let (wheel_load, caster_load) = (&loads[0].0, loads[0].1);
        let s = &f.modules()[0];
        let weight = 0.625 * G;
        let com_x = share * caster_x;
        let caster = weight * com_x / caster_x;
        assert!(
            (caster_load - caster).abs() < 0.02 * caster,
            "{share}: caster {caster_load} N, statics {caster} N"
        );
        let wheels: f64 = wheel_load.iter().sum();
        assert!(
            (wheels - (weight - caster)).abs() < 0.02 * weight,
            "{share}: wheels {wheels} N"
        );
        assert!(
            (wheel_load[0] - wheel_load[1]).abs() < 0.02 * weight,
            "{wheel_load:?}"
        );
        // Level within 0.6 deg: the rubber contacts, the caster's cup and the servo give
        // a few tenths of a mm under the caster's load, 42 mm behind the axle.
        assert!(s.pitch.abs() < 0.01 && s.roll.abs() < 1e-3, "level: {s:?}");
        assert!(s.heave.abs() < 0.5, "rests on its rollers: {} mm", s.heave);
    }
}

#[test]
fn a_docking_pair_is_captured_latches_lifts_its_casters_off_the_floor_and_moves_as_one() {
    let mut f = floor(FloorParams::default());
    f.add_robot(&[ModuleType::I], Pose::ORIGIN).unwrap();
    // The rear module's cone tip 5 mm behind the front's socket, 2 mm to the side.
    f.add_robot(&[ModuleType::II], Pose::new(-132.0 - 5.0, 2.0, 0.0))
        .unwrap();
    run(&mut f, 0.1);
    let loads = mean_loads(&mut f, 0.1);
    let before = [loads[0].1, loads[1].1];
    assert!(before.iter().all(|&c| c > 1.0), "casters down: {before:?}");
    f.dock(0, 1).expect("in capture");
    let mut stages = Vec::new();
    for _ in 0..1000 {
        f.step(DT);
        if let Some(l) = f.links().next()
            && stages.last() != Some(&l.stage)
        {
            stages.push(l.stage);
        }
    }
    assert_eq!(stages, [Stage::Centring, Stage::Latching, Stage::Locked]);
    assert_eq!(f.robots().len(), 1);
    for m in 0..2 {
        let s = &f.modules()[m];
        assert!((s.latch - Latch::default().travel).abs() < 1e-9);
        // The arm turned up and the ball left the floor: it carries nothing, the wheels all.
        assert!(s.caster_load == 0.0, "module {m} caster {}", s.caster_load);
    }
    let wheels: f64 = mean_loads(&mut f, 0.2)
        .iter()
        .flat_map(|l| l.0.iter())
        .sum();
    assert!((wheels - 1.25 * G).abs() < 0.05 * 1.25 * G, "{wheels} N");
    // Centred: one pitch apart, in line.
    let (a, b) = (f.modules()[0].pose, f.modules()[1].pose);
    assert!(
        ((a.x - b.x).hypot(a.y - b.y) - 132.0).abs() < 1.0,
        "{a:?} {b:?}"
    );
    // In line: the rear module sits on the front one's axis (its frame, not the world's:
    // the pair may have turned a little while it centred).
    let lateral = -a.theta.sin() * (b.x - a.x) + a.theta.cos() * (b.y - a.y);
    assert!(
        lateral.abs() < 1.0 && (a.theta - b.theta).abs() < 0.03,
        "{lateral:.3} mm off the front module's axis: {a:?} {b:?}"
    );
    // As one: a strafe moves both modules sideways together.
    f.set_command(0, Command::Twist(Twist::new(0.0, 60.0, 0.0)))
        .unwrap();
    run(&mut f, 1.5);
    let (a2, b2) = (f.modules()[0].pose, f.modules()[1].pose);
    assert!(a2.y - a.y > 60.0 && b2.y - b.y > 60.0, "{a2:?} {b2:?}");
    assert!(((a2.y - a.y) - (b2.y - b.y)).abs() < 2.0);
    assert!(((a2.x - b2.x).hypot(a2.y - b2.y) - 132.0).abs() < 1.0);
}

#[test]
fn a_wall_stops_a_module_driven_into_it() {
    let mut f = floor(FloorParams::default());
    f.add_robot(&[ModuleType::I], Pose::ORIGIN).unwrap();
    // A wall across the path, its face 100 mm ahead of the axle.
    f.add_wall(Wall {
        centre: glam::DVec2::new(110.0, 0.0),
        theta: std::f64::consts::FRAC_PI_2,
        length: 400.0,
        width: 20.0,
    })
    .unwrap();
    f.set_command(0, Command::Twist(Twist::new(80.0, 0.0, 0.0)))
        .unwrap();
    run(&mut f, 3.0);
    // The chassis's front face (64 mm ahead of the axle) stops at the wall's face.
    let x = f.modules()[0].pose.x;
    assert!(x < 100.0 - 64.0 + 1.0 && x > 30.0, "stopped at {x}");
    assert!(f.modules()[0].velocity.x.abs() < 2.0);
    assert_eq!(
        f.events()
            .iter()
            .filter(|e| e.kind == Kind::HitWall)
            .count(),
        1
    );
}

/// A pair strafing and turning, then a lone module added beside it.
fn scene() -> Floor {
    let mut f = floor(FloorParams {
        contact: ContactParams::paper_comparison(),
        ..FloorParams::default()
    });
    f.add_robot(&[ModuleType::I, ModuleType::II], Pose::ORIGIN)
        .unwrap();
    f.set_command(0, Command::Twist(Twist::new(30.0, 60.0, 0.2)))
        .unwrap();
    run(&mut f, 0.4);
    f.add_robot(&[ModuleType::II], Pose::new(0.0, -300.0, 0.5))
        .unwrap();
    f.set_command(2, Command::Twist(Twist::new(50.0, 0.0, 0.0)))
        .unwrap();
    run(&mut f, 0.4);
    f
}

#[test]
fn the_same_run_twice_gives_the_same_states_bit_for_bit() {
    let (a, b) = (scene(), scene());
    assert_eq!(a.modules(), b.modules());
    // A copy of a floor goes on as the floor does.
    let mut c = a.clone();
    let mut a = a;
    run(&mut a, 0.2);
    run(&mut c, 0.2);
    assert_eq!(a.modules(), c.modules());
    assert!(a.modules()[2].pose.x > 10.0, "the added module drove");
}

#[test]
fn a_minute_of_driving_stays_finite_on_the_floor() {
    let mut f = floor(FloorParams::default());
    f.add_robot(&[ModuleType::I], Pose::ORIGIN).unwrap();
    let twists = [
        Twist::new(80.0, 0.0, 0.3),
        Twist::new(-60.0, 0.0, -0.5),
        Twist::new(0.0, 0.0, 1.0),
    ];
    for k in 0..60 {
        f.set_command(0, Command::Twist(twists[k % 3])).unwrap();
        run(&mut f, 1.0);
        let s = &f.modules()[0];
        assert!(s.pose.is_finite() && s.velocity.is_finite(), "{k} s: {s:?}");
        assert!(s.heave.abs() < 2.0 && s.pitch.abs() < 0.1, "{k} s: {s:?}");
    }
    assert!(f.modules()[0].energy.is_finite() && f.modules()[0].energy > 0.0);
}

/// A lone design `name` told `twist` for 1.5 s: its mean body twist over the last second.
fn design_twist(name: &str, twist: Twist) -> Twist {
    let g = omnimod_sim::Geometry::default();
    let design = omnimod_sim::design::gallery_design(name, &g).unwrap();
    let mut f = floor(FloorParams::default());
    f.add_robot(&[design], Pose::ORIGIN).unwrap();
    f.set_command(0, Command::Twist(twist)).unwrap();
    run(&mut f, 0.5);
    mean_twist(&mut f, 1.0)
}

#[test]
fn a_differential_design_turns_on_its_tyres_without_sliding_sideways() {
    // Fixed wheels grip across: turning in place at 0.5 rad/s, the axle midpoint stays
    // put. The open-loop motors turn it some 20 % slower: each 20 mm tyre scrubs its
    // width as it turns on the spot.
    let t = design_twist("differential", Twist::new(0.0, 0.0, 0.5));
    assert!(t.omega > 0.35 && t.omega < 0.52, "{t:?}");
    assert!(t.vx.abs() < 2.0 && t.vy.abs() < 2.0, "{t:?}");
    let t = design_twist("differential", Twist::new(60.0, 0.0, 0.0));
    assert!(
        t.vx > 55.0 && t.vy.abs() < 1.0 && t.omega.abs() < 0.01,
        "{t:?}"
    );
}

#[test]
fn three_omni_wheels_strafe_alone_where_one_mecanum_module_cannot() {
    let t = design_twist("omni-3", Twist::new(0.0, 60.0, 0.0));
    assert!(
        t.vy > 50.0 && t.vx.abs() < 3.0 && t.omega.abs() < 0.02,
        "{t:?}"
    );
}

#[test]
fn an_undocked_pair_lowers_its_casters_and_the_rear_module_backs_away_unjoined() {
    let mut f = floor(FloorParams::default());
    f.add_robot(&[ModuleType::I, ModuleType::II], Pose::ORIGIN)
        .unwrap();
    run(&mut f, 0.2);
    assert!(
        mean_loads(&mut f, 0.1).iter().all(|l| l.1 == 0.0),
        "casters up"
    );
    f.undock(0).unwrap();
    run(&mut f, 2.5);
    assert_eq!(f.links().count(), 0, "separated");
    assert_eq!(f.robots().len(), 2);
    let (a, b) = (f.modules()[0].pose, f.modules()[1].pose);
    // The rear backed off by the mechanism's 60 mm, less what its open-loop motors lose.
    let apart = a.x - b.x;
    assert!(apart > 132.0 + 45.0 && apart < 132.0 + 65.0, "{apart}");
    let loads = mean_loads(&mut f, 0.2);
    assert!(loads.iter().all(|l| l.1 > 1.0), "casters down: {loads:?}");
}

#[test]
fn the_stiffest_strongest_admissible_robot_stays_finite() {
    let mut p = FloorParams {
        contact: ContactParams {
            friction: 50.0,
            motor_no_load_rpm: 1000.0,
            motor_stall_torque: 100.0,
            wheel_inertia: 10.0,
            joint_stiffness: 2000.0,
            joint_torsion: 200.0,
            ..ContactParams::default()
        },
        ..FloorParams::default()
    };
    p.motor_limit.enforce = false;
    p.multibody.dt = 0.005;
    p.multibody.solver_iterations = 1.0;
    let mut f = floor(p);
    f.add_robot(&[ModuleType::I, ModuleType::II], Pose::ORIGIN)
        .unwrap();
    f.set_command(0, Command::Twist(Twist::new(500.0, 300.0, 2.0)))
        .unwrap();
    for _ in 0..400 {
        f.step(0.005);
        for s in f.modules() {
            assert!(s.pose.is_finite() && s.velocity.is_finite(), "{s:?}");
            assert!(
                s.wheel_load
                    .iter()
                    .chain(&s.wheel_speed)
                    .all(|v| v.is_finite())
            );
        }
    }
}

/// A lone module's mean wheel speed (rad/s) over its second second, every wheel told
/// `command` rad/s forward, in the multibody model with `contact`'s motors.
fn wheel_speed_told(command: f64, contact: ContactParams) -> f64 {
    let mut f = floor(FloorParams {
        contact,
        ..FloorParams::default()
    });
    f.add_robot(&[ModuleType::I], Pose::ORIGIN).unwrap();
    f.set_command(0, Command::Wheels(vec![command, command]))
        .unwrap();
    run(&mut f, 1.0);
    let speeds = mean_loads(&mut f, 1.0)[0].2.clone();
    speeds.iter().sum::<f64>() / speeds.len() as f64
}

#[test]
fn the_multibody_wheels_follow_the_motor_settings_the_contact_model_reads() {
    let base = ContactParams::default();
    // Open loop a loaded wheel turns slower than told; the speed loop closes most of it.
    let told = 0.5 * base.motor().full_speed();
    let open = wheel_speed_told(told, base);
    let closed = wheel_speed_told(
        told,
        ContactParams {
            motor_gain: 5.0,
            ..base
        },
    );
    assert!(
        open < told && (told - closed) < 0.5 * (told - open),
        "told {told:.3} rad/s: open loop {open:.3}, with the loop {closed:.3}"
    );
    // Told more than the motors give, the wheels run at full duty: a flatter battery
    // caps them lower, in proportion to the voltage across the motor.
    let full = wheel_speed_told(100.0, base);
    let flat_params = ContactParams {
        battery_voltage: 6.4,
        ..base
    };
    let flat = wheel_speed_told(100.0, flat_params);
    let expected = flat_params.motor().supply() / base.motor().supply();
    assert!(
        (flat / full - expected).abs() < 0.05 * expected,
        "full duty: {full:.3} rad/s at 7.4 V, {flat:.3} at 6.4 V (ratio {:.3}, the supplies' {expected:.3})",
        flat / full
    );
}
