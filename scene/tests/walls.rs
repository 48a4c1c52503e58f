//! Walls are drawn as grey boxes that stand out from the floor in the usual and the
//! high-contrast theme, and nowhere else.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

mod support;

use omnimod_scene::offscreen::render_image;
use omnimod_scene::{Camera, Projection, SceneRenderer, SceneSnapshot, SceneTheme};
use omnimod_sim::Wall;
use omnimod_sim::glam::DVec2;
use support::gpu;
use support::pixels::{contrast, luminance};

const W: u32 = 480;
const H: u32 = 360;

fn camera() -> Camera {
    Camera {
        projection: Projection::Top,
        target: DVec2::new(200.0, 100.0).extend(0.0),
        distance: 600.0,
        ..Camera::default()
    }
}

/// Where the point `p` (world mm) at height `z` lands in the image.
fn pixel(camera: &Camera, p: DVec2, z: f64) -> (u32, u32) {
    let view = camera.view(W as f32 / H as f32);
    let clip = view.view_proj * (p.extend(z) - view.origin).as_vec3().extend(1.0);
    let ndc = clip.truncate() / clip.w;
    let x = ((f64::from(ndc.x) + 1.0) / 2.0 * f64::from(W)).round();
    let y = ((1.0 - f64::from(ndc.y)) / 2.0 * f64::from(H)).round();
    assert!((0.0..f64::from(W)).contains(&x) && (0.0..f64::from(H)).contains(&y));
    (x as u32, y as u32)
}

#[test]
fn a_wall_on_the_floor_was_not_drawn() {
    let gpu = gpu();
    let wall = Wall {
        centre: DVec2::new(200.0, 100.0),
        theta: 0.4,
        length: 300.0,
        width: 30.0,
    };
    let with = SceneSnapshot {
        walls: vec![wall],
        ..SceneSnapshot::default()
    };
    let along = DVec2::from_angle(wall.theta);
    let across = along.perp();
    for (name, theme) in [
        ("usual", SceneTheme::default()),
        ("high-contrast", SceneTheme::high_contrast()),
    ] {
        let draw = |snapshot: &SceneSnapshot| {
            let mut renderer = SceneRenderer::new(&gpu.device, &gpu.adapter);
            renderer.set_theme(theme);
            render_image(&gpu, &mut renderer, &camera(), snapshot, W, H)
                .expect("render")
                .0
        };
        let (drawn, bare) = (draw(&with), draw(&SceneSnapshot::default()));
        // Along the wall's top, from one end to the other, it stands out from the floor.
        for s in [-130.0, -60.0, 0.0, 60.0, 130.0] {
            let (x, y) = pixel(&camera(), wall.centre + along * s, 40.0);
            let (on, floor) = (drawn.get_pixel(x, y), bare.get_pixel(x, y));
            let c = contrast(luminance(on), luminance(floor));
            assert!(
                c > 2.0,
                "{name}: the wall {s} mm along is {on:?} on a floor of {floor:?} ({c:.1}:1)"
            );
        }
        // Beside it, and past its ends, the floor is untouched.
        for p in [
            wall.centre + across * 60.0,
            wall.centre - across * 60.0,
            wall.centre + along * 190.0,
            wall.centre - along * 190.0,
        ] {
            let (x, y) = pixel(&camera(), p, 0.0);
            assert_eq!(
                drawn.get_pixel(x, y),
                bare.get_pixel(x, y),
                "{name}: at {p}"
            );
        }
    }
}
