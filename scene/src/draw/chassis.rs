//! A module's chassis as drawn for its design: the largest box about the module's
//! origin, within the design's footprint, that clears every wheel by the paper's 4 mm
//! (the footprint counts the wheels in: the paper's 128 x 176 mm is a 128 x 80 mm
//! chassis between two wheels), and the faces its connectors sit on.

use omnimod_sim::glam::{DVec2, Vec2Swizzles};
use omnimod_sim::{Design, Rollers, WheelSpec};

use super::wheel::{Shape, WheelPlane};
use crate::body;

/// No chassis is drawn thinner than this either way (mm): past it, a wheel may cut in.
const MIN_HALF: f64 = 12.0;

/// The chassis of one module, in its frame (mm).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Chassis {
    /// Half its length (x) and half its width (y), about the origin.
    pub half: DVec2,
    /// The faces the male connector (front) and the female socket (rear) are set in.
    pub front: f64,
    pub rear: f64,
}

impl Chassis {
    /// The chassis of `design`; `paper` says it is one of the paper's modules, whose
    /// wheels carry the floor's roller count.
    pub(crate) fn of(design: &Design, paper: bool, rollers: &Rollers) -> Self {
        let mut half = DVec2::new(design.body.length, design.body.width) / 2.0;
        half = half.max(DVec2::splat(MIN_HALF));
        for wheel in design
            .wheels
            .iter()
            .filter_map(|w| Footprint::of(w, paper, rollers))
        {
            if wheel.clears(half) {
                continue;
            }
            let width = wheel.widest(half.x).min(half.y);
            let length = wheel.swapped().widest(half.y).min(half.x);
            let narrower = (width >= MIN_HALF).then_some(half.x * width);
            let shorter = (length >= MIN_HALF).then_some(length * half.y);
            match (narrower, shorter) {
                (Some(a), Some(b)) if b > a => half.x = length,
                (Some(_), _) => half.y = width,
                (None, Some(_)) => half.x = length,
                // Too close in to clear: the wheel cuts into the chassis.
                (None, None) => {}
            }
        }
        Self {
            half,
            front: design.connectors.front - body::CONNECTOR_INSET,
            rear: design.connectors.rear + body::CONNECTOR_INSET,
        }
    }
}

/// Where a wheel is at the chassis's bottom, on the floor plan, with the gap around
/// it: a rectangle centred at `c` with half sizes `a` along `e` and `b` along `n`.
#[derive(Clone, Copy, Debug)]
struct Footprint {
    c: DVec2,
    e: DVec2,
    n: DVec2,
    a: f64,
    b: f64,
}

impl Footprint {
    /// A driven wheel's; `None` for a castor, or a wheel too small to reach the chassis.
    fn of(w: &WheelSpec, paper: bool, rollers: &Rollers) -> Option<Self> {
        if !w.driven() {
            return None;
        }
        let r = w.radius();
        let above = body::BOTTOM - r;
        if above >= r {
            return None;
        }
        // Half the wheel's chord at the chassis's bottom.
        let chord = if above <= 0.0 {
            r
        } else {
            (r * r - above * above).sqrt()
        };
        let count = if paper { rollers.count } else { w.rollers() };
        let shape = Shape::of(w.kind(), w.gamma(), r, count, rollers);
        let beta = w.beta();
        let plane = WheelPlane::of(DVec2::new(-beta.sin(), beta.cos()));
        Some(Self {
            c: w.position(),
            e: plane.along(),
            n: plane.axle(),
            a: chord + body::WHEEL_GAP,
            b: shape.width / 2.0 + body::WHEEL_GAP,
        })
    }

    /// How far it reaches from its centre along `axis` (a unit vector).
    fn reach(&self, axis: DVec2) -> f64 {
        self.a * self.e.dot(axis).abs() + self.b * self.n.dot(axis).abs()
    }

    /// Whether the box of half sizes `h` about the origin clears it (touching does).
    fn clears(&self, h: DVec2) -> bool {
        let box_reach = |axis: DVec2| h.x * axis.x.abs() + h.y * axis.y.abs();
        self.c.x.abs() >= h.x + self.reach(DVec2::X)
            || self.c.y.abs() >= h.y + self.reach(DVec2::Y)
            || self.c.dot(self.e).abs() >= self.a + box_reach(self.e)
            || self.c.dot(self.n).abs() >= self.b + box_reach(self.n)
    }

    /// The widest half width at which a box of half length `hx` clears it.
    fn widest(&self, hx: f64) -> f64 {
        if self.c.x.abs() >= hx + self.reach(DVec2::X) {
            return f64::INFINITY;
        }
        let mut best = self.c.y.abs() - self.reach(DVec2::Y);
        for (axis, extent) in [(self.e, self.a), (self.n, self.b)] {
            let room = self.c.dot(axis).abs() - extent - hx * axis.x.abs();
            if axis.y.abs() > 1e-12 {
                best = best.max(room / axis.y.abs());
            } else if room >= 0.0 {
                return f64::INFINITY;
            }
        }
        best
    }

    /// The same with x and y swapped, so `widest` answers for the length.
    fn swapped(&self) -> Self {
        Self {
            c: self.c.yx(),
            e: self.e.yx(),
            n: self.n.yx(),
            ..*self
        }
    }
}

#[cfg(test)]
mod tests {
    use omnimod_sim::design::gallery_design;
    use omnimod_sim::{Chain, Geometry, ModuleType};

    use super::*;

    fn design(name: &str) -> Design {
        match gallery_design(name, &Geometry::default()) {
            Some(d) => d,
            None => panic!("no design {name}"),
        }
    }

    fn clears_all(design: &Design, c: &Chassis) -> bool {
        design
            .wheels
            .iter()
            .filter_map(|w| Footprint::of(w, false, &Rollers::default()))
            .all(|f| f.clears(c.half + DVec2::splat(-1e-6)))
    }

    #[test]
    fn the_papers_chassis_is_128_by_80_mm_with_its_faces_at_64_mm() {
        let Ok(chain) = Chain::with_types(&[ModuleType::I]) else {
            panic!("chain");
        };
        let c = Chassis::of(&chain.designs()[0], true, &Rollers::default());
        assert!((c.half.x - body::HALF_LENGTH).abs() < 1e-9, "{c:?}");
        assert!((c.half.y - body::HALF_WIDTH).abs() < 1e-9, "{c:?}");
        assert!((c.front - body::HALF_LENGTH).abs() < 1e-9);
        assert!((c.rear + body::HALF_LENGTH).abs() < 1e-9);
    }

    #[test]
    fn every_gallery_chassis_clears_its_wheels() {
        for name in omnimod_sim::design::GALLERY {
            let d = design(name);
            let c = Chassis::of(&d, false, &Rollers::default());
            assert!(clears_all(&d, &c), "{name}: {c:?}");
            assert!(c.half.min_element() >= MIN_HALF, "{name}: {c:?}");
            assert!(c.half.x <= d.body.length / 2.0 && c.half.y <= d.body.width / 2.0);
        }
    }

    #[test]
    fn a_wider_design_gets_a_wider_chassis() {
        let mut wide = design("I");
        for w in &mut wide.wheels {
            let p = w.position();
            w.set_position(DVec2::new(p.x, p.y.signum() * 110.0));
        }
        wide.body.width = 2.0 * (110.0 + 22.0);
        let c = Chassis::of(&wide, false, &Rollers::default());
        assert!(
            (c.half.y - (110.0 - 22.0 - body::WHEEL_GAP)).abs() < 1e-9,
            "{c:?}"
        );
    }
}
