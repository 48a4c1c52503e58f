//! The built-in designs: the paper's two modules and the ones a student compares
//! them with.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};

use super::{Body, Connectors, DEFAULT_ROLLERS, Design, WheelSpec};
use crate::geometry::Geometry;
use crate::module::ModuleType;

/// The paper's body half length, axle to face (64 mm at the 132 mm pitch), as a share of the pitch.
pub(crate) const BODY_LENGTH_RATIO: f64 = 64.0 / 132.0;
/// Half a wheel's width with its side plates (mm): 176 mm across at the 66 mm half-track.
pub(crate) const WHEEL_HALF_WIDTH: f64 = 22.0;

/// The gallery's names, in the order the palette shows them. `I` and `II` are the
/// paper's (sized by the floor's geometry); the others keep the paper's default sizes.
pub const GALLERY: [&str; 8] = [
    "I",
    "II",
    "omni",
    "omni-x",
    "mecanum-30",
    "mecanum-60",
    "differential",
    "omni-3",
];

/// Module I or II at geometry `g`: two Mecanum wheels on one axle, the left at
/// `beta = -90` deg, the right at `+90` deg.
pub(crate) fn paper(ty: ModuleType, g: &Geometry) -> Design {
    let (gl, gr) = ty.roller_angles();
    two_wheels(ty.name(), g, [(-FRAC_PI_2, gl), (FRAC_PI_2, gr)])
}

/// A module laid out as the paper's, with its own (beta, gamma) on the left and right.
fn two_wheels(name: &str, g: &Geometry, angles: [(f64, f64); 2]) -> Design {
    let wheel = |y: f64, (beta, gamma): (f64, f64)| WheelSpec::Swedish {
        x: 0.0,
        y,
        beta,
        gamma,
        radius: g.r,
        rollers: DEFAULT_ROLLERS,
    };
    Design {
        name: name.to_owned(),
        wheels: vec![wheel(g.w, angles[0]), wheel(-g.w, angles[1])],
        body: paper_body(g),
        connectors: Connectors {
            front: g.p / 2.0,
            rear: -g.p / 2.0,
        },
    }
}

/// The paper's body at geometry `g`.
fn paper_body(g: &Geometry) -> Body {
    Body {
        length: 2.0 * g.p * BODY_LENGTH_RATIO,
        width: 2.0 * (g.w + WHEEL_HALF_WIDTH),
        mass: Body::default().mass,
    }
}

/// The built-in design called `name`, the paper's at geometry `g`.
#[must_use]
pub fn gallery_design(name: &str, g: &Geometry) -> Option<Design> {
    let (q, h) = (FRAC_PI_4, FRAC_PI_2);
    let deg = f64::to_radians;
    Some(match name {
        "I" => paper(ModuleType::I, g),
        "II" => paper(ModuleType::II, g),
        // Omni wheels on the paper's axle: all four of a pair drive along x.
        "omni" => two_wheels(name, g, [(-h, 0.0), (h, 0.0)]),
        // Omni wheels turned 45 deg on the axle, as an X-drive's.
        "omni-x" => two_wheels(name, g, [(-q, 0.0), (q, 0.0)]),
        "mecanum-30" => two_wheels(name, g, [(-h, -deg(30.0)), (h, deg(30.0))]),
        "mecanum-60" => two_wheels(name, g, [(-h, -deg(60.0)), (h, deg(60.0))]),
        "differential" => {
            let mut d = two_wheels(name, g, [(-h, 0.0), (h, 0.0)]);
            d.wheels = [(g.w, -h), (-g.w, h)]
                .map(|(y, beta)| WheelSpec::Fixed {
                    x: 0.0,
                    y,
                    beta,
                    radius: g.r,
                })
                .to_vec();
            d
        }
        // Three omni wheels 120 deg apart, each driving along its tangent: holonomic alone.
        "omni-3" => {
            let mut d = two_wheels(name, g, [(0.0, 0.0), (0.0, 0.0)]);
            d.wheels = [90.0_f64, 210.0, 330.0]
                .map(|a| {
                    let a = deg(a);
                    WheelSpec::Swedish {
                        x: g.w * a.cos(),
                        y: g.w * a.sin(),
                        beta: a,
                        gamma: 0.0,
                        radius: g.r,
                        rollers: DEFAULT_ROLLERS,
                    }
                })
                .to_vec();
            let half = g.w + WHEEL_HALF_WIDTH;
            d.body.length = 2.0 * half;
            // As the paper's, the connectors reach 2 mm past the body's faces.
            d.connectors = Connectors {
                front: half + 2.0,
                rear: -half - 2.0,
            };
            d
        }
        _ => return None,
    })
}

/// Every built-in design at geometry `g`, in [`GALLERY`]'s order.
#[must_use]
pub fn gallery(g: &Geometry) -> Vec<Design> {
    GALLERY
        .iter()
        .filter_map(|n| gallery_design(n, g))
        .collect()
}
