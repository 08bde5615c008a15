//! `smclab table2`: the paper's Table 2 beside this implementation's, cell by cell, at θ(0) = 0
//! and at the θ(0) fitted to the SMC row.

use crate::fail::Fail;
use crate::output::outln;
use crate::run::run_all;
use smclab_core::metrics::error_stats;
use smclab_core::sim::Logging;
use smclab_core::{paper, Run, Scenario};

const HORIZONS: [u32; 2] = [10, 30];

/// E_j = mean |e_j| over [0, t] (Table 2's metric).
fn e(r: &Run, t: f64) -> [f64; 3] {
    error_stats(r, 0.0, t)
        .map(|s| s.mean_abs)
        .unwrap_or([f64::NAN; 3])
}

/// Every cell's |this − paper| / paper.
fn relative_differences(runs: &[Run]) -> impl Iterator<Item = f64> + '_ {
    runs.iter().flat_map(|r| {
        HORIZONS.into_iter().flat_map(move |h| {
            let p = paper::table2(r.controller, h).unwrap_or([f64::NAN; 3]);
            let o = e(r, h as f64);
            (0..3).map(move |j| ((o[j] - p[j]) / p[j]).abs())
        })
    })
}

fn max_rel(runs: &[Run]) -> f64 {
    relative_differences(runs).fold(0.0, f64::max)
}

fn min_rel(runs: &[Run]) -> f64 {
    relative_differences(runs).fold(f64::INFINITY, f64::min)
}

pub fn cmd_table2(json: bool) -> Result<String, Fail> {
    let scn = Scenario::paper();
    let runs = run_all(&scn, None, Logging::Metrics)?;
    let mut fitted = scn.clone();
    fitted.q0 = paper::FITTED_Q0;
    let fitted_runs = run_all(&fitted, None, Logging::Metrics)?;
    let mut out = String::new();
    if json {
        let mut rows = Vec::new();
        for r in &runs {
            for h in HORIZONS {
                rows.push(serde_json::json!({
                    "controller": r.controller.as_str(),
                    "horizon_s": h,
                    "paper": paper::table2(r.controller, h),
                    "this": e(r, h as f64),
                }));
            }
        }
        let doc = serde_json::json!({
            "rows": rows,
            "q0": scn.q0,
            "max_relative_difference": max_rel(&runs),
            "fitted_q0": paper::FITTED_Q0,
            "fitted_max_relative_difference": max_rel(&fitted_runs),
        });
        outln!(
            out,
            "{}",
            serde_json::to_string_pretty(&doc).unwrap_or_default()
        );
        return Ok(out);
    }
    outln!(out, "Table 2: E_j = mean |e_j| (rad) over the logged samples of [0, T]; paper preset, θ(0) = 0\n");
    outln!(
        out,
        "{:<8} {:>4}  {:>8} {:>8} {:>7}  {:>8} {:>8} {:>7}  {:>8} {:>8} {:>7}",
        "",
        "T",
        "E1 paper",
        "E1 here",
        "Δ",
        "E2 paper",
        "E2 here",
        "Δ",
        "E3 paper",
        "E3 here",
        "Δ"
    );
    for r in &runs {
        for h in HORIZONS {
            let p = paper::table2(r.controller, h).unwrap_or([f64::NAN; 3]);
            let o = e(r, h as f64);
            let mut line = format!("{:<8} {:>3}s", r.controller.as_str().to_uppercase(), h);
            for j in 0..3 {
                line.push_str(&format!(
                    "  {:>8.5} {:>8.5} {:>+6.1}%",
                    p[j],
                    o[j],
                    100.0 * (o[j] - p[j]) / p[j]
                ));
            }
            outln!(out, "{line}");
        }
    }
    let q = paper::FITTED_Q0;
    outln!(
        out,
        "\nThe paper does not state θ(0): 0 is used, and every cell is {:.0}–{:.0} % above the paper's with its ordering \
FTSMC < NFTSMC < SMC; θ(0) = ({}, {}, {}) rad, fitted to the SMC row, brings the largest difference down to {:.1} %.",
        100.0 * min_rel(&runs),
        100.0 * max_rel(&runs),
        q[0],
        q[1],
        q[2],
        100.0 * max_rel(&fitted_runs)
    );
    Ok(out)
}
