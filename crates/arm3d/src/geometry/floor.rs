//! The floor slab and its grid.

use nalgebra::{Matrix4, Vector3};

use super::instances::Buckets;
use super::lines::{push_segment, Segment};
use super::mesh::MeshKind;

/// Half-size of the floor and its grid (m).
pub const FLOOR_HALF: f32 = 1.2;

/// Adds the floor slab (top face at z = 0).
pub fn push_floor(out: &mut Buckets, color: [f32; 4]) {
    let s = 2.0 * FLOOR_HALF as f64;
    out.push(
        MeshKind::Cube,
        &(Matrix4::new_translation(&Vector3::new(0.0, 0.0, -0.01))
            * Matrix4::new_nonuniform_scaling(&Vector3::new(s, s, 0.02))),
        color,
    );
}

/// Appends the floor grid: lines every 0.1 m, stronger every 0.5 m, and short x (red) and y
/// (green) axes at the origin. `px` is the width of a thin line in physical pixels.
pub fn push_grid(out: &mut Vec<Segment>, minor: [f32; 4], major: [f32; 4], px: f32) {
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
