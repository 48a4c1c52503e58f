//! Scenario files: round trips, and a clear message for every kind of bad input.
#![allow(clippy::unwrap_used)]

use omnimod_sim::limits;
use omnimod_sim::{Command, Integrator, Pose, Preset, Scenario, ScenarioError, Segment, Twist};

fn good() -> serde_json::Value {
    serde_json::json!({
        "version": 1,
        "chain": ["I", "II"],
        "geometry": {"r": 27.3, "w": 66.0, "p": 132.0},
        "start_pose": {"x": 100.0, "y": -50.0, "theta": 0.5},
        "routine": [
            {"twist": {"vx": 0.0, "vy": 120.0, "omega": -0.45}, "duration": 5.0},
            {"wheels": [1.0, -1.0, 2.0, 0.5], "duration": 2.5}
        ],
        "motor_limit": {"max_rpm": 30.0, "enforce": true},
        "dt": 0.005,
        "integrator": "exact"
    })
}

/// Applies `edit` to the good scenario and returns the error message.
fn refused(edit: impl FnOnce(&mut serde_json::Value)) -> String {
    let mut v = good();
    edit(&mut v);
    let err = Scenario::from_json(&v.to_string()).unwrap_err();
    err.to_string()
}

#[test]
fn a_good_file_loads_with_every_field() {
    let s = Scenario::from_json(&good().to_string()).unwrap();
    assert_eq!(s.chain.len(), 2);
    assert_eq!(s.start_pose, Pose::new(100.0, -50.0, 0.5));
    assert_eq!(s.routine.len(), 2);
    assert_eq!(
        s.routine[1].command,
        Command::Wheels(vec![1.0, -1.0, 2.0, 0.5])
    );
    assert_eq!(s.config.integrator, Integrator::Exact);
    assert!(s.config.motor_limit.enforce);
    assert!((s.duration() - 7.5).abs() < 1e-12);
}

#[test]
fn round_trip_keeps_everything() {
    let s = Scenario::from_json(&good().to_string()).unwrap();
    let again = Scenario::from_json(&s.to_json()).unwrap();
    assert_eq!(s, again);
    for p in Preset::ALL {
        let s = Scenario::preset(p, 4.0);
        assert_eq!(
            Scenario::from_json(&s.to_json()).unwrap(),
            s,
            "{}",
            p.name()
        );
    }
}

#[test]
fn minimal_file_takes_the_defaults() {
    let s = Scenario::from_json(r#"{"version": 1, "chain": ["II"]}"#).unwrap();
    assert_eq!(s.chain.geometry(), omnimod_sim::Geometry::default());
    assert!(s.routine.is_empty());
    assert!(
        !s.config.motor_limit.enforce,
        "the paper's routines run unsaturated by default"
    );
}

type Edit = Box<dyn FnOnce(&mut serde_json::Value)>;

#[test]
fn each_bad_value_is_named_with_its_field() {
    let cases: Vec<(Edit, &str)> = vec![
        (
            Box::new(|v| v["version"] = 4.into()),
            "version: this build reads versions 1 to 3, the file is version 4",
        ),
        (
            Box::new(|v| v["chain"] = serde_json::json!([])),
            "chain: must have 1 to 64 modules, got 0",
        ),
        (
            Box::new(|v| v["chain"] = serde_json::json!(vec!["I"; 65])),
            "got 65",
        ),
        (
            Box::new(|v| v["chain"][1] = "III".into()),
            "chain[1]: no module called \"III\": use I, II, a design of the gallery (omni,",
        ),
        (
            Box::new(|v| v["geometry"]["r"] = 0.0.into()),
            "geometry.r: must be between 1 and 5000 mm, got 0",
        ),
        (
            Box::new(|v| v["geometry"]["w"] = (-3.0).into()),
            "geometry.w:",
        ),
        (Box::new(|v| v["geometry"]["p"] = 1e9.into()), "geometry.p:"),
        (
            Box::new(|v| v["routine"][0]["duration"] = (-1.0).into()),
            "routine[0].duration: must be between 0 and 3600 s, got -1",
        ),
        (
            Box::new(|v| v["routine"][0]["duration"] = 0.0.into()),
            "routine[0].duration: must be positive",
        ),
        (
            Box::new(|v| v["routine"][1]["wheels"] = serde_json::json!([1.0, 2.0])),
            "routine[1].wheels: the chain has 4 wheels, got 2 speeds",
        ),
        (
            Box::new(|v| v["routine"][0]["twist"]["vx"] = 1e6.into()),
            "routine[0].twist.vx:",
        ),
        (
            Box::new(|v| v["routine"][0]["wheels"] = serde_json::json!([0, 0, 0, 0])),
            "routine[0]: give either",
        ),
        (
            Box::new(|v| {
                v["routine"][1].as_object_mut().unwrap().remove("wheels");
            }),
            "routine[1]: needs a \"twist\" or \"wheels\"",
        ),
        (
            Box::new(|v| v["routine"][0]["duraton"] = 1.0.into()),
            "routine[0].duraton: unknown field `duraton`",
        ),
        (Box::new(|v| v["dt"] = 0.0.into()), "dt: must be between"),
        (
            Box::new(|v| {
                v["dt"] = 1e-5.into();
                v["routine"][0]["duration"] = 3600.0.into();
            }),
            "dt: 0.00001 s steps over 3602.5 s make 360250000 steps; at most 10000000",
        ),
        (
            Box::new(|v| v["motor_limit"]["max_rpm"] = (-30.0).into()),
            "motor_limit.max_rpm:",
        ),
        (
            Box::new(|v| v["start_pose"]["theta"] = 1e12.into()),
            "start_pose.theta:",
        ),
        (
            Box::new(|v| v["integrator"] = "euler".into()),
            "integrator: unknown variant `euler`",
        ),
        (
            Box::new(|v| {
                v["routine"] = serde_json::json!(vec![
                    serde_json::json!({"twist": {"vx": 1, "vy": 0, "omega": 0}, "duration": 1});
                    1001
                ]);
            }),
            "routine: has 1001 segments; at most 1000",
        ),
        (
            Box::new(|v| {
                v["routine"] = serde_json::json!(vec![
                    serde_json::json!({"twist": {"vx": 1, "vy": 0, "omega": 0}, "duration": 3600});
                    11
                ]);
            }),
            "routine: lasts 39600 s",
        ),
    ];
    for (edit, expected) in cases {
        let msg = refused(edit);
        assert!(msg.contains(expected), "expected {expected:?} in {msg:?}");
    }
}

#[test]
fn broken_json_says_where() {
    let err = Scenario::from_json("{\"version\": 1, \"chain\": [\"I\",").unwrap_err();
    assert!(matches!(err, ScenarioError::Syntax { .. }), "{err}");
    assert!(err.to_string().contains("line 1"), "{err}");
    let err = Scenario::from_json("").unwrap_err();
    assert!(err.to_string().starts_with("file:"), "{err}");
    let err = Scenario::from_json(r#"{"version": 1, "chain": ["I"], "dt": 1e999}"#).unwrap_err();
    assert!(err.to_string().starts_with("dt:"), "{err}");
}

#[test]
fn oversized_files_are_refused_before_parsing() {
    let big = " ".repeat(limits::FILE_BYTES + 1);
    assert_eq!(
        Scenario::from_json(&big).unwrap_err(),
        ScenarioError::TooLarge(limits::FILE_BYTES + 1)
    );
}

#[test]
fn scenarios_built_in_code_are_checked_by_the_same_rules() {
    let mut s = Scenario::preset(Preset::Paper2, 5.0);
    assert!(s.validate().is_ok());
    s.routine.push(Segment {
        command: Command::Twist(Twist::new(f64::NAN, 0.0, 0.0)),
        duration: 1.0,
    });
    let err = s.validate().unwrap_err().to_string();
    assert!(err.contains("routine[4]"), "{err}");
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(2000))]

    #[test]
    fn no_text_makes_the_loader_panic(text in ".{0,400}") {
        let _ = Scenario::from_json(&text);
    }

    #[test]
    fn no_edit_of_a_good_file_makes_the_loader_panic(
        cut in 0usize..600, insert in "[-+.eE0-9\\[\\]{}\",:a-zA-Z ]{0,12}",
    ) {
        let text = good().to_string();
        let cut = cut.min(text.len());
        let edited = format!("{}{insert}{}", &text[..cut], &text[cut..]);
        // Whatever loads is valid and runs (runs short enough for a debug build).
        if let Ok(s) = Scenario::from_json(&edited)
            && s.duration() / s.config.dt < 1e5
        {
            let k = omnimod_sim::Kinematics::new(s.chain.clone());
            let ran = k.run(s.start_pose, &s.routine, &s.config, |_| ());
            proptest::prop_assert!(ran.is_ok(), "{:?}", ran);
        }
    }
}

/// Found reading a refusal: a speed of 1e300 was quoted with all its 301 digits.
#[test]
fn a_huge_number_is_quoted_as_written_not_in_301_digits() {
    for (edit, quoted) in [
        (
            (|v: &mut serde_json::Value| v["routine"][0]["twist"]["vx"] = 1e300.into())
                as fn(&mut serde_json::Value),
            "got 1e300",
        ),
        (
            |v: &mut serde_json::Value| v["multibody"] = serde_json::json!({"dt": 1e300}),
            "got 1e300",
        ),
        (
            |v: &mut serde_json::Value| v["contact"] = serde_json::json!({"friction": 1e-300}),
            "got 1e-300",
        ),
    ] {
        let why = refused(edit);
        assert!(why.contains(quoted) && why.len() < 200, "{why}");
    }
}
