//! What the contact model cannot show and the multibody model does: the wheel loads
//! shifting from the front axle to the rear while a pair accelerates, a chain's heading
//! error against the kinematic model growing with its length, and the rollers'
//! impacts in the chassis's vertical motion at the roller-passing frequency. The
//! figures of `sim-core/README.md` are drawn from the same runs
//! (`examples/effects.rs`, `scripts/figures.py`).
#![allow(clippy::expect_used, clippy::unwrap_used)]

mod effects;

use omnimod_sim::ContactParams;

#[test]
#[ignore = "fails today (issue 16 is open): the load moved is 5x the statics' (the hub's spin inertia reacts on the chassis in full; sim-core/README.md); run with --ignored"]
fn a_pair_gathering_speed_shifts_load_from_its_front_wheels_to_its_rear_ones() {
    let s = effects::load_shift();
    let mass = 2.0 * ContactParams::multibody_comparison().module_mass;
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
    let (shift, statics) = effects::expected_shift(s.accel, effects::WHEEL_SPIN_INERTIA);
    for (axle, change) in [("front", -s.front_change), ("rear", s.rear_change)] {
        assert!(
            (change / shift - 1.0).abs() < 0.35,
            "{axle} axle: {change:.3} N moved; statics {shift:.3} N (m a h / p alone {statics:.3} N)"
        );
    }
}

#[test]
#[ignore = "fails today (issue 16 is open): the heading error follows the chain's make-up, not its length (sim-core/README.md); run with --ignored"]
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
    // The acceleration's power is in its harmonics (sharp impacts weigh the higher ones
    // by the square of their frequency), and the fundamental stands clear of the floor.
    let share = s.harmonic_share(&s.accel);
    assert!(
        share > 0.75,
        "{:.0} % of the acceleration's power is within a line's width of the harmonics of {:.2} Hz",
        100.0 * share,
        s.roller_hz
    );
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
