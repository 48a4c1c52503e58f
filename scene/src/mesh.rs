//! The unit meshes every part of the scene is an instance of. All of them go in
//! one vertex and one index buffer; a draw call per kind draws every instance of it.

use bytemuck::{Pod, Zeroable};
use std::f32::consts::TAU;

#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Vertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    /// Paint: 1 is bare, less is a darker stripe.
    pub shade: f32,
}

/// The kinds of unit mesh. Their order is the order they are drawn in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    /// Cube from -0.5 to 0.5.
    Box,
    /// Radius 1, from z = -0.5 to 0.5.
    Cylinder,
    /// A cylinder with four dark sectors on its faces: a turning wheel shows it turns.
    Hub,
    /// Radius 1.
    Sphere,
    /// A barrel along x from -0.5 to 0.5, radius 1 at its middle, with one dark stripe along it.
    Roller,
    /// Base radius 1 at z = 0, apex at z = 1.
    Cone,
}

impl Kind {
    pub const ALL: [Self; 6] = [
        Self::Box,
        Self::Cylinder,
        Self::Hub,
        Self::Sphere,
        Self::Roller,
        Self::Cone,
    ];
    pub const COUNT: usize = Self::ALL.len();

    pub fn index(self) -> usize {
        self as usize
    }
}

/// Where each kind sits in the shared buffers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Range {
    pub first_index: u32,
    pub index_count: u32,
}

#[derive(Debug, Default)]
pub struct Meshes {
    pub vertices: Vec<Vertex>,
    pub indices: Vec<u32>,
    pub ranges: [Range; Kind::COUNT],
}

impl Meshes {
    pub fn build() -> Self {
        let mut meshes = Self::default();
        for kind in Kind::ALL {
            let mut part = Part::default();
            match kind {
                Kind::Box => cube(&mut part),
                Kind::Cylinder => cylinder(&mut part, 32, false),
                Kind::Hub => cylinder(&mut part, 32, true),
                Kind::Sphere => sphere(&mut part, 24, 12),
                Kind::Roller => roller(&mut part, 16, 8),
                Kind::Cone => cone(&mut part, 24),
            }
            // Indices are stored already offset to the kind's first vertex: WebGL2 has no
            // base-vertex draws, so every draw uses a base vertex of 0.
            let base = len_u32(meshes.vertices.len());
            meshes.ranges[kind.index()] = Range {
                first_index: len_u32(meshes.indices.len()),
                index_count: len_u32(part.indices.len()),
            };
            meshes.vertices.extend(part.vertices);
            meshes.indices.extend(part.indices.iter().map(|i| i + base));
        }
        meshes
    }
}

fn len_u32(n: usize) -> u32 {
    u32::try_from(n).unwrap_or(u32::MAX)
}

#[derive(Default)]
struct Part {
    vertices: Vec<Vertex>,
    indices: Vec<u32>,
}

impl Part {
    fn vertex(&mut self, position: [f32; 3], normal: [f32; 3], shade: f32) -> u32 {
        self.vertices.push(Vertex {
            position,
            normal,
            shade,
        });
        len_u32(self.vertices.len() - 1)
    }

    fn quad(&mut self, a: u32, b: u32, c: u32, d: u32) {
        self.indices.extend([a, b, c, a, c, d]);
    }
}

fn cube(part: &mut Part) {
    // Per face: its normal and two in-plane axes with u x v = n (counter-clockwise from outside).
    let faces: [([f32; 3], [f32; 3], [f32; 3]); 6] = [
        ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
        ([-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]),
        ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]),
        ([0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
        ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
        ([0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]),
    ];
    for (n, u, v) in faces {
        let corner =
            |su: f32, sv: f32| [0, 1, 2].map(|i| 0.5 * n[i] + 0.5 * su * u[i] + 0.5 * sv * v[i]);
        let a = part.vertex(corner(-1.0, -1.0), n, 1.0);
        let b = part.vertex(corner(1.0, -1.0), n, 1.0);
        let c = part.vertex(corner(1.0, 1.0), n, 1.0);
        let d = part.vertex(corner(-1.0, 1.0), n, 1.0);
        part.quad(a, b, c, d);
    }
}

fn cylinder(part: &mut Part, segments: u32, striped: bool) {
    let ring = |i: u32| {
        let a = TAU * i as f32 / segments as f32;
        (a.cos(), a.sin())
    };
    for i in 0..segments {
        let (c0, s0) = ring(i);
        let (c1, s1) = ring(i + 1);
        let a = part.vertex([c0, s0, -0.5], [c0, s0, 0.0], 1.0);
        let b = part.vertex([c1, s1, -0.5], [c1, s1, 0.0], 1.0);
        let c = part.vertex([c1, s1, 0.5], [c1, s1, 0.0], 1.0);
        let d = part.vertex([c0, s0, 0.5], [c0, s0, 0.0], 1.0);
        part.quad(a, b, c, d);
        // Four dark sectors out of sixteen on each face.
        let shade = if striped && (i * 16 / segments).is_multiple_of(4) {
            0.35
        } else {
            1.0
        };
        for (z, nz) in [(0.5, 1.0), (-0.5, -1.0)] {
            let centre = part.vertex([0.0, 0.0, z], [0.0, 0.0, nz], shade);
            let p0 = part.vertex([c0, s0, z], [0.0, 0.0, nz], shade);
            let p1 = part.vertex([c1, s1, z], [0.0, 0.0, nz], shade);
            if nz > 0.0 {
                part.indices.extend([centre, p0, p1]);
            } else {
                part.indices.extend([centre, p1, p0]);
            }
        }
    }
}

fn sphere(part: &mut Part, segments: u32, rings: u32) {
    let mut grid = Vec::new();
    for r in 0..=rings {
        let polar = std::f32::consts::PI * r as f32 / rings as f32;
        for s in 0..=segments {
            let a = TAU * s as f32 / segments as f32;
            let p = [polar.sin() * a.cos(), polar.sin() * a.sin(), polar.cos()];
            // A band around the equator shows a rolling or lifting ball.
            let shade = if (polar - std::f32::consts::FRAC_PI_2).abs() < 0.2 {
                0.7
            } else {
                1.0
            };
            grid.push(part.vertex(p, p, shade));
        }
    }
    let row = segments + 1;
    for r in 0..rings {
        for s in 0..segments {
            let a = grid[(r * row + s) as usize];
            let b = grid[((r + 1) * row + s) as usize];
            let c = grid[((r + 1) * row + s + 1) as usize];
            let d = grid[(r * row + s + 1) as usize];
            part.quad(a, b, c, d);
        }
    }
}

/// Radius along the roller (t from -0.5 to 0.5): a barrel that tapers to 60 % at its ends.
fn roller_radius(t: f32) -> f32 {
    (1.0 - 2.56 * t * t).max(0.0).sqrt()
}

fn roller(part: &mut Part, segments: u32, stations: u32) {
    let mut grid = Vec::new();
    for k in 0..=stations {
        let t = k as f32 / stations as f32 - 0.5;
        let r = roller_radius(t);
        // d r / d t, for the normal of the curved profile.
        let slope = if r > 0.0 { -2.56 * t / r } else { 0.0 };
        for s in 0..=segments {
            let a = TAU * s as f32 / segments as f32;
            let (c, sn) = (a.cos(), a.sin());
            let n = [-slope, c, sn];
            let len = (n[0] * n[0] + 1.0).sqrt();
            let shade = if s < segments / 4 { 0.3 } else { 1.0 };
            grid.push(part.vertex([t, r * c, r * sn], [n[0] / len, c / len, sn / len], shade));
        }
    }
    let row = segments + 1;
    for k in 0..stations {
        for s in 0..segments {
            let a = grid[(k * row + s) as usize];
            let b = grid[(k * row + s + 1) as usize];
            let c = grid[((k + 1) * row + s + 1) as usize];
            let d = grid[((k + 1) * row + s) as usize];
            part.quad(a, b, c, d);
        }
    }
    // End caps.
    for (t, nx) in [(-0.5f32, -1.0f32), (0.5, 1.0)] {
        let r = roller_radius(t);
        let centre = part.vertex([t, 0.0, 0.0], [nx, 0.0, 0.0], 1.0);
        for s in 0..segments {
            let a0 = TAU * s as f32 / segments as f32;
            let a1 = TAU * (s + 1) as f32 / segments as f32;
            let p0 = part.vertex([t, r * a0.cos(), r * a0.sin()], [nx, 0.0, 0.0], 1.0);
            let p1 = part.vertex([t, r * a1.cos(), r * a1.sin()], [nx, 0.0, 0.0], 1.0);
            if nx > 0.0 {
                part.indices.extend([centre, p0, p1]);
            } else {
                part.indices.extend([centre, p1, p0]);
            }
        }
    }
}

fn cone(part: &mut Part, segments: u32) {
    let slant = std::f32::consts::FRAC_1_SQRT_2;
    for i in 0..segments {
        let a0 = TAU * i as f32 / segments as f32;
        let a1 = TAU * (i + 1) as f32 / segments as f32;
        let am = 0.5 * (a0 + a1);
        let apex = part.vertex(
            [0.0, 0.0, 1.0],
            [am.cos() * slant, am.sin() * slant, slant],
            1.0,
        );
        let p0 = part.vertex(
            [a0.cos(), a0.sin(), 0.0],
            [a0.cos() * slant, a0.sin() * slant, slant],
            1.0,
        );
        let p1 = part.vertex(
            [a1.cos(), a1.sin(), 0.0],
            [a1.cos() * slant, a1.sin() * slant, slant],
            1.0,
        );
        part.indices.extend([p0, p1, apex]);
        let centre = part.vertex([0.0, 0.0, 0.0], [0.0, 0.0, -1.0], 1.0);
        let b0 = part.vertex([a0.cos(), a0.sin(), 0.0], [0.0, 0.0, -1.0], 1.0);
        let b1 = part.vertex([a1.cos(), a1.sin(), 0.0], [0.0, 0.0, -1.0], 1.0);
        part.indices.extend([centre, b1, b0]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_kind_has_triangles_inside_its_buffers() {
        let meshes = Meshes::build();
        for kind in Kind::ALL {
            let r = meshes.ranges[kind.index()];
            assert!(
                r.index_count > 0 && r.index_count.is_multiple_of(3),
                "{kind:?}"
            );
            let end = (r.first_index + r.index_count) as usize;
            for &i in &meshes.indices[r.first_index as usize..end] {
                let v = i as usize;
                assert!(v < meshes.vertices.len(), "{kind:?} index out of range");
            }
        }
    }

    #[test]
    fn triangles_face_outwards() {
        // For convex unit meshes centred near the origin, each triangle's winding normal points away from the centre.
        let meshes = Meshes::build();
        for kind in Kind::ALL {
            let r = meshes.ranges[kind.index()];
            let centre = if kind == Kind::Cone {
                [0.0, 0.0, 0.25]
            } else {
                [0.0; 3]
            };
            let tris =
                &meshes.indices[r.first_index as usize..(r.first_index + r.index_count) as usize];
            for t in tris.chunks(3) {
                let p = [t[0], t[1], t[2]].map(|i| meshes.vertices[i as usize].position);
                let e1 = [0, 1, 2].map(|k| p[1][k] - p[0][k]);
                let e2 = [0, 1, 2].map(|k| p[2][k] - p[0][k]);
                let n = [
                    e1[1] * e2[2] - e1[2] * e2[1],
                    e1[2] * e2[0] - e1[0] * e2[2],
                    e1[0] * e2[1] - e1[1] * e2[0],
                ];
                let mid = [0, 1, 2].map(|k| (p[0][k] + p[1][k] + p[2][k]) / 3.0 - centre[k]);
                let d = n[0] * mid[0] + n[1] * mid[1] + n[2] * mid[2];
                assert!(d >= -1e-6, "{kind:?} has an inward triangle");
            }
        }
    }
}
