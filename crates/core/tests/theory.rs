//! The paper's conditions (eqs. 15, 23), the manifolds s = 0, the sliding criterion and the
//! perturbation D a run met, each against a hand derivation or an independent computation.

#![allow(clippy::unwrap_used)]
use nalgebra::{Matrix3, Vector3};
use smclab_core::perturbation::{eq23_check, k_measured, Verdict, S_FLOOR};
use smclab_core::theory::{
    eq15, eq23_k_admissible, manifold_curve, manifold_rate, phase, reaching_time, sliding_fraction,
    surface, Eq15, Phase, DEFAULT_SLIDING_TOL,
};
use smclab_core::{presets, simulate, ControllerId, Puma560, Run, Scenario};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// eq. 23 exactly as printed: Σ1 > 2K and Σ2 > Σ1 (5KΣ1 + 4K²) / (2(Σ1 − 2K)).
fn eq23_as_printed(s1: f64, s2: f64, k: f64) -> bool {
    s1 > 2.0 * k && s2 > s1 * (5.0 * k * s1 + 4.0 * k * k) / (2.0 * (s1 - 2.0 * k))
}

#[test]
fn eq23_largest_k_by_hand_and_against_the_printed_inequality() {
    // Table 1, Σ1 = 40, Σ2 = 50. By the rearrangement (theory::eq23_k_admissible's docs):
    // 4Σ1K² + (5Σ1² + 4Σ2)K − 2Σ1Σ2 = 160K² + 8200K − 4000 = 0, K = (−8200 + √(8200² + 4·160·4000))/320
    // = (−8200 + √69 800 000)/320 = (−8200 + 8354.6394…)/320 = 0.483248…
    let k = eq23_k_admissible(40.0, 50.0);
    let by_hand = (-8200.0 + 69_800_000f64.sqrt()) / 320.0;
    assert!(
        (k - by_hand).abs() < 1e-12 && (k - 0.483_248).abs() < 1e-6,
        "{k}"
    );
    // The eq23-violated preset, Σ1 = 3, Σ2 = 2: 12K² + 53K − 12 = 0, K = (−53 + √(2809 + 576))/24
    // = 0.215864…, "only for K < 0.22" as its description says.
    let k = eq23_k_admissible(3.0, 2.0);
    assert!((k - (-53.0 + 3385f64.sqrt()) / 24.0).abs() < 1e-12, "{k}");
    // Against the inequality as printed, on a grid of gains: it holds just below K*, fails at
    // and above it (and K* < Σ1/2).
    for &s1 in &[0.5, 3.0, 40.0, 200.0, 1e4] {
        for &s2 in &[0.1, 2.0, 50.0, 1e3, 1e6] {
            let k = eq23_k_admissible(s1, s2);
            assert!(k > 0.0 && k < s1 / 2.0, "Σ1 {s1} Σ2 {s2}: {k}");
            assert!(eq23_as_printed(s1, s2, k * (1.0 - 1e-9)), "{s1} {s2} {k}");
            assert!(eq23_as_printed(s1, s2, 0.0));
            assert!(!eq23_as_printed(s1, s2, k * (1.0 + 1e-9)), "{s1} {s2} {k}");
            assert!(!eq23_as_printed(s1, s2, s1));
            let mut g = Scenario::paper().ftsmc;
            g.sigma1[0] = s1;
            g.sigma2[0] = s2;
            assert!(g.satisfies_eq23(0, k * (1.0 - 1e-9)) && !g.satisfies_eq23(0, k * 1.000001));
        }
    }
    assert_eq!(eq23_k_admissible(0.0, 50.0), 0.0);
    assert_eq!(eq23_k_admissible(40.0, 0.0), 0.0);
}

#[test]
fn eq15_by_hand_and_not_applicable_within_phi() {
    let g = Scenario::paper().ftsmc; // γ1 = γ2 = 1, α = 0.6: ϕ = 1
                                     // e(0) = 2: t1 = ln 2 / 1, t2 = 1^{0.4}/(1 · 0.4) = 2.5
    match eq15(&g, 0, -2.0) {
        Eq15::Bound { t1, t2, total } => {
            assert!((t1 - 2f64.ln()).abs() < 1e-15 && (t2 - 2.5).abs() < 1e-15);
            assert!((total - (2f64.ln() + 2.5)).abs() < 1e-15);
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(eq15(&g, 1, 2.0).total(), g.eq15_sliding_time_bound(1, 2.0));
    // γ1 = 2, γ2 = 1, α = 0.5: ϕ = (1/2)^{1/0.5} = 0.25; e(0) = 1: t1 = ln 4 / 2, t2 = 0.5/0.5 = 1
    let mut h = g;
    h.gamma1 = [2.0; 3];
    h.alpha = [0.5; 3];
    let Eq15::Bound { t1, t2, .. } = eq15(&h, 2, 1.0) else {
        panic!()
    };
    assert!((t1 - 4f64.ln() / 2.0).abs() < 1e-15 && (t2 - 1.0).abs() < 1e-15);
    // The paper preset starts at |e(0)| = 0.6 ≤ ϕ = 1: not applicable, with the reason.
    let e = eq15(&g, 0, -0.6);
    let Eq15::NotApplicable {
        e0,
        phi,
        second_phase_alone,
    } = e
    else {
        panic!("{e:?}")
    };
    assert_eq!((e0, phi), (0.6, 1.0));
    assert!((second_phase_alone - 0.6f64.powf(0.4) / 0.4).abs() < 1e-15);
    assert!(e.reason().unwrap().contains("ϕ") && e.total().is_none());
    assert!(eq15(&g, 0, 1.0).total().is_none(), "|e(0)| = ϕ is not > ϕ");
}

#[test]
fn eq15_bounds_the_measured_convergence_of_the_large_initial_error_preset() {
    // T ≤ T_r + T_s (after eq. 15): the measured time to |e| < 1e-3 for good is below the
    // measured reaching time plus eq. 15's bound from the error at that time.
    let scn = presets::get("large-initial-error").unwrap().scenario();
    let run = simulate(&scn, ControllerId::Ftsmc).unwrap();
    for j in 0..3 {
        let tr = reaching_time(&run, j, DEFAULT_SLIDING_TOL).unwrap();
        let e_r = run.e[run.index_at(tr)][j];
        let ts = eq15(&scn.ftsmc, j, e_r).total().unwrap();
        let settled = run.totals.settled_since[j].unwrap();
        assert!(
            settled < tr + ts,
            "joint {}: {settled} vs {tr} + {ts}",
            j + 1
        );
        assert!(ts > 2.5 && ts < 3.0, "{ts}");
    }
}

fn laws(scn: &Scenario) -> Vec<smclab_core::AnyController> {
    ControllerId::ALL.map(|id| scn.controller(id)).to_vec()
}

#[test]
fn a_point_on_each_manifold_curve_gives_s_near_zero() {
    let mut other = Scenario::paper();
    for (k, v) in [
        ("smc.c", "0.5,3,7"),
        ("nftsmc.l", "7,5,9"),
        ("nftsmc.q", "5,3,7"),
        ("nftsmc.varpi", "0.3,2,5"),
        ("ftsmc.alpha", "0.4,0.6,0.9"),
        ("ftsmc.gamma1", "2,1,0.5"),
        ("ftsmc.mu2", "3"),
    ] {
        other.set(k, v).unwrap();
    }
    other.validate().unwrap();
    for scn in [Scenario::paper(), other] {
        for law in laws(&scn) {
            for i in 0..3 {
                for &e in &[
                    -2.5, -1.0, -0.3, -0.01, -1e-4, -1e-8, 0.0, 1e-8, 1e-4, 0.01, 0.3, 1.0, 2.5,
                ] {
                    let de = manifold_rate(&law, i, e);
                    let s = surface(&law, i, e, de);
                    let tol = 1e-13 * (1.0 + de.abs() + e.abs());
                    assert!(
                        s.abs() <= tol,
                        "{:?} joint {i} e {e}: ė {de}, s {s}",
                        law.id()
                    );
                    // Off the curve s is not 0: the curve is the manifold, not any curve.
                    let off = surface(&law, i, e, de + 0.1);
                    assert!(off.abs() > 1e-6, "{:?} {e}: {off}", law.id());
                }
                let pts = manifold_curve(&law, i, -1.5, 0.5, 101);
                assert_eq!(pts.len(), 101);
                assert_eq!((pts[0][0], pts[100][0]), (-1.5, 0.5));
                assert!(pts.windows(2).all(|w| w[0][0] < w[1][0]));
                assert!(pts.iter().any(|p| p[0].abs() < 1e-3), "dense near 0");
            }
        }
    }
}

#[test]
fn manifold_curves_match_the_closed_forms() {
    let scn = Scenario::paper();
    let [smc, nft, ft] = ControllerId::ALL.map(|id| scn.controller(id));
    for &e in &[-1.7, -0.2, 0.05, 0.9, 2.0] {
        // SMC: ė = −c e, c = 2
        assert!((manifold_rate(&smc, 0, e) + 2.0 * e).abs() < 1e-15);
        // NFTSMC: ė = −sgn(e) (ϖ|e|)^{q/l}, ϖ = 2, q/l = 3/5
        let want = -e.signum() * (2.0 * e.abs()).powf(0.6);
        assert!((manifold_rate(&nft, 1, e) - want).abs() < 1e-14 * want.abs());
        // FTSMC: ė = −A e − B |e|^α sgn e, A = 2γ1/(1 + e^{−μ1(|e|−ϕ)}), B = 2γ2/(1 + e^{μ2(|e|−ϕ)})
        let a = 2.0 / (1.0 + (-1.2 * (e.abs() - 1.0)).exp());
        let b = 2.0 / (1.0 + (1.4 * (e.abs() - 1.0)).exp());
        let want = -a * e - b * e.abs().powf(0.6) * e.signum();
        assert!((manifold_rate(&ft, 2, e) - want).abs() < 1e-14, "{e}");
    }
}

#[test]
fn the_sliding_criterion_and_reaching_times() {
    assert_eq!(phase(0.02, 0.02), Phase::Sliding);
    assert_eq!(phase(-0.020001, 0.02), Phase::Reaching);
    assert_eq!(phase(f64::NAN, 0.02), Phase::Reaching);
    let paper = Scenario::paper();
    let mut short = paper.clone();
    short.t_end = 5.0;
    let violated = presets::get("eq23-violated").unwrap().scenario();
    for id in ControllerId::ALL {
        let run = simulate(&short, id).unwrap();
        for j in 0..3 {
            // The paper's runs reach |s| ≤ 0.02 within a tenth of a second and stay there.
            let tr = reaching_time(&run, j, DEFAULT_SLIDING_TOL).unwrap();
            assert!(tr > 0.0 && tr < 0.1, "{id} joint {j}: {tr}");
            assert_eq!(sliding_fraction(&run, j, DEFAULT_SLIDING_TOL), Some(1.0));
        }
    }
    let run = simulate(&violated, ControllerId::Ftsmc).unwrap();
    // The violated gains let s leave the band for long stretches (joint 3 most).
    let f3 = sliding_fraction(&run, 2, DEFAULT_SLIDING_TOL).unwrap();
    assert!(f3 < 0.5, "{f3}");
    assert_eq!(reaching_time(&run, 0, 1e-300), None);
}

/// D = −M̂⁻¹Δu from its definition, for one logged sample: Δu = (M − M̂)θ̈ + (h − ĥ) + (G − Ĝ) +
/// fr + δd with the true model M, h, G from `Puma560::scaled`, θ̈ = M⁻¹(τ − h − G − fr − δd)
/// from the logged torque, fr and δd written out from eq. 1, solved by LU.
fn d_by_definition(scn: &Scenario, run: &Run, k: usize) -> Vector3<f64> {
    let (q, dq) = (run.q[k], run.dq[k]);
    let nominal = Puma560::nominal().dynamics(&q, &dq);
    let truth = Puma560::scaled(scn.plant.inertia_scale, scn.plant.gravity_scale).dynamics(&q, &dq);
    let fd = Vector3::from_fn(|i, _| {
        scn.friction.viscous[i] * dq[i]
            + scn.friction.coulomb[i] * dq[i].signum() * (dq[i] != 0.0) as u8 as f64
            + scn.disturbance.amplitude[i] * dq[i].sin()
    });
    let tau = Vector3::from(run.tau[k]);
    let lu = |m: Matrix3<f64>, b: Vector3<f64>| m.lu().solve(&b).unwrap();
    let ddq = lu(truth.m, tau - truth.h - truth.g - fd);
    let du = (truth.m - nominal.m) * ddq + (truth.h - nominal.h) + (truth.g - nominal.g) + fd;
    -lu(nominal.m, du)
}

#[test]
fn logged_d_is_the_perturbation_of_eqs_2_to_5() {
    for (preset, t_end) in [("paper", 3.0), ("inertia-error-30", 3.0)] {
        let mut scn = presets::get(preset).unwrap().scenario();
        scn.t_end = t_end;
        for id in ControllerId::ALL {
            let run = simulate(&scn, id).unwrap();
            assert_eq!(run.d.len(), run.len());
            for k in (0..run.len()).step_by(37) {
                let want = d_by_definition(&scn, &run, k);
                for j in 0..3 {
                    let got = run.d[k][j];
                    assert!(
                        (got - want[j]).abs() <= 1e-9 * (1.0 + want[j].abs()),
                        "{preset} {id} t {} joint {}: {got} vs {}",
                        run.t[k],
                        j + 1,
                        want[j]
                    );
                }
            }
        }
    }
}

/// K_meas by brute force over the definition in `perturbation`'s docs.
fn k_by_definition(run: &Run, j: usize, tol: f64) -> Option<f64> {
    (0..run.len())
        .filter(|&k| run.s[k][j].abs() <= tol && run.s[k][j].abs() >= S_FLOOR)
        .map(|k| run.d[k][j].abs() / run.s[k][j].abs().sqrt())
        .reduce(f64::max)
}

#[test]
fn eq23_is_violated_where_the_preset_says_and_on_the_paper_preset() {
    let tol = DEFAULT_SLIDING_TOL;
    let violated = presets::get("eq23-violated").unwrap().scenario();
    let run = simulate(&violated, ControllerId::Ftsmc).unwrap();
    let checks = eq23_check(&violated.controller(ControllerId::Ftsmc), &run, tol);
    for (j, c) in checks.iter().enumerate() {
        let m = c.measured.unwrap();
        assert_eq!(Some(m.k), k_by_definition(&run, j, tol));
        assert!((c.k_admissible.unwrap() - 0.215_864).abs() < 1e-6);
        assert_eq!(c.verdict, Verdict::Violated, "joint {}", j + 1);
        assert!(m.k > 100.0 && m.samples > 1000, "{m:?}");
        assert_eq!(run.s[run.index_at(m.t)][j], m.s);
    }
    // The paper preset (10 s): K* = 0.483 against a measured K in the hundreds on every joint —
    // the Coulomb friction and the disturbance do not vanish with s, so eq. 19 cannot hold.
    let mut paper = Scenario::paper();
    paper.t_end = 10.0;
    let run = simulate(&paper, ControllerId::Ftsmc).unwrap();
    for (j, c) in eq23_check(&paper.controller(ControllerId::Ftsmc), &run, tol)
        .iter()
        .enumerate()
    {
        let m = c.measured.unwrap();
        assert_eq!(Some(m.k), k_by_definition(&run, j, tol));
        assert!((c.k_admissible.unwrap() - 0.483_248).abs() < 1e-6);
        assert!(m.k > 100.0 && m.d_max > 1.0, "{m:?}");
        assert_eq!(c.verdict, Verdict::Violated);
    }
    // SMC has no super-twisting gains: not applicable, with the reason.
    let smc = simulate(&paper, ControllerId::Smc).unwrap();
    let c = &eq23_check(&paper.controller(ControllerId::Smc), &smc, tol)[0];
    assert!(matches!(&c.verdict, Verdict::NotApplicable(r) if r.contains("FTSMC")));
    assert_eq!(c.k_admissible, None);
}

#[test]
fn eq23_is_satisfied_without_friction_and_disturbance() {
    // With no friction, no disturbance and no model error D ≡ 0: K_meas = 0 < K*.
    let mut scn = Scenario::paper();
    scn.t_end = 3.0;
    scn.set("friction.viscous", "0").unwrap();
    scn.set("friction.coulomb", "0").unwrap();
    scn.set("disturbance.amplitude", "0").unwrap();
    let run = simulate(&scn, ControllerId::Ftsmc).unwrap();
    assert!(run.d.iter().all(|d| d.iter().all(|&x| x == 0.0)));
    for c in eq23_check(
        &scn.controller(ControllerId::Ftsmc),
        &run,
        DEFAULT_SLIDING_TOL,
    ) {
        assert_eq!(c.verdict, Verdict::Satisfied, "{c:?}");
        assert_eq!(c.measured.unwrap().k, 0.0);
    }
    // No sliding sample (a tolerance nothing meets): not applicable.
    let c = &eq23_check(&scn.controller(ControllerId::Ftsmc), &run, 1e-300)[1];
    assert!(matches!(c.verdict, Verdict::NotApplicable(_)), "{c:?}");
    assert!(k_measured(&run, 1, 1e-300).is_none());
}
