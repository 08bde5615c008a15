//! Fig. 5: the joint torques τ (applied), and the commanded torque dashed beside it where the
//! actuator limited it in the window.

use super::time_series::TimeSeries;
use smclab_core::Run;

fn tau(r: &Run, k: usize, j: usize) -> f64 {
    r.tau[k][j]
}

/// The controller's commanded torque, before the actuator limits (`actuator.tau_max`,
/// `actuator.rate_max`); equal to τ without them, and then not drawn.
fn tau_cmd(r: &Run, k: usize, j: usize) -> f64 {
    r.tau_cmd[k][j]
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
    theory_marks: false,
    commanded: Some(tau_cmd),
};
