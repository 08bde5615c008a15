//! Metrics of a run over any time window.
//!
//! Table 2's E_j: the printed formula lost its root (EQUATIONS.md, "Table 2 metric"); it is
//! E_j = (1/N) Σ_k √(e_j(k)²) = mean |e_j| over the logged samples of the window.

use crate::run::Run;
pub use crate::totals::SETTLE_TOL;
use crate::NJ;
use serde::{Deserialize, Serialize};

/// Error statistics over a window, per joint.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct JointStats {
    /// Table 2's E_j = mean |e_j| (rad).
    pub mean_abs: [f64; NJ],
    /// mean e_j² (rad²).
    pub mean_square: [f64; NJ],
    /// √(mean e_j²) (rad).
    pub rms: [f64; NJ],
    /// max |e_j| (rad).
    pub max_abs: [f64; NJ],
    /// Samples in the window.
    pub samples: usize,
}

/// Index range of the samples with t0 ≤ t ≤ t1 (both ends inclusive, to within h/1000).
pub fn window(run: &Run, t0: f64, t1: f64) -> std::ops::Range<usize> {
    let eps = run.dt * 1e-3;
    let lo = run.t.partition_point(|&t| t < t0 - eps);
    let hi = run.t.partition_point(|&t| t <= t1 + eps);
    lo..hi.max(lo)
}

/// Error statistics of e over [t0, t1]. `None` for an empty window.
pub fn error_stats(run: &Run, t0: f64, t1: f64) -> Option<JointStats> {
    let r = window(run, t0, t1);
    let n = r.len();
    if n == 0 {
        return None;
    }
    let mut st = JointStats {
        mean_abs: [0.0; NJ],
        mean_square: [0.0; NJ],
        rms: [0.0; NJ],
        max_abs: [0.0; NJ],
        samples: n,
    };
    for e in &run.e[r] {
        for j in 0..NJ {
            let a = e[j].abs();
            st.mean_abs[j] += a;
            st.mean_square[j] += a * a;
            st.max_abs[j] = st.max_abs[j].max(a);
        }
    }
    for j in 0..NJ {
        st.mean_abs[j] /= n as f64;
        st.mean_square[j] /= n as f64;
        st.rms[j] = st.mean_square[j].sqrt();
    }
    Some(st)
}

/// For each joint, the time after which |e_j| stays below `tol` until the end of the run
/// (`None` if the last sample is not below it). Meaningful for finished runs.
pub fn settling_time(run: &Run, tol: f64) -> [Option<f64>; NJ] {
    std::array::from_fn(|j| {
        let last_above = run
            .e
            .iter()
            .rposition(|e| e[j].abs() >= tol || e[j].is_nan());
        match last_above {
            None => run.t.first().copied(),
            Some(k) if k + 1 < run.len() => Some(run.t[k + 1]),
            Some(_) => None,
        }
    })
}

/// Total variation of τ_j over [t0, t1]: Σ |τ_j(k+1) − τ_j(k)| (N·m). Chattering shows here.
pub fn torque_total_variation(run: &Run, t0: f64, t1: f64) -> [f64; NJ] {
    let r = window(run, t0, t1);
    let tau = &run.tau[r];
    std::array::from_fn(|j| tau.windows(2).map(|w| (w[1][j] - w[0][j]).abs()).sum())
}

/// max |τ_j| over [t0, t1] (N·m).
pub fn peak_torque(run: &Run, t0: f64, t1: f64) -> [f64; NJ] {
    let r = window(run, t0, t1);
    std::array::from_fn(|j| {
        run.tau[r.clone()]
            .iter()
            .fold(0.0, |m, t| f64::max(m, t[j].abs()))
    })
}

/// The metrics the CLI prints and the UI tabulates, over the whole logged run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Table 2's E_j over [0, T] (rad).
    pub mean_abs_error: [f64; NJ],
    pub mean_square_error: [f64; NJ],
    pub rms_error: [f64; NJ],
    pub max_abs_error: [f64; NJ],
    /// The steady-state window [t_ss, T], t_ss = max(0, T − 10 s) for T ≥ 20 s, else 2T/3.
    pub steady_window: [f64; 2],
    pub steady_max_abs_error: [f64; NJ],
    pub steady_rms_error: [f64; NJ],
    /// Time after which |e_j| < [`SETTLE_TOL`] for good (s).
    pub settling_time: [Option<f64>; NJ],
    pub settle_tol: f64,
    /// Σ |Δτ_j| over [0, T] (N·m).
    pub torque_total_variation: [f64; NJ],
    pub peak_torque: [f64; NJ],
    /// Integration steps the whole-run metrics cover (the logged samples when `stride` is 1).
    pub samples: usize,
    pub diverged: bool,
    pub diverged_at: Option<f64>,
    pub diverged_reason: Option<String>,
}

/// Start of the steady-state window for a horizon T.
pub fn steady_start(t_end: f64) -> f64 {
    if t_end >= 20.0 {
        t_end - 10.0
    } else {
        t_end * 2.0 / 3.0
    }
}

impl Summary {
    /// All metrics of a run. `None` if the run logged no sample. The whole-run metrics are
    /// over every integration step ([`Run::totals`]); the steady window's over the logged
    /// samples (every step unless the run is longer than `sim::MAX_SAMPLES` steps).
    pub fn of(run: &Run) -> Option<Summary> {
        let t_end = run.t_last();
        let all = &run.totals;
        if run.is_empty() || all.count == 0 {
            return None;
        }
        let t_ss = steady_start(t_end);
        let ss = error_stats(run, t_ss, t_end)?;
        let (diverged_at, diverged_reason) = match run.diverged() {
            Some((t, r)) => (Some(t), Some(r.to_string())),
            None => (None, None),
        };
        let mean_square = all.mean_square();
        Some(Summary {
            mean_abs_error: all.mean_abs(),
            mean_square_error: mean_square,
            rms_error: mean_square.map(f64::sqrt),
            max_abs_error: all.max_abs_e,
            steady_window: [t_ss, t_end],
            steady_max_abs_error: ss.max_abs,
            steady_rms_error: ss.rms,
            settling_time: all.settled_since,
            settle_tol: SETTLE_TOL,
            torque_total_variation: all.torque_variation,
            peak_torque: all.peak_torque,
            samples: all.count,
            diverged: diverged_at.is_some(),
            diverged_at,
            diverged_reason,
        })
    }
}
