//! Walls on the floor: a robot driven into one stops at it in the kinematic model and
//! is held off it in the contact model, the touch is logged once with the module, the
//! wall and the point; scenario files carry walls and refuse bad ones.
#![allow(clippy::expect_used, clippy::unwrap_used)]

use omnimod_sim::floor::collide::separation;
use omnimod_sim::glam::DVec2;
use omnimod_sim::{
    Command, Floor, FloorEvent, FloorEventKind, FloorParams, Model, ModuleType, Pose, Scenario,
    Twist, Wall,
};

/// Slow enough that the paper's 30 rpm motor limit does not cut it (mm/s).
const SPEED: f64 = 60.0;
/// The front face of a lone module's body is this far ahead of its axle (mm).
const HALF_LENGTH: f64 = 64.0;
/// Its sides are this far from its axle (mm).
const HALF_WIDTH: f64 = 88.0;

/// A wall across the +x axis whose near face is at `x`, 20 mm thick and 600 mm long.
fn across_at(x: f64) -> Wall {
    Wall {
        centre: DVec2::new(x + 10.0, 0.0),
        theta: std::f64::consts::FRAC_PI_2,
        length: 600.0,
        width: 20.0,
    }
}

/// A lone module I at the origin, with a far wall (0) and `wall` (1), driving at `vx` mm/s.
fn floor_with(model: Model, wall: Wall, vx: f64) -> Floor {
    let mut f = Floor::new(FloorParams::default(), model).expect("floor");
    f.add_robot(&[ModuleType::I], Pose::ORIGIN).expect("robot");
    let far = Wall {
        centre: DVec2::new(-2000.0, 0.0),
        theta: 0.0,
        length: 100.0,
        width: 100.0,
    };
    assert_eq!(f.add_wall(far).expect("far wall"), 0);
    assert_eq!(f.add_wall(wall).expect("wall"), 1);
    f.set_command(0, Command::Twist(Twist::new(vx, 0.0, 0.0)))
        .expect("command");
    f
}

/// How deep module 0's body is in wall `w` (mm, 0 when apart).
fn depth(f: &Floor, w: usize) -> f64 {
    let body = f.footprint(0).expect("module");
    let wall = f.walls()[w].corners();
    separation(&wall, &body).map_or(0.0, |s| (-s.distance).max(0.0))
}

fn wall_hits(f: &Floor) -> Vec<&FloorEvent> {
    f.events()
        .iter()
        .filter(|e| e.kind == FloorEventKind::HitWall)
        .collect()
}

/// Drives `steps` steps of `dt`, returning the deepest the body went into wall 1.
fn drive(f: &mut Floor, steps: usize, dt: f64) -> f64 {
    let mut deepest = 0.0_f64;
    for _ in 0..steps {
        f.step(dt);
        deepest = deepest.max(depth(f, 1));
    }
    deepest
}

/// The one `hit_wall` logged: module 0 met wall 1 in the middle of its front face.
fn assert_one_hit(f: &Floor, arrival: f64) {
    let hits = wall_hits(f);
    assert_eq!(hits.len(), 1, "one event for one contact: {:?}", f.events());
    let e = hits[0];
    assert_eq!((e.front, e.rear, e.ok), (0, 0, true));
    assert_eq!(e.kind.name(), "hit_wall");
    let touch = e.wall.expect("the wall and the point");
    assert_eq!(touch.wall, 1);
    assert!(
        (touch.point - DVec2::new(300.0, 0.0)).length() < 1.0,
        "touched at {}",
        touch.point
    );
    assert!((e.t - arrival).abs() < 0.1, "touched at {} s", e.t);
    assert!(e.message.contains("wall 1"), "{}", e.message);
}

#[test]
fn a_robot_driven_into_a_wall_went_through_it_in_the_kinematic_model() {
    let mut f = floor_with(Model::Kinematic, across_at(300.0), SPEED);
    // Held for 6 s at the app's frame rate: it arrives after 3.9 s and keeps pushing.
    let deepest = drive(&mut f, 360, 1.0 / 60.0);
    assert!(
        deepest < 1e-6,
        "the body overlapped the wall by {deepest} mm"
    );
    let x = f.modules()[0].pose.x;
    assert!((x - (300.0 - HALF_LENGTH)).abs() < 0.01, "stopped at {x}");
    assert_one_hit(&f, (300.0 - HALF_LENGTH) / SPEED);
    // Backed off and driven in again, it is a second contact.
    f.set_command(0, Command::Twist(Twist::new(-SPEED, 0.0, 0.0)))
        .expect("back");
    drive(&mut f, 30, 1.0 / 60.0);
    f.set_command(0, Command::Twist(Twist::new(SPEED, 0.0, 0.0)))
        .expect("again");
    drive(&mut f, 60, 1.0 / 60.0);
    assert_eq!(wall_hits(&f).len(), 2);
}

#[test]
fn a_robot_turning_beside_a_wall_swung_its_corner_into_it() {
    // The wall along the module's left side, 5 mm off; turning on the spot swings a
    // corner (at 109 mm from the axle) into it.
    let beside = Wall {
        centre: DVec2::new(0.0, HALF_WIDTH + 5.0 + 10.0),
        theta: 0.0,
        length: 600.0,
        width: 20.0,
    };
    let mut f = floor_with(Model::Kinematic, beside, 0.0);
    f.set_command(0, Command::Twist(Twist::new(0.0, 0.0, 0.5)))
        .expect("turn");
    let deepest = drive(&mut f, 240, 1.0 / 60.0);
    assert!(deepest < 1e-6, "the corner went {deepest} mm into the wall");
    let theta = f.modules()[0].pose.theta;
    assert!(theta > 0.01 && theta < 0.5, "turned {theta} rad");
    assert_eq!(wall_hits(&f).len(), 1, "{:?}", f.events());
}

#[test]
fn a_robot_driven_into_a_wall_went_through_it_in_the_contact_model() {
    let mut f = floor_with(Model::Contact, across_at(300.0), SPEED);
    let dt = f.params().contact.dt;
    let deepest = drive(&mut f, (6.0 / dt) as usize, dt);
    assert!(deepest < 1.0, "the body sank {deepest} mm into the wall");
    let x = f.modules()[0].pose.x;
    assert!(x > 300.0 - HALF_LENGTH - 2.0, "held off at {x}");
    // The motors take a moment to reach speed, so it arrives a little later.
    let hits = wall_hits(&f);
    let arrival = hits.first().map_or(0.0, |e| e.t);
    assert!(arrival > 3.9 && arrival < 4.4, "arrived at {arrival} s");
    assert_one_hit(&f, arrival);
}

#[test]
fn a_robot_driving_along_a_wall_a_few_mm_off_was_said_to_touch_it() {
    for model in [Model::Kinematic, Model::Contact] {
        let along = Wall {
            centre: DVec2::new(500.0, HALF_WIDTH + 4.0 + 10.0),
            theta: 0.0,
            length: 1000.0,
            width: 20.0,
        };
        let mut f = floor_with(model, along, SPEED);
        let dt = match model {
            Model::Kinematic => 1.0 / 60.0,
            Model::Contact => f.params().contact.dt,
            Model::Multibody => f.params().multibody.dt,
        };
        drive(&mut f, (6.0 / dt) as usize, dt);
        assert!(f.modules()[0].pose.x > 350.0, "{model:?}: it drove on");
        assert!(wall_hits(&f).is_empty(), "{model:?}: {:?}", f.events());
        assert!(depth(&f, 1) == 0.0);
    }
}

#[test]
fn a_bad_wall_was_put_on_the_floor() {
    let mut f = Floor::new(FloorParams::default(), Model::Kinematic).expect("floor");
    let good = across_at(300.0);
    for bad in [
        Wall {
            length: f64::NAN,
            ..good
        },
        Wall {
            width: -1.0,
            ..good
        },
        Wall { width: 0.0, ..good },
        Wall {
            centre: DVec2::new(f64::INFINITY, 0.0),
            ..good
        },
    ] {
        assert!(f.add_wall(bad).is_err(), "{bad:?}");
    }
    for _ in 0..omnimod_sim::limits::WALLS {
        f.add_wall(good).expect("within the cap");
    }
    assert!(f.add_wall(good).is_err(), "one past the cap");
    assert_eq!(f.walls().len(), omnimod_sim::limits::WALLS);
}

/// A lone module at the origin driving 360 mm along +x, and `walls` as its file gives them.
fn scenario_with(walls: &serde_json::Value) -> Result<Scenario, String> {
    let v = serde_json::json!({
        "version": 2,
        "chain": ["I"],
        "routine": [{"twist": {"vx": 60.0, "vy": 0.0, "omega": 0.0}, "duration": 6.0}],
        "walls": walls,
    });
    Scenario::from_json(&v.to_string()).map_err(|e| e.to_string())
}

#[test]
fn a_scenarios_walls_were_lost_on_the_way_to_a_file_and_back() {
    let s = scenario_with(&serde_json::json!([
        {"x": 310.0, "y": 0.0, "theta": std::f64::consts::FRAC_PI_2, "length": 600.0, "width": 20.0},
        {"x": 0.0, "y": -400.0, "length": 2000.0, "width": 15.0}
    ]))
    .expect("walls");
    assert_eq!(s.floor.walls.len(), 2);
    assert_eq!(
        s.floor.walls[1],
        Wall {
            centre: DVec2::new(0.0, -400.0),
            theta: 0.0,
            length: 2000.0,
            width: 15.0,
        },
        "theta defaults to 0"
    );
    let text = s.to_json();
    assert!(text.contains("\"walls\""), "{text}");
    assert_eq!(Scenario::from_json(&text).expect("read back"), s);
    // A file without walls still reads, and writes none.
    let bare = scenario_with(&serde_json::json!([])).expect("no walls");
    assert!(bare.floor.walls.is_empty());
    assert!(!bare.to_json().contains("walls"));
}

#[test]
fn a_scenarios_wall_stopped_nothing_in_its_run() {
    let s = scenario_with(&serde_json::json!([
        {"x": 310.0, "y": 0.0, "theta": std::f64::consts::FRAC_PI_2, "length": 600.0, "width": 20.0}
    ]))
    .expect("walls");
    for model in [Model::Kinematic, Model::Contact] {
        let run = omnimod_sim::run_floor(&s, model, |_, _| {}).expect("run");
        assert!(
            run.end_pose.x < 300.0 - HALF_LENGTH + 0.5,
            "{model:?}: ended at {}",
            run.end_pose.x
        );
        let hits: Vec<_> = run
            .events
            .iter()
            .filter(|e| e.kind == FloorEventKind::HitWall)
            .collect();
        assert_eq!(hits.len(), 1, "{model:?}: {:?}", run.events);
        let json = serde_json::to_value(hits[0]).expect("json");
        assert_eq!(json["kind"], "hit_wall");
        assert_eq!(json["wall"]["wall"], 0);
        assert!((json["wall"]["point"][0].as_f64().expect("x") - 300.0).abs() < 1.0);
    }
}

#[test]
fn a_bad_wall_in_a_scenario_was_not_named() {
    let wall = |x: f64, length: f64, width: f64| serde_json::json!({"x": x, "y": 0.0, "length": length, "width": width});
    let refused = |walls: serde_json::Value| scenario_with(&walls).expect_err("refused");
    assert_eq!(
        refused(serde_json::json!([
            wall(500.0, 10.0, 10.0),
            wall(500.0, 10.0, -5.0)
        ])),
        "walls[1].width: must be between 0 and 100000 mm, got -5"
    );
    assert_eq!(
        refused(serde_json::json!([wall(500.0, 0.0, 10.0)])),
        "walls[0].length: must be positive, got 0"
    );
    assert_eq!(
        refused(serde_json::json!([wall(500.0, 1e6, 10.0)])),
        "walls[0].length: must be between 0 and 100000 mm, got 1000000"
    );
    assert!(
        refused(serde_json::json!([{"x": 1.0, "y": 0.0, "length": 10.0}]))
            .contains("missing field `width`")
    );
    assert!(
        refused(
            serde_json::json!([{"x": 1.0, "y": 0.0, "length": 10.0, "width": 1.0, "height": 4.0}])
        )
        .contains("unknown field `height`")
    );
    assert_eq!(
        refused(serde_json::json!([
            wall(500.0, 10.0, 10.0),
            wall(50.0, 10.0, 10.0)
        ])),
        "walls[1]: overlaps module 0 at the start"
    );
    let many: Vec<_> = (0..=omnimod_sim::limits::WALLS)
        .map(|i| wall(1000.0 + 20.0 * i as f64, 10.0, 10.0))
        .collect();
    assert_eq!(
        refused(serde_json::Value::Array(many)),
        "walls: has 65 walls; at most 64"
    );
    // A NaN cannot be written in JSON; a scenario built in code is checked the same way.
    let mut s = scenario_with(&serde_json::json!([wall(500.0, 10.0, 10.0)])).expect("good");
    s.floor.walls[0].length = f64::NAN;
    assert_eq!(
        s.validate().map_err(|e| e.to_string()),
        Err("walls[0].length: must be a finite number, got NaN".to_owned())
    );
}
