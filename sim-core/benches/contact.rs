//! One 1 ms step of the contact model for a chain of 1, 4 and 64 modules driving
//! the paper's combined motion (real-time factor = 1 ms / the step's time), and the
//! solid bodies' cost: a crowded floor and a module pressed against a pair.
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

/// `robots` lone modules on a grid 400 mm apart, each driving forward, in `model`:
/// every step tests each pair of bodies for contact.
fn crowded(robots: usize, model: Model) -> Floor {
    let mut floor = Floor::new(FloorParams::default(), model).unwrap();
    for k in 0..robots {
        let (row, col) = ((k / 4) as f64, (k % 4) as f64);
        let m = floor
            .add_robot(
                Chain::paper(1).modules(),
                Pose::new(400.0 * col, 400.0 * row, 0.0),
            )
            .unwrap();
        floor
            .set_command(m, Command::Twist(Twist::new(60.0, 0.0, 0.0)))
            .unwrap();
    }
    for _ in 0..200 {
        floor.step(0.001);
    }
    floor
}

#[divan::bench(args = [2, 16])]
fn crowded_kinematic_step(bencher: divan::Bencher<'_, '_>, robots: usize) {
    let mut floor = crowded(robots, Model::Kinematic);
    bencher.bench_local(|| floor.step(divan::black_box(0.001)));
}

#[divan::bench(args = [2, 16])]
fn crowded_contact_step(bencher: divan::Bencher<'_, '_>, robots: usize) {
    let mut floor = crowded(robots, Model::Contact);
    bencher.bench_local(|| floor.step(divan::black_box(0.001)));
}

/// A lone module pressed against a resting pair's rear: the contact holds every step.
#[divan::bench(args = [Model::Kinematic, Model::Contact])]
fn pressed_step(bencher: divan::Bencher<'_, '_>, model: Model) {
    let mut floor = Floor::new(FloorParams::default(), model).unwrap();
    floor
        .add_robot(Chain::paper(2).modules(), Pose::ORIGIN)
        .unwrap();
    let lone = floor
        .add_robot(Chain::paper(1).modules(), Pose::new(-400.0, 0.0, 0.0))
        .unwrap();
    floor
        .set_command(lone, Command::Twist(Twist::new(100.0, 0.0, 0.0)))
        .unwrap();
    // Long enough to reach the pair and press on it.
    for _ in 0..5000 {
        floor.step(0.001);
    }
    bencher.bench_local(|| floor.step(divan::black_box(0.001)));
}
