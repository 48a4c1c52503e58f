//! The one boundary between the floor's units and types and rapier's: the floor works
//! in mm, kg, s with glam 0.34; rapier is built in SI (metres) for conditioning, with
//! the glam 0.33 types its maths crate (glamx) brings.

use glam::DVec3;
use rapier3d_f64::math::{Mat3, Pose3, Rotation, Vector};

/// Metres per millimetre.
pub(super) const M: f64 = 1e-3;
/// Newton metres per kg mm^2/s^2, the floor's unit of torque.
pub(super) const NM_PER_FLOOR: f64 = 1e-6;
/// kg m^2 per kg mm^2.
pub(super) const KG_M2: f64 = 1e-6;

/// A floor point or displacement (mm) in rapier's metres.
pub(super) fn metres(v: DVec3) -> Vector {
    Vector::new(v.x * M, v.y * M, v.z * M)
}

/// A rapier vector (metres, or m/s) in the floor's mm (or mm/s).
pub(super) fn mm(v: Vector) -> DVec3 {
    DVec3::new(v.x / M, v.y / M, v.z / M)
}

/// A unit direction or angular velocity: no scale, only the type.
pub(super) fn dir(v: DVec3) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

/// See [`dir`]: the other way.
pub(super) fn floor_dir(v: Vector) -> DVec3 {
    DVec3::new(v.x, v.y, v.z)
}

/// The rotation by `angle` (rad) about the world's z axis.
pub(super) fn yaw(angle: f64) -> Rotation {
    Rotation::from_rotation_z(angle)
}

/// The rotation whose frame has axes `x` and `y` (orthonormal, floor types) and their
/// cross product as z.
pub(super) fn frame(x: DVec3, y: DVec3) -> Rotation {
    let z = x.cross(y);
    Rotation::from_mat3(&Mat3::from_cols(dir(x), dir(y), dir(z))).normalize()
}

/// A rapier pose from a floor point (mm) and a rotation.
pub(super) fn pose(p: DVec3, rotation: Rotation) -> Pose3 {
    Pose3::from_parts(metres(p), rotation)
}
