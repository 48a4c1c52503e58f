//! The model's subcommands: each turns parsed flags into one JSON object.

use omnimod_sim::{
    Integrator, Kinematics, Model, MotorLimit, PAPER_SEGMENT_S, Preset, Scenario, limits,
};
use serde_json::{Value, json};

use crate::args::{self, echo, shown};
use crate::cli::{ChainArgs, Cmd, FkArgs, IkArgs, RunArgs};
use crate::compare_out;
use crate::csv_out::CsvOut;

/// Runs a model subcommand (`exercise` has its own module).
pub fn run_command(command: &Cmd) -> Result<Value, String> {
    match command {
        Cmd::Jacobian(a) => jacobian(a),
        Cmd::Ik(a) => ik(a),
        Cmd::Fk(a) => fk(a),
        Cmd::Run(a) => run(a),
        Cmd::Exercise(_) => Err("'exercise' is not a model command".to_owned()),
    }
}

fn jacobian(flags: &ChainArgs) -> Result<Value, String> {
    let kin = Kinematics::new(args::chain(flags)?);
    let m = kin.mobility();
    // A lone module also says where Q is and the free twist (turning about Q at 1 rad/s).
    let free = kin.free_motion();
    let kind = m.kind();
    Ok(json!({
        "chain": kin.chain().modules(),
        "rows": kin.jacobian().rows().iter().map(glam::DVec3::to_array).collect::<Vec<_>>(),
        "rank": m.rank,
        "singular_values": m.singular_values,
        "sliding_rows": m.sliding_rows,
        "degree_of_mobility": m.degree_of_mobility(),
        "holonomic": m.holonomic(),
        "kind": kind.name(),
        "kind_explanation": kind.explanation(),
        "closure": kin.closure().iter().map(|c| json!({
            "name": c,
            "row": c.row().to_array(),
            "equation": c.equation(),
        })).collect::<Vec<_>>(),
        "null_j": m.null_j,
        "null_jt": m.null_jt,
        "free_rotation_point": free.map(|(q, _)| q.to_array()),
        "free_twist": free.map(|(_, t)| t.to_array()),
    }))
}

fn ik(flags: &IkArgs) -> Result<Value, String> {
    let kin = Kinematics::new(args::chain(&flags.chain)?);
    let limit = args::max_rpm(flags.max_rpm.as_deref())?.unwrap_or_default();
    let cmd = kin
        .inverse(args::twist(&flags.twist)?, &limit)
        .map_err(|e| e.to_string())?;
    Ok(json!({
        "wheel_speeds": cmd.wheel_speeds,
        "saturation_scale": cmd.saturation.scale,
    }))
}

fn fk(flags: &FkArgs) -> Result<Value, String> {
    let kin = Kinematics::new(args::chain(&flags.chain)?);
    let wheels = args::numbers("wheels", &flags.wheels)?;
    let fk = kin.forward(&wheels).map_err(|e| format!("--wheels: {e}"))?;
    Ok(json!({
        "twist": fk.twist.to_array(),
        "residual": fk.residual,
    }))
}

/// The scenario `run` simulates: the file or the preset, with the flags applied.
pub fn load_scenario(flags: &RunArgs) -> Result<Scenario, String> {
    if flags.robot.is_some() && flags.scenario.is_some() {
        return Err("--robot drives a robot file's robot through a preset's twists; a scenario file names its own chains (put the design in its \"designs\")".to_owned());
    }
    let mut scenario = match (&flags.scenario, &flags.preset) {
        (Some(path), _) => {
            if flags.segment_s.is_some() {
                return Err("--segment-s sets the length of a preset's segments; a scenario file gives its own".to_owned());
            }
            read_scenario(path)?
        }
        (None, Some(name)) => {
            let preset = Preset::parse(name).ok_or_else(|| {
                format!(
                    "--preset: unknown preset '{}' (paper-1, paper-2, paper-3 or paper-4)",
                    echo(name)
                )
            })?;
            let segment_s = args::optional_number("segment-s", flags.segment_s.as_deref())?
                .unwrap_or(PAPER_SEGMENT_S);
            if !(segment_s > 0.0 && segment_s <= limits::SEGMENT_S) {
                return Err(format!(
                    "--segment-s must be more than 0 and at most {} s, got {}",
                    limits::SEGMENT_S,
                    args::readable(segment_s)
                ));
            }
            // The multibody model runs the paper's routines with the values identified on them.
            let model = flags.model.as_deref().map(args::model).transpose()?;
            preset.comparison_scenario(segment_s, model.unwrap_or(Model::Kinematic))
        }
        // clap requires one of the two.
        (None, None) => {
            return Err(
                "'run' needs --scenario FILE or --preset paper-1|paper-2|paper-3|paper-4"
                    .to_owned(),
            );
        }
    };
    if let Some(path) = &flags.robot {
        if args::geometry_given(&flags.geometry) {
            return Err(args::GEOMETRY_WITH_ROBOT.to_owned());
        }
        // A lone module of the file's design, where the preset's chain would start.
        scenario.chain = args::robot(path)?;
    } else if args::geometry_given(&flags.geometry) {
        let geometry = args::geometry(&flags.geometry, scenario.chain.geometry())?;
        scenario.chain = omnimod_sim::Chain::new(scenario.chain.modules().to_vec(), geometry)
            .map_err(|e| e.to_string())?;
    }
    if let Some(dt) = args::optional_number("dt", flags.dt.as_deref())? {
        scenario.config.dt = dt;
    }
    if let Some(name) = &flags.integrator {
        scenario.config.integrator = Integrator::parse(name).ok_or_else(|| {
            format!(
                "--integrator: unknown integrator '{}' (rk4 or exact)",
                echo(name)
            )
        })?;
    }
    if let Some(limit) = args::max_rpm(flags.max_rpm.as_deref())? {
        scenario.config.motor_limit = limit;
    }
    if let Some(name) = &flags.model {
        scenario.floor.model = args::model(name)?;
    }
    // The flags went in after the file's checks: check the whole again.
    scenario.validate().map_err(|e| e.to_string())?;
    Ok(scenario)
}

fn read_scenario(path: &std::path::Path) -> Result<Scenario, String> {
    let text = omnimod_sim::files::read_capped(path)
        .map_err(|e| format!("--scenario {}: {e}", shown(path)))?;
    Scenario::from_json(&text).map_err(|e| format!("--scenario {}: {e}", shown(path)))
}

fn run(flags: &RunArgs) -> Result<Value, String> {
    let scenario = load_scenario(flags)?;
    let model = scenario.floor.model;
    // Refused before anything runs or a CSV file is written.
    let compared = flags
        .compare
        .then(|| compare_out::compared_model(flags, model))
        .transpose()?;
    let plain = model == Model::Kinematic
        && scenario.floor.robots.is_empty()
        && scenario.floor.events.is_empty()
        && scenario.floor.walls.is_empty();
    let mut out = if plain {
        run_kinematic(flags, &scenario)?
    } else {
        run_on_floor(flags, &scenario)?
    };
    out["model"] = json!(model.name());
    if let Some(compared) = compared {
        out["compare"] = compare_out::compare(flags, &scenario, compared)?;
    }
    Ok(out)
}

/// The paper's kinematic run of one chain: one report per segment.
fn run_kinematic(flags: &RunArgs, scenario: &Scenario) -> Result<Value, String> {
    let kin = Kinematics::new(scenario.chain.clone());
    let mut csv = flags
        .csv
        .as_deref()
        .map(|path| CsvOut::plain(path, kin.chain().wheel_count()))
        .transpose()?;
    let reports = kin
        .run(
            scenario.start_pose,
            &scenario.routine,
            &scenario.config,
            |s| {
                if let Some(w) = csv.as_mut() {
                    w.sample(s);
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
        "energy": Value::Null,
    }))
}

/// A run on the floor: other robots, docking events, walls, either model. Refused docks are
/// events in the output, not errors. The CSV carries every robot at every step.
fn run_on_floor(flags: &RunArgs, scenario: &Scenario) -> Result<Value, String> {
    let mut csv = flags
        .csv
        .as_deref()
        .map(|path| CsvOut::floor(path, floor_wheels(scenario), scenario.floor.model))
        .transpose()?;
    let run = omnimod_sim::run_floor(scenario, scenario.floor.model, |_, floor| {
        if let Some(w) = csv.as_mut() {
            w.robots(floor);
        }
    })
    .map_err(|e| e.to_string())?;
    if let Some(w) = csv {
        w.finish()?;
    }
    Ok(json!({
        "end_pose": run.end_pose.to_array(),
        "events": run.events,
        "unreached_events": run.unreached_events,
        "energy": compare_out::energy(scenario.floor.model, &run.energy),
    }))
}

/// The driven wheels of every module on the floor: the most one robot can have.
fn floor_wheels(scenario: &Scenario) -> usize {
    scenario.chain.wheel_count()
        + scenario
            .floor
            .robots
            .iter()
            .map(|(c, _)| c.wheel_count())
            .sum::<usize>()
}
