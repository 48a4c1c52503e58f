//! Walls: solid grey boxes standing on the floor, lower than a module's chassis top so
//! a robot pressed against one stays in view from the usual camera.

use omnimod_sim::Wall;
use omnimod_sim::glam::{DQuat, DVec3};

use super::Builder;
use crate::mesh::Kind;
use crate::paint::colors;

/// How tall a wall is drawn (mm); the model's walls have no height.
pub const HEIGHT: f64 = 40.0;

pub(super) fn draw(b: &mut Builder<'_>, wall: &Wall) {
    b.push(
        Kind::Box,
        wall.centre.extend(HEIGHT / 2.0),
        DQuat::from_rotation_z(wall.theta),
        DVec3::new(wall.length, wall.width, HEIGHT),
        colors::wall(),
    );
}
