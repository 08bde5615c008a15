//! Min/max decimation of uniformly sampled traces: about two points per pixel column, so that
//! three controllers × 30 000 samples plot smoothly and every spike stays visible.

/// Index range of the samples of a trace sampled at `t_k = k·dt` (k < `len`) that cover the
/// window [x0, x1], with one sample of margin on each side so lines reach the plot's edges.
#[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN dt or bounds: everything
pub fn visible_range(len: usize, dt: f64, x0: f64, x1: f64) -> std::ops::Range<usize> {
    if len == 0 || !(dt > 0.0) || !(x1 >= x0) {
        return 0..len;
    }
    let lo = ((x0 / dt).floor() - 1.0).max(0.0);
    let hi = ((x1 / dt).ceil() + 2.0).max(0.0);
    let lo = if lo.is_finite() {
        (lo as usize).min(len)
    } else {
        0
    };
    let hi = if hi.is_finite() {
        (hi as usize).min(len)
    } else {
        len
    };
    lo..hi.max(lo)
}

/// Reduces the samples `range` of (t, y) to at most `2 × columns` points: for each column, the
/// minimum and the maximum in their time order. Non-finite values are skipped (a plot never
/// receives a NaN). When the range already fits, every finite sample is returned.
pub fn min_max(
    t: &[f64],
    y: impl Fn(usize) -> f64,
    range: std::ops::Range<usize>,
    columns: usize,
    out: &mut Vec<[f64; 2]>,
) {
    out.clear();
    let range = range.start.min(t.len())..range.end.min(t.len());
    let n = range.len();
    let columns = columns.max(1);
    if n <= 2 * columns {
        out.extend(range.filter_map(|k| {
            let v = y(k);
            v.is_finite().then_some([t[k], v])
        }));
        return;
    }
    out.reserve(2 * columns + 2);
    let per = n as f64 / columns as f64;
    for c in 0..columns {
        let a = range.start + (c as f64 * per) as usize;
        let b = (range.start + ((c + 1) as f64 * per) as usize).min(range.end);
        let mut lo: Option<(usize, f64)> = None;
        let mut hi: Option<(usize, f64)> = None;
        for k in a..b {
            let v = y(k);
            if !v.is_finite() {
                continue;
            }
            if lo.is_none_or(|(_, m)| v < m) {
                lo = Some((k, v));
            }
            if hi.is_none_or(|(_, m)| v > m) {
                hi = Some((k, v));
            }
        }
        match (lo, hi) {
            (Some((i, u)), Some((j, w))) if i == j => out.push([t[i], u.max(w)]),
            (Some((i, u)), Some((j, w))) => {
                if i < j {
                    out.push([t[i], u]);
                    out.push([t[j], w]);
                } else {
                    out.push([t[j], w]);
                    out.push([t[i], u]);
                }
            }
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_extremes_and_bounds_the_count() {
        let n = 30_001;
        let t: Vec<f64> = (0..n).map(|k| k as f64 * 1e-3).collect();
        let y = |k: usize| {
            if k == 12_345 {
                100.0
            } else if k == 20_000 {
                -50.0
            } else {
                (k as f64 * 1e-3).sin()
            }
        };
        let mut out = Vec::new();
        min_max(&t, y, 0..n, 500, &mut out);
        assert!(out.len() <= 1000, "{}", out.len());
        assert!(out.iter().any(|p| p[1] == 100.0));
        assert!(out.iter().any(|p| p[1] == -50.0));
        assert!(out.windows(2).all(|w| w[0][0] <= w[1][0]), "time order");
    }

    #[test]
    fn short_traces_pass_through_and_nan_is_dropped() {
        let t = [0.0, 1.0, 2.0, 3.0];
        let y = [1.0, f64::NAN, 3.0, f64::INFINITY];
        let mut out = Vec::new();
        min_max(&t, |k| y[k], 0..4, 100, &mut out);
        assert_eq!(out, vec![[0.0, 1.0], [2.0, 3.0]]);
    }

    #[test]
    fn visible_range_is_clamped() {
        assert_eq!(visible_range(1001, 0.01, 2.0, 4.0), 199..402);
        assert_eq!(visible_range(1001, 0.01, -5.0, 100.0), 0..1001);
        assert_eq!(visible_range(10, 0.01, 50.0, 60.0), 10..10);
        assert_eq!(visible_range(10, 0.0, 0.0, 1.0), 0..10);
    }
}
