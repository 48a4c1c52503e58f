//! Golden tests against the paper's equations (10)-(14) and its routines,
//! as resolved in `shared/spec/MODEL.md`.
#![allow(clippy::unwrap_used, clippy::float_cmp)]

use ModuleType::{I, II};
use omnimod_sim::glam::DVec3;
use omnimod_sim::{
    Chain, Geometry, Integrator, Kinematics, ModuleType, MotorLimit, Pose, Preset, RunConfig, Twist,
};

const D: f64 = 66.0;
const R: f64 = 27.3;

/// `-1/r * printed`, the form every matrix of the paper is printed in.
fn scaled(printed: &[[f64; 3]]) -> Vec<DVec3> {
    printed
        .iter()
        .map(|r| DVec3::from_array(*r) * (-1.0 / R))
        .collect()
}

fn assert_rows(actual: &[DVec3], expected: &[DVec3], tol: f64) {
    assert_eq!(actual.len(), expected.len());
    for (i, (a, e)) in actual.iter().zip(expected).enumerate() {
        assert!(
            (*a - *e).abs().max_element() < tol,
            "row {i}: got {a}, expected {e}"
        );
    }
}

fn chain(types: &[ModuleType], w: f64, p: f64) -> Chain {
    Chain::new(types.to_vec(), Geometry { r: R, w, p }).unwrap()
}

#[test]
fn equation_13_three_modules_to_1e9() {
    let k = Kinematics::new(chain(&[I, I, II], D / 2.0, D));
    let expected = scaled(&[
        [-1.0, 1.0, 0.5 * D + D],
        [1.0, 1.0, 0.5 * D + D],
        [-1.0, 1.0, 0.5 * D],
        [1.0, 1.0, 0.5 * D],
        [-1.0, -1.0, 0.5 * D + D],
        [1.0, -1.0, 0.5 * D + D],
    ]);
    assert_rows(k.jacobian().rows(), &expected, 1e-9);
}

#[test]
fn equation_14_four_modules_to_1e9() {
    let k = Kinematics::new(chain(&[I, I, II, II], D / 2.0, D));
    let expected = scaled(&[
        [-1.0, 1.0, 2.0 * D],
        [1.0, 1.0, 2.0 * D],
        [-1.0, 1.0, D],
        [1.0, 1.0, D],
        [-1.0, -1.0, D],
        [1.0, -1.0, D],
        [-1.0, -1.0, 2.0 * D],
        [1.0, -1.0, 2.0 * D],
    ]);
    assert_rows(k.jacobian().rows(), &expected, 1e-9);
}

#[test]
fn wheel_positions_match_the_papers_alpha_and_l_for_13_and_14() {
    // (13): alpha_{1,1} = 26.57 deg = atan(1/2), l = sqrt(d^2 + (d/2)^2); (14): 18.43 deg = atan(1/3).
    let three = chain(&[I, I, II], D / 2.0, D).wheels();
    let w = three[0].position;
    assert!((w.y.atan2(w.x) - 0.5_f64.atan()).abs() < 1e-12);
    assert!((w.length() - (D * D + 0.25 * D * D).sqrt()).abs() < 1e-9);
    assert!(
        (three[2].position.y.atan2(three[2].position.x) - std::f64::consts::FRAC_PI_2).abs()
            < 1e-12
    );
    let four = chain(&[I, I, II, II], D / 2.0, D).wheels();
    let w = four[0].position;
    assert!((w.y.atan2(w.x) - (1.0_f64 / 3.0).atan()).abs() < 1e-12);
    assert!((w.length() - ((0.5 * D).powi(2) + (1.5 * D).powi(2)).sqrt()).abs() < 1e-9);
    assert!((four[2].position.length() - 0.5 * 2.0_f64.sqrt() * D).abs() < 1e-9);
}

#[test]
fn equations_10_and_11_lone_modules_use_d_not_sqrt2_d() {
    // The paper prints sqrt(2) d in the rotation column; wheels at distance d give d.
    let one = Kinematics::new(chain(&[I], D, 2.0 * D));
    assert_rows(
        one.jacobian().rows(),
        &scaled(&[[-1.0, 1.0, D], [1.0, 1.0, D]]),
        1e-9,
    );
    let two = Kinematics::new(chain(&[II], D, 2.0 * D));
    assert_rows(
        two.jacobian().rows(),
        &scaled(&[[-1.0, -1.0, D], [1.0, -1.0, D]]),
        1e-9,
    );
}

#[test]
fn equation_12_is_a_relabelled_sign_flipped_version_of_the_rows_its_parameters_give() {
    // l = sqrt(2) d (printed "2 sqrt(d)"): wheels at (+-d, +-d), so w = d, p = 2d.
    let k = Kinematics::new(chain(&[I, II], D, 2.0 * D));
    let rows = k.jacobian().rows();
    let from_parameters = scaled(&[
        [-1.0, 1.0, 2.0 * D],
        [1.0, 1.0, 2.0 * D],
        [-1.0, -1.0, 2.0 * D],
        [1.0, -1.0, 2.0 * D],
    ]);
    assert_rows(rows, &from_parameters, 1e-9);
    let printed = scaled(&[
        [1.0, 1.0, -2.0 * D],
        [-1.0, 1.0, 2.0 * D],
        [-1.0, 1.0, -2.0 * D],
        [1.0, 1.0, 2.0 * D],
    ]);
    // Printed row order is (-rear left, front left, -rear right, front right).
    let relabelled = [-rows[2], rows[0], -rows[3], rows[1]];
    assert_rows(&relabelled, &printed, 1e-9);
}

#[test]
fn positive_wheel_speed_drives_left_forward_and_right_backward() {
    let k = Kinematics::new(Chain::paper(1));
    let forward = k
        .inverse(
            Twist::new(50.0, 0.0, 0.0),
            &MotorLimit::new(1e4, false).unwrap(),
        )
        .unwrap();
    assert!(
        forward.wheel_speeds[0] > 0.0,
        "left wheel forward is positive"
    );
    assert!(
        forward.wheel_speeds[1] < 0.0,
        "right wheel forward is negative"
    );
    assert!((forward.wheel_speeds[0] - 50.0 / 27.3).abs() < 1e-12);
}

#[test]
fn lone_module_is_rank_2_free_to_turn_about_q() {
    for (ty, qx) in [(I, D), (II, -D)] {
        let k = Kinematics::new(chain(&[ty], D, 2.0 * D));
        let m = k.mobility();
        assert_eq!(m.rank, 2, "{ty}");
        assert!(!m.holonomic());
        let (q, free) = k.free_motion().unwrap();
        assert!(
            (q.x - qx).abs() < 1e-9 && q.y.abs() < 1e-9,
            "{ty}: Q at {q}"
        );
        // The free twist is in null(J): the wheels neither make nor stop it.
        let speeds = k.jacobian().apply(free.to_vec());
        assert!(speeds.iter().all(|s| s.abs() < 1e-12), "{speeds:?}");
        let n = DVec3::from_array(m.null_j[0]);
        assert!(n.cross(free.to_vec()).length() < 1e-9 * free.to_vec().length());
    }
}

#[test]
fn lone_module_closure_is_differential_drive() {
    let k = Kinematics::new(chain(&[I], D, 2.0 * D));
    let fk = k.forward(&[2.0, -1.0]).unwrap();
    // vx = r (phi1 - phi2) / 2, omega = -r (phi1 + phi2) / (2 w), no lateral slip.
    assert!((fk.twist.vx - R * 1.5).abs() < 1e-12);
    assert_eq!(fk.twist.vy, 0.0);
    assert!((fk.twist.omega + R * 1.0 / (2.0 * D)).abs() < 1e-12);
    assert!(fk.residual.iter().all(|r| r.abs() < 1e-12));
}

#[test]
fn lone_module_told_to_strafe_turns_instead() {
    let k = Kinematics::new(chain(&[I], D, 2.0 * D));
    let limit = MotorLimit::new(1e4, false).unwrap();
    let (done, _) = k.achieved(Twist::new(0.0, 66.0, 0.0), &limit).unwrap();
    assert!(done.vy.abs() < 1e-12 && done.vx.abs() < 1e-12);
    assert!(
        (done.omega - 1.0).abs() < 1e-12,
        "vy/w = 1 rad/s, got {}",
        done.omega
    );
}

#[test]
fn module_order_changes_the_rank() {
    let g = Geometry::default(); // p = 2w: the II-I pair's two points Q coincide
    let rank = |t: &[ModuleType]| {
        Kinematics::new(Chain::new(t.to_vec(), g).unwrap())
            .mobility()
            .rank
    };
    assert_eq!(rank(&[I, II]), 3);
    assert_eq!(rank(&[I, I]), 3);
    assert_eq!(rank(&[II, II]), 3);
    assert_eq!(
        rank(&[II, I]),
        2,
        "II in front of I cannot be turned by its wheels"
    );
    let k = Kinematics::new(Chain::new(vec![II, I], g).unwrap());
    let null = DVec3::from_array(k.mobility().null_j[0]);
    assert!(
        (null - DVec3::Z).length() < 1e-9,
        "the free motion is rotation on the spot: {null}"
    );
    // Off the p = 2w coincidence the same order is holonomic.
    let other = Geometry { p: 140.0, ..g };
    assert_eq!(
        Kinematics::new(Chain::new(vec![II, I], other).unwrap())
            .mobility()
            .rank,
        3
    );
    // Three or more modules: every order is holonomic.
    for n in 3..=5 {
        for bits in 0..(1u32 << n) {
            let types: Vec<_> = (0..n)
                .map(|k| if bits >> k & 1 == 0 { I } else { II })
                .collect();
            assert_eq!(rank(&types), 3, "{types:?}");
        }
    }
}

#[test]
fn null_spaces_have_the_right_dimensions() {
    for n in 1..=8 {
        let k = Kinematics::new(Chain::paper(n));
        let m = k.mobility();
        assert_eq!(m.null_j.len(), 3 - m.rank);
        assert_eq!(m.null_jt.len(), 2 * n - m.rank);
        for v in &m.null_jt {
            let jt: DVec3 = k
                .jacobian()
                .rows()
                .iter()
                .zip(v)
                .map(|(r, x)| *r * *x)
                .sum();
            assert!(jt.length() < 1e-12, "J^T v = {jt}");
        }
    }
}

#[test]
fn rk4_matches_the_exact_solution_to_1e6_mm_on_the_four_presets() {
    for preset in Preset::ALL {
        let k = Kinematics::new(preset.chain());
        let routine = preset.routine(5.0);
        let mut rk4 = Vec::new();
        let mut exact = Vec::new();
        let config = RunConfig::default();
        k.run(Pose::ORIGIN, &routine, &config, |s| rk4.push(s.pose))
            .unwrap();
        let config = RunConfig {
            integrator: Integrator::Exact,
            ..config
        };
        k.run(Pose::ORIGIN, &routine, &config, |s| exact.push(s.pose))
            .unwrap();
        assert_eq!(rk4.len(), exact.len());
        assert_eq!(rk4.len(), 2001, "20 s at 10 ms, plus t = 0");
        let worst = rk4
            .iter()
            .zip(&exact)
            .map(|(a, b)| (a.x - b.x).hypot(a.y - b.y))
            .fold(0.0, f64::max);
        assert!(
            worst < 1e-6,
            "{}: RK4 differs from exact by {worst} mm",
            preset.name()
        );
    }
}

#[test]
fn exact_integration_of_a_circle_closes() {
    // 0.3 rad/s for 2 pi / 0.3 s at 80 mm/s drives a full circle back to the start.
    let k = Kinematics::new(Chain::paper(1));
    let t = std::f64::consts::TAU / 0.3;
    let seg = omnimod_sim::Segment {
        command: omnimod_sim::Command::Twist(Twist::new(80.0, 0.0, 0.3)),
        duration: t,
    };
    let config = RunConfig {
        integrator: Integrator::Exact,
        ..RunConfig::default()
    };
    let r = k.run(Pose::ORIGIN, &[seg], &config, |_| {}).unwrap();
    let end = r[0].end_pose;
    assert!(end.x.abs() < 1e-9 && end.y.abs() < 1e-9, "{end:?}");
    assert!((end.theta - std::f64::consts::TAU).abs() < 1e-12);
}

#[test]
fn paper_routines_need_more_than_30_rpm_and_say_so() {
    // Flagged, not scaled, by default. MODEL.md quotes "about 8.8 rad/s"; the default
    // geometry gives 9.30 rad/s (88.8 rpm) in paper-4's last segment, derived here.
    let k = Kinematics::new(Preset::Paper4.chain());
    let r = k
        .run(
            Pose::ORIGIN,
            &Preset::Paper4.routine(5.0),
            &RunConfig::default(),
            |_| {},
        )
        .unwrap();
    assert!(r.iter().all(|s| s.motion.saturation.scale == 1.0));
    let limit = MotorLimit::default().max_wheel_speed();
    for s in &r {
        for (w, flagged) in s
            .motion
            .wheel_speeds
            .iter()
            .zip(&s.motion.saturation.over_limit)
        {
            assert_eq!(*flagged, w.abs() > limit, "{w} rad/s against {limit}");
        }
    }
    let fastest = r
        .iter()
        .flat_map(|s| s.motion.wheel_speeds.iter())
        .fold(0.0_f64, |m, w| m.max(w.abs()));
    // Rear module (type II, axle at -1.5 p), left wheel: |phi| = (vx + vy + |omega| (w + 1.5 p)) / r.
    let g = Geometry::default();
    let derived = (120.0 + 15.0 + 0.45 * (g.w + 1.5 * g.p)) / g.r;
    assert!(
        (fastest - derived).abs() < 1e-9,
        "fastest wheel {fastest} rad/s, derived {derived}"
    );
    assert!(fastest > 2.9 * limit);
}

#[test]
fn a_run_is_deterministic() {
    let run = || {
        let k = Kinematics::new(Preset::Paper3.chain());
        let mut poses = Vec::new();
        k.run(
            Pose::new(10.0, -5.0, 0.2),
            &Preset::Paper3.routine(3.3),
            &RunConfig::default(),
            |s| {
                poses.push(s.pose.to_array().map(f64::to_bits));
            },
        )
        .unwrap();
        poses
    };
    assert_eq!(run(), run());
}

#[test]
fn runs_of_impossible_length_are_refused_before_they_start() {
    let k = Kinematics::new(Chain::paper(2));
    let seg = |duration| omnimod_sim::Segment {
        command: omnimod_sim::Command::Twist(Twist::ZERO),
        duration,
    };
    let config = RunConfig {
        dt: 1e-6,
        ..RunConfig::default()
    };
    let mut calls = 0;
    let err = k
        .run(Pose::ORIGIN, &[seg(3600.0)], &config, |_| calls += 1)
        .unwrap_err();
    assert!(err.to_string().contains("steps; at most"), "{err}");
    assert_eq!(calls, 0);
    for bad in [f64::NAN, f64::INFINITY, -1.0, 0.0] {
        assert!(
            k.run(Pose::ORIGIN, &[seg(bad)], &RunConfig::default(), |_| {})
                .is_err(),
            "{bad}"
        );
    }
}

#[test]
fn rank_is_found_at_every_corner_of_the_admitted_geometry() {
    let (lo, hi) = (*Geometry::RANGE.start(), *Geometry::RANGE.end());
    for r in [lo, hi] {
        for w in [lo, hi] {
            for p in [lo, hi] {
                let g = Geometry { r, w, p };
                for types in [
                    vec![I, I],
                    vec![I, II],
                    vec![II, I],
                    vec![II, II],
                    vec![I; 64],
                ] {
                    let k = Kinematics::new(Chain::new(types.clone(), g).unwrap());
                    assert_eq!(k.mobility().rank, 3, "{types:?} at {g:?}");
                }
                assert_eq!(
                    Kinematics::new(Chain::new(vec![I], g).unwrap())
                        .mobility()
                        .rank,
                    2
                );
            }
        }
    }
}

#[test]
fn rank_and_null_space_do_not_depend_on_the_unit_of_length() {
    // The same robot in mm and in units ten times larger: J's linear columns change
    // scale, its rotation column does not, and the mobility must not care.
    for (types, g) in [
        (vec![II, I], Geometry::default()),
        (vec![I], Geometry::default()),
        (
            vec![I, II, I],
            Geometry {
                r: 5.0,
                w: 300.0,
                p: 2.0,
            },
        ),
    ] {
        let big = Geometry {
            r: g.r * 10.0,
            w: g.w * 10.0,
            p: g.p * 10.0,
        };
        let a = Kinematics::new(Chain::new(types.clone(), g).unwrap()).mobility();
        let b = Kinematics::new(Chain::new(types.clone(), big).unwrap()).mobility();
        assert_eq!(a.rank, b.rank, "{types:?}");
        assert_eq!(a.null_jt.len(), b.null_jt.len());
    }
}

#[test]
fn rank_2_chain_forward_kinematics_leave_the_free_rotation_out() {
    // II in front of I, p = 2w: omega is not driven, so the least-squares twist has none,
    // and equal-and-opposite turning commands are pure fight.
    let k = Kinematics::new(Chain::new(vec![II, I], Geometry::default()).unwrap());
    let strafe = k.jacobian().apply(DVec3::new(0.0, 50.0, 0.0));
    let fk = k.forward(&strafe).unwrap();
    assert!(
        (fk.twist.vy - 50.0).abs() < 1e-9 && fk.twist.omega.abs() < 1e-12,
        "{:?}",
        fk.twist
    );
    assert!(fk.residual.iter().all(|r| r.abs() < 1e-12));
    let fight = k.forward(&[1.0, 1.0, 1.0, 1.0]).unwrap();
    assert!(fight.twist.to_vec().length() < 1e-9, "{:?}", fight.twist);
    let jt: DVec3 = k
        .jacobian()
        .rows()
        .iter()
        .zip(&fight.residual)
        .map(|(r, e)| *r * *e)
        .sum();
    assert!(jt.length() < 1e-12);
}
