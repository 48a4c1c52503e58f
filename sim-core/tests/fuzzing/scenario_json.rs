//! Scenario files (`Scenario::from_json`): what teachers write by hand, what a
//! shared link carries, what the app opens. Used by `tests/fuzz.rs`, by the app's
//! `tests/fuzz_inputs.rs` (a link's scenario is checked the same way) and by
//! cargo-fuzz's `scenario_json` target.

use omnimod_sim::scenario::{Action, Event, MAX_EVENTS};
use omnimod_sim::{
    Chain, Command, Geometry, Integrator, MAX_MODULES, Model, ModuleType, MotorLimit, Pose, Preset,
    Scenario, ScenarioError, Segment, Twist, limits, step_count,
};
use serde_json::{Map, Value, json};

use super::{Rng, Target, names_the_problem, one_line};

pub const TARGET: Target = Target {
    name: "scenario_json",
    seeds,
    dictionary: DICTIONARY,
    generate: Some(generate),
    check,
    max_len: limits::FILE_BYTES + 4096,
};

const DICTIONARY: &[&str] = &[
    "\"version\":",
    "\"chain\":",
    "\"geometry\":",
    "\"r\":",
    "\"w\":",
    "\"p\":",
    "\"start_pose\":",
    "\"x\":",
    "\"y\":",
    "\"theta\":",
    "\"routine\":",
    "\"twist\":",
    "\"vx\":",
    "\"vy\":",
    "\"omega\":",
    "\"wheels\":",
    "\"duration\":",
    "\"motor_limit\":",
    "\"max_rpm\":",
    "\"enforce\":",
    "\"dt\":",
    "\"integrator\":",
    "\"robots\":",
    "\"pose\":",
    "\"events\":",
    "\"at\":",
    "\"dock\":",
    "\"undock\":",
    "\"auto_dock\":",
    "\"front\":",
    "\"rear\":",
    "\"after\":",
    "\"model\":",
    "\"kinematic\"",
    "\"contact\"",
    "\"contact\":",
    "\"docking\":",
    "\"rk4\"",
    "\"exact\"",
    "\"I\"",
    "\"II\"",
    "true",
    "false",
    "null",
    "1e309",
    "-0",
    "3600",
    "3600.0000001",
    "36000",
    "0.00001",
    "4294967296",
    "-1",
    "1e-320",
    "\"\\u0000\"",
    "\"\\ud800\"",
    "{",
    "}",
    "[",
    "]",
    ",",
    ":",
];

fn seeds() -> Vec<Vec<u8>> {
    let mut seeds: Vec<Vec<u8>> = Preset::ALL
        .iter()
        .map(|p| Scenario::preset(*p, 5.0).to_json().into_bytes())
        .collect();
    seeds.push(br#"{"version":1,"chain":["I"]}"#.to_vec());
    seeds.push(
        br#"{"version":1,"chain":["II","I"],"routine":[{"wheels":[1,-1,1,-1],"duration":2}]}"#
            .to_vec(),
    );
    seeds
}

/// Feeds `data` to the parser. A scenario it accepts must pass every check a file
/// gets and come back unchanged from its own file; a refusal must be one line that
/// names the field (or says the file is too large).
pub fn check(data: &[u8]) -> Option<String> {
    let text = String::from_utf8_lossy(data);
    match Scenario::from_json(&text) {
        Ok(scenario) => {
            check_scenario(&scenario);
            None
        }
        Err(e) => {
            let message = e.to_string();
            one_line(&message);
            if let ScenarioError::TooLarge(n) = &e {
                assert!(*n > limits::FILE_BYTES, "{n} bytes called too large");
            }
            if let ScenarioError::Syntax {
                path: name,
                message: why,
            }
            | ScenarioError::Invalid {
                field: name,
                problem: why,
            } = &e
            {
                names_the_problem(name, why);
            }
            Some(message)
        }
    }
}

/// What every accepted scenario keeps to: the file limits, and a lossless round trip.
pub fn check_scenario(s: &Scenario) {
    if let Err(e) = s.validate() {
        panic!("an accepted scenario fails validation: {e}");
    }
    assert!((1..=MAX_MODULES).contains(&s.chain.len()));
    assert!(s.routine.len() <= limits::SEGMENTS);
    assert!(s.duration() <= limits::ROUTINE_S);
    let steps: usize = s
        .routine
        .iter()
        .map(|seg| step_count(seg.duration, s.config.dt))
        .sum();
    assert!(steps as f64 <= limits::STEPS, "{steps} steps");
    match Scenario::from_json(&s.to_json()) {
        Ok(back) => same_file(&s.to_json(), &back.to_json()),
        Err(e) => panic!("an accepted scenario's own file is refused: {e}"),
    }
}

/// Two files hold the same scenario, numbers to within an ulp or two: `serde_json`'s
/// default float parsing is not correctly rounded, so a number can move by its last
/// bit on a trip through a file (tests/fuzz.rs, `scenario_round_trip_moves_a_float`).
/// Exact equality is the goal, once that is fixed.
pub fn same_file(a: &str, b: &str) {
    fn same(a: &Value, b: &Value, at: &str) {
        match (a, b) {
            (Value::Object(x), Value::Object(y)) => {
                assert_eq!(x.len(), y.len(), "{at}: other keys");
                for (k, v) in x {
                    let Some(w) = y.get(k) else {
                        panic!("{at}.{k}: lost on a trip through a file")
                    };
                    same(v, w, &format!("{at}.{k}"));
                }
            }
            (Value::Array(x), Value::Array(y)) => {
                assert_eq!(x.len(), y.len(), "{at}: another length");
                for (i, (v, w)) in x.iter().zip(y).enumerate() {
                    same(v, w, &format!("{at}[{i}]"));
                }
            }
            (Value::Number(x), Value::Number(y)) => {
                let (x, y) = (
                    x.as_f64().unwrap_or(f64::NAN),
                    y.as_f64().unwrap_or(f64::NAN),
                );
                assert!(
                    (x - y).abs() <= 4.0 * f64::EPSILON * x.abs().max(f64::MIN_POSITIVE),
                    "{at}: {x} became {y} on a trip through a file"
                );
            }
            _ => assert_eq!(a, b, "{at}: changed on a trip through a file"),
        }
    }
    match (serde_json::from_str(a), serde_json::from_str(b)) {
        (Ok(x), Ok(y)) => same(&x, &y, "file"),
        _ => panic!("a scenario's own file is not JSON"),
    }
}

/// Numbers near and past every limit, and the awkward floats.
const NUMBERS: &[f64] = &[
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    1e-320,
    1e-5,
    0.99e-5,
    1.0,
    1.000_000_1,
    3600.0,
    3_600.000_000_1,
    36_000.0,
    1e4,
    10_000.000_1,
    1e6,
    1e7,
    1e7 + 1.0,
    1e308,
    -1e308,
    4_294_967_295.0,
    4_294_967_296.0,
    5000.0,
    5000.1,
];

fn number(rng: &mut Rng, lo: f64, hi: f64) -> f64 {
    if rng.one_in(40) {
        *rng.pick(NUMBERS)
    } else {
        lo + (hi - lo) * rng.unit()
    }
}

fn random_scenario(rng: &mut Rng) -> Scenario {
    let n = if rng.one_in(20) {
        1 + rng.below(MAX_MODULES)
    } else {
        1 + rng.below(5)
    };
    let modules: Vec<ModuleType> = (0..n)
        .map(|_| *rng.pick(&[ModuleType::I, ModuleType::II]))
        .collect();
    let range = Geometry::RANGE;
    let geometry = if rng.one_in(2) {
        Geometry::default()
    } else {
        Geometry {
            r: number(rng, *range.start(), 100.0),
            w: number(rng, *range.start(), 200.0),
            p: number(rng, *range.start(), 300.0),
        }
    };
    let mut scenario = Scenario::preset(Preset::Paper2, 5.0);
    if let Ok(chain) = Chain::new(modules, geometry) {
        scenario.chain = chain;
    }
    let wheels = scenario.chain.wheel_count();
    let segments = if rng.one_in(200) {
        limits::SEGMENTS + rng.below(3)
    } else {
        rng.below(8)
    };
    scenario.routine = (0..segments)
        .map(|_| Segment {
            command: if rng.one_in(2) {
                Command::Twist(Twist::new(
                    number(rng, -300.0, 300.0),
                    number(rng, -300.0, 300.0),
                    number(rng, -2.0, 2.0),
                ))
            } else {
                Command::Wheels(
                    (0..wheels + usize::from(rng.one_in(10)))
                        .map(|_| number(rng, -5.0, 5.0))
                        .collect(),
                )
            },
            duration: number(rng, 0.0, 20.0),
        })
        .collect();
    scenario.start_pose = Pose::new(
        number(rng, -2000.0, 2000.0),
        number(rng, -2000.0, 2000.0),
        number(rng, -7.0, 7.0),
    );
    scenario.config.dt = number(rng, limits::DT_MIN, 0.05);
    scenario.config.integrator = *rng.pick(&[Integrator::Rk4, Integrator::Exact]);
    scenario.config.motor_limit = MotorLimit {
        max_rpm: number(rng, 1.0, 100.0),
        enforce: rng.one_in(2),
    };
    random_floor(rng, &mut scenario);
    scenario
}

/// Other robots, docking events (sometimes naming modules that are not there, or out
/// of time order) and the model.
fn random_floor(rng: &mut Rng, scenario: &mut Scenario) {
    let others = if rng.one_in(3) { rng.below(4) } else { 0 };
    let geometry = scenario.chain.geometry();
    scenario.floor.robots = (0..others)
        .filter_map(|_| {
            let modules: Vec<ModuleType> = (0..=rng.below(3))
                .map(|_| *rng.pick(&[ModuleType::I, ModuleType::II]))
                .collect();
            let pose = Pose::new(
                number(rng, -2000.0, 2000.0),
                number(rng, -2000.0, 2000.0),
                number(rng, -7.0, 7.0),
            );
            Chain::new(modules, geometry).ok().map(|c| (c, pose))
        })
        .collect();
    let modules = scenario.module_count();
    let events = if rng.one_in(300) {
        MAX_EVENTS + 1
    } else if rng.one_in(3) {
        rng.below(6)
    } else {
        0
    };
    let module = |rng: &mut Rng| {
        let past_the_end = usize::from(rng.one_in(10));
        rng.below(modules + past_the_end)
    };
    scenario.floor.events = (0..events)
        .map(|_| Event {
            at: number(rng, 0.0, 30.0),
            action: match rng.below(3) {
                0 => Action::Dock {
                    front: module(rng),
                    rear: module(rng),
                },
                1 => Action::Undock { after: module(rng) },
                _ => Action::AutoDock {
                    front: module(rng),
                    rear: module(rng),
                },
            },
        })
        .collect();
    if !rng.one_in(10) {
        scenario.floor.events.sort_by(|a, b| a.at.total_cmp(&b.at));
    }
    scenario.floor.model = *rng.pick(&[Model::Kinematic, Model::Contact]);
}

/// A scenario file built from parts (mostly within the limits, some just past them),
/// with a few of its values, keys or shapes changed.
fn generate(rng: &mut Rng) -> Vec<u8> {
    let file = random_scenario(rng).to_json();
    let Ok(mut tree) = serde_json::from_str::<Value>(&file) else {
        return file.into_bytes();
    };
    let edits = if rng.one_in(2) { 0 } else { 1 + rng.below(3) };
    for _ in 0..edits {
        edit(rng, &mut tree, 0);
    }
    let text = if rng.one_in(2) {
        serde_json::to_string(&tree)
    } else {
        serde_json::to_string_pretty(&tree)
    };
    text.unwrap_or(file).into_bytes()
}

/// Changes one node somewhere under `v`: its value, its type, a key, or its size.
fn edit(rng: &mut Rng, v: &mut Value, depth: usize) {
    let descend = depth < 6 && rng.below(3) > 0;
    match v {
        Value::Object(map) if descend && !map.is_empty() => {
            let key = rng.pick(&map.keys().cloned().collect::<Vec<_>>()).clone();
            if let Some(child) = map.get_mut(&key) {
                return edit(rng, child, depth + 1);
            }
        }
        Value::Array(items) if descend && !items.is_empty() => {
            let i = rng.below(items.len());
            return edit(rng, &mut items[i], depth + 1);
        }
        _ => {}
    }
    match (rng.below(6), &mut *v) {
        (0, Value::Object(map)) if !map.is_empty() => {
            let key = rng.pick(&map.keys().cloned().collect::<Vec<_>>()).clone();
            map.remove(&key);
        }
        (1, Value::Object(map)) => {
            let key = rng.pick(&["duraton", "docks", "version", "", "chain"]);
            map.insert((*key).to_owned(), json!(1));
        }
        (2, Value::Array(items)) if !items.is_empty() => {
            let item = rng.pick(items).clone();
            let times = if rng.one_in(10) {
                2000
            } else {
                1 + rng.below(4)
            };
            items.extend(std::iter::repeat_n(item, times));
        }
        (3, Value::Array(items)) => items.clear(),
        _ => *v = odd_value(rng),
    }
}

fn odd_value(rng: &mut Rng) -> Value {
    match rng.below(8) {
        0 => Value::Null,
        1 => Value::Bool(rng.one_in(2)),
        2 => json!(rng.pick(&["I", "II", "III", "", "rk4", "exact", "Exact", "i"])),
        3 => json!([]),
        4 => Value::Object(Map::new()),
        5 => json!(-1_i64),
        6 => json!(u64::MAX),
        _ => json!(*rng.pick(NUMBERS)),
    }
}
