//! Ticks of an axis whose plot units are log10 of the value (the trade-off view, the tune's
//! best cost): at a linear 1-2-5 step of the value where the axis spans less than a decade, at
//! 1…9, 1-2-5 or 1 × 10ⁿ where it spans more, at every 2, 5, 10 … decades where it spans
//! many. egui_plot's default spacer marks whole decades (or steps of 0.1 decade, at odd values)
//! only: on a phone-wide axis of E from 0.084 to 0.109 that left a single "0.100". Marks are at
//! least `min_px` apart everywhere on the axis, or `floor_px` where that leaves fewer than three
//! (the closest pair sets each mark's `step_size`, which egui_plot compares with the axis'
//! label spacing), and none within `edge_px` of an end (where its label would be cut).

use super::ticks::{nice_at_least, GRID_MIN_PX};
use crate::format::{fmt_tick_as, plain_axis};
use egui_plot::{GridInput, GridMark};
use std::ops::RangeInclusive;

/// The values per decade of each mantissa set, densest first.
const SETS: [&[f64]; 3] = [
    &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0],
    &[1.0, 2.0, 5.0],
    &[1.0],
];

/// Marks over `bounds` (log10 units) spread over `length_px` pixels: `px.0` apart, or `px.1`
/// where that gives fewer than three.
pub fn log_marks(bounds: (f64, f64), length_px: f64, px: (f64, f64)) -> Vec<GridMark> {
    marks_within(bounds, length_px / (bounds.1 - bounds.0), px)
}

/// Marks within `bounds` (log10 units) at `px_per_decade`: `px.0` apart, or `px.1` where that
/// gives fewer than three. The spacing is chosen on the marks inside `bounds` only, so an
/// axis' trimmed ends ([`log_spacer`]) count neither for its labels nor against them.
fn marks_within(bounds: (f64, f64), px_per_decade: f64, px: (f64, f64)) -> Vec<GridMark> {
    let (b0, b1) = bounds;
    let span = b1 - b0;
    if !(span.is_finite() && span > 0.0 && px_per_decade.is_finite() && px_per_decade > 0.0) {
        return Vec::new();
    }
    let (min_px, floor_px) = px;
    // 10^b stays finite and normal (the bounds of a plot of finite positive values).
    let values = b0 > -300.0 && b1 < 300.0;
    if values && span <= 1.0 {
        let m = linear(b0, b1, px_per_decade, min_px)
            .or_else(|| linear(b0, b1, px_per_decade, floor_px));
        if let Some(m) = m {
            return m;
        }
    }
    if values {
        for set in SETS {
            let gap = closest(set);
            if gap * px_per_decade >= min_px {
                let m = in_decades(b0, b1, set, gap);
                if m.len() >= 2 {
                    return m;
                }
            }
        }
    }
    // Every k decades.
    let mut k = 1.0;
    while k * px_per_decade < min_px {
        k = nice_at_least(k * 1.5);
    }
    let (first, last) = ((b0 / k).ceil() as i64, (b1 / k).floor() as i64);
    (first..=last)
        .map(|i| GridMark {
            value: i as f64 * k,
            step_size: k,
        })
        .collect()
}

/// Marks at multiples of the smallest 1-2-5 step of the value whose closest pair (the top
/// two: a log axis packs values closest at its top) is `min_px` apart; `None` under three.
fn linear(b0: f64, b1: f64, px_per_decade: f64, min_px: f64) -> Option<Vec<GridMark>> {
    let (lo, hi) = (10f64.powf(b0), 10f64.powf(b1));
    let range = |s: f64| ((lo / s).ceil() as i64, (hi / s).floor() as i64);
    // The top pair's gap (decades); infinite when the step leaves fewer than two marks.
    let gap = |s: f64| {
        let (first, last) = range(s);
        if last - first < 1 {
            f64::INFINITY
        } else {
            (last as f64 / (last - 1) as f64).log10()
        }
    };
    let mut s = nice_at_least((hi - lo) / 100.0);
    if !(s.is_normal() && s > 0.0) {
        return None;
    }
    // 1-2-5 steps from a hundredth of the range: the loop ends within a few dozen.
    while gap(s) * px_per_decade < min_px {
        s = nice_at_least(s * 1.5);
    }
    let (first, last) = range(s);
    if last - first < 2 {
        return None;
    }
    let step_size = gap(s);
    Some(
        (first..=last)
            .map(|k| GridMark {
                value: (k as f64 * s).log10(),
                step_size,
            })
            .collect(),
    )
}

/// The closest pair of a mantissa set's values, the next decade's 1 included (decades).
fn closest(set: &[f64]) -> f64 {
    set.iter()
        .zip(set.iter().skip(1).chain([&10.0]))
        .map(|(a, b)| (b / a).log10())
        .fold(f64::INFINITY, f64::min)
}

/// The set's values in every decade that meets [b0, b1].
fn in_decades(b0: f64, b1: f64, set: &[f64], gap: f64) -> Vec<GridMark> {
    let mut out = Vec::new();
    for d in (b0.floor() as i64)..=(b1.ceil() as i64) {
        for m in set {
            let v = d as f64 + m.log10();
            if v >= b0 && v <= b1 {
                out.push(GridMark {
                    value: v,
                    step_size: gap,
                });
            }
        }
    }
    out
}

/// The spacer of a log10 axis whose labels need `px` pixels ([`log_marks`]), with no mark
/// within `edge_px` of either end. The spacing is chosen among the marks that stay: choosing
/// it on the whole axis let a pair at a trimmed end veto the closer step (a phone's E axis from
/// 0.083 to 0.111 lost 0.105–0.110 and kept 0.0900 and 0.100 alone).
pub fn log_spacer(px: (f64, f64), edge_px: f64) -> impl Fn(GridInput) -> Vec<GridMark> {
    move |input: GridInput| {
        let (b0, b1) = input.bounds;
        // Pixels per log10 unit (egui_plot's base step is GRID_MIN_PX long).
        let px_per_decade = GRID_MIN_PX / input.base_step_size;
        let edge = edge_px / px_per_decade;
        marks_within((b0 + edge, b1 - edge), px_per_decade, px)
    }
}

/// Pixels between the x labels of a log axis: the end of their spacing (`ticks::X_LABELS`,
/// where they are drawn at full strength), or at the least about a label's width ("0.0850").
pub const LOG_X_PX: (f64, f64) = (50.0, 45.0);
/// The same for the y labels (egui_plot's spacing of 20–30 px).
pub const LOG_Y_PX: (f64, f64) = (30.0, 20.0);
/// An x label's half width: no x mark this close to an end.
pub const X_EDGE_PX: f64 = 22.0;

/// The label of a mark at `v` (log10 of the value) on an axis over `range` (log10 units), in
/// one notation for the whole axis (`format::plain_axis`): a value's own notation mixed them
/// on one axis, a chattering axis read "500 … 50000, 1.00e5, 2.00e5".
pub fn label(v: f64, range: &RangeInclusive<f64>) -> String {
    let x = 10f64.powf(v);
    if !x.is_normal() {
        // Beyond an f64 (the every-k-decades marks of a huge range): the decade.
        return format!("1e{}", v.round());
    }
    let plain = plain_axis(10f64.powf(*range.start()), 10f64.powf(*range.end()), true);
    fmt_tick_as(x, plain)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn values(m: &[GridMark]) -> Vec<f64> {
        m.iter().map(|g| 10f64.powf(g.value)).collect()
    }

    /// The pixel gaps between neighbouring marks.
    fn gaps(m: &[GridMark], b0: f64, px_per_decade: f64) -> Vec<f64> {
        let px: Vec<f64> = m.iter().map(|g| (g.value - b0) * px_per_decade).collect();
        px.windows(2).map(|w| w[1] - w[0]).collect()
    }

    /// What egui_plot gives a spacer for `bounds` drawn over `len_px` pixels.
    fn input(bounds: (f64, f64), len_px: f64) -> GridInput {
        GridInput {
            bounds,
            base_step_size: (bounds.1 - bounds.0) * GRID_MIN_PX / len_px,
        }
    }

    fn check(bounds: (f64, f64), len: f64, px: (f64, f64)) -> Vec<GridMark> {
        let min_px = if log_marks(bounds, len, (px.0, px.0)).len() >= 3 {
            px.0
        } else {
            px.1
        };
        let m = log_marks(bounds, len, px);
        let ppd = len / (bounds.1 - bounds.0);
        assert!(
            m.iter().all(|g| g.value >= bounds.0 && g.value <= bounds.1),
            "{m:?}"
        );
        for (g, mark) in gaps(&m, bounds.0, ppd).iter().zip(&m) {
            assert!(
                *g >= min_px * (1.0 - 1e-9),
                "{g} px apart: {:?}",
                values(&m)
            );
            // egui_plot labels a mark when step_size spans more than the label spacing.
            assert!(mark.step_size * ppd >= min_px * (1.0 - 1e-9));
        }
        m
    }

    #[test]
    fn a_phone_wide_axis_within_a_decade_gets_three_or_more_round_values() {
        // The trade-off view of an 8 × 8 map at 390 px: E from 0.084 to 0.109 over ≈ 290 px.
        let m = check((0.084f64.log10(), 0.109f64.log10()), 290.0, LOG_X_PX);
        let v = values(&m);
        assert!(v.len() >= 3, "{v:?}");
        for x in &v {
            let r = (x / 0.005).round() * 0.005;
            assert!((x - r).abs() < 1e-12, "{x} is not a multiple of 0.005");
        }
    }

    #[test]
    fn a_short_axis_within_a_decade_takes_the_closer_spacing_for_three_labels() {
        // The tune's best cost from 0.947 to 1.03 on a 110 px tall plot.
        let b = (0.947f64.log10(), 1.03f64.log10());
        assert!(log_marks(b, 110.0, (LOG_Y_PX.0, LOG_Y_PX.0)).len() < 3);
        let v = values(&check(b, 110.0, LOG_Y_PX));
        assert!(v.len() >= 3, "{v:?}");
    }

    #[test]
    fn no_mark_lies_within_the_edge_of_the_axis() {
        let b = (0.084f64.log10(), 0.11f64.log10());
        let all = log_marks(b, 290.0, LOG_X_PX);
        assert!(
            values(&all).iter().any(|x| (x - 0.11).abs() < 1e-12),
            "{:?}",
            values(&all)
        );
        let kept = log_spacer(LOG_X_PX, X_EDGE_PX)(input(b, 290.0));
        let v = values(&kept);
        assert!(
            v.len() >= 3 && v.iter().all(|x| (x - 0.11).abs() > 1e-12),
            "{v:?}"
        );
    }

    #[test]
    fn the_trimmed_ends_do_not_decide_the_spacing() {
        // The phone's trade-off view (390 × 844): the plot's E bounds 0.0826–0.111 over 285 px.
        // On the whole axis 0.005 fails at its top pair (0.105–0.110, 45 px) and 0.010 gives
        // 0.09, 0.10, 0.11, of which the edge takes 0.11: two labels.
        let b = (0.0826f64.log10(), 0.111f64.log10());
        let v = values(&log_spacer(LOG_X_PX, X_EDGE_PX)(input(b, 285.0)));
        assert!(v.len() >= 4, "{v:?}");
        let ppd = 285.0 / (b.1 - b.0);
        for x in &v {
            let r = (x / 0.005).round() * 0.005;
            assert!((x - r).abs() < 1e-12, "{x} is not a multiple of 0.005");
            let from_end = (x.log10() - b.0).min(b.1 - x.log10()) * ppd;
            assert!(from_end >= X_EDGE_PX, "{x} is {from_end} px from an end");
        }
        let px: Vec<f64> = v.iter().map(|x| x.log10() * ppd).collect();
        assert!(px.windows(2).all(|w| w[1] - w[0] >= LOG_X_PX.1), "{v:?}");
        // Too short for anything inside its edges: nothing.
        assert!(log_spacer(LOG_X_PX, X_EDGE_PX)(input(b, 40.0)).is_empty());
    }

    #[test]
    fn decades_get_1_2_5_or_1_to_9_when_there_is_room_and_whole_decades_when_not() {
        let m = check((2.0, 5.2), 600.0, LOG_Y_PX);
        let v = values(&m);
        assert!(v.iter().any(|x| (x - 200.0).abs() < 1e-9), "{v:?}");
        let few = check((2.0, 5.2), 100.0, LOG_Y_PX);
        let v = values(&few);
        assert_eq!(v.len(), 4, "{v:?}");
        assert!(v.iter().all(|x| x.log10().fract().abs() < 1e-9), "{v:?}");
        // Many decades on few pixels: every k decades.
        let wide = check((-100.0, 100.0), 200.0, LOG_Y_PX);
        assert!(wide.len() >= 3 && wide.len() <= 8, "{wide:?}");
    }

    #[test]
    fn degenerate_or_huge_bounds_give_no_marks_or_a_bounded_few() {
        assert!(log_marks((1.0, 1.0), 100.0, LOG_Y_PX).is_empty());
        assert!(log_marks((f64::NAN, 1.0), 100.0, LOG_Y_PX).is_empty());
        assert!(log_marks((0.0, 1.0), 0.0, LOG_Y_PX).is_empty());
        assert!(log_marks((0.0, 1e-300), 100.0, LOG_Y_PX).len() <= 1);
        let m = log_marks((-1e6, 1e6), 300.0, LOG_Y_PX);
        assert!(m.len() <= 11, "{}", m.len());
    }

    /// The labels of an axis over [lo, hi] (values) at the marks `log_marks` gives it.
    fn labels(lo: f64, hi: f64, len: f64) -> Vec<String> {
        let b = (lo.log10(), hi.log10());
        log_marks(b, len, LOG_Y_PX)
            .iter()
            .map(|m| label(m.value, &(b.0..=b.1)))
            .collect()
    }

    #[test]
    fn an_axis_writes_all_its_labels_in_one_notation() {
        // The trade-off view's chattering axis of an 8 × 8 map (Σ|Δτ| from 400 to 2.5e5):
        // plain digits, three significant, up to the 100000s.
        let plain = labels(400.0, 2.5e5, 370.0);
        assert!(plain.len() >= 5, "{plain:?}");
        assert!(plain.iter().all(|l| !l.contains('e')), "{plain:?}");
        assert!(plain.contains(&"200000".to_string()) && plain.contains(&"500".to_string()));
        // Reaching 10⁶: scientific throughout, with the digits the mantissa needs.
        let big = labels(400.0, 2.5e6, 600.0);
        assert!(big.iter().all(|l| l.contains('e')), "{big:?}");
        assert!(big.contains(&"2e6".to_string()) && big.contains(&"5e2".to_string()));
        assert_eq!(labels(0.084, 0.109, 290.0)[..2], ["0.0850", "0.0900"]);
        assert!(labels(0.084, 0.109, 290.0).contains(&"0.100".to_string()));
        // Small values: scientific throughout, with the digits the mantissa needs.
        let small = labels(2e-5, 3e-3, 300.0);
        assert!(small.iter().all(|l| l.contains('e')), "{small:?}");
        assert!(small.contains(&"1e-4".to_string()), "{small:?}");
        assert_eq!(label(1.5e6f64.log10(), &(6.0..=6.5)), "1.5e6");
        // Marks beyond an f64 say their decade.
        assert_eq!(label(400.0, &(-500.0..=500.0)), "1e400");
    }
}
