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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floor_top_is_at_zero_and_spans_the_grid() {
        let mut b = Buckets::default();
        push_floor(&mut b, [0.5; 4]);
        assert_eq!(b.count(MeshKind::Cube), 1);
        let m = b.mesh[MeshKind::Cube as usize][0].model;
        // Unit cube −0.5..0.5 → top face at z = centre + half the z scale.
        let top = m[3][2] + 0.5 * m[2][2];
        assert!(top.abs() < 1e-6, "floor top at {top}");
        assert!((0.5 * m[0][0] - FLOOR_HALF).abs() < 1e-6);
        assert!((0.5 * m[1][1] - FLOOR_HALF).abs() < 1e-6);
    }

    #[test]
    fn grid_lines_every_decimetre_stronger_every_half_metre() {
        let (minor, major) = ([0.1; 4], [0.9; 4]);
        let mut out = Vec::new();
        push_grid(&mut out, minor, major, 2.0);
        // 25 lines each way from −1.2 to 1.2 m, plus the two axes.
        assert_eq!(out.len(), 2 * 25 + 2);
        let majors: Vec<f32> = out
            .iter()
            .filter(|s| s.color == major)
            .filter(|s| s.p0[1] == -FLOOR_HALF)
            .map(|s| s.p0[0])
            .collect();
        assert_eq!(majors.len(), 5, "{majors:?}");
        for (x, want) in majors.iter().zip([-1.0, -0.5, 0.0, 0.5, 1.0]) {
            assert!((x - want).abs() < 1e-6, "{majors:?}");
        }
        assert!(out
            .iter()
            .all(|s| s.p0[2] > 0.0 && s.p1[2] > 0.0 && s.width_px >= 2.0));
        assert!(out
            .iter()
            .filter(|s| s.color == major)
            .all(|s| s.width_px > 2.0));
    }
}
