//! The unit meshes (cylinder, cube, sphere) every part of the scene is an instance of, built once
//! into one vertex and one index buffer.

use bytemuck::{Pod, Zeroable};
use nalgebra::Vector3;

/// One mesh vertex, as the shader's `MeshIn` locations 0 and 1 read it.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct Vertex {
    /// Position in the unit mesh.
    pub pos: [f32; 3],
    /// Outward unit normal.
    pub normal: [f32; 3],
}

/// The meshes, in the order of [`Meshes::ranges`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshKind {
    /// Radius 1, axis z from 0 to 1, capped.
    Cylinder = 0,
    /// The cube −0.5..0.5.
    Cube = 1,
    /// Radius 1 about the origin.
    Sphere = 2,
}

/// Number of [`MeshKind`]s.
pub const MESH_KINDS: usize = 3;

impl MeshKind {
    /// All kinds, in index order.
    pub const ALL: [MeshKind; MESH_KINDS] = [MeshKind::Cylinder, MeshKind::Cube, MeshKind::Sphere];

    /// Centre of the unit mesh (parts are inflated about it).
    pub fn unit_centre(self) -> Vector3<f64> {
        match self {
            MeshKind::Cylinder => Vector3::new(0.0, 0.0, 0.5),
            MeshKind::Cube | MeshKind::Sphere => Vector3::zeros(),
        }
    }
}

/// All unit meshes in one vertex and one index buffer. Indices are absolute (no base vertex:
/// WebGL2 has none).
pub struct Meshes {
    /// The vertices of all meshes.
    pub vertices: Vec<Vertex>,
    /// Triangle list, counter-clockwise seen from outside.
    pub indices: Vec<u32>,
    /// (first index, index count) per [`MeshKind`].
    pub ranges: [(u32, u32); MESH_KINDS],
}

impl Meshes {
    /// Builds the cylinder, cube and sphere.
    pub fn new() -> Self {
        let mut m = Meshes {
            vertices: Vec::new(),
            indices: Vec::new(),
            ranges: [(0, 0); MESH_KINDS],
        };
        let start = m.indices.len() as u32;
        m.cylinder(32);
        m.ranges[0] = (start, m.indices.len() as u32 - start);
        let start = m.indices.len() as u32;
        m.cube();
        m.ranges[1] = (start, m.indices.len() as u32 - start);
        let start = m.indices.len() as u32;
        m.sphere(24, 14);
        m.ranges[2] = (start, m.indices.len() as u32 - start);
        m
    }

    fn vertex(&mut self, pos: [f32; 3], normal: [f32; 3]) -> u32 {
        let i = self.vertices.len() as u32;
        self.vertices.push(Vertex { pos, normal });
        i
    }

    fn cylinder(&mut self, segments: u32) {
        let ring = |i: u32| {
            let a = std::f32::consts::TAU * (i % segments) as f32 / segments as f32;
            (a.cos(), a.sin())
        };
        // Side: smooth normals.
        let base = self.vertices.len() as u32;
        for i in 0..segments {
            let (c, s) = ring(i);
            self.vertex([c, s, 0.0], [c, s, 0.0]);
            self.vertex([c, s, 1.0], [c, s, 0.0]);
        }
        for i in 0..segments {
            let j = (i + 1) % segments;
            let (b0, t0, b1, t1) = (
                base + 2 * i,
                base + 2 * i + 1,
                base + 2 * j,
                base + 2 * j + 1,
            );
            self.indices.extend_from_slice(&[b0, b1, t1, b0, t1, t0]);
        }
        // Caps: flat normals.
        for (z, nz) in [(0.0f32, -1.0f32), (1.0, 1.0)] {
            let centre = self.vertex([0.0, 0.0, z], [0.0, 0.0, nz]);
            let first = centre + 1;
            for i in 0..segments {
                let (c, s) = ring(i);
                self.vertex([c, s, z], [0.0, 0.0, nz]);
            }
            for i in 0..segments {
                let (a, b) = (first + i, first + (i + 1) % segments);
                if nz > 0.0 {
                    self.indices.extend_from_slice(&[centre, a, b]);
                } else {
                    self.indices.extend_from_slice(&[centre, b, a]);
                }
            }
        }
    }

    fn cube(&mut self) {
        // (normal, u, v) with u × v = normal.
        let faces: [([f32; 3], [f32; 3], [f32; 3]); 6] = [
            ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
            ([-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]),
            ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]),
            ([0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
            ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
            ([0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]),
        ];
        for (n, u, v) in faces {
            let corner = |su: f32, sv: f32| {
                [
                    0.5 * (n[0] + su * u[0] + sv * v[0]),
                    0.5 * (n[1] + su * u[1] + sv * v[1]),
                    0.5 * (n[2] + su * u[2] + sv * v[2]),
                ]
            };
            let a = self.vertex(corner(-1.0, -1.0), n);
            let b = self.vertex(corner(1.0, -1.0), n);
            let c = self.vertex(corner(1.0, 1.0), n);
            let d = self.vertex(corner(-1.0, 1.0), n);
            self.indices.extend_from_slice(&[a, b, c, a, c, d]);
        }
    }

    fn sphere(&mut self, slices: u32, stacks: u32) {
        let base = self.vertices.len() as u32;
        for j in 0..=stacks {
            let phi =
                -std::f32::consts::FRAC_PI_2 + std::f32::consts::PI * j as f32 / stacks as f32;
            let (sp, cp) = phi.sin_cos();
            for i in 0..=slices {
                let th = std::f32::consts::TAU * i as f32 / slices as f32;
                let p = [cp * th.cos(), cp * th.sin(), sp];
                self.vertex(p, p);
            }
        }
        let row = slices + 1;
        for j in 0..stacks {
            for i in 0..slices {
                let a = base + j * row + i;
                let (b, c, d) = (a + 1, a + row + 1, a + row);
                if j > 0 {
                    self.indices.extend_from_slice(&[a, b, c]);
                }
                if j + 1 < stacks {
                    self.indices.extend_from_slice(&[a, c, d]);
                }
            }
        }
    }

    /// Axis-aligned bounds (min, max) of one mesh's referenced vertices.
    pub fn bounds(&self, kind: MeshKind) -> ([f32; 3], [f32; 3]) {
        let (first, count) = self.ranges[kind as usize];
        let mut lo = [f32::INFINITY; 3];
        let mut hi = [f32::NEG_INFINITY; 3];
        for &i in &self.indices[first as usize..(first + count) as usize] {
            let v = &self.vertices[i as usize].pos;
            for k in 0..3 {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        (lo, hi)
    }
}

impl Default for Meshes {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri_normals_agree(m: &Meshes, kind: MeshKind) {
        let (first, count) = m.ranges[kind as usize];
        assert!(count > 0 && count % 3 == 0);
        let idx = &m.indices[first as usize..(first + count) as usize];
        for t in idx.chunks(3) {
            let v = |i: u32| {
                let v = &m.vertices[i as usize];
                (Vector3::from(v.pos), Vector3::from(v.normal))
            };
            let (a, na) = v(t[0]);
            let (b, nb) = v(t[1]);
            let (c, nc) = v(t[2]);
            let face = (b - a).cross(&(c - a));
            assert!(face.norm() > 1e-7, "{kind:?}: degenerate triangle {t:?}");
            // Counter-clockwise seen from outside: the face normal agrees with the vertex normals.
            assert!(
                face.dot(&(na + nb + nc)) > 0.0,
                "{kind:?}: triangle {t:?} is wound inwards"
            );
        }
    }

    #[test]
    fn meshes_have_unit_bounds_and_outward_winding() {
        let m = Meshes::new();
        let (lo, hi) = m.bounds(MeshKind::Cylinder);
        assert_eq!(
            (lo, hi),
            ([-1.0, -1.0, 0.0], [1.0, 1.0, 1.0]),
            "{lo:?} {hi:?}"
        );
        let (lo, hi) = m.bounds(MeshKind::Cube);
        assert_eq!((lo, hi), ([-0.5; 3], [0.5; 3]));
        let (lo, hi) = m.bounds(MeshKind::Sphere);
        for k in 0..3 {
            assert!(
                (lo[k] + 1.0).abs() < 1e-5 && (hi[k] - 1.0).abs() < 1e-5,
                "{lo:?} {hi:?}"
            );
        }
        for kind in MeshKind::ALL {
            tri_normals_agree(&m, kind);
        }
        assert!(m.indices.iter().all(|&i| (i as usize) < m.vertices.len()));
    }
}
