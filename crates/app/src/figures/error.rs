//! Fig. 3: the tracking error e = θ − θd, optionally as log10 |e|, with each run's reaching and
//! convergence times and eq. 15's bound T_s marked (`marks.rs`).

use super::time_series::TimeSeries;
use smclab_core::Run;

fn e(r: &Run, k: usize, j: usize) -> f64 {
    r.e[k][j]
}

pub static FIGURE: TimeSeries = TimeSeries {
    key: "e",
    title: "e (Fig. 3)",
    short: "e",
    unit: "rad",
    value: e,
    reference: None,
    log_abs: true,
    log_slope: true,
    theory_marks: true,
    commanded: None,
};
