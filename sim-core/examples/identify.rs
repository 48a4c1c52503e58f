//! Identifies what the paper does not give, for the multibody model, on the paper's
//! routines 1 and 2, and predicts routines 3 and 4 with the values found.
//!
//!     cargo run --release -p omnimod-sim --example identify            # search, then the table
//!     cargo run --release -p omnimod-sim --example identify -- --table # the table at the values in code
//!     ... -- --threads 4                                                # runs in parallel (default 2)
//!
//! The unknowns, each searched within a stated band:
//! - the rollers' bearing friction (`MultibodyParams::roller_bearing_friction`), 0.05 to
//!   5 N mm on a log scale (a 6 mm roller's plain bearing: a friction coefficient of 0.1
//!   to 0.5 at a 1 mm pin under a few newtons);
//! - the floor's friction (`ContactParams::friction`), 0.3 to 1.2 (rubber on a floor);
//! - the motors' stall torque (`motor_stall_torque`), the data sheet's 2 kg cm +-20 %;
//! - their no-load speed (`motor_no_load_rpm`), the comparison's 120 rpm +-20 % (the
//!   prototype's 30 rpm motors cannot turn the routines' wheels: see the README).
//!
//! The objective is the sum, over every RMSE the paper reports for routines 1 and 2
//! (ten numbers), of the squared log of ours over the paper's: each quantity counts
//! by its ratio, whatever its unit. Search: a grid of three values per unknown (81
//! points), then a pattern search from the best point (each unknown up and down by a
//! step, the step halved when no move improves, down to 1/32 of the band). Segments
//! last 5 s, the presets' assumption: the paper gives no durations.

#![allow(clippy::print_stdout)]

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use omnimod_sim::{
    ContactParams, FITTED_ON, Model, MultibodyParams, PAPER_SEGMENT_S, Preset, Rmse, compare,
};

/// One unknown: its name in the parameter structs, its band and whether the band is
/// searched on a log scale.
struct Unknown {
    name: &'static str,
    unit: &'static str,
    lo: f64,
    hi: f64,
    log: bool,
}

const UNKNOWNS: [Unknown; 4] = [
    Unknown {
        name: "roller_bearing_friction",
        unit: "N mm",
        lo: 0.05,
        hi: 5.0,
        log: true,
    },
    Unknown {
        name: "friction",
        unit: "",
        lo: 0.3,
        hi: 1.2,
        log: false,
    },
    Unknown {
        name: "motor_stall_torque",
        unit: "kg cm",
        lo: 1.6,
        hi: 2.4,
        log: false,
    },
    Unknown {
        name: "motor_no_load_rpm",
        unit: "rpm",
        lo: 96.0,
        hi: 144.0,
        log: false,
    },
];

/// A point of the search: each unknown's place in its band, 0 to 1.
type Point = [f64; 4];
/// The unknowns' values at a point, in the order of [`UNKNOWNS`].
type Values = [f64; 4];

fn values(x: &Point) -> Values {
    std::array::from_fn(|i| UNKNOWNS[i].value(x[i]))
}

impl Unknown {
    fn value(&self, u: f64) -> f64 {
        let u = u.clamp(0.0, 1.0);
        if self.log {
            (self.lo.ln() + u * (self.hi / self.lo).ln()).exp()
        } else {
            self.lo + u * (self.hi - self.lo)
        }
    }
}

/// The parameters with `v`: the identified ones in code, with the unknowns replaced.
fn params(v: &Values) -> (ContactParams, MultibodyParams) {
    let multibody = MultibodyParams {
        roller_bearing_friction: v[0],
        ..MultibodyParams::paper_comparison()
    };
    let contact = ContactParams {
        friction: v[1],
        motor_stall_torque: v[2],
        motor_no_load_rpm: v[3],
        ..ContactParams::multibody_comparison()
    };
    (contact, multibody)
}

/// The values in code.
fn in_code() -> Values {
    let (c, m) = (
        ContactParams::multibody_comparison(),
        MultibodyParams::paper_comparison(),
    );
    [
        m.roller_bearing_friction,
        c.friction,
        c.motor_stall_torque,
        c.motor_no_load_rpm,
    ]
}

/// The multibody model against the kinematic one on `preset` with `v`.
fn rmse(preset: Preset, v: &Values) -> Result<Rmse, String> {
    let mut s = preset.comparison_scenario(PAPER_SEGMENT_S, Model::Multibody);
    (s.floor.contact, s.floor.multibody) = params(v);
    compare(&s, Model::Multibody, |_, _| {})
        .map(|c| c.rmse)
        .map_err(|e| format!("{}: {e}", preset.name()))
}

/// Each of `presets` with each of `points`, on `threads` threads: `[point][preset]`.
fn run_all(
    points: &[Values],
    presets: &[Preset],
    threads: usize,
) -> Result<Vec<Vec<Rmse>>, String> {
    let jobs: Vec<(usize, usize)> = (0..points.len())
        .flat_map(|p| (0..presets.len()).map(move |r| (p, r)))
        .collect();
    let out = Mutex::new(vec![vec![Rmse::default(); presets.len()]; points.len()]);
    let next = AtomicUsize::new(0);
    let failure = Mutex::new(None);
    std::thread::scope(|scope| {
        for _ in 0..threads.max(1) {
            scope.spawn(|| {
                while let Some(&(p, r)) = jobs.get(next.fetch_add(1, Ordering::Relaxed)) {
                    match rmse(presets[r], &points[p]) {
                        Ok(v) => {
                            if let Ok(mut o) = out.lock() {
                                o[p][r] = v;
                            }
                        }
                        Err(e) => {
                            if let Ok(mut f) = failure.lock() {
                                *f = Some(e);
                            }
                        }
                    }
                }
            });
        }
    });
    if let Some(e) = failure.into_inner().map_err(|e| e.to_string())? {
        return Err(e);
    }
    out.into_inner().map_err(|e| e.to_string())
}

/// log(ours / paper's) for every RMSE the paper reports on `presets`, in order.
fn residuals(presets: &[Preset], rmse: &[Rmse]) -> Vec<f64> {
    presets
        .iter()
        .zip(rmse)
        .flat_map(|(p, r)| {
            p.reported_rmse()
                .iter()
                .map(move |(name, paper)| (r.by_name(name).unwrap_or(0.0) / paper).max(1e-9).ln())
        })
        .collect()
}

fn objective(rmse: &[Rmse]) -> f64 {
    residuals(&FITTED_ON, rmse).iter().map(|r| r * r).sum()
}

/// Evaluates `points` and returns the best with its objective.
fn best_of(points: &[Point], threads: usize) -> Result<(Point, f64), String> {
    let all = run_all(
        &points.iter().map(values).collect::<Vec<_>>(),
        &FITTED_ON,
        threads,
    )?;
    let mut best = (points[0], f64::INFINITY);
    for (x, r) in points.iter().zip(&all) {
        let j = objective(r);
        if j < best.1 {
            best = (*x, j);
        }
    }
    Ok(best)
}

fn search(threads: usize) -> Result<Values, String> {
    let levels = [0.0, 0.5, 1.0];
    let grid: Vec<Point> = (0..81)
        .map(|k: usize| std::array::from_fn(|i| levels[k / 3_usize.pow(i as u32) % 3]))
        .collect();
    let (mut x, mut j) = best_of(&grid, threads)?;
    eprintln!("grid: best J = {j:.4} at {}", describe(&values(&x)));
    let mut step = 0.25;
    while step >= 1.0 / 32.0 {
        let moves: Vec<Point> = (0..8)
            .filter_map(|k| {
                let (i, sign) = (k / 2, if k % 2 == 0 { 1.0 } else { -1.0 });
                let to = (x[i] + sign * step).clamp(0.0, 1.0);
                // A move the band's edge stops is no move.
                ((to - x[i]).abs() > 1e-12).then(|| {
                    let mut y = x;
                    y[i] = to;
                    y
                })
            })
            .collect();
        let (y, jy) = best_of(&moves, threads)?;
        if jy < j {
            (x, j) = (y, jy);
            eprintln!("step {step}: J = {j:.4} at {}", describe(&values(&x)));
        } else {
            step /= 2.0;
        }
    }
    Ok(values(&x))
}

fn describe(v: &Values) -> String {
    UNKNOWNS
        .iter()
        .zip(v)
        .map(|(u, v)| format!("{} {v:.3}", u.name))
        .collect::<Vec<_>>()
        .join(", ")
}

fn quantity(name: &str) -> String {
    let unit = match name {
        "x" | "y" => "mm",
        "theta" => "rad",
        "omega" => "rad/s",
        _ => "mm/s",
    };
    format!("{name} ({unit})")
}

fn table(v: &Values, threads: usize) -> Result<(), String> {
    let all = run_all(&[*v], &Preset::ALL, threads)?;
    let rmse = &all[0];
    println!("| unknown | band | identified |");
    println!("| --- | --- | --- |");
    for (u, v) in UNKNOWNS.iter().zip(v) {
        let scale = if u.log { ", log scale" } else { "" };
        let unit = if u.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", u.unit)
        };
        println!(
            "| `{}` | {} to {}{unit}{scale} | {v:.3}{unit} |",
            u.name, u.lo, u.hi
        );
    }
    let fitted = residuals(&FITTED_ON, &rmse[..2]);
    let worst = fitted.iter().fold(0.0_f64, |a, r| a.max(r.abs()));
    println!();
    println!(
        "Objective (sum of squared log ratios over the {} fitted RMSEs): {:.4}; the worst fitted ratio is {:.3} (|log| {:.3}).",
        fitted.len(),
        objective(&rmse[..2]),
        worst.exp(),
        worst
    );
    println!();
    println!("| routine | quantity | paper | ours | ours / paper | |");
    println!("| --- | --- | --- | --- | --- | --- |");
    for (p, r) in Preset::ALL.iter().zip(rmse) {
        let role = if FITTED_ON.contains(p) {
            "fitted"
        } else {
            "predicted"
        };
        for (name, paper) in p.reported_rmse() {
            let ours = r.by_name(name).unwrap_or(f64::NAN);
            println!(
                "| {} | {} | {paper} | {ours:.4} | {:.2} | {role} |",
                p.name(),
                quantity(name),
                ours / paper
            );
        }
    }
    Ok(())
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let threads = args
        .iter()
        .position(|a| a == "--threads")
        .and_then(|i| args.get(i + 1))
        .map(|n| n.parse::<usize>().map_err(|e| format!("--threads: {e}")))
        .transpose()?
        .unwrap_or(2);
    let x = if args.iter().any(|a| a == "--table") {
        in_code()
    } else {
        search(threads)?
    };
    eprintln!("at {}", describe(&x));
    table(&x, threads)
}
