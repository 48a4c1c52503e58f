//! The scene draws each module design from its own wheels, body and connectors: the
//! omni-3's three wheels at their angles, tyres without rollers on a conventional
//! module, a wider body for a wider design, castors where the design has them, and
//! rollers that turn as the kinematics says for any roller angle.
//!
//! A missing adapter fails the run (install lavapipe: `apt install mesa-vulkan-drivers`).
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

mod support;

use omnimod_scene::draw::build;
use omnimod_scene::mesh::Kind;
use omnimod_scene::snapshot::{RobotState, RobotView};
use omnimod_scene::{Camera, Projection, SceneSnapshot};
use omnimod_sim::design::{CASTOR_RADIUS, GALLERY, gallery_design};
use omnimod_sim::glam::{DVec2, DVec3};
use omnimod_sim::{
    Chain, Design, Geometry, Kinematics, ModuleKind, ModuleType, MotorLimit, Pose, Rollers, Twist,
    WheelPhases, WheelSpec,
};
use support::{gpu, render};

const SIZE: (u32, u32) = (480, 480);

fn design(name: &str) -> Design {
    gallery_design(name, &Geometry::default()).expect("a gallery design")
}

fn chain(kinds: &[ModuleKind]) -> Chain {
    Chain::new(kinds.to_vec(), Geometry::default()).expect("chain")
}

/// The wheel speeds that drive `chain` at `twist`.
fn speeds(chain: &Chain, twist: Twist) -> Vec<f64> {
    Kinematics::new(chain.clone())
        .inverse(twist, &MotorLimit::new(1e4, false).expect("limit"))
        .expect("ik")
        .wheel_speeds
}

/// `chain` at the origin moving with `twist`, its wheels and rollers at `phases`, with no
/// marks of the centre of rotation or of Q over it.
fn robot_at(chain: &Chain, twist: Twist, phases: &WheelPhases, rollers: &Rollers) -> RobotView {
    let n = chain.wheel_count();
    let mut view = RobotView::new(
        &RobotState {
            chain,
            pose: Pose::ORIGIN,
            twist,
            wheel_speeds: &speeds(chain, twist),
            over_limit: &vec![false; n],
            phases,
            latch_angles: &vec![0.0; chain.len()],
        },
        rollers,
    );
    view.show_icr = false;
    view.free_rotation = None;
    view
}

fn still(kinds: &[ModuleKind]) -> RobotView {
    let chain = chain(kinds);
    robot_at(
        &chain,
        Twist::ZERO,
        &WheelPhases::new(chain.wheel_count()),
        &Rollers::default(),
    )
}

fn scene(robot: RobotView) -> SceneSnapshot {
    SceneSnapshot {
        robots: vec![robot],
        ..SceneSnapshot::default()
    }
}

/// Looking straight down on the module, 400 mm of floor across.
fn top() -> Camera {
    Camera {
        projection: Projection::Top,
        target: DVec3::new(0.0, 0.0, 40.0),
        distance: 200.0,
        ..Camera::default()
    }
}

/// The pixel a floor point (robot frame at the origin, mm) lands on in the top view.
fn pixel(camera: &Camera, p: DVec2) -> (u32, u32) {
    let (w, h) = SIZE;
    let view = camera.view(w as f32 / h as f32);
    let clip = view.view_proj * (p.extend(0.0) - view.origin).as_vec3().extend(1.0);
    let ndc = clip.truncate() / clip.w;
    let x = (f64::from(ndc.x) + 1.0) / 2.0 * f64::from(w);
    let y = (1.0 - f64::from(ndc.y)) / 2.0 * f64::from(h);
    (x as u32, y as u32)
}

/// How many of the 49 pixels within 3 px of floor point `p` differ clearly from the
/// empty floor.
fn covered(image: &image::RgbaImage, floor: &image::RgbaImage, camera: &Camera, p: DVec2) -> usize {
    let (cx, cy) = pixel(camera, p);
    let mut n = 0;
    for y in cy.saturating_sub(3)..=cy + 3 {
        for x in cx.saturating_sub(3)..=cx + 3 {
            let (a, b) = (image.get_pixel(x, y), floor.get_pixel(x, y));
            if (0..3).any(|c| a[c].abs_diff(b[c]) > 40) {
                n += 1;
            }
        }
    }
    n
}

/// The mean of `f` over the pixels within 3 px of floor point `p`.
fn mean(
    image: &image::RgbaImage,
    camera: &Camera,
    p: DVec2,
    f: impl Fn(&image::Rgba<u8>) -> f64,
) -> f64 {
    let (cx, cy) = pixel(camera, p);
    let mut sum = 0.0;
    for y in cy - 3..=cy + 3 {
        for x in cx - 3..=cx + 3 {
            sum += f(image.get_pixel(x, y));
        }
    }
    sum / 49.0
}

/// How many pixels differ clearly (by more than 24 in some channel).
fn changed_pixels(a: &image::RgbaImage, b: &image::RgbaImage) -> usize {
    a.pixels()
        .zip(b.pixels())
        .filter(|(p, q)| (0..3).any(|c| p[c].abs_diff(q[c]) > 24))
        .count()
}

#[test]
fn an_omni_3_module_draws_its_three_wheels_at_their_angles() {
    let gpu = gpu();
    let camera = top();
    let (w, h) = SIZE;
    let (floor, _) = render(&gpu, &camera, &SceneSnapshot::default(), w, h);
    let omni3 = still(&[design("omni-3").into()]);
    let (image, _) = render(&gpu, &camera, &scene(omni3.clone()), w, h);
    assert_eq!(omni3.wheels.len(), 3);
    for wheel in &omni3.wheels {
        let along = wheel.drive;
        let out = wheel.position.normalize();
        // Rollers and rim along the wheel's plane, either side of its contact point...
        for side in [1.0, -1.0] {
            let p = wheel.position + along * (side * 18.0);
            assert!(
                covered(&image, &floor, &camera, p) > 24,
                "no wheel at {p} of the wheel at {}",
                wheel.position
            );
        }
        // ...and bare floor beyond its outer face, across the plane.
        let beyond = wheel.position + out * 24.0;
        assert!(
            covered(&image, &floor, &camera, beyond) < 5,
            "something drawn at {beyond}, outside the wheel at {}",
            wheel.position
        );
    }
    // Where the paper's right wheel would be, the omni-3 has none; module I has one.
    let right = DVec2::new(0.0, -70.0);
    assert!(covered(&image, &floor, &camera, right) < 5);
    let (paper, _) = render(&gpu, &camera, &scene(still(&[ModuleType::I.into()])), w, h);
    assert!(covered(&paper, &floor, &camera, right) > 24);
}

#[test]
fn a_differential_module_draws_tyres_and_no_rollers() {
    let diff = still(&[design("differential").into()]);
    let omni = still(&[design("omni").into()]);
    let rollers = |r: &RobotView| {
        build(&scene(r.clone()), DVec3::ZERO, DVec2::X).by_kind[Kind::Roller.index()].len()
    };
    assert_eq!(rollers(&diff), 0);
    assert_eq!(rollers(&omni), 2 * 10);
    // From above, the top of a tyre is dark rubber; an omni wheel's shows its grey rollers.
    let gpu = gpu();
    let camera = top();
    let (w, h) = SIZE;
    let luminance = |r: &RobotView| {
        let (image, _) = render(&gpu, &camera, &scene(r.clone()), w, h);
        mean(
            &image,
            &camera,
            DVec2::new(0.0, 66.0),
            support::pixels::luminance,
        )
    };
    let (tyre, rim) = (luminance(&diff), luminance(&omni));
    assert!(tyre < 0.05, "the tyre's top is not dark: {tyre:.3}");
    assert!(
        rim > 0.15,
        "the omni wheel's rollers are not grey: {rim:.3}"
    );
}

#[test]
fn a_wider_design_draws_a_wider_body() {
    let mut wide = design("omni");
    wide.name = "wide".into();
    for wheel in &mut wide.wheels {
        let p = wheel.position();
        wheel.set_position(DVec2::new(p.x, p.y.signum() * 110.0));
    }
    wide.body.width = 2.0 * (110.0 + 22.0);
    let gpu = gpu();
    let camera = top();
    let (w, h) = SIZE;
    // The deck's green, 75 mm out from the axis: beyond the paper's 40 mm chassis.
    let green = |r: RobotView| {
        let (image, _) = render(&gpu, &camera, &scene(r), w, h);
        mean(&image, &camera, DVec2::new(30.0, 75.0), |p| {
            f64::from(p[1]) - f64::from(p[0].max(p[2]))
        })
    };
    let (wide, narrow) = (
        green(still(&[wide.into()])),
        green(still(&[design("omni").into()])),
    );
    assert!(
        wide > 30.0,
        "no deck 75 mm out on the wide design: {wide:.1}"
    );
    assert!(
        narrow < 5.0,
        "a deck 75 mm out on the paper's body: {narrow:.1}"
    );
}

#[test]
fn a_castor_is_drawn_as_a_ball_at_its_contact_point() {
    let mut trike = design("differential");
    trike.name = "trike".into();
    trike.wheels.push(WheelSpec::Castor { x: 45.0, y: 20.0 });
    let spheres = |r: RobotView| {
        build(&scene(r), DVec3::ZERO, DVec2::X).by_kind[Kind::Sphere.index()]
            .iter()
            .map(|i| {
                DVec3::new(
                    i.translation[0].into(),
                    i.translation[1].into(),
                    i.translation[2].into(),
                )
            })
            .collect::<Vec<_>>()
    };
    let with = spheres(still(&[trike.into()]));
    let without = spheres(still(&[design("differential").into()]));
    assert_eq!(with.len(), without.len() + 1);
    let ball = DVec3::new(45.0, 20.0, CASTOR_RADIUS);
    assert!(
        with.iter().any(|p| p.distance(ball) < 1e-3),
        "no ball at {ball}: {with:?}"
    );
}

#[test]
fn the_papers_modules_take_the_floors_roller_count_and_a_design_keeps_its_own() {
    let six = Rollers {
        count: 6,
        ..Rollers::default()
    };
    let rollers = |kinds: &[ModuleKind]| {
        let chain = chain(kinds);
        let r = robot_at(
            &chain,
            Twist::ZERO,
            &WheelPhases::new(chain.wheel_count()),
            &six,
        );
        let snap = SceneSnapshot {
            rollers: six,
            ..scene(r)
        };
        build(&snap, DVec3::ZERO, DVec2::X).by_kind[Kind::Roller.index()].len()
    };
    assert_eq!(rollers(&[ModuleType::I.into()]), 2 * 6);
    assert_eq!(rollers(&[design("omni").into()]), 2 * 10);
}

#[test]
fn every_gallery_design_draws_finite_instances() {
    for name in GALLERY {
        let chain = chain(&[design(name).into(), design(name).into()]);
        let twist = Twist::new(40.0, 30.0, 0.2);
        let mut phases = WheelPhases::new(chain.wheel_count());
        phases.advance(&speeds(&chain, twist), &vec![1.0; chain.wheel_count()], 0.7);
        let list = build(
            &scene(robot_at(&chain, twist, &phases, &Rollers::default())),
            DVec3::ZERO,
            DVec2::X,
        );
        for i in list.by_kind.iter().flatten() {
            let all = [i.translation, i.rotation, i.scale, i.color];
            assert!(all.iter().flatten().all(|v| v.is_finite()), "{name}: {i:?}");
        }
        assert!(list.by_kind[Kind::Hub.index()].len() >= chain.wheel_count());
    }
}

/// Each wheel's roller spin rate (rad/s) when `chain` moves with `twist`.
fn roller_rates(chain: &Chain, twist: Twist) -> Vec<f64> {
    omnimod_sim::roller_rates(chain, twist, &speeds(chain, twist), &Rollers::default())
}

#[test]
fn rollers_turn_as_the_kinematics_says_for_omni_and_60_deg_wheels() {
    let v = 100.0;
    let rho = Rollers::default().radius;
    // Driving along an omni wheel's plane leaves its rollers still; across it, they
    // take all of the motion: the omni module's wheels all drive along x.
    let omni = chain(&[design("omni").into()]);
    for r in roller_rates(&omni, Twist::new(v, 0.0, 0.0)) {
        assert!(r.abs() < 1e-9, "{r}");
    }
    for r in roller_rates(&omni, Twist::new(0.0, v, 0.0)) {
        assert!((r.abs() - v / rho).abs() < 1e-9, "{r}");
    }
    // The omni-3 strafing: the wheel at 90 deg, driving along x, does not turn, and its
    // rollers carry the whole strafe; the other two turn and their rollers spin as well.
    let omni3 = chain(&[design("omni-3").into()]);
    let strafe = Twist::new(0.0, v, 0.0);
    let turning = speeds(&omni3, strafe);
    let rates = roller_rates(&omni3, strafe);
    assert!(turning[0].abs() < 1e-9 && (rates[0].abs() - v / rho).abs() < 1e-9);
    assert!(rates[1..].iter().all(|r| r.abs() > 1.0), "{rates:?}");
    // 60 deg rollers: still driving forward; in a strafe they roll across their axles at
    // v / cos 60 deg, twice the strafe.
    let sixty = chain(&[design("mecanum-60").into()]);
    for r in roller_rates(&sixty, Twist::new(v, 0.0, 0.0)) {
        assert!(r.abs() < 1e-9, "{r}");
    }
    for r in roller_rates(&sixty, strafe) {
        assert!((r.abs() - 2.0 * v / rho).abs() < 1e-9, "{r}");
    }
}

#[test]
fn an_omni_modules_rollers_stand_still_driving_forward_and_spin_in_an_omni_3_strafe() {
    let gpu = gpu();
    let (w, h) = (480, 320);
    let camera = Camera {
        yaw: -1.2,
        pitch: 0.45,
        target: DVec3::new(0.0, 0.0, 27.0),
        distance: 420.0,
        ..Camera::default()
    };
    let r = Geometry::default().r;
    let v = 100.0;
    // Half a wheel turn looks the same for the wheel itself (10 rollers, 4 hub sectors):
    // any change comes from the rollers turning about their own axles.
    let half_turn = std::f64::consts::PI * r / v;
    let images = |chain: &Chain, twist: Twist, wheels_turn: bool| {
        let n = chain.wheel_count();
        let speeds = speeds(chain, twist);
        let rates = roller_rates(chain, twist);
        let mut later = WheelPhases::new(n);
        later.advance(
            if wheels_turn { &speeds[..] } else { &[][..] },
            &rates,
            half_turn,
        );
        let start = robot_at(chain, twist, &WheelPhases::new(n), &Rollers::default());
        let end = robot_at(chain, twist, &later, &Rollers::default());
        let (a, _) = render(&gpu, &camera, &scene(start), w, h);
        let (b, _) = render(&gpu, &camera, &scene(end), w, h);
        changed_pixels(&a, &b)
    };
    let forward = images(
        &chain(&[design("omni").into()]),
        Twist::new(v, 0.0, 0.0),
        true,
    );
    assert!(
        forward < 20,
        "driving forward, only the wheel's symmetry should show: {forward} pixels changed"
    );
    // Only the rollers turn here (the wheels are held at their phases).
    let strafe = images(
        &chain(&[design("omni-3").into()]),
        Twist::new(0.0, v, 0.0),
        false,
    );
    assert!(
        strafe > 100,
        "strafing, the omni-3's rollers should have turned: {strafe} pixels changed"
    );
}
