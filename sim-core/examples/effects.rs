//! Writes what only the multibody model shows as CSV files for `scripts/figures.py`,
//! and prints the numbers `sim-core/README.md` quotes:
//!
//!     cargo run --release -p omnimod-sim --example effects -- target/effects
//!     python3 scripts/figures.py target/effects docs
//!
//! The measurements are `tests/effects/mod.rs`, which `tests/multibody_effects.rs` checks.

#![allow(clippy::print_stdout)]

#[path = "../tests/effects/mod.rs"]
mod effects;

use std::fmt::Write as _;
use std::path::Path;

use omnimod_sim::ContactParams;

fn write(dir: &Path, name: &str, text: &str) -> Result<(), String> {
    let path = dir.join(name);
    std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))
}

fn main() -> Result<(), String> {
    let dir = std::env::args()
        .nth(1)
        .ok_or("usage: effects DIR (where the CSV files go)")?;
    let dir = Path::new(&dir);
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;

    let shift = effects::load_shift();
    let mut csv = String::from("t_s,vx_mm_s,front_n,rear_n,pitch_rad\n");
    for s in &shift.samples {
        let _ = writeln!(csv, "{},{},{},{},{}", s.t, s.vx, s.front, s.rear, s.pitch);
    }
    write(dir, "load_shift.csv", &csv)?;
    let (physical, statics) = effects::expected_shift(shift.accel, effects::WHEEL_SPIN_INERTIA);
    // What the model's hubs spin with: the gear motor's inertia seen at the wheel too.
    let spin = ContactParams::multibody_comparison().wheel_inertia + effects::WHEEL_SPIN_INERTIA;
    let (modelled, _) = effects::expected_shift(shift.accel, spin);
    let (lo, hi) = effects::ACCEL_WINDOW;
    write(
        dir,
        "load_meta.csv",
        &format!(
            "window_from_s,window_to_s,accel_mm_s2,front_change_n,rear_change_n,statics_n,with_wheels_n,with_hub_inertia_n\n{lo},{hi},{},{},{},{statics},{physical},{modelled}\n",
            shift.accel, shift.front_change, shift.rear_change
        ),
    )?;
    println!(
        "load shift: weight {:.3} N, mean acceleration {:.0} mm/s^2 over {lo} to {hi} s, front {:+.3} N, rear {:+.3} N; m a h / p {statics:.3} N, with the wheels' spin {physical:.3} N, with the hubs' {spin:.0} kg mm^2 {modelled:.3} N",
        shift.weight, shift.accel, shift.front_change, shift.rear_change
    );

    let mut rmse = String::from("n,theta_rmse_rad\n");
    let mut series = Vec::new();
    for n in 1..=4 {
        let (r, s) = effects::chain_heading(n);
        let _ = writeln!(rmse, "{n},{r}");
        println!("chain of {n}: theta RMSE {r:.4} rad");
        series.push(s);
    }
    write(dir, "chain_rmse.csv", &rmse)?;
    let mut csv = String::from("t_s,n1,n2,n3,n4\n");
    for i in 0..series[0].len() {
        let _ = write!(csv, "{}", series[0][i].0);
        for s in &series {
            let _ = write!(csv, ",{}", s.get(i).map_or(f64::NAN, |p| p.1));
        }
        csv.push('\n');
    }
    write(dir, "chain_heading.csv", &csv)?;

    let sp = effects::roller_spectrum();
    let mut csv = String::from("f_hz,accel_mm_s2,heave_mm\n");
    for ((f, a), h) in sp.freqs.iter().zip(&sp.accel).zip(&sp.heave) {
        let _ = writeln!(csv, "{f},{a},{h}");
    }
    write(dir, "roller_spectrum.csv", &csv)?;
    write(
        dir,
        "roller_meta.csv",
        &format!(
            "wheel_speed_rad_s,rollers,roller_hz\n{},{},{}\n",
            sp.wheel_speed, sp.rollers, sp.roller_hz
        ),
    )?;
    let show = |a: &[f64]| {
        sp.lines(a, 5)
            .iter()
            .map(|&hz| format!("{hz:.2} Hz (x{})", sp.harmonic(hz).1))
            .collect::<Vec<_>>()
            .join(", ")
    };
    println!(
        "rollers: wheels at {:.3} rad/s, {} rollers: {:.3} Hz; acceleration lines {} ({:.0} % of its power at the harmonics); heave lines {} ({:.0} %)",
        sp.wheel_speed,
        sp.rollers,
        sp.roller_hz,
        show(&sp.accel),
        100.0 * sp.harmonic_share(&sp.accel),
        show(&sp.heave),
        100.0 * sp.harmonic_share(&sp.heave)
    );
    Ok(())
}
