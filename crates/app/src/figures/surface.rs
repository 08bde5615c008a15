//! Fig. 6: the sliding surfaces s.

use super::time_series::TimeSeries;
use smclab_core::Run;

fn s(r: &Run, k: usize, j: usize) -> f64 {
    r.s[k][j]
}

pub static FIGURE: TimeSeries = TimeSeries {
    key: "s",
    title: "s (Fig. 6)",
    short: "s",
    unit: "",
    value: s,
    reference: None,
    log_abs: false,
    log_slope: false,
    theory_marks: false,
    commanded: None,
};
