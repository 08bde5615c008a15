//! Fig. 2: the joint angles θ against the desired θd.

use super::time_series::TimeSeries;
use smclab_core::Run;

fn theta(r: &Run, k: usize, j: usize) -> f64 {
    r.q[k][j]
}

fn desired(r: &Run, k: usize, j: usize) -> f64 {
    r.qd[k][j]
}

pub static FIGURE: TimeSeries = TimeSeries {
    key: "theta",
    title: "θ vs θd (Fig. 2)",
    short: "θ",
    unit: "rad",
    value: theta,
    reference: Some(("θd", desired)),
    log_abs: false,
    log_slope: false,
    theory_marks: false,
    commanded: None,
};
