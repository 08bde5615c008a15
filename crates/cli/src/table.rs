//! `smclab run`'s default output: Table 2's E_j and the other metrics, one row per controller.

use crate::output::outln;
use smclab_core::metrics::Summary;
use smclab_core::params::fmt_num;
use smclab_core::{Run, Scenario};

fn fmt_e(x: f64) -> String {
    format!("{x:.5e}")
}

pub fn print_table(out: &mut String, scn: &Scenario, runs: &[Run]) {
    let t_end = scn.steps() as f64 * scn.dt;
    outln!(
        out,
        "preset {} · T = {} s · h = {} s · {} · θ(0) = {}",
        scn.preset,
        fmt_num(t_end),
        fmt_num(scn.dt),
        scn.integrator.as_str(),
        scn.get("q0").unwrap_or_default()
    );
    outln!(out);
    outln!(
        out,
        "{:<18} {:>12} {:>12} {:>12}   {:>12} {:>12} {:>12}",
        "controller",
        "E1 [rad]",
        "E2 [rad]",
        "E3 [rad]",
        "ss max|e1|",
        "ss max|e2|",
        "ss max|e3|"
    );
    for r in runs {
        let Some(s) = Summary::of(r) else { continue };
        outln!(
            out,
            "{:<18} {:>12} {:>12} {:>12}   {:>12} {:>12} {:>12}",
            r.controller.label(),
            fmt_e(s.mean_abs_error[0]),
            fmt_e(s.mean_abs_error[1]),
            fmt_e(s.mean_abs_error[2]),
            fmt_e(s.steady_max_abs_error[0]),
            fmt_e(s.steady_max_abs_error[1]),
            fmt_e(s.steady_max_abs_error[2]),
        );
    }
    outln!(out);
    outln!(
        out,
        "{:<18} {:>38}   {:>38}",
        "controller",
        "torque total variation τ1 τ2 τ3 [N·m]",
        "peak |τ| [N·m]"
    );
    for r in runs {
        let Some(s) = Summary::of(r) else { continue };
        let tv = s
            .torque_total_variation
            .map(|x| format!("{x:.4e}"))
            .join(" ");
        let pk = s.peak_torque.map(|x| format!("{x:.2}")).join(" ");
        outln!(out, "{:<18} {:>38}   {:>38}", r.controller.label(), tv, pk);
    }
    outln!(out);
    for r in runs {
        let Some(s) = Summary::of(r) else { continue };
        let settle = s
            .settling_time
            .map(|t| t.map_or("never".to_string(), |t| format!("{t:.3} s")))
            .join(", ");
        let status = match r.diverged() {
            Some((t, why)) => format!("DIVERGED at t = {t:.3} s: {why}"),
            None => "finished".into(),
        };
        outln!(
            out,
            "{:<18} |e| < {} rad from: {settle}; {status}",
            r.controller.label(),
            fmt_num(s.settle_tol)
        );
    }
    outln!(
        out,
        "\nsteady state (ss) = [{}, {}] s",
        fmt_num(smclab_core::metrics::steady_start(t_end)),
        fmt_num(t_end)
    );
}
