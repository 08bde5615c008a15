//! Fig. 5: the joint torques τ.

use super::time_series::TimeSeries;
use smclab_core::Run;

fn tau(r: &Run, k: usize, j: usize) -> f64 {
    r.tau[k][j]
}

pub static FIGURE: TimeSeries = TimeSeries {
    key: "tau",
    title: "τ (Fig. 5)",
    short: "τ",
    unit: "N·m",
    value: tau,
    reference: None,
    log_abs: false,
    log_slope: false,
};
