//! Decimation of a 2-D polyline whose x is not monotone (a phase portrait, the (s, v) plane),
//! where the time-column min/max of `decimate.rs` does not apply. Pure, no UI.
//!
//! [`simplify`] works in screen units (the points scaled by pixels per plot unit) and keeps a
//! subset of the samples, always the first and the last finite one, such that every finite
//! sample lies within the tolerance it returns of the kept polyline:
//!
//! 1. radial distance: a sample closer than tol/2 to the last kept one is dropped (it lies
//!    within tol/2 of a kept point; a sharp turn moves farther than that and is kept);
//! 2. Ramer–Douglas–Peucker with tol/2 on what is left, iterative (an explicit stack), over
//!    chunks of at most [`CHUNK`] points (chunk ends kept), so its cost is bounded by
//!    n·[`CHUNK`] whatever the curve; a point it drops lies within tol/2 of the chord kept
//!    over it, so a sample dropped by either step lies within tol/2 + tol/2 = tol of the result;
//! 3. if more than `max_points` remain (a chattering curve that fills an area), the tolerance
//!    is doubled and the whole is done again: the count is bounded, and the tolerance used says
//!    how faithful it still is.
//!
//! Non-finite samples (a diverged run) are skipped, as `decimate::min_max` skips them.

/// Points RDP looks at together (see step 2).
pub const CHUNK: usize = 256;

/// Distance from `p` to the segment [a, b].
pub fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let u = if len2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (qx, qy) = (a[0] + u * dx, a[1] + u * dy);
    ((p[0] - qx).powi(2) + (p[1] - qy).powi(2)).sqrt()
}

/// Keeps the indices (in `out`, increasing) of samples `0..n` of `point` to draw at `scale`
/// pixels per plot unit (x, y) within `tol_px` pixels, at most `max_points` of them (at least
/// 2). Returns the tolerance used (px): `tol_px`, or a multiple of it when the count had to be
/// bounded. An empty `out` when no sample is finite.
pub fn simplify(
    point: impl Fn(usize) -> [f64; 2],
    n: usize,
    scale: [f64; 2],
    tol_px: f64,
    max_points: usize,
    out: &mut Vec<usize>,
) -> f64 {
    out.clear();
    let screen: Vec<(usize, [f64; 2])> = (0..n)
        .filter_map(|k| {
            let p = point(k);
            let q = [p[0] * scale[0], p[1] * scale[1]];
            (q[0].is_finite() && q[1].is_finite()).then_some((k, q))
        })
        .collect();
    let max_points = max_points.max(2);
    let mut tol = if tol_px > 0.0 && tol_px.is_finite() {
        tol_px
    } else {
        1.0
    };
    let mut radial = Vec::new();
    let mut pts = Vec::new();
    let mut kept = Vec::new();
    loop {
        radial_pass(&screen, tol / 2.0, &mut radial);
        pts.clear();
        pts.extend(radial.iter().map(|&i| screen[i].1));
        kept.clear();
        let mut start = 0;
        while start + 1 < pts.len() {
            let end = (start + CHUNK).min(pts.len());
            rdp(&pts[start..end], start, tol / 2.0, &mut kept);
            start = end - 1;
        }
        if pts.len() == 1 {
            kept.push(0);
        }
        // A chunk's last point is the next one's first.
        kept.dedup();
        // Doubling ends: the radial pass alone keeps 2 points once tol exceeds the extent.
        if kept.len() <= max_points || pts.len() <= 2 || !tol.is_finite() {
            break;
        }
        tol *= 2.0;
    }
    out.extend(kept.iter().map(|&i| screen[radial[i]].0));
    tol
}

/// Positions (in `screen`) of the samples kept by the radial-distance pass: the first, each
/// one at least `tol` from the last kept, and the last.
fn radial_pass(screen: &[(usize, [f64; 2])], tol: f64, out: &mut Vec<usize>) {
    out.clear();
    let Some(last) = screen.len().checked_sub(1) else {
        return;
    };
    out.push(0);
    let mut anchor = screen[0].1;
    for (i, (_, p)) in screen.iter().enumerate().skip(1) {
        let d = ((p[0] - anchor[0]).powi(2) + (p[1] - anchor[1]).powi(2)).sqrt();
        if d >= tol || i == last {
            out.push(i);
            anchor = *p;
        }
    }
}

/// Ramer–Douglas–Peucker over `pts` (both ends kept): pushes, in order, `offset` plus the
/// position of each point kept. Iterative: a stack of spans still to split.
fn rdp(pts: &[[f64; 2]], offset: usize, tol: f64, kept: &mut Vec<usize>) {
    let n = pts.len();
    if n == 0 {
        return;
    }
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[n - 1] = true;
    let mut stack = vec![(0, n - 1)];
    while let Some((a, b)) = stack.pop() {
        if b <= a + 1 {
            continue;
        }
        let (mut far, mut dmax) = (a, -1.0);
        for (i, p) in pts.iter().enumerate().take(b).skip(a + 1) {
            let d = segment_distance(*p, pts[a], pts[b]);
            if d > dmax {
                (far, dmax) = (i, d);
            }
        }
        if dmax > tol {
            keep[far] = true;
            stack.push((a, far));
            stack.push((far, b));
        }
    }
    kept.extend((0..n).filter(|&i| keep[i]).map(|i| i + offset));
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance from `p` to the polyline through `q`, computed independently of
    /// [`segment_distance`]: each segment parametrised as a + u(b − a), the squared distance a
    /// quadratic in u minimised at its vertex (clamped), and a degenerate segment's distance
    /// to its point.
    fn to_polyline(p: [f64; 2], q: &[[f64; 2]]) -> f64 {
        let point = |a: [f64; 2]| (p[0] - a[0]).hypot(p[1] - a[1]);
        if q.len() == 1 {
            return point(q[0]);
        }
        q.windows(2)
            .map(|w| {
                let (a, b) = (w[0], w[1]);
                // |a − p + u d|² = A u² + B u + C
                let d = [b[0] - a[0], b[1] - a[1]];
                let r = [a[0] - p[0], a[1] - p[1]];
                let qa = d[0] * d[0] + d[1] * d[1];
                let qb = 2.0 * (r[0] * d[0] + r[1] * d[1]);
                if qa == 0.0 {
                    return point(a);
                }
                let u = (-qb / (2.0 * qa)).clamp(0.0, 1.0);
                point([a[0] + u * d[0], a[1] + u * d[1]])
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// A super-twisting-like spiral into the origin, 30 000 samples.
    fn spiral(k: usize) -> [f64; 2] {
        let t = k as f64 * 1e-3;
        let r = (-0.2 * t).exp();
        [r * (5.0 * t).cos(), 3.0 * r * (5.0 * t).sin()]
    }

    fn check_within(
        point: impl Fn(usize) -> [f64; 2],
        n: usize,
        scale: [f64; 2],
        idx: &[usize],
        tol: f64,
    ) {
        let sc = |p: [f64; 2]| [p[0] * scale[0], p[1] * scale[1]];
        let kept: Vec<[f64; 2]> = idx.iter().map(|&k| sc(point(k))).collect();
        for k in 0..n {
            let p = sc(point(k));
            if !(p[0].is_finite() && p[1].is_finite()) {
                continue;
            }
            let d = to_polyline(p, &kept);
            assert!(
                d <= tol + 1e-9,
                "sample {k} is {d} px from the result (tol {tol})"
            );
        }
    }

    #[test]
    fn a_spiral_stays_within_the_tolerance_and_shrinks() {
        let n = 30_000;
        let scale = [300.0, 80.0];
        let mut idx = Vec::new();
        let tol = simplify(spiral, n, scale, 1.0, 4000, &mut idx);
        assert_eq!(tol, 1.0, "no need to widen it");
        assert_eq!(idx.first(), Some(&0));
        assert_eq!(idx.last(), Some(&(n - 1)));
        assert!(idx.windows(2).all(|w| w[0] < w[1]), "in sample order");
        assert!(idx.len() < n / 5, "{} points kept", idx.len());
        check_within(spiral, n, scale, &idx, tol);
    }

    #[test]
    fn a_sharp_turn_is_kept() {
        // Out along x and straight back: RDP keeps the tip, which is far from the chord.
        let pts: Vec<[f64; 2]> = (0..=200)
            .map(|k| [if k <= 100 { k } else { 200 - k } as f64, 0.01 * k as f64])
            .collect();
        let mut idx = Vec::new();
        let tol = simplify(|k| pts[k], pts.len(), [1.0, 1.0], 1.0, 100, &mut idx);
        assert!(idx.contains(&100), "{idx:?}");
        assert!(idx.len() <= 6, "{idx:?}");
        check_within(|k| pts[k], pts.len(), [1.0, 1.0], &idx, tol);
    }

    #[test]
    fn a_curve_filling_an_area_is_bounded_with_a_wider_tolerance() {
        // Chattering: ±1 every sample over a slow drift, 30 000 samples.
        let n = 30_000;
        let chatter = |k: usize| {
            let t = k as f64 * 1e-3;
            [
                t.sin(),
                if k.is_multiple_of(2) { 1.0 } else { -1.0 } + 0.1 * t,
            ]
        };
        let scale = [200.0, 100.0];
        let mut idx = Vec::new();
        let tol = simplify(chatter, n, scale, 1.0, 1000, &mut idx);
        assert!(idx.len() <= 1000, "{}", idx.len());
        assert!(tol > 1.0, "the tolerance had to grow: {tol}");
        assert_eq!((idx[0], *idx.last().unwrap()), (0, n - 1));
        check_within(chatter, n, scale, &idx, tol);
    }

    #[test]
    fn non_finite_samples_are_skipped_without_panic() {
        let n = 1000;
        let diverged = |k: usize| match k {
            0 | 500 => [f64::NAN, 0.0],
            300 => [1.0, f64::INFINITY],
            998.. => [f64::NEG_INFINITY, f64::NAN],
            _ => spiral(k * 30),
        };
        let mut idx = Vec::new();
        let tol = simplify(diverged, n, [100.0, 100.0], 0.5, 200, &mut idx);
        assert_eq!(idx.first(), Some(&1), "the first finite sample");
        assert_eq!(idx.last(), Some(&997), "the last finite sample");
        assert!(!idx.iter().any(|k| [0, 300, 500, 998, 999].contains(k)));
        check_within(diverged, n, [100.0, 100.0], &idx, tol);
        // Nothing finite, one point, a constant, a NaN scale.
        simplify(|_| [f64::NAN; 2], 10, [1.0, 1.0], 1.0, 10, &mut idx);
        assert!(idx.is_empty());
        simplify(|_| [1.0, 2.0], 1, [1.0, 1.0], 1.0, 10, &mut idx);
        assert_eq!(idx, [0]);
        simplify(|_| [1.0, 2.0], 50, [1.0, 1.0], 1.0, 10, &mut idx);
        assert_eq!(idx, [0, 49]);
        simplify(spiral, 100, [f64::NAN, 1.0], 1.0, 10, &mut idx);
        assert!(idx.is_empty());
        simplify(spiral, 100, [1.0, 1.0], f64::NAN, 0, &mut idx);
        assert!(idx.len() <= 2, "{idx:?}");
    }
}
