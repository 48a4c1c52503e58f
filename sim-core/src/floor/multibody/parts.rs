//! The parts of one module the paper does not weigh, with stated masses, and how a
//! module's mass is shared among them so that the whole weighs what the module does
//! and its centre of mass sits where the caster's share of the weight puts it.

use glam::{DVec2, DVec3};

use crate::design::Design;
use crate::floor::params::ContactParams;
use crate::latch::Latch;

/// A Mecanum wheel's hub with its side plates (kg): a 55 mm wheel.
const HUB_MASS: f64 = 0.04;
/// One roller (kg): a 12 mm rubber barrel on its steel pin. A lighter roller (on an
/// impulse joint, under a chassis 60 times its weight) needs more solver iterations to
/// carry its share of the load without sinking.
const ROLLER_MASS: f64 = 0.006;
/// A fixed wheel's tyre and hub (kg).
const TYRE_MASS: f64 = 0.04;
/// The latch arm (kg).
pub(super) const ARM_MASS: f64 = 0.008;
/// A caster ball, the latch's or a design's castor (kg): an 11 mm steel ball in its cup.
pub(super) const BALL_MASS: f64 = 0.01;
/// The most of a module's mass its moving parts may take: a design light for its wheels
/// keeps a chassis that weighs something.
const PARTS_SHARE: f64 = 0.5;
/// Height of the chassis box (mm) and its clearance over the floor (mm).
pub(super) const CHASSIS_HEIGHT: f64 = 40.0;
/// See [`CHASSIS_HEIGHT`].
pub(super) const CHASSIS_CLEARANCE: f64 = 5.0;

/// The masses of one module's parts (kg) and where its chassis's centre of mass is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Masses {
    pub(super) hub: f64,
    pub(super) roller: f64,
    pub(super) tyre: f64,
    pub(super) arm: f64,
    pub(super) ball: f64,
    pub(super) chassis: f64,
    /// The chassis's centre of mass in the module frame (mm, z above the floor).
    pub(super) chassis_com: DVec3,
    /// The whole module's centre of mass along x (mm): where the caster's share puts it.
    pub(super) com_x: f64,
}

/// Rollers on a wheel: the physics panel's count for the paper's modules, a design's own
/// for the others.
pub(super) fn roller_count(paper: bool, design_rollers: u32, panel: u32) -> u32 {
    if paper { panel } else { design_rollers }
}

/// Shares `mass` (kg) among the chassis and the parts of `design`, `rollers` on each
/// Swedish wheel. The module's centre of mass sits on its centre line at the x where the
/// floor carries the contact model's share of the weight on the latch's caster at rest
/// (`caster_load`), so both models start from one static balance; the multibody model
/// then moves the load as the module tilts, brakes or lifts its caster.
pub(super) fn masses(
    design: &Design,
    mass: f64,
    rollers: impl Fn(u32) -> u32,
    c: &ContactParams,
    latch: &Latch,
) -> Masses {
    let caster_x = latch.caster_x(0.0);
    let com_x = c.caster_load * caster_x;
    // (mass, x) of every part but the chassis, at unit part masses.
    let mut parts: Vec<(f64, f64)> = Vec::new();
    for w in &design.wheels {
        let x = w.position().x;
        match w {
            crate::design::WheelSpec::Swedish { rollers: n, .. } => {
                parts.push((HUB_MASS + ROLLER_MASS * f64::from(rollers(*n)), x));
            }
            crate::design::WheelSpec::Fixed { .. } => parts.push((TYRE_MASS, x)),
            crate::design::WheelSpec::Castor { .. } => parts.push((BALL_MASS, x)),
        }
    }
    parts.push((ARM_MASS, latch.pivot_x));
    parts.push((BALL_MASS, caster_x));
    let total: f64 = parts.iter().map(|p| p.0).sum();
    let scale = (PARTS_SHARE * mass / total.max(f64::MIN_POSITIVE)).min(1.0);
    let chassis = mass - scale * total;
    let moment: f64 = parts.iter().map(|(m, x)| scale * m * x).sum();
    let chassis_x = (mass * com_x - moment) / chassis;
    Masses {
        hub: scale * HUB_MASS,
        roller: scale * ROLLER_MASS,
        tyre: scale * TYRE_MASS,
        arm: scale * ARM_MASS,
        ball: scale * BALL_MASS,
        chassis,
        chassis_com: DVec2::new(chassis_x, 0.0).extend(CHASSIS_CLEARANCE + CHASSIS_HEIGHT / 2.0),
        com_x,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Geometry;
    use crate::module::ModuleType;

    #[test]
    fn the_parts_weigh_the_module_and_balance_at_the_casters_share() {
        let g = Geometry::default();
        let design = crate::design::ModuleKind::Paper(ModuleType::I).design(&g);
        let (c, latch) = (ContactParams::default(), Latch::default());
        let m = masses(&design, 0.625, |_| 10, &c, &latch);
        let parts = 2.0 * (m.hub + 10.0 * m.roller) + m.arm + m.ball;
        assert!((m.chassis + parts - 0.625).abs() < 1e-12);
        let moment =
            m.chassis * m.chassis_com.x + m.arm * latch.pivot_x + m.ball * latch.caster_x(0.0);
        assert!((moment / 0.625 - c.caster_load * latch.caster_x(0.0)).abs() < 1e-9);
        // The caster is about 42 mm behind the axle: a 20 % share puts the centre 8.4 mm behind.
        assert!((m.com_x + 8.38).abs() < 0.05, "{}", m.com_x);
    }

    #[test]
    fn a_light_design_keeps_a_chassis_of_half_its_mass() {
        let g = Geometry::default();
        let design = crate::design::ModuleKind::Paper(ModuleType::II).design(&g);
        let m = masses(
            &design,
            0.05,
            |_| 16,
            &ContactParams::default(),
            &Latch::default(),
        );
        assert!((m.chassis - 0.025).abs() < 1e-12, "{}", m.chassis);
    }
}
