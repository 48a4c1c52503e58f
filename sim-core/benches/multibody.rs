//! The multibody model: one simulated second of a lone module, a pair and the paper's
//! 4-module chain driving the paper's combined motion, at the default 2 ms step
//! (real-time factor = 1 s / the time per iteration), with the default three rollers a
//! wheel as bodies and with every roller a body; and the 4-module chain with more
//! substeps or more solver passes, what step convergence would cost.
#![allow(clippy::unwrap_used)]

use omnimod_sim::{Chain, Command, Floor, FloorParams, Model, MultibodyParams, Pose, Twist};

fn main() {
    divan::main();
}

/// A chain of `modules` told the paper's combined motion, past its start-up, stepped
/// with `multibody` changed by `set`.
fn driving(modules: usize, set: impl FnOnce(&mut MultibodyParams)) -> Floor {
    let mut params = FloorParams::default();
    set(&mut params.multibody);
    let mut floor = Floor::new(params, Model::Multibody).unwrap();
    floor
        .add_robot(Chain::paper(modules).modules(), Pose::ORIGIN)
        .unwrap();
    floor
        .set_command(0, Command::Twist(Twist::new(60.0, 20.0, 0.2)))
        .unwrap();
    let dt = floor.params().multibody.dt;
    for _ in 0..100 {
        floor.step(dt);
    }
    floor
}

/// One simulated second of `floor` at its step.
fn second(bencher: divan::Bencher<'_, '_>, mut floor: Floor) {
    let dt = floor.params().multibody.dt;
    let steps = (1.0 / dt).round() as usize;
    bencher.bench_local(|| {
        for _ in 0..steps {
            floor.step(divan::black_box(dt));
        }
    });
}

#[divan::bench(args = [1, 2, 4], sample_count = 10, sample_size = 1)]
fn multibody_second(bencher: divan::Bencher<'_, '_>, modules: usize) {
    second(bencher, driving(modules, |_| {}));
}

#[divan::bench(args = [1, 2, 4], sample_count = 10, sample_size = 1)]
fn multibody_second_every_roller(bencher: divan::Bencher<'_, '_>, modules: usize) {
    second(bencher, driving(modules, |p| p.active_rollers = 100.0));
}

/// The 4-module chain with more substeps a step (the default 4), each one pass.
#[divan::bench(args = [8, 16], sample_count = 10, sample_size = 1)]
fn chain_of_4_substeps(bencher: divan::Bencher<'_, '_>, substeps: usize) {
    second(
        bencher,
        driving(4, |p| p.solver_iterations = substeps as f64),
    );
}

/// The 4-module chain with more solver passes a substep (the default 1), 4 substeps.
#[divan::bench(args = [2, 4], sample_count = 10, sample_size = 1)]
fn chain_of_4_passes(bencher: divan::Bencher<'_, '_>, passes: usize) {
    second(bencher, driving(4, |p| p.pgs_iterations = passes as f64));
}
