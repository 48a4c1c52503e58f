//! The contact model against the kinematic one: the ideal limit tracks it, backlash
//! makes long chains turn wrong, halving the step changes little, and nothing blows
//! up. The paper's own RMSEs are those of its multibody simulation: the multibody
//! model is identified against them (`tests/identification.rs`).
#![allow(clippy::expect_used, clippy::unwrap_used)]

use omnimod_sim::{
    Chain, Command, ContactParams, Model, Preset, Rmse, Scenario, Segment, Twist, compare,
    run_floor,
};
use proptest::prelude::*;

fn rmse(scenario: &Scenario) -> Rmse {
    compare(scenario, Model::Contact, |_, _| {})
        .expect("compare")
        .rmse
}

fn preset_with(preset: Preset, contact: ContactParams) -> Scenario {
    let mut s = Scenario::preset(preset, 5.0);
    s.floor.contact = contact;
    s
}

#[test]
fn stiff_frictional_couplings_without_backlash_track_the_kinematic_model() {
    for preset in Preset::ALL {
        let r = rmse(&preset_with(preset, ContactParams::ideal()));
        // Stated tolerance: 2 mm in position, 0.005 rad in heading over 20 s routines.
        assert!(r.x < 2.0 && r.y < 2.0, "{}: {r:?}", preset.name());
        assert!(r.theta < 0.005, "{}: {r:?}", preset.name());
    }
}

#[test]
fn backlash_makes_the_heading_error_grow_from_two_to_four_modules() {
    let theta = |n: usize, backlash: f64| {
        let mut s = Scenario::preset(Preset::Paper4, 5.0);
        s.chain = Chain::paper(n);
        s.floor.contact.backlash = backlash;
        // A speed loop (gain 3) holds the wheels near their command, so what is left is
        // the couplings' (open loop, the loaded wheels' lag turns both chains alike).
        s.floor.contact.motor_gain = 3.0;
        rmse(&s).theta
    };
    let (two, four) = (theta(2, 3.0), theta(4, 3.0));
    assert!(
        four > 2.0 * two,
        "2 modules {two:.4} rad, 4 modules {four:.4} rad"
    );
    // Without free play the two chains err alike: the growth is the backlash's.
    let (two0, four0) = (theta(2, 0.0), theta(4, 0.0));
    assert!(four0 < 1.5 * two0, "{two0:.4} vs {four0:.4}");
}

#[test]
fn halving_the_step_changes_the_path_by_less_than_a_millimetre() {
    for preset in Preset::ALL {
        let s = Scenario::preset(preset, 5.0);
        let mut half = s.clone();
        half.floor.contact.dt = s.floor.contact.dt / 2.0;
        let mut coarse = Vec::new();
        run_floor(&s, Model::Contact, |x, _| coarse.push(x.pose)).expect("run");
        let mut fine = Vec::new();
        run_floor(&half, Model::Contact, |x, _| fine.push(x.pose)).expect("run");
        assert_eq!(fine.len(), 2 * coarse.len() - 1);
        for (i, a) in coarse.iter().enumerate() {
            let b = fine[2 * i];
            let d = (a.position() - b.position()).length();
            // Stated tolerance: 1 mm and 0.001 rad anywhere along a 20 s routine.
            assert!(d < 1.0, "{} at sample {i}: {d} mm", preset.name());
            assert!((a.theta - b.theta).abs() < 1e-3, "{}", preset.name());
        }
    }
}

#[test]
fn the_prototypes_30_rpm_motors_saturate_physically() {
    // The paper's routine 2 asks for up to 8.8 rad/s; 30 rpm is 3.14 rad/s.
    let s = preset_with(Preset::Paper2, ContactParams::default());
    let limit = ContactParams::default().no_load_speed();
    let mut fastest = 0.0_f64;
    run_floor(&s, Model::Contact, |_, floor| {
        for m in floor.modules() {
            fastest = fastest
                .max(m.wheel_speed[0].abs())
                .max(m.wheel_speed[1].abs());
        }
    })
    .expect("run");
    assert!(fastest <= limit * 1.001, "{fastest} rad/s past {limit}");
    assert!(
        fastest > 0.9 * limit,
        "the wheels ran at full speed: {fastest}"
    );
}

#[test]
fn rollers_spin_in_a_strafe_and_not_in_a_forward_drive() {
    let rates = |twist: Twist| {
        let mut s = preset_with(Preset::Paper2, ContactParams::paper_comparison());
        s.routine = vec![Segment {
            command: Command::Twist(twist),
            duration: 1.0,
        }];
        let mut r = 0.0_f64;
        run_floor(&s, Model::Contact, |_, floor| {
            r = floor.modules()[0].roller_rate[0].abs();
        })
        .expect("run");
        r
    };
    assert!(rates(Twist::new(0.0, 100.0, 0.0)) > 10.0);
    assert!(rates(Twist::new(100.0, 0.0, 0.0)) < 1.0);
}

#[test]
fn a_lone_module_with_free_rollers_does_not_follow_the_closure() {
    // The kinematic closure (no sideways slip at the axle) holds only while the
    // rollers resist spinning. Free rollers leave the rotation about Q to inertia,
    // and driving forward with Q ahead of the centre of mass that rotation grows
    // (d omega/dt = m w vx / (I + m w^2) omega): the module slews off its arc.
    let heading = |roller_resistance: f64| {
        let mut s = preset_with(
            Preset::Paper1,
            ContactParams {
                roller_resistance,
                caster_resistance: 0.0,
                ..ContactParams::paper_comparison()
            },
        );
        s.routine.truncate(1);
        run_floor(&s, Model::Contact, |_, _| {})
            .expect("run")
            .end_pose
            .theta
    };
    let closure = 0.3 * 5.0;
    assert!((heading(0.05) - closure).abs() < 0.1, "{}", heading(0.05));
    assert!((heading(0.0) - closure).abs() > 0.5, "{}", heading(0.0));
}

#[test]
fn the_contact_model_is_deterministic() {
    let s = Scenario::preset(Preset::Paper3, 2.0);
    let mut a = Vec::new();
    run_floor(&s, Model::Contact, |x, _| a.push(x.clone())).expect("run");
    let mut b = Vec::new();
    run_floor(&s, Model::Contact, |x, _| b.push(x.clone())).expect("run");
    assert_eq!(a, b);
}

fn params() -> impl Strategy<Value = ContactParams> {
    let d = ContactParams::default();
    let f = d.fields();
    let range = move |i: usize| f[i].2..=f[i].3;
    (
        (
            range(0),
            range(1),
            range(2),
            range(3),
            range(4),
            range(5),
            range(6),
            range(7),
        ),
        (
            range(8),
            range(9),
            range(10),
            range(11),
            range(12),
            range(13),
            range(14),
        ),
    )
        .prop_map(
            |((dt, mass, fr, rr, cr, cl, slip, bl), (js, jt, rpm, torque, gain, wi, ripple))| {
                ContactParams {
                    dt,
                    module_mass: mass,
                    friction: fr,
                    roller_resistance: rr,
                    caster_resistance: cr,
                    caster_load: cl,
                    slip_speed: slip,
                    backlash: bl,
                    joint_stiffness: js,
                    joint_torsion: jt,
                    motor_no_load_rpm: rpm,
                    motor_stall_torque: torque,
                    motor_gain: gain,
                    wheel_inertia: wi,
                    roller_ripple: ripple,
                    ..ContactParams::default()
                }
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn no_admissible_input_gives_a_nan_or_blows_up(
        contact in params(),
        n in 1usize..=4,
        vx in -10_000.0..10_000.0f64,
        vy in -10_000.0..10_000.0f64,
        omega in -100.0..100.0f64,
    ) {
        let mut s = Scenario::preset(Preset::Paper2, 0.2);
        s.chain = Chain::paper(n);
        s.floor.contact = ContactParams { dt: contact.dt.max(5e-4), ..contact };
        s.routine = vec![Segment { command: Command::Twist(Twist::new(vx, vy, omega)), duration: 0.2 }];
        // The fastest any wheel can turn is its speed at full duty; the body cannot outrun it much.
        let bound = contact.motor().full_speed() * 27.3 * 4.0 + 100.0;
        run_floor(&s, Model::Contact, |x, floor| {
            assert!(x.pose.is_finite() && x.twist.is_finite(), "{x:?}");
            for m in floor.modules() {
                assert!(m.velocity.truncate().length() < bound, "{:?}", m.velocity);
                assert!(m.wheel_speed.iter().all(|w| w.is_finite()));
            }
        }).expect("run");
    }
}

#[test]
fn the_floors_kinematic_model_is_the_papers_run() {
    for preset in Preset::ALL {
        let s = Scenario::preset(preset, 5.0);
        let kin = omnimod_sim::Kinematics::new(s.chain.clone());
        let mut want = Vec::new();
        kin.run(s.start_pose, &s.routine, &s.config, |x| {
            want.push(x.clone());
        })
        .expect("run");
        let mut got = Vec::new();
        run_floor(&s, Model::Kinematic, |x, _| got.push(x.clone())).expect("floor");
        assert_eq!(got.len(), want.len());
        for (a, b) in got.iter().zip(&want) {
            assert!((a.t - b.t).abs() < 1e-9);
            assert!(
                (a.pose.position() - b.pose.position()).length() < 1e-6,
                "{a:?} {b:?}"
            );
            assert!((a.pose.theta - b.pose.theta).abs() < 1e-9);
        }
    }
}
