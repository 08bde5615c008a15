//! Robust y limits of a plot from the points on screen: the range follows the visible data,
//! but a short spike far outside the bulk of it (a 642 N·m transient over ±50 N·m of
//! steady torque) does not squash the rest into a band: it is clipped, and the plot marks it
//! with its value. Hand-written (a few lines): egui_plot's auto bounds only take the full
//! extent.

/// The y range to show and what it leaves out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct YLimits {
    pub lo: f64,
    pub hi: f64,
    /// The largest value above `hi` (a clipped spike), if any.
    pub above: Option<f64>,
    /// The smallest value below `lo`, if any.
    pub below: Option<f64>,
}

/// Fraction of the points below the low and above the high percentile that may lie outside
/// the range (1 % each side).
const TAIL: f64 = 0.01;
/// How far past the percentiles, in units of their spread, data is still shown unclipped.
const REACH: f64 = 1.0;
/// Margin added to each side, as a fraction of the range.
const MARGIN: f64 = 0.06;

/// The limits of `values` (finite ones; the slice is reordered). None when there is none.
pub fn robust(values: &mut [f64]) -> Option<YLimits> {
    let n = partition_finite(values);
    let v = &mut values[..n];
    if v.is_empty() {
        return None;
    }
    let min = v.iter().copied().fold(f64::INFINITY, f64::min);
    let max = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let k_lo = ((n as f64 * TAIL) as usize).min(n - 1);
    let k_hi = (n - 1).saturating_sub((n as f64 * TAIL) as usize);
    let p_lo = select(v, k_lo);
    let p_hi = select(v, k_hi);
    let spread = p_hi - p_lo;
    let reach = REACH * spread;
    let (mut lo, mut hi) = (min, max);
    let (mut above, mut below) = (None, None);
    // A spread of 0 (a constant with a spike) clips nothing: the spike is the data.
    if spread > 0.0 {
        if max > p_hi + reach {
            hi = p_hi + reach;
            above = Some(max);
        }
        if min < p_lo - reach {
            lo = p_lo - reach;
            below = Some(min);
        }
    }
    let range = hi - lo;
    let pad = if range > 0.0 {
        MARGIN * range
    } else {
        // A constant: a band around it of 10 % of its size (or 1e-9 around 0).
        (lo.abs() * 0.1).max(1e-9)
    };
    Some(YLimits {
        lo: lo - pad,
        hi: hi + pad,
        above,
        below,
    })
}

/// Moves the finite values to the front; returns how many there are.
fn partition_finite(v: &mut [f64]) -> usize {
    let mut n = 0;
    for i in 0..v.len() {
        if v[i].is_finite() {
            v.swap(n, i);
            n += 1;
        }
    }
    n
}

/// The `k`-th smallest value (O(n), reorders `v`).
fn select(v: &mut [f64], k: usize) -> f64 {
    *v.select_nth_unstable_by(k, f64::total_cmp).1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_spike_is_clipped_and_reported() {
        // ±50 N·m of torque over 1000 points and one 642 N·m spike.
        let mut v: Vec<f64> = (0..1000).map(|k| 50.0 * (k as f64 * 0.05).sin()).collect();
        v[10] = 642.0;
        let l = robust(&mut v).unwrap();
        assert_eq!(l.above, Some(642.0));
        assert_eq!(l.below, None);
        assert!(l.hi < 200.0 && l.hi > 50.0, "{l:?}");
        assert!(l.lo < -50.0 && l.lo > -80.0, "{l:?}");
    }

    #[test]
    fn data_without_outliers_is_shown_whole_with_a_margin() {
        let mut v: Vec<f64> = (0..500).map(|k| k as f64).collect();
        v.push(f64::NAN);
        let l = robust(&mut v).unwrap();
        assert_eq!((l.above, l.below), (None, None));
        assert!(l.lo < 0.0 && l.hi > 499.0 && l.hi < 560.0, "{l:?}");
    }

    #[test]
    fn a_wide_transient_is_not_a_spike() {
        // The first 10 % of the run is a large transient: it is data, not an outlier.
        let mut v: Vec<f64> = (0..1000)
            .map(|k| if k < 100 { 2429.0 } else { 1.0 })
            .collect();
        let l = robust(&mut v).unwrap();
        assert_eq!(l.above, None);
        assert!(l.hi > 2429.0);
    }

    #[test]
    fn constants_and_empties() {
        let mut c = vec![3.0; 20];
        let l = robust(&mut c).unwrap();
        assert!(l.lo < 3.0 && l.hi > 3.0);
        let mut z = vec![0.0; 5];
        let l = robust(&mut z).unwrap();
        assert!(l.lo < 0.0 && l.hi > 0.0);
        assert_eq!(robust(&mut []), None);
        assert_eq!(robust(&mut [f64::NAN, f64::INFINITY]), None);
    }
}
