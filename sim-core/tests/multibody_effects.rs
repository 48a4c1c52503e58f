//! What the contact model cannot show and the multibody model does: the wheel loads
//! shifting from the front axle to the rear while a pair accelerates, a chain's heading
//! error against the kinematic model growing with its length, and the rollers'
//! impacts in the chassis's vertical motion at the roller-passing frequency. The
//! figures of `sim-core/README.md` are drawn from the same runs
//! (`examples/effects.rs`, `scripts/figures.py`).
#![allow(clippy::expect_used, clippy::unwrap_used)]

mod effects;

use omnimod_sim::{ContactParams, Geometry};

/// The pair's centre of mass above the floor (mm): each module's 0.41 kg chassis box
/// 25 mm up (5 mm clearance, 40 mm high), its 0.2 kg of hubs and rollers at the axle,
/// 27.3 mm up.
const COM_HEIGHT: f64 = 26.0;
/// What turns at the wheel's speed on each wheel (kg mm^2): a 40 g hub and ten 6 g
/// rollers about 21 mm from the axle. The gear motor's rotor turns faster, by the gear
/// ratio G, and carries 1/G of its inertia seen at the wheel as angular momentum: at
/// most a few kg mm^2 more.
const WHEEL_SPIN_INERTIA: f64 = 45.0;

#[test]
fn a_pair_gathering_speed_shifts_load_from_its_front_wheels_to_its_rear_ones() {
    let s = effects::load_shift();
    let c = ContactParams::multibody_comparison();
    let g = Geometry::default();
    let mass = 2.0 * c.module_mass;
    assert!(
        (s.weight - mass * 9.81).abs() < 0.02 * mass * 9.81,
        "the wheels carry the pair at rest: {:.3} N",
        s.weight
    );
    assert!(
        s.accel > 200.0,
        "the pair gathers speed: {:.0} mm/s^2",
        s.accel
    );
    assert!(
        s.front_change < 0.0 && s.rear_change > 0.0,
        "front {:+.3} N, rear {:+.3} N",
        s.front_change,
        s.rear_change
    );
    // Statics of the whole pair (the floor's horizontal push at floor level, the body's
    // momentum at its centre of mass, and the wheels' spin taken up by the floor's normal
    // loads): each axle's load moves by (m a h + 4 I a / r) / p.
    let shift =
        (mass * s.accel * COM_HEIGHT + 4.0 * WHEEL_SPIN_INERTIA * s.accel / g.r) / g.p / 1000.0;
    let statics = mass * s.accel * COM_HEIGHT / g.p / 1000.0;
    for (axle, change) in [("front", -s.front_change), ("rear", s.rear_change)] {
        assert!(
            (change / shift - 1.0).abs() < 0.35,
            "{axle} axle: {change:.3} N moved; statics {shift:.3} N (m a h / p alone {statics:.3} N)"
        );
    }
}

#[test]
fn a_chains_heading_error_grows_with_its_length() {
    let rmse: Vec<f64> = (1..=4).map(|n| effects::chain_heading(n).0).collect();
    for n in 1..4 {
        assert!(
            rmse[n] > rmse[n - 1],
            "theta RMSE by chain length 1..4: {rmse:?} rad"
        );
    }
}

#[test]
fn the_rollers_impacts_shake_the_chassis_at_the_roller_passing_frequency() {
    let s = effects::roller_spectrum();
    assert!(
        (s.wheel_speed - effects::WHEEL_SPEED).abs() < 0.1 * effects::WHEEL_SPEED,
        "the wheels turn as told: {:.3} rad/s",
        s.wheel_speed
    );
    // The heave's strongest line is the roller-passing frequency itself.
    let heave = s.lines(&s.heave, 1)[0];
    assert!(
        s.harmonic(heave).0 < 0.03 && s.harmonic(heave).1 == 1,
        "heave peaks at {heave:.2} Hz; rollers pass at {:.2} Hz",
        s.roller_hz
    );
    // The acceleration's lines are its harmonics (sharp impacts weigh the higher ones by
    // the square of their frequency), and the fundamental stands clear of the floor.
    for hz in s.lines(&s.accel, 5) {
        assert!(
            s.harmonic(hz).0 < 0.03,
            "an acceleration line at {hz:.2} Hz is no harmonic of {:.2} Hz",
            s.roller_hz
        );
    }
    let mut sorted = s.accel.clone();
    sorted.sort_by(f64::total_cmp);
    let median = sorted[sorted.len() / 2];
    let fundamental = s.at(&s.accel, s.roller_hz);
    assert!(
        fundamental > 5.0 * median,
        "{fundamental:.1} mm/s^2 at {:.2} Hz against a median of {median:.1}",
        s.roller_hz
    );
}
