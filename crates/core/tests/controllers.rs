//! Closed-loop behaviour of the three laws and the guards of their singular terms.

#![allow(clippy::unwrap_used)]
mod common;
use common::*;
use smclab_core::controller::Controller;
use smclab_core::ftsmc::{Ftsmc, FtsmcGains};
use smclab_core::metrics::error_stats;
use smclab_core::nftsmc::Nftsmc;
use smclab_core::plant::{Disturbance, Friction};
use smclab_core::{simulate, ControllerId, RunStatus, Scenario};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

fn nominal_plant(t_end: f64) -> Scenario {
    let mut s = Scenario::paper();
    s.friction = Friction::none();
    s.disturbance = Disturbance::none();
    s.t_end = t_end;
    s
}

#[test]
fn every_law_drives_the_error_toward_zero_on_the_nominal_plant() {
    let scn = nominal_plant(8.0);
    for id in ControllerId::ALL {
        let run = simulate(&scn, id).unwrap();
        assert_eq!(run.status, RunStatus::Finished);
        let start = error_stats(&run, 0.0, 0.0).unwrap().max_abs;
        let end = error_stats(&run, 6.0, 8.0).unwrap().max_abs;
        for j in 0..3 {
            assert!(
                start[j] > 0.3,
                "{id}: the run must start off the trajectory"
            );
            assert!(
                end[j] < 1e-2 * start[j],
                "{id} joint {}: |e| {} → {}",
                j + 1,
                start[j],
                end[j]
            );
        }
    }
}

#[test]
fn nftsmc_stays_real_for_negative_e_dot() {
    let c = Nftsmc::new(Scenario::paper().nftsmc);
    for de in [-1.0, -1e-3, -1e-12, -5.0] {
        let cmd = c.command(&[0.1, -0.2, 0.0], &[de; 3], &[0.0; 3], &[0.0; 3]);
        for j in 0..3 {
            assert!(
                cmd.w[j].is_finite() && cmd.s[j].is_finite(),
                "ė = {de}: {cmd:?}"
            );
        }
        // s = e + ϖ⁻¹ sig(ė)^{5/3}: the real odd power keeps the sign of ė.
        let want = 0.0 - (-de).powf(5.0 / 3.0) / 2.0;
        assert!((cmd.s[2] - want).abs() < 1e-12, "{} vs {want}", cmd.s[2]);
    }
}

#[test]
fn ftsmc_torque_is_finite_at_zero_error_and_for_alpha_near_its_limits() {
    let mut rng = Lcg(5);
    for alpha in [1e-9, 1e-6, 0.01, 0.5, 0.6, 0.99, 1.0 - 1e-9] {
        let mut g = Scenario::paper().ftsmc;
        g.alpha = [alpha; 3];
        let c = Ftsmc::new(g);
        let mut cases = vec![
            ([0.0; 3], [0.0; 3]),
            ([0.0; 3], [1.0, -1.0, 1e3]),
            ([1e-300, -1e-320, 5e-324], [1e3, -1e3, 1.0]),
        ];
        for _ in 0..200 {
            let scale = 10f64.powf(rng.range(-15.0, 1.0));
            cases.push((rng.v3(-scale, scale), rng.v3(-100.0, 100.0)));
        }
        for (e, de) in cases {
            let cmd = c.command(&e, &de, &[1.0; 3], &[0.5; 3]);
            for j in 0..3 {
                assert!(
                    cmd.w[j].is_finite() && cmd.s[j].is_finite() && cmd.dz[j].is_finite(),
                    "α={alpha} e={e:?} ė={de:?}: {cmd:?}"
                );
            }
        }
        // e = 0 exactly, ė = 0: s = 0, no switching, w = θ̈d + v.
        let cmd = c.command(&[0.0; 3], &[0.0; 3], &[1.0; 3], &[0.5; 3]);
        assert_eq!(cmd.s, [0.0; 3]);
        assert_eq!(cmd.dz, [0.0; 3]);
        assert_eq!(cmd.w, [1.5; 3]);
    }
}

#[test]
fn ftsmc_surface_is_eq8_and_phi_is_derived() {
    let g = Scenario::paper().ftsmc;
    let c = Ftsmc::new(g);
    assert_eq!(c.phi(), [1.0; 3]); // (γ2/γ1)^{1/(1−α)} = 1
                                   // Direct evaluation of eq. 8 at a few points.
    for &(e, de) in &[(0.3, -0.2), (-1.7, 0.4), (2e-4, 1e-3)] {
        let e1 = (-1.2 * (f64::abs(e) - 1.0)).exp();
        let e2 = (1.4 * (f64::abs(e) - 1.0)).exp();
        let s = de + 2.0 / (1.0 + e1) * e + 2.0 / (1.0 + e2) * f64::abs(e).powf(0.6) * e.signum();
        let got = c.surface(&[e; 3], &[de; 3])[0];
        assert!((got - s).abs() < 1e-14, "{got} vs {s}");
    }
    let mut g2 = g;
    g2.gamma2 = [2.0; 3];
    g2.alpha = [0.5; 3];
    assert!((Ftsmc::new(g2).phi()[0] - 4.0).abs() < 1e-12); // 2^{1/0.5}
}

#[test]
fn ftsmc_n_is_the_time_derivative_of_the_manifold_terms() {
    // ṡ = ë + N (eq. 17): N = d/dt (A e + B |e|^α sgn e) along e(t) = e0 + ė t.
    let c = Ftsmc::new(Scenario::paper().ftsmc);
    for &(e0, de) in &[(0.4, -0.3), (-0.9, 0.25), (1.6, 0.1)] {
        let part = |e: f64| c.surface(&[e; 3], &[0.0; 3])[0];
        let h = 1e-6;
        let num = (part(e0 + de * h) - part(e0 - de * h)) / (2.0 * h);
        // With θ̈d = 0, v = 0, e and ė fixed: w = −N − Σ1 |s|^{1/2} sgn s.
        let cmd = c.command(&[e0; 3], &[de; 3], &[0.0; 3], &[0.0; 3]);
        let s = cmd.s[0];
        let n = -cmd.w[0] - 40.0 * s.abs().sqrt() * s.signum();
        assert!((n - num).abs() < 1e-6, "N = {n}, d/dt = {num}");
    }
}

#[test]
fn eq23_and_eq15_helpers() {
    // Σ1 = 40, K = 1: Σ2 > 40 (200 + 4) / 76 ≈ 107.4
    let b = FtsmcGains::eq23_sigma2_bound(40.0, 1.0).unwrap();
    assert!((b - 40.0 * 204.0 / 76.0).abs() < 1e-12);
    assert!(FtsmcGains::eq23_sigma2_bound(2.0, 1.0).is_none());
    let g = Scenario::paper().ftsmc;
    assert!(!g.satisfies_eq23(0, 1.0));
    assert!(g.satisfies_eq23(0, 0.1));
    // T_s < ln(|e0|/ϕ)/γ1 + ϕ^{1−α}/(γ2(1−α)) = ln 2 + 2.5 for e0 = 2
    let t = g.eq15_sliding_time_bound(0, 2.0).unwrap();
    assert!((t - (2f64.ln() + 2.5)).abs() < 1e-12);
    assert!(g.eq15_sliding_time_bound(0, 0.5).is_none());
}

#[test]
fn divergence_is_a_result_with_a_time_and_a_reason() {
    let mut scn = Scenario::paper();
    scn.set("smc.sigma", "0").unwrap();
    scn.set("smc.xi", "0").unwrap();
    scn.set("smc.c", "0.001").unwrap();
    scn.set("disturbance.amplitude", "10000").unwrap();
    scn.set("plant.inertia_scale", "0.1").unwrap();
    scn.set("t_end", "30").unwrap();
    let run = simulate(&scn, ControllerId::Smc).unwrap();
    let (t, reason) = run.diverged().expect("this scenario must diverge");
    assert!(t > 0.0 && t <= 30.0 && !reason.is_empty(), "{t} {reason}");
    assert!(!run.is_empty() && run.t_last() < t);
    for k in 0..run.len() {
        assert!(run.q[k]
            .iter()
            .chain(&run.tau[k])
            .chain(&run.s[k])
            .all(|x| x.is_finite()));
    }
}

#[test]
fn the_step_loop_never_grows_the_run_buffers() {
    // Buffers are reserved for T/h + 1 samples up front: no reallocation while stepping.
    let mut scn = Scenario::paper();
    scn.set("t_end", "2").unwrap();
    let mut sim = smclab_core::Simulator::new(&scn, ControllerId::Ftsmc).unwrap();
    let (cap_t, cap_tau) = (sim.run().t.capacity(), sim.run().tau.capacity());
    assert!(cap_t >= 2001);
    while !sim.advance(137) {}
    assert_eq!(sim.run().len(), 2001);
    assert_eq!(
        (sim.run().t.capacity(), sim.run().tau.capacity()),
        (cap_t, cap_tau)
    );
    // Resuming in slices gives the same run as one call.
    assert_eq!(sim.run(), &simulate(&scn, ControllerId::Ftsmc).unwrap());
}

/// With ė = 0 every term of w but θ̈d and the reaching law vanishes (SMC: c ė; NFTSMC:
/// sig(ė)^{2−l/q}; FTSMC: N, each term of which has a factor ė), so w = θ̈d + reaching(s, z)
/// must hold for the `reaching` the equations panel shows, at any e and z; and every gain key an
/// equation names is one of the law's keys.
#[test]
fn the_reaching_term_is_the_part_of_w_that_is_left_when_e_dot_is_zero() {
    let mut scn = Scenario::paper();
    scn.smc.boundary = [0.0, 0.05, 0.2];
    scn.nftsmc.boundary = [0.1, 0.0, 0.0];
    for id in ControllerId::ALL {
        let law = scn.controller(id);
        for (k, e0) in [-1.7, -0.3, -1e-4, 0.0, 2e-6, 0.02, 0.9, 3.0]
            .iter()
            .enumerate()
        {
            let e = [*e0, -0.5 * e0, 0.25 + e0];
            let z = [0.3 * k as f64 - 1.0, 0.0, -0.7];
            let ddqd = [0.4, -2.0, 1.1];
            let c = law.command(&e, &[0.0; 3], &ddqd, &z);
            for i in 0..3 {
                let reach = law.reaching(i, c.s[i], z[i]);
                assert!(
                    (c.w[i] - (ddqd[i] + reach)).abs() <= 1e-12 * (1.0 + c.w[i].abs()),
                    "{id} joint {i}: w = {} but θ̈d + reaching = {}",
                    c.w[i],
                    ddqd[i] + reach
                );
            }
        }
        let keys: Vec<&str> = smclab_core::params::PARAMS
            .iter()
            .filter(|p| p.group == smclab_core::params::Group::Gains(id))
            .map(|p| p.key)
            .collect();
        assert!(!law.equations().is_empty());
        for eq in law.equations() {
            for k in eq.keys {
                assert!(
                    keys.contains(k),
                    "{id}: '{k}' of '{}' is not one of {keys:?}",
                    eq.text
                );
            }
        }
    }
}
