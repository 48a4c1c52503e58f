//! The multibody model: one simulated second of a lone module, a pair and the paper's
//! 4-module chain driving the paper's combined motion, at the default 2 ms step
//! (real-time factor = 1 s / the time per iteration).
#![allow(clippy::unwrap_used)]

use omnimod_sim::{Chain, Command, Floor, FloorParams, Model, Pose, Twist};

fn main() {
    divan::main();
}

/// A chain of `modules` told the paper's combined motion, past its start-up.
fn driving(modules: usize) -> Floor {
    let mut floor = Floor::new(FloorParams::default(), Model::Multibody).unwrap();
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

#[divan::bench(args = [1, 2, 4], sample_count = 10, sample_size = 1)]
fn multibody_second(bencher: divan::Bencher<'_, '_>, modules: usize) {
    let mut floor = driving(modules);
    let dt = floor.params().multibody.dt;
    let steps = (1.0 / dt).round() as usize;
    bencher.bench_local(|| {
        for _ in 0..steps {
            floor.step(divan::black_box(dt));
        }
    });
}
