//! One control step of the kinematic model: inverse kinematics for a twist, then
//! one RK4 step of the pose, for chains of 4 and 64 modules; and the Jacobian
//! analysis a UI redoes when the chain changes.
#![allow(clippy::unwrap_used)]

use divan::black_box;
use omnimod_sim::{Chain, Integrator, Kinematics, MotorLimit, Pose, Twist};

fn main() {
    divan::main();
}

const LIMIT: MotorLimit = MotorLimit {
    max_rpm: 30.0,
    enforce: true,
};

#[divan::bench(args = [1, 4, 64])]
fn ik_and_rk4_step(bencher: divan::Bencher<'_, '_>, modules: usize) {
    let kin = Kinematics::new(Chain::paper(modules));
    let twist = Twist::new(120.0, 15.0, -0.45);
    let pose = Pose::new(10.0, 20.0, 0.3);
    bencher.bench_local(|| {
        let cmd = kin.inverse(black_box(twist), &LIMIT).unwrap();
        let next = Integrator::Rk4.step(black_box(pose), twist, 0.01);
        (cmd, next)
    });
}

#[divan::bench(args = [1, 4, 64])]
fn fk_least_squares(bencher: divan::Bencher<'_, '_>, modules: usize) {
    let kin = Kinematics::new(Chain::paper(modules));
    let speeds: Vec<f64> = (0..2 * modules).map(|i| (i as f64 * 0.37).sin()).collect();
    bencher.bench_local(|| kin.forward(black_box(&speeds)).unwrap());
}

#[divan::bench(args = [4, 64])]
fn build_and_analyse_chain(modules: usize) -> usize {
    let kin = Kinematics::new(Chain::paper(black_box(modules)));
    kin.mobility().null_jt.len()
}
