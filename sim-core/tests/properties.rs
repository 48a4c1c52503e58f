//! Property tests of the kinematic model over random chains, geometries and commands.
#![allow(clippy::unwrap_used)]

use omnimod_sim::glam::{DVec2, DVec3};
use omnimod_sim::{Chain, Geometry, Kinematics, ModuleType, MotorLimit, Twist, linalg};
use proptest::prelude::*;

fn module_type() -> impl Strategy<Value = ModuleType> {
    prop_oneof![Just(ModuleType::I), Just(ModuleType::II)]
}

fn geometry() -> impl Strategy<Value = Geometry> {
    // The whole admitted range, log-uniform so small and large lengths both occur.
    let length = || (0.0..(5000.0_f64).ln()).prop_map(f64::exp);
    (length(), length(), length()).prop_map(|(r, w, p)| Geometry { r, w, p })
}

fn chain(max: usize) -> impl Strategy<Value = Chain> {
    (prop::collection::vec(module_type(), 1..=max), geometry())
        .prop_map(|(types, g)| Chain::new(types, g).unwrap())
}

fn twist() -> impl Strategy<Value = Twist> {
    (-500.0..500.0, -500.0..500.0, -3.0..3.0).prop_map(|(vx, vy, w)| Twist::new(vx, vy, w))
}

const NO_LIMIT: MotorLimit = MotorLimit {
    max_rpm: 1e5,
    enforce: false,
};

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn fk_inverts_ik_on_every_rank_3_chain(chain in chain(64), xi in twist()) {
        let k = Kinematics::new(chain);
        prop_assume!(k.mobility().rank == 3);
        let speeds = k.inverse(xi, &NO_LIMIT).unwrap();
        let back = k.forward(&speeds.wheel_speeds).unwrap();
        let err = (back.twist.to_vec() - xi.to_vec()).abs();
        prop_assert!(err.x < 1e-6 && err.y < 1e-6 && err.z < 1e-9, "{:?} -> {:?}", xi, back.twist);
        let scale = speeds.wheel_speeds.iter().fold(1.0, |m: f64, s| m.max(s.abs()));
        prop_assert!(back.residual.iter().all(|r| r.abs() < 1e-12 * scale));
    }

    #[test]
    fn residual_is_orthogonal_to_the_range_of_j(chain in chain(16), seed in prop::collection::vec(-20.0..20.0, 128)) {
        let k = Kinematics::new(chain);
        let speeds = &seed[..k.chain().wheel_count()];
        let fk = k.forward(speeds).unwrap();
        let jt_res: DVec3 = k.jacobian().rows().iter().zip(&fk.residual).map(|(r, e)| *r * *e).sum();
        let scale = speeds.iter().map(|s| s.abs()).fold(1.0, f64::max);
        if k.chain().is_lone() {
            // The closure solves the 2 x 2 system exactly: no residual at all.
            prop_assert!(fk.residual.iter().all(|r| r.abs() < 1e-9 * scale));
        } else {
            prop_assert!(jt_res.length() < 1e-9 * scale * k.jacobian().rows()[0].length(), "J^T e = {}", jt_res);
        }
    }

    #[test]
    fn chain_rows_are_the_papers_wheel_formula_in_polar_form(chain in chain(64)) {
        let rows = omnimod_sim::Jacobian::of(&chain);
        let wheels = chain.wheels();
        prop_assert_eq!(rows.rows().len(), 2 * chain.len());
        for (row, wheel) in rows.rows().iter().zip(&wheels) {
            // -1/(r cos g) [sin(b+g), -cos(b+g), -l cos(b - a + g)], a and l the wheel's polar coordinates.
            let (b, g) = (wheel.beta, wheel.gamma);
            let (l, a) = (wheel.position.length(), wheel.position.y.atan2(wheel.position.x));
            let k = -1.0 / (wheel.radius * g.cos());
            let paper = DVec3::new((b + g).sin(), -(b + g).cos(), -l * (b - a + g).cos()) * k;
            prop_assert!((*row - paper).abs().max_element() < 1e-9 * (1.0 + l / wheel.radius), "{} vs {}", row, paper);
        }
    }

    #[test]
    fn chain_rows_are_lone_module_rows_moved_to_each_axle(chain in chain(64)) {
        // A module docked at axle x_k sees the twist shifted by the rigid-body transport
        // v(x_k) = v + omega z x (x_k, 0): its rows are the lone module's rows composed with it.
        let j = omnimod_sim::Jacobian::of(&chain);
        for (k, ty) in chain.modules().iter().enumerate() {
            let lone = Chain::new(vec![ty.clone()], chain.geometry()).unwrap();
            let lone_rows = omnimod_sim::Jacobian::of(&lone);
            let x = chain.axle_x(k);
            for side in 0..2 {
                let l = lone_rows.rows()[side];
                let moved = DVec3::new(l.x, l.y, l.z + x * l.y);
                let row = j.rows()[2 * k + side];
                prop_assert!((row - moved).abs().max_element() < 1e-9 * (1.0 + x.abs() / chain.geometry().r));
            }
        }
    }

    #[test]
    fn saturation_never_exceeds_the_limit_and_keeps_direction(chain in chain(64), xi in twist(), rpm in 1.0..200.0) {
        let k = Kinematics::new(chain);
        let limit = MotorLimit::new(rpm, true).unwrap();
        let free = k.inverse(xi, &NO_LIMIT).unwrap().wheel_speeds;
        let cmd = k.inverse(xi, &limit).unwrap();
        let max = limit.max_wheel_speed();
        prop_assert!(cmd.saturation.scale > 0.0 && cmd.saturation.scale <= 1.0);
        for ((s, f), flagged) in cmd.wheel_speeds.iter().zip(&free).zip(&cmd.saturation.over_limit) {
            prop_assert!(s.abs() <= max * (1.0 + 1e-12), "{} > {}", s, max);
            prop_assert!((s - f * cmd.saturation.scale).abs() <= 1e-12 * f.abs().max(1.0));
            prop_assert!(!*flagged || cmd.saturation.scale < 1.0);
        }
        let any_flagged = cmd.saturation.over_limit.iter().any(|f| *f);
        prop_assert_eq!(any_flagged, cmd.saturation.scale < 1.0);
    }

    #[test]
    fn svd_reconstructs_and_is_orthonormal(rows in prop::collection::vec((-1e3..1e3, -1e3..1e3, -1e3..1e3), 3..40)) {
        let rows: Vec<DVec3> = rows.into_iter().map(|(a, b, c)| DVec3::new(a, b, c)).collect();
        let svd = linalg::svd(&rows);
        let scale = rows.iter().map(|r| r.abs().max_element()).fold(1.0, f64::max);
        for (i, row) in rows.iter().enumerate() {
            let rebuilt: DVec3 = (0..3).map(|k| svd.v[k] * (svd.sigma[k] * svd.u[k][i])).sum();
            prop_assert!((rebuilt - *row).abs().max_element() < 1e-10 * scale);
        }
        for a in 0..3 {
            for b in 0..3 {
                let want = if a == b { 1.0 } else { 0.0 };
                prop_assert!((svd.v[a].dot(svd.v[b]) - want).abs() < 1e-12);
            }
        }
        prop_assert!(svd.sigma[0] >= svd.sigma[1] && svd.sigma[1] >= svd.sigma[2]);
        for a in 0..3 {
            for b in 0..3 {
                if svd.sigma[a] > 1e-9 * svd.sigma[0] && svd.sigma[b] > 1e-9 * svd.sigma[0] {
                    let want = if a == b { 1.0 } else { 0.0 };
                    prop_assert!((linalg::dot(&svd.u[a], &svd.u[b]) - want).abs() < 1e-9);
                }
            }
        }
    }

    #[test]
    fn lone_module_velocity_of_q_is_fixed_by_its_wheels(ty in module_type(), g in geometry(), xi in twist()) {
        let k = Kinematics::new(Chain::new(vec![ty], g).unwrap());
        let (q, _) = k.free_motion().unwrap();
        let speeds = k.jacobian().apply(xi.to_vec());
        // Adding any turn about Q leaves the wheel speeds unchanged.
        let about_q = DVec3::new(q.y, -q.x, 1.0) * 0.7;
        let same = k.jacobian().apply(xi.to_vec() + about_q);
        for (a, b) in speeds.iter().zip(&same) {
            prop_assert!((a - b).abs() < 1e-9 * (1.0 + a.abs()));
        }
        let expected = DVec2::new(if ty == ModuleType::I { g.w } else { -g.w }, 0.0);
        prop_assert!((q - expected).length() < 1e-9 * g.w);
    }
}
