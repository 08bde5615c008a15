//! Property tests over random valid scenarios: no panic, no non-finite value in any logged
//! sample, divergence only as a reported result. (Native only: proptest's runner uses the OS.)
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::unwrap_used)]
use proptest::prelude::*;
use smclab_core::{simulate, ControllerId, Integrator, RunStatus, Scenario};

fn joint(lo: f64, hi: f64) -> impl Strategy<Value = [f64; 3]> {
    [lo..hi, lo..hi, lo..hi]
}

prop_compose! {
    fn scenario()(
        t_end in 0.05f64..1.5,
        dt in prop_oneof![Just(1e-3), Just(5e-4), Just(2e-3), 1e-4f64..5e-3],
        integrator in prop_oneof![Just(Integrator::Ode3), Just(Integrator::Rk4), Just(Integrator::Euler)],
        q0 in joint(-2.0, 2.0),
        dq0 in joint(-3.0, 3.0),
        amp in joint(0.0, 1.5),
        omega in joint(0.0, 4.0),
        visc in joint(0.0, 20.0),
        coul in joint(0.0, 20.0),
        dist in joint(-50.0, 50.0),
        inertia_scale in 0.3f64..3.0,
        gravity_scale in 0.0f64..3.0,
        c in joint(0.05, 30.0),
        sigma in joint(0.0, 200.0),
        lq in prop_oneof![Just((5.0, 3.0)), Just((7.0, 5.0)), Just((9.0, 5.0)), Just((9.0, 7.0)), Just((13.0, 7.0))],
        varpi in joint(0.05, 20.0),
        gamma1 in joint(0.1, 5.0),
        gamma2 in joint(0.1, 5.0),
        mu in joint(0.05, 10.0),
        alpha in joint(1e-6, 1.0 - 1e-6),
        s1 in joint(0.0, 300.0),
        s2 in joint(0.0, 300.0),
    ) -> Scenario {
        let mut s = Scenario::paper();
        s.t_end = t_end;
        s.dt = dt;
        s.integrator = integrator;
        s.q0 = q0;
        s.dq0 = dq0;
        s.traj.amplitude = amp;
        s.traj.omega = omega;
        s.friction.viscous = visc;
        s.friction.coulomb = coul;
        s.disturbance.amplitude = dist;
        s.plant.inertia_scale = inertia_scale;
        s.plant.gravity_scale = gravity_scale;
        s.smc.c = c;
        s.smc.sigma = sigma;
        s.nftsmc.l = [lq.0; 3];
        s.nftsmc.q = [lq.1; 3];
        s.nftsmc.varpi = varpi;
        s.nftsmc.sigma = sigma;
        s.ftsmc.gamma1 = gamma1;
        s.ftsmc.gamma2 = gamma2;
        s.ftsmc.mu1 = mu;
        s.ftsmc.mu2 = mu;
        s.ftsmc.alpha = alpha;
        s.ftsmc.sigma1 = s1;
        s.ftsmc.sigma2 = s2;
        s
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn random_valid_scenarios_never_produce_non_finite_samples(scn in scenario()) {
        // ϕ may overflow for extreme γ2/γ1 with α near 1: validation must say so, not the run.
        if scn.validate().is_err() {
            return Ok(());
        }
        for id in ControllerId::ALL {
            let run = simulate(&scn, id).expect("validated");
            prop_assert!(!run.is_empty());
            for k in 0..run.len() {
                for sig in [&run.q[k], &run.dq[k], &run.e[k], &run.de[k], &run.tau[k], &run.s[k], &run.z[k]] {
                    prop_assert!(sig.iter().all(|x| x.is_finite()), "{id} at t={}: {sig:?}", run.t[k]);
                }
            }
            match &run.status {
                RunStatus::Finished => prop_assert_eq!(run.len(), scn.steps() + 1),
                RunStatus::Diverged { t, reason } => {
                    prop_assert!(!reason.is_empty());
                    prop_assert!(*t > run.t_last());
                }
                RunStatus::Running => prop_assert!(false, "a finished simulate() left the run running"),
            }
        }
    }

    #[test]
    fn set_then_get_round_trips_any_finite_gain(v in -1e6f64..1e6, key in prop::sample::select(vec!["smc.sigma", "ftsmc.sigma1", "traj.phase", "q0"])) {
        let mut s = Scenario::paper();
        s.set(key, &format!("{v:e}")).unwrap();
        let text = s.get(key).unwrap();
        let mut s2 = Scenario::paper();
        s2.set(key, &text).unwrap();
        prop_assert_eq!(s, s2);
    }
}
