//! What only the multibody model shows, measured: the wheel loads shifting while a pair
//! accelerates, a chain's heading error against the kinematic model as it grows, and
//! the rollers' impacts in the chassis's vertical acceleration. Shared by
//! `tests/multibody_effects.rs`, which checks them, and `examples/effects.rs`, which
//! writes them for `scripts/figures.py`.
#![allow(dead_code, clippy::expect_used, clippy::unwrap_used)]

use std::f64::consts::TAU;

use omnimod_sim::{
    Chain, Command, ContactParams, Floor, Geometry, Model, PAPER_SEGMENT_S, Preset, Scenario,
    Twist, compare, floor_of,
};

/// The pair the loads are measured on, and the module the rollers are.
fn floor(n: usize) -> (Floor, f64) {
    let mut s = Preset::Paper1.comparison_scenario(PAPER_SEGMENT_S, Model::Multibody);
    s.chain = Chain::paper(n);
    let f = floor_of(&s, Model::Multibody).expect("floor");
    let dt = s.floor.multibody.dt;
    (f, dt)
}

/// One step of the pair's run.
#[derive(Clone, Copy, Debug)]
pub struct LoadSample {
    /// Time since the command (s; negative while at rest).
    pub t: f64,
    /// Forward speed (mm/s).
    pub vx: f64,
    /// The front module's two wheels together, and the rear's (N).
    pub front: f64,
    pub rear: f64,
    /// The pair's mean pitch (rad, nose down positive).
    pub pitch: f64,
}

/// The pair's centre of mass above the floor (mm): each module's 0.41 kg chassis box
/// 25 mm up (5 mm clearance, 40 mm high), its 0.2 kg of hubs and rollers at the axle,
/// 27.3 mm up.
pub const COM_HEIGHT: f64 = 26.0;
/// What turns at the wheel's speed on each wheel (kg mm^2): a 40 g hub and ten 6 g
/// rollers about 21 mm from the axle. The gear motor's rotor turns faster, by the gear
/// ratio G, and carries only 1/G of its inertia seen at the wheel as angular momentum:
/// a few kg mm^2 more at most.
pub const WHEEL_SPIN_INERTIA: f64 = 45.0;

/// What each axle's load should move by (N) while the pair gains `accel` (mm/s^2):
/// the statics of the whole pair (the floor's push at floor level, the body's momentum
/// at its centre of mass, the wheels' spin taken up by the floor's normal loads),
/// `(m a h + 4 I a / r) / p`, with `spin` (kg mm^2) turning on each wheel; and
/// `m a h / p` alone.
pub fn expected_shift(accel: f64, spin: f64) -> (f64, f64) {
    let (c, g) = (ContactParams::multibody_comparison(), Geometry::default());
    let mass = 2.0 * c.module_mass;
    let body = mass * accel * COM_HEIGHT / g.p / 1000.0;
    (body + 4.0 * spin * accel / g.r / g.p / 1000.0, body)
}

/// The pair's loads at rest and while it gathers speed.
#[derive(Debug)]
pub struct LoadShift {
    pub samples: Vec<LoadSample>,
    /// Mean forward acceleration over the window (mm/s^2).
    pub accel: f64,
    /// Mean change of the front axle's and the rear axle's load over the window, from rest (N).
    pub front_change: f64,
    pub rear_change: f64,
    /// The weight on the wheels at rest (N).
    pub weight: f64,
}

/// The window after the command in which the loads are averaged (s): the open-loop
/// motors' time constant under the pair is about 0.08 s.
pub const ACCEL_WINDOW: (f64, f64) = (0.0, 0.1);
/// The forward speed told (mm/s) and how long the pair rests first (s).
pub const PAIR_SPEED: f64 = 120.0;
pub const REST_S: f64 = 0.5;

/// A paper pair (I, II) at rest for [`REST_S`], then told [`PAIR_SPEED`] forward for 1 s.
pub fn load_shift() -> LoadShift {
    let (mut f, dt) = floor(2);
    let mut samples = Vec::new();
    let steps = |s: f64| (s / dt).round() as usize;
    f.set_command(0, Command::Twist(Twist::ZERO))
        .expect("command");
    for i in 0..steps(REST_S) + steps(1.0) {
        if i == steps(REST_S) {
            f.set_command(0, Command::Twist(Twist::new(PAIR_SPEED, 0.0, 0.0)))
                .expect("command");
        }
        f.step(dt);
        let (_, twist) = f.robot_state(0).expect("robot");
        let m = f.modules();
        let axle = |k: usize| m[k].wheel_load.iter().sum::<f64>();
        samples.push(LoadSample {
            t: f.time() - REST_S,
            vx: twist.vx,
            front: axle(0),
            rear: axle(1),
            pitch: (m[0].pitch + m[1].pitch) / 2.0,
        });
    }
    let mean = |lo: f64, hi: f64, g: &dyn Fn(&LoadSample) -> f64| {
        let v: Vec<f64> = samples
            .iter()
            .filter(|s| s.t > lo && s.t <= hi)
            .map(g)
            .collect();
        v.iter().sum::<f64>() / v.len().max(1) as f64
    };
    let at = |t: f64| {
        samples
            .iter()
            .min_by(|a, b| (a.t - t).abs().total_cmp(&(b.t - t).abs()))
            .map_or(0.0, |s| s.vx)
    };
    let (lo, hi) = ACCEL_WINDOW;
    let rest = (-0.2, 0.0);
    let (front0, rear0) = (
        mean(rest.0, rest.1, &|s| s.front),
        mean(rest.0, rest.1, &|s| s.rear),
    );
    LoadShift {
        accel: (at(hi) - at(lo)) / (hi - lo),
        front_change: mean(lo, hi, &|s| s.front) - front0,
        rear_change: mean(lo, hi, &|s| s.rear) - rear0,
        weight: front0 + rear0,
        samples,
    }
}

/// The heading error of a paper chain of `n` modules on the paper's routine 1's twists
/// (forward and turning, which every chain can do, a lone module too): its RMSE (rad)
/// and `(t, multibody - kinematic)` every 20 ms.
pub fn chain_heading(n: usize) -> (f64, Vec<(f64, f64)>) {
    let mut s: Scenario = Preset::Paper1.comparison_scenario(PAPER_SEGMENT_S, Model::Multibody);
    s.chain = Chain::paper(n);
    let every = (0.02 / s.floor.multibody.dt).round().max(1.0) as usize;
    let mut series = Vec::new();
    let mut i = 0;
    let c = compare(&s, Model::Multibody, |k, m| {
        if i % every == 0 {
            series.push((k.t, m.pose.theta - k.pose.theta));
        }
        i += 1;
    })
    .expect("compare");
    (c.rmse.theta, series)
}

/// The chassis's vertical motion while a lone module drives straight.
#[derive(Debug)]
pub struct Spectrum {
    /// Candidate frequencies (Hz).
    pub freqs: Vec<f64>,
    /// The vertical acceleration's amplitude at each (mm/s^2).
    pub accel: Vec<f64>,
    /// The heave's amplitude at each (mm).
    pub heave: Vec<f64>,
    /// The wheels' mean speed (rad/s) and rollers per wheel.
    pub wheel_speed: f64,
    pub rollers: u32,
    /// Rollers per wheel times the wheel speed over 2 pi (Hz).
    pub roller_hz: f64,
}

/// The wheel speed told (rad/s), the run (s) and the start left out (s).
pub const WHEEL_SPEED: f64 = 4.0;
pub const SPECTRUM_RUN_S: f64 = 4.0;
pub const SPECTRUM_SETTLE_S: f64 = 1.0;

/// The amplitude of `x` (sampled every `dt` s, its mean taken out) at `hz`: a plain DFT
/// through a Hann window, so a line's leakage does not read as lines beside it.
fn amplitude(x: &[f64], dt: f64, hz: f64) -> f64 {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let (mut re, mut im) = (0.0, 0.0);
    for (k, v) in x.iter().enumerate() {
        let hann = 0.5 - 0.5 * (TAU * k as f64 / n).cos();
        let phase = TAU * hz * k as f64 * dt;
        re += hann * (v - mean) * phase.cos();
        im -= hann * (v - mean) * phase.sin();
    }
    // The window halves a line's sum.
    4.0 * re.hypot(im) / n
}

/// A lone module told [`WHEEL_SPEED`] on both wheels (straight ahead): the spectra of
/// its chassis's heave and vertical acceleration (the heave's second difference) at
/// every 0.05 Hz from 0.5 to 40 Hz.
pub fn roller_spectrum() -> Spectrum {
    let (mut f, dt) = floor(1);
    let rollers = f.params().rollers.count;
    f.set_command(0, Command::Wheels(vec![WHEEL_SPEED, -WHEEL_SPEED]))
        .expect("command");
    let (mut heave, mut speed) = (Vec::new(), Vec::new());
    for _ in 0..(SPECTRUM_RUN_S / dt).round() as usize {
        f.step(dt);
        if f.time() > SPECTRUM_SETTLE_S {
            let m = &f.modules()[0];
            heave.push(m.heave);
            speed.push((m.wheel_speed[0].abs() + m.wheel_speed[1].abs()) / 2.0);
        }
    }
    let accel: Vec<f64> = heave
        .windows(3)
        .map(|w| (w[2] - 2.0 * w[1] + w[0]) / (dt * dt))
        .collect();
    let freqs: Vec<f64> = (10..=800).map(|k| f64::from(k) * 0.05).collect();
    let wheel_speed = speed.iter().sum::<f64>() / speed.len() as f64;
    Spectrum {
        accel: freqs.iter().map(|&hz| amplitude(&accel, dt, hz)).collect(),
        heave: freqs.iter().map(|&hz| amplitude(&heave, dt, hz)).collect(),
        roller_hz: f64::from(rollers) * wheel_speed / TAU,
        freqs,
        wheel_speed,
        rollers,
    }
}

impl Spectrum {
    /// The frequencies (Hz) of the `n` highest local maxima of `amplitude`, highest first.
    pub fn lines(&self, amplitude: &[f64], n: usize) -> Vec<f64> {
        let mut peaks: Vec<(f64, f64)> = (1..amplitude.len() - 1)
            .filter(|&i| amplitude[i] > amplitude[i - 1] && amplitude[i] >= amplitude[i + 1])
            .map(|i| (self.freqs[i], amplitude[i]))
            .collect();
        peaks.sort_by(|a, b| b.1.total_cmp(&a.1));
        peaks.into_iter().take(n).map(|p| p.0).collect()
    }

    /// How far `hz` is from the nearest multiple of the roller-passing frequency, as a
    /// share of that frequency, and which multiple it is.
    pub fn harmonic(&self, hz: f64) -> (f64, u32) {
        let k = (hz / self.roller_hz).round().max(1.0);
        ((hz - k * self.roller_hz).abs() / self.roller_hz, k as u32)
    }

    /// The share of the power (amplitude squared) of `amplitude` within a line's width of
    /// a multiple of the roller-passing frequency: the Hann window's main lobe, +-2/T for
    /// a record of T seconds.
    pub fn harmonic_share(&self, amplitude: &[f64]) -> f64 {
        let lobe = 2.0 / (SPECTRUM_RUN_S - SPECTRUM_SETTLE_S);
        let (mut on, mut all) = (0.0, 0.0);
        for (&hz, a) in self.freqs.iter().zip(amplitude) {
            let k = (hz / self.roller_hz).round().max(1.0);
            if (hz - k * self.roller_hz).abs() <= lobe {
                on += a * a;
            }
            all += a * a;
        }
        on / all.max(f64::MIN_POSITIVE)
    }

    /// `amplitude` at the candidate frequency nearest `hz`.
    pub fn at(&self, amplitude: &[f64], hz: f64) -> f64 {
        let i = self
            .freqs
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1 - hz).abs().total_cmp(&(b.1 - hz).abs()))
            .map_or(0, |(i, _)| i);
        amplitude[i]
    }
}
