//! The subcommands: each turns parsed flags into one JSON object.

use std::io::Write;

use omnimod_sim::limits;
use omnimod_sim::{
    Integrator, Kinematics, Model, MotorLimit, PAPER_SEGMENT_S, Preset, Sample, Scenario,
};
use serde_json::{Value, json};

use crate::args::{Args, shorten};

const GEOMETRY: [&str; 3] = ["r", "w", "p"];

/// The flags each subcommand takes (`None`: no such subcommand).
pub fn flags(command: &str) -> Option<&'static [&'static str]> {
    Some(match command {
        "jacobian" => &["chain", "r", "w", "p"],
        "ik" => &["chain", "twist", "max-rpm", "r", "w", "p"],
        "fk" => &["chain", "wheels", "r", "w", "p"],
        "run" => &[
            "scenario",
            "preset",
            "segment-s",
            "dt",
            "integrator",
            "max-rpm",
            "csv",
            "model",
            "compare",
            "r",
            "w",
            "p",
        ],
        _ => return None,
    })
}

pub fn run_command(args: &Args) -> Result<Value, String> {
    match args.command.as_str() {
        "jacobian" => jacobian(args),
        "ik" => ik(args),
        "fk" => fk(args),
        "run" => run(args),
        other => Err(format!("unknown command '{}'", shorten(other))),
    }
}

fn jacobian(args: &Args) -> Result<Value, String> {
    let chain = args.chain()?;
    let kin = Kinematics::new(chain);
    let m = kin.mobility();
    // A lone module also says where Q is and the free twist (turning about Q at 1 rad/s).
    let free = kin.free_motion();
    Ok(json!({
        "chain": kin.chain().modules(),
        "rows": kin.jacobian().rows().iter().map(glam::DVec3::to_array).collect::<Vec<_>>(),
        "rank": m.rank,
        "singular_values": m.singular_values,
        "holonomic": m.holonomic(),
        "null_j": m.null_j,
        "null_jt": m.null_jt,
        "free_rotation_point": free.map(|(q, _)| q.to_array()),
        "free_twist": free.map(|(_, t)| t.to_array()),
    }))
}

fn ik(args: &Args) -> Result<Value, String> {
    let kin = Kinematics::new(args.chain()?);
    let limit = args.max_rpm()?.unwrap_or_default();
    let cmd = kin
        .inverse(args.twist()?, &limit)
        .map_err(|e| e.to_string())?;
    Ok(json!({
        "wheel_speeds": cmd.wheel_speeds,
        "saturation_scale": cmd.saturation.scale,
    }))
}

fn fk(args: &Args) -> Result<Value, String> {
    let kin = Kinematics::new(args.chain()?);
    let wheels = args.numbers("wheels")?;
    let fk = kin.forward(&wheels).map_err(|e| format!("--wheels: {e}"))?;
    Ok(json!({
        "twist": fk.twist.to_array(),
        "residual": fk.residual,
    }))
}

fn load_scenario(args: &Args) -> Result<Scenario, String> {
    let mut scenario = match (args.get("scenario"), args.get("preset")) {
        (Some(path), None) => {
            if args.get("segment-s").is_some() {
                return Err("--segment-s sets the length of a preset's segments; a scenario file gives its own".to_owned());
            }
            read_scenario(path)?
        }
        (None, Some(name)) => {
            let preset = Preset::parse(name).ok_or_else(|| {
                format!(
                    "--preset: unknown preset '{}' (paper-1, paper-2, paper-3 or paper-4)",
                    shorten(name)
                )
            })?;
            let segment_s = args.number("segment-s")?.unwrap_or(PAPER_SEGMENT_S);
            if !(segment_s > 0.0 && segment_s <= limits::SEGMENT_S) {
                return Err(format!(
                    "--segment-s must be more than 0 and at most {} s, got {segment_s}",
                    limits::SEGMENT_S
                ));
            }
            Scenario::preset(preset, segment_s)
        }
        (Some(_), Some(_)) => return Err("give --scenario or --preset, not both".to_owned()),
        (None, None) => {
            return Err(
                "'run' needs --scenario FILE or --preset paper-1|paper-2|paper-3|paper-4"
                    .to_owned(),
            );
        }
    };
    if GEOMETRY.iter().any(|g| args.get(g).is_some()) {
        let geometry = args.geometry(scenario.chain.geometry())?;
        scenario.chain = omnimod_sim::Chain::new(scenario.chain.modules().to_vec(), geometry)
            .map_err(|e| e.to_string())?;
    }
    if let Some(dt) = args.number("dt")? {
        scenario.config.dt = dt;
    }
    if let Some(name) = args.get("integrator") {
        scenario.config.integrator = Integrator::parse(name).ok_or_else(|| {
            format!(
                "--integrator: unknown integrator '{}' (rk4 or exact)",
                shorten(name)
            )
        })?;
    }
    if let Some(limit) = args.max_rpm()? {
        scenario.config.motor_limit = limit;
    }
    if let Some(name) = args.get("model") {
        scenario.floor.model = Model::parse(name).ok_or_else(|| {
            format!(
                "--model: unknown model '{}' (kinematic or contact)",
                shorten(name)
            )
        })?;
    }
    // The flags went in after the file's checks: check the whole again.
    scenario.validate().map_err(|e| e.to_string())?;
    Ok(scenario)
}

fn read_scenario(path: &str) -> Result<Scenario, String> {
    let text = read_capped(path, "--scenario")?;
    Scenario::from_json(&text).map_err(|e| format!("--scenario {}: {e}", shorten(path)))
}

/// A file's text, at most one byte past the cap, so an oversized file is reported by
/// its parser rather than truncated; errors name `what` and the path.
pub fn read_capped(path: &str, what: &str) -> Result<String, String> {
    let file = std::fs::File::open(path).map_err(|e| format!("{what} {}: {e}", shorten(path)))?;
    let mut text = String::new();
    std::io::Read::read_to_string(
        &mut std::io::Read::take(file, limits::FILE_BYTES as u64 + 1),
        &mut text,
    )
    .map_err(|e| format!("{what} {}: {e}", shorten(path)))?;
    Ok(text)
}

fn run(args: &Args) -> Result<Value, String> {
    let scenario = load_scenario(args)?;
    let model = scenario.floor.model;
    let plain = model == Model::Kinematic
        && scenario.floor.robots.is_empty()
        && scenario.floor.events.is_empty();
    let mut out = if plain {
        run_kinematic(args, &scenario)?
    } else {
        run_on_floor(args, &scenario)?
    };
    out["model"] = json!(model.name());
    if args.switch("compare") {
        let c = omnimod_sim::compare(&scenario, |_, _| {}).map_err(|e| e.to_string())?;
        out["compare"] = json!({
            "rmse": c.rmse,
            "samples": c.samples,
            "dt": scenario.floor.contact.dt,
            "kinematic_end_pose": c.kinematic.end_pose.to_array(),
            "contact_end_pose": c.contact.end_pose.to_array(),
        });
    }
    Ok(out)
}

/// The paper's kinematic run of one chain: one report per segment.
fn run_kinematic(args: &Args, scenario: &Scenario) -> Result<Value, String> {
    let kin = Kinematics::new(scenario.chain.clone());
    let mut csv = args
        .get("csv")
        .map(|path| CsvWriter::create(path, kin.chain().wheel_count()))
        .transpose()?;
    let reports = kin
        .run(
            scenario.start_pose,
            &scenario.routine,
            &scenario.config,
            |s| {
                if let Some(w) = csv.as_mut() {
                    w.row(s);
                }
            },
        )
        .map_err(|e| e.to_string())?;
    if let Some(w) = csv {
        w.finish()?;
    }
    let limit: MotorLimit = scenario.config.motor_limit;
    Ok(json!({
        "segments": reports.iter().map(|r| json!({
            "end_pose": r.end_pose.to_array(),
            "wheel_speeds": r.motion.wheel_speeds,
            "saturation_scale": r.motion.saturation.scale,
            "over_limit": r.motion.saturation.over_limit,
        })).collect::<Vec<_>>(),
        "end_pose": reports.last().map_or(scenario.start_pose, |r| r.end_pose).to_array(),
        "motor_limit": {"max_rpm": limit.max_rpm, "enforce": limit.enforce},
    }))
}

/// A run on the floor: other robots, docking events, either model. Refused docks are
/// events in the output, not errors.
fn run_on_floor(args: &Args, scenario: &Scenario) -> Result<Value, String> {
    let mut csv = None;
    let mut csv_wheels = 0;
    let mut rows_error = None;
    let run = omnimod_sim::run_floor(scenario, scenario.floor.model, |s, _| {
        // The robot of module 0 may change its number of wheels when it docks: the
        // CSV keeps the columns it started with, padding or cutting the rest.
        if csv.is_none()
            && rows_error.is_none()
            && let Some(path) = args.get("csv")
        {
            csv_wheels = s.wheel_speeds.len();
            match CsvWriter::create(path, csv_wheels) {
                Ok(w) => csv = Some(w),
                Err(e) => rows_error = Some(e),
            }
        }
        if let Some(w) = csv.as_mut() {
            let mut s = s.clone();
            s.wheel_speeds.resize(csv_wheels, 0.0);
            w.row(&s);
        }
    })
    .map_err(|e| e.to_string())?;
    if let Some(e) = rows_error {
        return Err(e);
    }
    if let Some(w) = csv {
        w.finish()?;
    }
    Ok(json!({
        "end_pose": run.end_pose.to_array(),
        "events": run.events,
        "unreached_events": run.unreached_events,
    }))
}

/// Streams samples to a CSV file; the first write error is kept and reported at the end.
struct CsvWriter {
    path: String,
    out: std::io::BufWriter<std::fs::File>,
    error: Option<std::io::Error>,
}

impl CsvWriter {
    fn create(path: &str, wheels: usize) -> Result<Self, String> {
        let file =
            std::fs::File::create(path).map_err(|e| format!("--csv {}: {e}", shorten(path)))?;
        let mut w = Self {
            path: path.to_owned(),
            out: std::io::BufWriter::new(file),
            error: None,
        };
        let wheel_cols: String = (1..=wheels).map(|i| format!(",wheel_{i}")).collect();
        w.write(&format!("t,x,y,theta,vx,vy,omega{wheel_cols}\n"));
        Ok(w)
    }

    fn row(&mut self, s: &Sample) {
        let mut line = format!(
            "{},{},{},{},{},{},{}",
            s.t, s.pose.x, s.pose.y, s.pose.theta, s.twist.vx, s.twist.vy, s.twist.omega
        );
        for w in &s.wheel_speeds {
            line.push(',');
            line.push_str(&w.to_string());
        }
        line.push('\n');
        self.write(&line);
    }

    fn write(&mut self, text: &str) {
        if self.error.is_none()
            && let Err(e) = self.out.write_all(text.as_bytes())
        {
            self.error = Some(e);
        }
    }

    fn finish(mut self) -> Result<(), String> {
        if self.error.is_none()
            && let Err(e) = self.out.flush()
        {
            self.error = Some(e);
        }
        match self.error {
            Some(e) => Err(format!("--csv {}: {e}", shorten(&self.path))),
            None => Ok(()),
        }
    }
}
