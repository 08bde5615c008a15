//! The paper preset against reference/paper-preset.json (two independent implementations of
//! EQUATIONS.md): E_j at 10 s and 30 s within 1e-6 relative; logged samples within 1e-6
//! relative + 1e-9 absolute up to the time the file marks as comparable; Table 2's ordering.

#![allow(clippy::unwrap_used)]
mod common;
use common::*;
use smclab_core::integrator::Integrator;
use smclab_core::metrics::{self, error_stats};
use smclab_core::sim::ClosedLoop;
use smclab_core::{simulate, ControllerId, Run, RunStatus, Scenario};
use std::sync::OnceLock;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// The paper's three controllers (its Table 2 and the reference file have these; a controller
/// added to the lab later is not part of this check).
const PAPER: [ControllerId; 3] = [ControllerId::Smc, ControllerId::Nftsmc, ControllerId::Ftsmc];

fn runs() -> &'static [Run; 3] {
    static RUNS: OnceLock<[Run; 3]> = OnceLock::new();
    RUNS.get_or_init(|| {
        PAPER.map(|id| simulate(&Scenario::paper(), id).expect("paper preset is valid"))
    })
}

fn reference(id: ControllerId) -> serde_json::Value {
    json(PAPER_PRESET_JSON)["controllers"][id.as_str()].clone()
}

#[test]
fn runs_finish_with_every_sample() {
    for run in runs() {
        assert_eq!(run.status, RunStatus::Finished);
        assert_eq!(run.len(), 30_001);
        assert_eq!(run.t[30_000], 30.0);
    }
}

#[test]
fn mean_abs_error_matches_reference_at_10_and_30_s() {
    for (run, id) in runs().iter().zip(PAPER) {
        let r = reference(id);
        for (t1, key) in [(10.0, "mean_abs_error_10s"), (30.0, "mean_abs_error_30s")] {
            let got = error_stats(run, 0.0, t1).unwrap().mean_abs;
            let want = v3(&r[key]);
            for j in 0..3 {
                assert!(
                    rel_close(got[j], want[j], 1e-6, 0.0),
                    "{id} E{} over [0,{t1}]: {} vs {}",
                    j + 1,
                    got[j],
                    want[j]
                );
            }
        }
        let got = error_stats(run, 0.0, 10.0).unwrap().mean_square;
        let want = v3(&r["mean_square_error_10s"]);
        for j in 0..3 {
            assert!(
                rel_close(got[j], want[j], 1e-6, 0.0),
                "{id} mean square {}: {} vs {}",
                j + 1,
                got[j],
                want[j]
            );
        }
    }
}

#[test]
fn other_metrics_match_reference() {
    for (run, id) in runs().iter().zip(PAPER) {
        let r = reference(id);
        let peak = metrics::peak_torque(run, 0.0, 30.0);
        let want = v3(&r["max_abs_torque"]);
        for j in 0..3 {
            assert!(
                rel_close(peak[j], want[j], 1e-6, 0.0),
                "{id} peak τ{}: {} vs {}",
                j + 1,
                peak[j],
                want[j]
            );
        }
        // Steady state and chattering are rounding-sensitive for FTSMC: compare their size.
        let ss = error_stats(run, 20.0, 30.0).unwrap().max_abs;
        let tv = metrics::torque_total_variation(run, 0.0, 30.0);
        let (want_ss, want_tv) = (
            v3(&r["max_abs_error_last_10s"]),
            v3(&r["torque_total_variation_30s"]),
        );
        // (absolute 1e-9 rad as for the samples: NFTSMC's late max |e| ~ 1e-4 moves by 3e-10)
        let (rel_ss, rel_tv) = if id == ControllerId::Ftsmc {
            (1.0, 0.2)
        } else {
            (1e-6, 1e-6)
        };
        for j in 0..3 {
            assert!(
                rel_close(ss[j], want_ss[j], rel_ss, 1e-9),
                "{id} max|e{}| last 10 s: {} vs {}",
                j + 1,
                ss[j],
                want_ss[j]
            );
            assert!(
                rel_close(tv[j], want_tv[j], rel_tv, 0.0),
                "{id} TV τ{}: {} vs {}",
                j + 1,
                tv[j],
                want_tv[j]
            );
        }
    }
}

#[test]
fn logged_samples_match_reference_where_comparable() {
    for (run, id) in runs().iter().zip(PAPER) {
        let r = reference(id);
        // Strictly before the marked time: at FTSMC's t = 2 s the state already chatters and
        // is decided by rounding (see `ftsmc_samples_at_2_s_are_decided_by_rounding`).
        let until = r["samples_comparable_until_s"].as_f64().unwrap();
        let mut compared = 0;
        for s in r["samples"].as_array().unwrap() {
            let t = s["t"].as_f64().unwrap();
            if t > until || (t == until && until < 30.0) {
                continue;
            }
            let k = run.index_at(t);
            assert!((run.t[k] - t).abs() < 1e-12);
            for (key, got) in [
                ("theta", &run.q[k]),
                ("e", &run.e[k]),
                ("e_dot", &run.de[k]),
                ("tau", &run.tau[k]),
                ("s", &run.s[k]),
            ] {
                let want = v3(&s[key]);
                for j in 0..3 {
                    assert!(
                        rel_close(got[j], want[j], 1e-6, 1e-9),
                        "{id} {key}{} at t={t}: {} vs {}",
                        j + 1,
                        got[j],
                        want[j]
                    );
                }
            }
            compared += 1;
        }
        assert!(compared >= 6, "{id}: only {compared} samples compared");
    }
}

#[test]
fn ftsmc_samples_at_2_s_are_decided_by_rounding() {
    // The same equations with the arithmetic reordered: a plain ode3 loop on
    // ClosedLoop::derivative, which evaluates θd(t) directly at every stage instead of by the
    // simulator's angle-addition formula (a few ulps apart). Up to 1 s both agree far inside
    // the reference tolerance; at 2 s FTSMC chatters and they differ by more than it, while
    // staying at the chatter's size (|e| ~ 1e-7 rad) — which is why the t = 2 s sample is
    // compared at that size only.
    let scn = Scenario::paper();
    let cl = ClosedLoop::new(&scn, ControllerId::Ftsmc);
    let h = scn.dt;
    let mut y = [0.0; 9];
    let sim = &runs()[2];
    let (mut ok_at_1, mut diff_at_2) = (false, 0.0f64);
    for k in 0..=2000usize {
        let t = k as f64 * h;
        let des = scn.traj.at(t);
        let close = (0..3).all(|j| {
            rel_close(y[3 + j] - des.dq[j], sim.de[k][j], 1e-6, 1e-9)
                && rel_close(y[j], sim.q[k][j], 1e-6, 1e-9)
        });
        if k == 1000 {
            ok_at_1 = close;
        }
        if k == 2000 {
            diff_at_2 = (0..3)
                .map(|j| (y[3 + j] - des.dq[j] - sim.de[k][j]).abs())
                .fold(0.0, f64::max);
            break;
        }
        let k1 = cl.derivative(t, &y);
        y = Integrator::Ode3.step(&mut |c, y| cl.derivative(t + c * h, y), &y, &k1, h);
    }
    assert!(
        ok_at_1,
        "t = 1 s must not depend on the order of the arithmetic"
    );
    assert!(
        diff_at_2 > 1e-9,
        "t = 2 s was expected to be rounding-sensitive (Δė = {diff_at_2:e})"
    );
    assert!(
        diff_at_2 < 1e-3,
        "…but only at the chatter's size (Δė = {diff_at_2:e})"
    );
    // The reference at 2 s agrees with this implementation at the chatter's size.
    let r = reference(ControllerId::Ftsmc);
    let s2 = r["samples"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["t"].as_f64() == Some(2.0))
        .unwrap()
        .clone();
    let k2 = sim.index_at(2.0);
    for j in 0..3 {
        assert!((sim.e[k2][j] - v3(&s2["e"])[j]).abs() < 1e-6);
        assert!((sim.tau[k2][j] - v3(&s2["tau"])[j]).abs() < 20.0);
    }
}

#[test]
fn table2_ordering_ftsmc_below_nftsmc_below_smc_on_every_joint() {
    let [smc, nft, fts] = runs();
    for t1 in [10.0, 30.0] {
        let e = |r: &Run| error_stats(r, 0.0, t1).unwrap().mean_abs;
        let (a, b, c) = (e(smc), e(nft), e(fts));
        for j in 0..3 {
            assert!(
                c[j] < b[j] && b[j] < a[j],
                "joint {} at {t1} s: FTSMC {} NFTSMC {} SMC {}",
                j + 1,
                c[j],
                b[j],
                a[j]
            );
        }
    }
}

#[test]
fn ftsmc_rms_error_over_the_last_10_s_is_below_1e6() {
    let rms = error_stats(&runs()[2], 20.0, 30.0).unwrap().rms;
    for j in 0..3 {
        assert!(rms[j] < 1e-6, "joint {}: RMS {}", j + 1, rms[j]);
    }
}

#[test]
fn a_10_s_run_gives_the_same_e_j_as_the_first_10_s_of_a_30_s_run() {
    let mut scn = Scenario::paper();
    scn.set("t_end", "10").unwrap();
    let short = simulate(&scn, ControllerId::Smc).unwrap();
    assert_eq!(short.len(), 10_001);
    let a = error_stats(&short, 0.0, 10.0).unwrap().mean_abs;
    let b = error_stats(&runs()[0], 0.0, 10.0).unwrap().mean_abs;
    assert_eq!(a, b);
}
