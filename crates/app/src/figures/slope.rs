//! The reference slope of Fig. 3 in its log10 |e| mode: what exponential convergence looks like,
//! so that exponential (a straight line) and finite-time (steepening to zero) convergence can
//! be told apart by eye.
//!
//! The line is SMC's manifold itself: on s = ė + c e = 0, ė = −c e, so
//!
//! ```text
//!   e(t) = e(t0) exp(−c (t − t0)),   log10 |e(t)| = log10 |e(t0)| − c (t − t0) / ln 10,
//! ```
//!
//! a straight line of slope −c/ln 10 decades per second, with c the running scenario's SMC gain
//! of the joint. It starts where the sliding phase starts (t0: the first sample with
//! |s_j| ≤ `DEFAULT_SLIDING_TOL`, `theory::reaching_time`) of the SMC run if it is shown, else
//! of the first run shown, at that run's |e(t0)|, and ends at the window's end or at the log
//! plot's floor. A trajectory below it and bending down converges faster than any exponential
//! of rate c (FTSMC's and NFTSMC's finite time); SMC's own follows it until its chattering
//! floor.

use super::Shown;
use egui_plot::{Line, LineStyle, PlotUi};
use smclab_core::theory::{reaching_time, DEFAULT_SLIDING_TOL};
use smclab_core::ControllerId;
use std::collections::BTreeMap;

/// The two ends (t, log10 |e|) of the reference line for joint `j` with SMC gain `c`, drawn
/// over the time window [_, `t1`] down to `floor` (log10). `None` when no run shown reaches
/// the sliding phase, c is not positive or e(t0) is 0.
pub fn exponential(
    shown: &[Shown],
    j: usize,
    c: f64,
    t1: f64,
    floor: f64,
) -> Option<[[f64; 2]; 2]> {
    let anchor = shown
        .iter()
        .find(|s| s.0 == ControllerId::Smc)
        .or_else(|| shown.first())?;
    let r = &anchor.1;
    let t0 = reaching_time(r, j, DEFAULT_SLIDING_TOL)?;
    let e0 = r.e[r.index_at(t0)][j].abs();
    if !(c > 0.0 && e0 > 0.0 && e0.is_finite() && t1 > t0) {
        return None;
    }
    let y0 = e0.log10();
    let slope = -c / std::f64::consts::LN_10;
    // Where it meets the floor, if before the window's end.
    let t_floor = t0 + (floor - y0) / slope;
    let t_end = t1.min(t_floor.max(t0));
    Some([[t0, y0], [t_end, y0 + slope * (t_end - t0)]])
}

/// Draws the line (dotted, in `color`, `width` points) and lists it in `curves` as `slope`.
pub fn draw(
    pu: &mut PlotUi<'_>,
    line: [[f64; 2]; 2],
    color: egui::Color32,
    width: f32,
    curves: &mut BTreeMap<String, Vec<[f64; 2]>>,
) {
    pu.line(
        Line::new("exponential", line.to_vec())
            .color(color)
            .width(width)
            .style(LineStyle::Dotted { spacing: 7.0 }),
    );
    curves.insert("slope".to_string(), line.to_vec());
}

/// The legend's text for the line, with SMC's c of the joints shown (one number when they
/// agree).
pub fn legend(c: &[f64; 3], shown: &[bool; 3]) -> String {
    let mut cs: Vec<String> = (0..3)
        .filter(|&j| shown[j])
        .map(|j| crate::format::fmt_sig(c[j]))
        .collect();
    cs.dedup();
    format!("exponential at SMC's c = {}", cs.join(", "))
}
