//! One 1 ms step of the contact model for a chain of 1, 4 and 64 modules driving
//! the paper's combined motion. Real-time factor = 1 ms / the step's time.
#![allow(clippy::unwrap_used)]

use omnimod_sim::{Chain, Command, Floor, FloorParams, Model, Pose, Twist};

fn main() {
    divan::main();
}

/// A chain of `modules` told the paper's combined motion, in `model`.
fn driving(modules: usize, model: Model) -> Floor {
    let mut floor = Floor::new(FloorParams::default(), model).unwrap();
    floor
        .add_robot(Chain::paper(modules).modules(), Pose::ORIGIN)
        .unwrap();
    floor
        .set_command(0, Command::Twist(Twist::new(60.0, 20.0, 0.2)))
        .unwrap();
    // Past the start-up transient, so the step is a typical one.
    for _ in 0..200 {
        floor.step(0.001);
    }
    floor
}

#[divan::bench(args = [1, 4, 64])]
fn contact_step(bencher: divan::Bencher<'_, '_>, modules: usize) {
    let mut floor = driving(modules, Model::Contact);
    bencher.bench_local(|| floor.step(divan::black_box(0.001)));
}

#[divan::bench(args = [1, 4, 64])]
fn kinematic_floor_step(bencher: divan::Bencher<'_, '_>, modules: usize) {
    let mut floor = driving(modules, Model::Kinematic);
    bencher.bench_local(|| floor.step(divan::black_box(0.001)));
}
