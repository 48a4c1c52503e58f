//! A chassis the multibody model pitches is drawn pitched: seen from the side, its
//! nose goes down and its tail up about the axle, and the wheels stay where they were.
//! The renders are kept under `target/scene-tilt/` to look at.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

mod support;

use omnimod_scene::body;
use omnimod_scene::snapshot::{RobotState, RobotView, Tilt};
use omnimod_scene::{Camera, SceneSnapshot};
use omnimod_sim::glam::DVec3;
use omnimod_sim::{Chain, ModuleType, Pose, Rollers, Twist, WheelPhases};
use support::{gpu, render};

const W: u32 = 480;
const H: u32 = 320;
/// Nose down, as a module braking hard or with its caster lifted would sit.
const PITCH: f64 = 0.15;

fn lone_module(tilt: Tilt) -> SceneSnapshot {
    let chain = Chain::with_types(&[ModuleType::I]).expect("chain");
    let n = chain.wheel_count();
    let robot = RobotView::new(
        &RobotState {
            chain: &chain,
            pose: Pose::ORIGIN,
            twist: Twist::ZERO,
            wheel_speeds: &vec![0.0; n],
            over_limit: &vec![false; n],
            phases: &WheelPhases::new(n),
            latch_angles: &[],
        },
        &Rollers::default(),
    )
    .tilted(&[tilt]);
    // The markers of Q and the centre of rotation stand at the nose: out of the way.
    let robot = RobotView {
        show_icr: false,
        free_rotation: None,
        ..robot
    };
    SceneSnapshot {
        robots: vec![robot],
        ..SceneSnapshot::default()
    }
}

/// The height (mm) of the pitched deck's middle at `x` (mm) along the robot: the deck
/// turned by `PITCH` about the axle (at the wheel's radius), nose down.
fn pitched_deck(x: f64) -> f64 {
    let h = body::TOP + body::DECK / 2.0 - body::AXLE_Z;
    let (s, c) = PITCH.sin_cos();
    // The deck's point that lands at `x`, and where it lands.
    let along = (x - h * s) / c;
    body::AXLE_Z - along * s + h * c
}

/// From the robot's right, nearly level: its front (+x) is to the right of the image.
fn side_camera() -> Camera {
    Camera {
        target: DVec3::new(0.0, 0.0, 50.0),
        yaw: -std::f64::consts::FRAC_PI_2,
        pitch: 0.08,
        distance: 300.0,
        ..Camera::default()
    }
}

/// Where a world point lands in the image.
fn pixel(camera: &Camera, p: DVec3) -> (u32, u32) {
    let view = camera.view(W as f32 / H as f32);
    let clip = view.view_proj * (p - view.origin).as_vec3().extend(1.0);
    let ndc = clip.truncate() / clip.w;
    let x = ((f64::from(ndc.x) + 1.0) / 2.0 * f64::from(W)).round();
    let y = ((1.0 - f64::from(ndc.y)) / 2.0 * f64::from(H)).round();
    assert!((3.0..f64::from(W) - 3.0).contains(&x) && (3.0..f64::from(H) - 3.0).contains(&y));
    (x as u32, y as u32)
}

/// The mean colour of the 3 x 3 pixels around `at` (the deck is 4 mm thick).
fn colour(image: &image::RgbaImage, at: (u32, u32)) -> [f64; 3] {
    let mut sum = [0.0; 3];
    for y in at.1 - 1..=at.1 + 1 {
        for x in at.0 - 1..=at.0 + 1 {
            let p = image.get_pixel(x, y);
            for c in 0..3 {
                sum[c] += f64::from(p[c]) / 9.0;
            }
        }
    }
    sum
}

/// The mean difference per channel (0 to 255) of two colours.
fn apart(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|c| (a[c] - b[c]).abs()).sum::<f64>() / 3.0
}

fn keep(image: &image::RgbaImage, name: &str) {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/scene-tilt");
    std::fs::create_dir_all(&dir).expect("target/scene-tilt");
    image
        .save_with_format(dir.join(format!("{name}.png")), image::ImageFormat::Png)
        .expect("a PNG");
}

#[test]
fn a_pitched_chassis_is_drawn_nose_down_about_its_axle() {
    let gpu = gpu();
    let camera = side_camera();
    let (level, _) = render(&gpu, &camera, &lone_module(Tilt::LEVEL), W, H);
    let pitched_tilt = Tilt {
        pitch: PITCH,
        roll: 0.0,
        heave: 0.0,
    };
    let (pitched, _) = render(&gpu, &camera, &lone_module(pitched_tilt), W, H);
    keep(&level, "level");
    keep(&pitched, "pitched");

    // The deck's near side, 50 mm from the axle at either end: level its middle is at
    // 82 mm; pitched, the rear end rises by 8 mm and the front end drops by 7 mm.
    let deck = body::TOP + body::DECK / 2.0;
    let side = -(body::HALF_WIDTH + 3.0);
    let at = |x: f64, z: f64| pixel(&camera, DVec3::new(x, side, z));
    let (rear, front) = (pitched_deck(-50.0), pitched_deck(50.0));
    assert!(rear > deck + 7.0 && front < deck - 6.0, "{rear} {front}");
    let (l, p) = (&level, &pitched);

    // Where the pitched deck's tail is, the level image has the space above the deck;
    // the pitched one has the deck, as the level one has it at the level deck.
    let deck_colour = colour(l, at(-50.0, deck));
    let tail = at(-50.0, rear);
    assert!(
        apart(colour(l, tail), deck_colour) > 20.0,
        "level: above the deck is not the deck"
    );
    assert!(
        apart(colour(p, tail), deck_colour) < 12.0,
        "pitched: the tail rose into {tail:?}"
    );
    // Where the level deck's nose is, the pitched image has the space above the deck.
    let nose = at(50.0, deck);
    let above = colour(l, at(50.0, deck + 10.0));
    assert!(apart(colour(l, nose), above) > 20.0);
    assert!(
        apart(colour(p, nose), above) < 12.0,
        "pitched: the nose dropped out of {nose:?}"
    );

    // The wheel's lower half, at the floor, is where it was.
    let wheel = pixel(
        &camera,
        DVec3::new(0.0, -(66.0 + body::WHEEL_WIDTH / 2.0), 8.0),
    );
    assert!(
        apart(colour(p, wheel), colour(l, wheel)) < 4.0,
        "the wheel moved at {wheel:?}"
    );
}
