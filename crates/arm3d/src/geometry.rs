//! CPU-side geometry: unit meshes (cylinder, box, sphere), the arm's parts placed by the core's
//! forward kinematics, the floor grid and decimated end-effector trails. Nothing here touches the
//! GPU, so all of it is unit-tested.

use nalgebra::{Matrix4, Vector3};
use smclab_core::kinematics::{self, SHOULDER_HEIGHT};

/// Floats per mesh vertex: position xyz, normal xyz.
pub const VERTEX_FLOATS: usize = 6;
/// Floats per mesh instance: model matrix (4 columns), normal matrix (3 columns padded to
/// vec4), colour (sRGB, unmultiplied alpha).
pub const INSTANCE_FLOATS: usize = 32;
/// Floats per line-segment instance: p0 xyz + width (physical px), p1 xyz + pad, colour.
pub const SEGMENT_FLOATS: usize = 12;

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

    fn unit_centre(self) -> Vector3<f64> {
        match self {
            MeshKind::Cylinder => Vector3::new(0.0, 0.0, 0.5),
            MeshKind::Cube | MeshKind::Sphere => Vector3::zeros(),
        }
    }
}

/// All unit meshes in one vertex and one index buffer. Indices are absolute (no base vertex:
/// WebGL2 has none).
pub struct Meshes {
    /// Interleaved [`VERTEX_FLOATS`] per vertex.
    pub vertices: Vec<f32>,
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

    fn vertex(&mut self, p: [f32; 3], n: [f32; 3]) -> u32 {
        let i = (self.vertices.len() / VERTEX_FLOATS) as u32;
        self.vertices
            .extend_from_slice(&[p[0], p[1], p[2], n[0], n[1], n[2]]);
        i
    }

    fn cylinder(&mut self, segments: u32) {
        let ring = |i: u32| {
            let a = std::f32::consts::TAU * (i % segments) as f32 / segments as f32;
            (a.cos(), a.sin())
        };
        // Side: smooth normals.
        let base = (self.vertices.len() / VERTEX_FLOATS) as u32;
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
        let base = (self.vertices.len() / VERTEX_FLOATS) as u32;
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
            let v = &self.vertices[i as usize * VERTEX_FLOATS..][..3];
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

/// Instance data of one frame, bucketed by mesh kind so that each bucket is one instanced draw.
#[derive(Default, Clone)]
pub struct Buckets {
    /// [`INSTANCE_FLOATS`] per instance, one vector per [`MeshKind`].
    pub mesh: [Vec<f32>; MESH_KINDS],
}

impl Buckets {
    /// Empties the buckets, keeping their capacity.
    pub fn clear(&mut self) {
        for b in &mut self.mesh {
            b.clear();
        }
    }

    /// Number of instances of one kind.
    pub fn count(&self, kind: MeshKind) -> usize {
        self.mesh[kind as usize].len() / INSTANCE_FLOATS
    }

    /// Adds one instance with a world transform `model` (unit mesh → world). Returns false
    /// (and adds nothing) if the transform is singular or not finite.
    pub fn push(&mut self, kind: MeshKind, model: &Matrix4<f64>, color: [f32; 4]) -> bool {
        if !model.iter().all(|x| x.is_finite()) {
            return false;
        }
        let lin = model.fixed_view::<3, 3>(0, 0).into_owned();
        let Some(inv) = lin.try_inverse() else {
            return false;
        };
        let nm = inv.transpose();
        let out = &mut self.mesh[kind as usize];
        for c in 0..4 {
            for r in 0..4 {
                out.push(model[(r, c)] as f32);
            }
        }
        for c in 0..3 {
            for r in 0..3 {
                out.push(nm[(r, c)] as f32);
            }
            out.push(0.0);
        }
        out.extend_from_slice(&color);
        true
    }
}

/// Cross-section and joint dimensions of the drawn arm (m). Lengths come from the DH table.
pub mod dims {
    /// Pedestal column radius and top height.
    pub const PEDESTAL_RADIUS: f64 = 0.10;
    /// Base plate radius and thickness.
    pub const BASE_RADIUS: f64 = 0.22;
    /// Base plate thickness.
    pub const BASE_THICKNESS: f64 = 0.03;
    /// Rotating trunk (joint 1) radius and half-height about the shoulder.
    pub const TRUNK_RADIUS: f64 = 0.095;
    /// Half-height of the trunk.
    pub const TRUNK_HALF: f64 = 0.11;
    /// Shoulder drum (joint 2 axis) radius.
    pub const SHOULDER_RADIUS: f64 = 0.085;
    /// Upper-arm box height (in the arm's plane) and thickness (along the joint axes).
    pub const UPPER_HEIGHT: f64 = 0.11;
    /// Upper-arm thickness.
    pub const UPPER_THICK: f64 = 0.07;
    /// Elbow (joint 3 axis) radius.
    pub const ELBOW_RADIUS: f64 = 0.058;
    /// Forearm radius.
    pub const FOREARM_RADIUS: f64 = 0.042;
    /// Wrist ball radius.
    pub const WRIST_RADIUS: f64 = 0.05;
    /// Tool flange radius.
    pub const FLANGE_RADIUS: f64 = 0.035;
}

/// Top of the pedestal (m): the rotating trunk starts here.
pub const PEDESTAL_TOP: f64 = SHOULDER_HEIGHT - dims::TRUNK_HALF;

fn translation(x: f64, y: f64, z: f64) -> Matrix4<f64> {
    Matrix4::new_translation(&Vector3::new(x, y, z))
}
fn scaling(x: f64, y: f64, z: f64) -> Matrix4<f64> {
    Matrix4::new_nonuniform_scaling(&Vector3::new(x, y, z))
}
/// Unit cylinder → cylinder of radius r along the local z axis from z0 to z1.
fn cyl_z(z0: f64, z1: f64, r: f64) -> Matrix4<f64> {
    translation(0.0, 0.0, z0) * scaling(r, r, z1 - z0)
}
/// Unit cylinder → cylinder of radius r along the world segment p0 → p1.
fn cyl_between(p0: Vector3<f64>, p1: Vector3<f64>, r: f64) -> Matrix4<f64> {
    let d = p1 - p0;
    let len = d.norm();
    let z = if len > 0.0 { d / len } else { Vector3::z() };
    let helper = if z.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let x = helper.cross(&z).normalize();
    let y = z.cross(&x);
    let mut m = Matrix4::identity();
    m.fixed_view_mut::<3, 1>(0, 0).copy_from(&(x * r));
    m.fixed_view_mut::<3, 1>(0, 1).copy_from(&(y * r));
    m.fixed_view_mut::<3, 1>(0, 2).copy_from(&(z * len));
    m.fixed_view_mut::<3, 1>(0, 3).copy_from(&p0);
    m
}
fn pos(m: &Matrix4<f64>) -> Vector3<f64> {
    Vector3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)])
}

fn scaled(c: [f32; 4], k: f32) -> [f32; 4] {
    [c[0] * k, c[1] * k, c[2] * k, c[3]]
}

/// One drawn part: mesh, transform relative to a link frame (or world), colour factor.
struct Part {
    kind: MeshKind,
    model: Matrix4<f64>,
    shade: f32,
}

/// Adds the instances of one arm (trunk, shoulder, upper arm, elbow, forearm, wrist, flange; not
/// the shared pedestal) at joint angles `q`. Each part is scaled about its own centre by
/// `inflate` (1 = true size; slightly different values per arm keep coincident arms from
/// z-fighting, and a ghost a little larger shows as a skin). Returns false and adds nothing if
/// any angle is not finite.
pub fn push_arm(out: &mut Buckets, q: &[f64; 3], color: [f32; 4], inflate: f64) -> bool {
    if !q.iter().all(|x| x.is_finite()) || !inflate.is_finite() {
        return false;
    }
    use dims::*;
    let f = kinematics::link_frames(q);
    let (d2, d3) = (kinematics::DH_D[1], kinematics::DH_D[2]);
    let a2 = kinematics::DH_A[2];
    let joint = 0.72;
    let parts = [
        // Trunk: rotates with joint 1 about the vertical axis through the shoulder.
        Part {
            kind: MeshKind::Cylinder,
            model: f[1] * cyl_z(-TRUNK_HALF, TRUNK_HALF * 0.8, TRUNK_RADIUS),
            shade: joint,
        },
        // Shoulder drum on the joint-2 axis (frame 2's z), from the trunk axis out to the upper arm.
        Part {
            kind: MeshKind::Cylinder,
            model: f[2] * cyl_z(-d2, -UPPER_THICK * 0.4, SHOULDER_RADIUS),
            shade: joint,
        },
        // Upper arm: from joint 2 to joint 3 along frame 2's x axis (a2), in the plane z2 = 0.
        Part {
            kind: MeshKind::Cube,
            model: f[2] * translation(0.5 * a2, 0.0, 0.0) * scaling(a2, UPPER_HEIGHT, UPPER_THICK),
            shade: 1.0,
        },
        Part {
            kind: MeshKind::Cylinder,
            model: f[2] * cyl_z(-0.5 * UPPER_THICK, 0.5 * UPPER_THICK, 0.5 * UPPER_HEIGHT),
            shade: 1.0,
        },
        Part {
            kind: MeshKind::Cylinder,
            model: f[2]
                * translation(a2, 0.0, 0.0)
                * cyl_z(-0.5 * UPPER_THICK, 0.5 * UPPER_THICK, 0.5 * UPPER_HEIGHT),
            shade: 1.0,
        },
        // Elbow on the joint-3 axis: from the forearm's plane (z3 = 0) into the upper arm (z3 = −d3).
        Part {
            kind: MeshKind::Cylinder,
            model: f[3] * cyl_z(-0.8 * FOREARM_RADIUS, -d3, ELBOW_RADIUS),
            shade: joint,
        },
        // Forearm: joint 3 to the wrist centre.
        Part {
            kind: MeshKind::Cylinder,
            model: cyl_between(pos(&f[3]), pos(&f[4]), FOREARM_RADIUS),
            shade: 1.0,
        },
        // Wrist ball and the short stub to the tool flange.
        Part {
            kind: MeshKind::Sphere,
            model: f[4] * scaling(WRIST_RADIUS, WRIST_RADIUS, WRIST_RADIUS),
            shade: joint,
        },
        Part {
            kind: MeshKind::Cylinder,
            model: f[4] * cyl_z(0.0, kinematics::WRIST_TO_FLANGE, 0.7 * FLANGE_RADIUS),
            shade: 1.0,
        },
        Part {
            kind: MeshKind::Cylinder,
            model: f[5] * cyl_z(-0.008, 0.004, FLANGE_RADIUS),
            shade: 0.5,
        },
    ];
    for p in &parts {
        let c = p.kind.unit_centre();
        let local_centre = p.model.transform_point(&nalgebra::Point3::from(c)).coords;
        let model = if inflate == 1.0 {
            p.model
        } else {
            translation(local_centre.x, local_centre.y, local_centre.z)
                * Matrix4::new_scaling(inflate)
                * translation(-local_centre.x, -local_centre.y, -local_centre.z)
                * p.model
        };
        out.push(p.kind, &model, scaled(color, p.shade));
    }
    true
}

/// Adds the fixed pedestal (base plate and column up to [`PEDESTAL_TOP`]).
pub fn push_pedestal(out: &mut Buckets, color: [f32; 4]) {
    use dims::*;
    out.push(
        MeshKind::Cylinder,
        &cyl_z(0.0, BASE_THICKNESS, BASE_RADIUS),
        scaled(color, 0.85),
    );
    out.push(
        MeshKind::Cylinder,
        &cyl_z(0.0, PEDESTAL_TOP, PEDESTAL_RADIUS),
        color,
    );
}

/// Half-size of the floor and its grid (m).
pub const FLOOR_HALF: f32 = 1.2;

/// Adds the floor slab (top face at z = 0).
pub fn push_floor(out: &mut Buckets, color: [f32; 4]) {
    let s = 2.0 * FLOOR_HALF as f64;
    out.push(
        MeshKind::Cube,
        &(translation(0.0, 0.0, -0.01) * scaling(s, s, 0.02)),
        color,
    );
}

/// Appends one line segment (world points, width in physical pixels).
pub fn push_segment(
    out: &mut Vec<f32>,
    p0: [f32; 3],
    p1: [f32; 3],
    width_px: f32,
    color: [f32; 4],
) {
    out.extend_from_slice(&[p0[0], p0[1], p0[2], width_px, p1[0], p1[1], p1[2], 0.0]);
    out.extend_from_slice(&color);
}

/// Appends the floor grid: lines every 0.1 m, stronger every 0.5 m, and short x (red) and y
/// (green) axes at the origin. `px` is the width of a thin line in physical pixels.
pub fn push_grid(out: &mut Vec<f32>, minor: [f32; 4], major: [f32; 4], px: f32) {
    let h = FLOOR_HALF;
    let z = 0.002;
    let n = (h / 0.1).round() as i32;
    for i in -n..=n {
        let t = i as f32 * 0.1;
        let (c, w) = if i % 5 == 0 {
            (major, 1.6 * px)
        } else {
            (minor, px)
        };
        push_segment(out, [t, -h, z], [t, h, z], w, c);
        push_segment(out, [-h, t, z], [h, t, z], w, c);
    }
    let z = 0.004;
    push_segment(
        out,
        [0.0, 0.0, z],
        [0.3, 0.0, z],
        2.5 * px,
        [0.85, 0.2, 0.2, 1.0],
    );
    push_segment(
        out,
        [0.0, 0.0, z],
        [0.0, 0.3, z],
        2.5 * px,
        [0.2, 0.7, 0.25, 1.0],
    );
}

/// Shortest step kept between trail points (m).
pub const TRAIL_MIN_STEP: f32 = 0.0015;
/// Most segments drawn per trail; longer paths are decimated with a larger step.
pub const TRAIL_MAX_SEGMENTS: usize = 3000;

fn finite3(p: &[f32; 3]) -> bool {
    p.iter().all(|x| x.is_finite())
}
fn dist(a: &[f32; 3], b: &[f32; 3]) -> f32 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// Appends a polyline as segments, decimated: a point closer than the step to the last kept one
/// is skipped (the step grows so that at most `max_segments` are emitted), the last point is
/// always joined, and a non-finite point breaks the line. Returns the number of segments added.
pub fn push_trail(
    out: &mut Vec<f32>,
    points: &[[f32; 3]],
    min_step: f32,
    max_segments: usize,
    width_px: f32,
    color: [f32; 4],
) -> usize {
    let mut length = 0.0f32;
    let mut prev: Option<&[f32; 3]> = None;
    for p in points {
        if finite3(p) {
            if let Some(a) = prev {
                length += dist(a, p);
            }
            prev = Some(p);
        } else {
            prev = None;
        }
    }
    let max_segments = max_segments.max(1);
    // Margin for the forced joins at breaks and at the end.
    let step = min_step
        .max(length / (max_segments as f32 * 0.9))
        .max(f32::MIN_POSITIVE);
    let mut added = 0usize;
    let mut last: Option<[f32; 3]> = None;
    let mut pending: Option<[f32; 3]> = None;
    for p in points {
        if !finite3(p) {
            if let (Some(a), Some(b)) = (last, pending) {
                if added < max_segments {
                    push_segment(out, a, b, width_px, color);
                    added += 1;
                }
            }
            last = None;
            pending = None;
            continue;
        }
        match last {
            None => last = Some(*p),
            Some(a) => {
                if dist(&a, p) >= step {
                    if added >= max_segments {
                        break;
                    }
                    push_segment(out, a, *p, width_px, color);
                    added += 1;
                    last = Some(*p);
                    pending = None;
                } else {
                    pending = Some(*p);
                }
            }
        }
    }
    if let (Some(a), Some(b)) = (last, pending) {
        if added < max_segments {
            push_segment(out, a, b, width_px, color);
            added += 1;
        }
    }
    added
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
                let s = &m.vertices[i as usize * VERTEX_FLOATS..][..6];
                (
                    Vector3::new(s[0], s[1], s[2]),
                    Vector3::new(s[3], s[4], s[5]),
                )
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
        assert!(m
            .indices
            .iter()
            .all(|&i| (i as usize) < m.vertices.len() / VERTEX_FLOATS));
    }

    /// World-space corners of all instances of one bucket.
    fn instance_corners(b: &Buckets, kind: MeshKind) -> Vec<Vector3<f32>> {
        let unit: Vec<[f32; 3]> = match kind {
            MeshKind::Cylinder => {
                let mut v = Vec::new();
                for z in [0.0, 1.0] {
                    for k in 0..32 {
                        let a = std::f32::consts::TAU * k as f32 / 32.0;
                        v.push([a.cos(), a.sin(), z]);
                    }
                }
                v
            }
            MeshKind::Cube => (0..8)
                .map(|i| {
                    [
                        if i & 1 == 0 { -0.5 } else { 0.5 },
                        if i & 2 == 0 { -0.5 } else { 0.5 },
                        if i & 4 == 0 { -0.5 } else { 0.5 },
                    ]
                })
                .collect(),
            MeshKind::Sphere => vec![
                [1.0, 0.0, 0.0],
                [-1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, -1.0, 0.0],
                [0.0, 0.0, 1.0],
                [0.0, 0.0, -1.0],
            ],
        };
        let mut out = Vec::new();
        for inst in b.mesh[kind as usize].chunks(INSTANCE_FLOATS) {
            let m = |c: usize, r: usize| inst[c * 4 + r];
            for p in &unit {
                out.push(Vector3::new(
                    m(0, 0) * p[0] + m(1, 0) * p[1] + m(2, 0) * p[2] + m(3, 0),
                    m(0, 1) * p[0] + m(1, 1) * p[1] + m(2, 1) * p[2] + m(3, 1),
                    m(0, 2) * p[0] + m(1, 2) * p[1] + m(2, 2) * p[2] + m(3, 2),
                ));
            }
        }
        out
    }

    #[test]
    fn arm_at_zero_has_the_real_proportions() {
        let mut b = Buckets::default();
        assert!(push_arm(&mut b, &[0.0; 3], [1.0, 0.5, 0.2, 1.0], 1.0));
        // The upper-arm box spans x from 0 to a2 = 0.4318 at shoulder height (horizontal).
        let boxes = instance_corners(&b, MeshKind::Cube);
        assert_eq!(boxes.len(), 8);
        let xmin = boxes.iter().map(|p| p.x).fold(f32::INFINITY, f32::min);
        let xmax = boxes.iter().map(|p| p.x).fold(f32::NEG_INFINITY, f32::max);
        assert!(
            xmin.abs() < 1e-5 && (xmax - 0.4318).abs() < 1e-5,
            "{xmin} {xmax}"
        );
        let zc = boxes.iter().map(|p| p.z).sum::<f32>() / 8.0;
        assert!((zc - 0.6718).abs() < 1e-5, "upper arm centre height {zc}");
        // The whole arm reaches from the pedestal top to above the wrist (0.6718 + 0.4331).
        let all: Vec<_> = MeshKind::ALL
            .iter()
            .flat_map(|&k| instance_corners(&b, k))
            .collect();
        let ztop = all.iter().map(|p| p.z).fold(f32::NEG_INFINITY, f32::max);
        let zlow = all.iter().map(|p| p.z).fold(f32::INFINITY, f32::min);
        assert!(
            (ztop - (0.6718 + 0.4331 + 0.0563 + 0.004)).abs() < 0.02,
            "top {ztop}"
        );
        assert!((zlow - PEDESTAL_TOP as f32).abs() < 1e-4, "bottom {zlow}");
        // The forearm cylinder points up: its axis is (nearly) +z and 0.433 m long.
        let fore = &b.mesh[MeshKind::Cylinder as usize][5 * INSTANCE_FLOATS..6 * INSTANCE_FLOATS];
        let axis = Vector3::new(fore[8], fore[9], fore[10]);
        assert!((axis.norm() - (0.4331f32.powi(2) + 0.0203f32.powi(2)).sqrt()).abs() < 1e-5);
        assert!(axis.z / axis.norm() > 0.99, "{axis:?}");
    }

    #[test]
    fn non_finite_angles_draw_nothing() {
        let mut b = Buckets::default();
        assert!(!push_arm(&mut b, &[0.0, f64::NAN, 0.0], [1.0; 4], 1.0));
        assert!(!push_arm(&mut b, &[f64::INFINITY, 0.0, 0.0], [1.0; 4], 1.0));
        assert!(MeshKind::ALL.iter().all(|&k| b.count(k) == 0));
        // Singular transforms are refused too.
        assert!(!b.push(MeshKind::Cube, &Matrix4::zeros(), [1.0; 4]));
    }

    #[test]
    fn inflation_keeps_the_part_centres() {
        let mut a = Buckets::default();
        let mut b = Buckets::default();
        push_arm(&mut a, &[0.3, -0.5, 0.7], [1.0; 4], 1.0);
        push_arm(&mut b, &[0.3, -0.5, 0.7], [1.0; 4], 1.05);
        let ca = instance_corners(&a, MeshKind::Cube);
        let cb = instance_corners(&b, MeshKind::Cube);
        let mean = |v: &[Vector3<f32>]| v.iter().sum::<Vector3<f32>>() / v.len() as f32;
        assert!((mean(&ca) - mean(&cb)).norm() < 1e-5);
        let span = |v: &[Vector3<f32>]| v.iter().map(|p| (p - mean(v)).norm()).fold(0.0, f32::max);
        assert!((span(&cb) / span(&ca) - 1.05).abs() < 1e-4);
    }

    fn segments(v: &[f32]) -> Vec<([f32; 3], [f32; 3])> {
        v.chunks(SEGMENT_FLOATS)
            .map(|s| ([s[0], s[1], s[2]], [s[4], s[5], s[6]]))
            .collect()
    }

    #[test]
    fn trail_decimation_bounds_the_count_and_keeps_the_ends() {
        // 30 000 samples of a 0.5 m circle arc: capped at max segments, joined end to end.
        let n = 30_000;
        let pts: Vec<[f32; 3]> = (0..n)
            .map(|i| {
                let a = 3.0 * i as f32 / n as f32;
                [0.5 * a.cos(), 0.5 * a.sin(), 1.0]
            })
            .collect();
        let mut out = Vec::new();
        let k = push_trail(&mut out, &pts, TRAIL_MIN_STEP, 500, 2.0, [1.0; 4]);
        assert!(k <= 500 && k > 400, "{k}");
        let s = segments(&out);
        assert_eq!(s.len(), k);
        assert_eq!(s[0].0, pts[0]);
        assert_eq!(s.last().map(|x| x.1), Some(pts[n - 1]));
        for w in s.windows(2) {
            assert_eq!(w[0].1, w[1].0, "segments form a connected strip");
        }
        // A short path keeps every point at least min_step apart, the last one always.
        let mut out = Vec::new();
        let pts = [
            [0.0, 0.0, 0.0],
            [0.0005, 0.0, 0.0],
            [0.002, 0.0, 0.0],
            [0.0025, 0.0, 0.0],
        ];
        assert_eq!(
            push_trail(&mut out, &pts, TRAIL_MIN_STEP, 100, 1.0, [1.0; 4]),
            2
        );
        assert_eq!(segments(&out), vec![(pts[0], pts[2]), (pts[2], pts[3])]);
    }

    #[test]
    fn trail_breaks_at_non_finite_points() {
        let mut out = Vec::new();
        let pts = [
            [0.0, 0.0, 0.0],
            [0.1, 0.0, 0.0],
            [f32::NAN, 0.0, 0.0],
            [0.2, 0.0, 0.0],
            [0.3, 0.0, 0.0],
        ];
        assert_eq!(
            push_trail(&mut out, &pts, TRAIL_MIN_STEP, 100, 1.0, [1.0; 4]),
            2
        );
        assert!(out.iter().all(|x| x.is_finite()));
        assert_eq!(segments(&out), vec![(pts[0], pts[1]), (pts[3], pts[4])]);
        assert_eq!(
            push_trail(&mut Vec::new(), &[], TRAIL_MIN_STEP, 100, 1.0, [1.0; 4]),
            0
        );
    }
}
