//! Fig. 4: the error rate ė.

use super::time_series::TimeSeries;
use smclab_core::Run;

fn de(r: &Run, k: usize, j: usize) -> f64 {
    r.de[k][j]
}

pub static FIGURE: TimeSeries = TimeSeries {
    key: "de",
    title: "\u{117} (Fig. 4)",
    short: "\u{117}",
    unit: "rad/s",
    value: de,
    reference: None,
    log_abs: false,
    log_slope: false,
    theory_marks: false,
    commanded: None,
};
