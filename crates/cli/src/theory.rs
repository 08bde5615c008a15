//! `smclab theory`: the paper's conditions against the runs of the scenario, per joint — eq. 23's
//! largest admissible K beside the K the run met, with the verdict; eq. 15's bound beside the
//! measured reaching and convergence times (`smclab_core::checks`).

use crate::args::TheoryArgs;
use crate::fail::Fail;
use crate::output::outln;
use smclab_core::checks::{run_checks, RunChecks};
use smclab_core::perturbation::S_FLOOR;
use smclab_core::theory::Eq15;
use smclab_core::Scenario;

pub fn cmd_theory(a: &TheoryArgs) -> Result<String, Fail> {
    if !(a.tol.is_finite() && a.tol > 0.0) {
        return Err(Fail::bad(format!(
            "--tol {}: must be a positive finite number",
            a.tol
        )));
    }
    let scn = crate::scenario::scenario(&a.scenario)?;
    let runs = crate::run::run_all(&scn, a.jobs, smclab_core::sim::Logging::Full)?;
    let checks: Vec<RunChecks> = runs
        .iter()
        .map(|r| run_checks(&scn.controller(r.controller), r, a.tol))
        .collect();
    let mut out = String::new();
    if a.json {
        let doc = serde_json::json!({
            "scenario": scn,
            "fragment": smclab_core::share::encode(&scn),
            "checks": checks,
        });
        outln!(
            out,
            "{}",
            serde_json::to_string_pretty(&doc).unwrap_or_default()
        );
    } else {
        print(&mut out, &scn, &runs, &checks);
    }
    Ok(out)
}

fn opt_s(t: Option<f64>) -> String {
    t.map_or("never".into(), |t| format!("{t:.3} s"))
}

fn print(out: &mut String, scn: &Scenario, runs: &[smclab_core::Run], checks: &[RunChecks]) {
    let tol = checks.first().map_or(0.0, |c| c.tol);
    outln!(
        out,
        "preset {} · sliding phase: |s_i| ≤ {tol} · converged: |e_i| < {} rad to the end",
        scn.preset,
        smclab_core::metrics::SETTLE_TOL
    );
    for (c, r) in checks.iter().zip(runs) {
        outln!(out);
        let status = match r.diverged() {
            Some((t, why)) => format!(" — DIVERGED at t = {t:.3} s: {why}"),
            None => String::new(),
        };
        outln!(out, "{}{status}", r.controller.label());
        outln!(
            out,
            "  {:<6} {:>10} {:>12} {:>9} {:>14}",
            "joint",
            "e(0) [rad]",
            "reaching t_r",
            "sliding",
            "converged at"
        );
        for (j, jc) in c.joints.iter().enumerate() {
            let frac = jc
                .sliding_fraction
                .map_or("-".into(), |f| format!("{:.1} %", 100.0 * f));
            outln!(
                out,
                "  {:<6} {:>10.4} {:>12} {:>9} {:>14}",
                j + 1,
                jc.e0,
                opt_s(jc.reaching_time),
                frac,
                opt_s(jc.converged_at)
            );
        }
        if c.joints.iter().any(|j| j.eq15.is_some()) {
            outln!(out, "  eq. 15, finite-time bound of the sliding phase T_s < ln(|e(0)|/ϕ)/γ1 + ϕ^(1−α)/(γ2(1−α)):");
            for (j, jc) in c.joints.iter().enumerate() {
                match jc.eq15 {
                    Some(Eq15::Bound { t1, t2, total }) => outln!(
                        out,
                        "    joint {}: T_s < {total:.3} s ({t1:.3} + {t2:.3}); measured t_r {} + T_s bound = {} vs converged at {}",
                        j + 1,
                        opt_s(jc.reaching_time),
                        jc.reaching_time.map_or("-".into(), |t| format!("{:.3} s", t + total)),
                        opt_s(jc.converged_at)
                    ),
                    Some(e @ Eq15::NotApplicable { second_phase_alone, .. }) => outln!(
                        out,
                        "    joint {}: not applicable — {} (the second phase alone would give {second_phase_alone:.3} s)",
                        j + 1,
                        e.reason().unwrap_or_default()
                    ),
                    None => {}
                }
            }
        }
        let any_k = c.joints.iter().any(|j| j.eq23.k_admissible.is_some());
        if any_k {
            outln!(
                out,
                "  eq. 23, super-twisting gains for |D_i| ≤ K|s_i|^(1/2): K_meas = max |D_i|/|s_i|^(1/2) over the sliding samples with |s_i| ≥ {S_FLOOR:e}"
            );
            outln!(
                out,
                "    {:<6} {:>8} {:>8} {:>12} {:>12} {:>10} {:>14}  verdict",
                "joint",
                "Σ1",
                "Σ2",
                "K admissible",
                "K measured",
                "at t [s]",
                "max|D| [rad/s²]"
            );
        }
        for (j, jc) in c.joints.iter().enumerate() {
            let e = &jc.eq23;
            match (e.k_admissible, &e.verdict) {
                (Some(k_adm), v) => {
                    let (km, at, dmax) =
                        e.measured
                            .map_or(("-".into(), "-".into(), "-".into()), |m| {
                                (
                                    format!("{:.4e}", m.k),
                                    format!("{:.3}", m.t),
                                    format!("{:.4}", m.d_max),
                                )
                            });
                    let why = match v {
                        smclab_core::perturbation::Verdict::NotApplicable(r) => format!(" ({r})"),
                        _ => String::new(),
                    };
                    outln!(
                        out,
                        "    {:<6} {:>8} {:>8} {:>12.5} {:>12} {:>10} {:>14}  {}{why}",
                        j + 1,
                        scn.ftsmc.sigma1[j],
                        scn.ftsmc.sigma2[j],
                        k_adm,
                        km,
                        at,
                        dmax,
                        v.badge().to_uppercase()
                    );
                }
                (None, _) if j == 0 => outln!(
                    out,
                    "  eq. 23: not applicable (it is the super-twisting gain condition, FTSMC only)"
                ),
                _ => {}
            }
        }
    }
}
