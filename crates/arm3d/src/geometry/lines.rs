//! Screen-width line segments (one instance each, widened in the vertex shader) and the
//! decimated end-effector trails made of them.

use bytemuck::{Pod, Zeroable};

/// One line segment, as the shader's `SegIn` locations 0 to 2 read it (three `vec4`s).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct Segment {
    /// Start point (m, world).
    pub p0: [f32; 3],
    /// Width in physical pixels (the `w` of the shader's `p0`).
    pub width_px: f32,
    /// End point (m, world).
    pub p1: [f32; 3],
    /// Unused `w` of the shader's `p1`.
    pub _pad: f32,
    /// sRGB colour, unmultiplied alpha.
    pub color: [f32; 4],
}

/// Appends one line segment (world points, width in physical pixels).
pub fn push_segment(
    out: &mut Vec<Segment>,
    p0: [f32; 3],
    p1: [f32; 3],
    width_px: f32,
    color: [f32; 4],
) {
    out.push(Segment {
        p0,
        width_px,
        p1,
        _pad: 0.0,
        color,
    });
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
    out: &mut Vec<Segment>,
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

    fn segments(v: &[Segment]) -> Vec<([f32; 3], [f32; 3])> {
        v.iter().map(|s| (s.p0, s.p1)).collect()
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
        assert!(bytemuck::cast_slice::<Segment, f32>(&out)
            .iter()
            .all(|x| x.is_finite()));
        assert_eq!(segments(&out), vec![(pts[0], pts[1]), (pts[3], pts[4])]);
        assert_eq!(
            push_trail(&mut Vec::new(), &[], TRAIL_MIN_STEP, 100, 1.0, [1.0; 4]),
            0
        );
    }
}
