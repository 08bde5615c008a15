//! Beyond the paper's idealisation: actuator limits, a digital controller (zero-order hold),
//! measurement noise and the boundary layer, each against a small independent computation, and
//! each "off" value leaving the paper's runs bit for bit as before.

#![allow(clippy::unwrap_used)]
use nalgebra::Vector3;
use smclab_core::metrics::{error_stats, torque_total_variation};
use smclab_core::{share, simulate, Controller, ControllerId, Puma560, Run, Scenario};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

mod common;
use common::fingerprint;

fn paper(t_end: f64, sets: &[(&str, &str)]) -> Scenario {
    let mut scn = Scenario::paper();
    scn.t_end = t_end;
    for (k, v) in sets {
        scn.set(k, v).unwrap();
    }
    scn.validate().unwrap();
    scn
}

#[test]
fn off_values_set_explicitly_leave_the_paper_run_bit_identical() {
    let scn = paper(
        10.0,
        &[
            ("actuator.tau_max", "0"),
            ("actuator.rate_max", "0"),
            ("control.sample_time", "0"),
            ("noise.theta", "0"),
            ("noise.theta_dot", "0"),
            ("noise.seed", "12345"),
            ("smc.boundary", "0"),
            ("nftsmc.boundary", "0"),
        ],
    );
    assert_eq!(
        fingerprint(&simulate(&scn, ControllerId::Smc).unwrap()),
        0x4a2a_3c29_9755_33c8
    );
    assert_eq!(
        fingerprint(&simulate(&scn, ControllerId::Nftsmc).unwrap()),
        0x444e_eca2_8808_102f
    );
    assert_eq!(
        share::encode(&scn),
        "v=1&preset=paper&t_end=10&noise.seed=12345"
    );
}

#[test]
fn saturation_bounds_the_applied_torque_and_passes_it_below_the_limit() {
    let scn = paper(3.0, &[("actuator.tau_max", "50,60,20")]);
    let max = [50.0, 60.0, 20.0];
    for id in ControllerId::ALL {
        let run = simulate(&scn, id).unwrap();
        let mut saturated = 0;
        for k in 0..run.len() {
            for j in 0..3 {
                let (c, a) = (run.tau_cmd[k][j], run.tau[k][j]);
                // independent clamp: min(max(c, −τmax), τmax)
                let want = c.max(-max[j]).min(max[j]);
                assert_eq!(a.to_bits(), want.to_bits(), "{id} t {} j {j}", run.t[k]);
                assert!(a.abs() <= max[j]);
                saturated += (c.abs() > max[j]) as usize;
            }
        }
        assert!(saturated > 0, "{id}: the limit is never reached");
    }
    // A limit nothing reaches gives the continuous law's run through the general loop (the
    // nominal model re-evaluated per stage, the plant from the applied torque): the same E_j to
    // 1e-9 for SMC and NFTSMC (FTSMC's late chatter is decided by rounding, EQUATIONS.md).
    let loose = paper(5.0, &[("actuator.tau_max", "1e6")]);
    let base = paper(5.0, &[]);
    for id in [ControllerId::Smc, ControllerId::Nftsmc] {
        let a = error_stats(&simulate(&loose, id).unwrap(), 0.0, 5.0).unwrap();
        let b = error_stats(&simulate(&base, id).unwrap(), 0.0, 5.0).unwrap();
        for j in 0..3 {
            assert!(
                (a.mean_abs[j] - b.mean_abs[j]).abs() < 1e-9 * b.mean_abs[j],
                "{id} E{}: {} vs {}",
                j + 1,
                a.mean_abs[j],
                b.mean_abs[j]
            );
        }
    }
}

#[test]
fn the_rate_limit_bounds_each_step_of_the_applied_torque() {
    // Joint 3 not rate limited (0), joints 1 and 2 at 1000 N·m/s after a 150 N·m limit.
    let scn = paper(
        2.0,
        &[
            ("actuator.tau_max", "150"),
            ("actuator.rate_max", "1000,1000,0"),
        ],
    );
    let (r, h, max) = ([1000.0, 1000.0, 0.0], scn.dt, 150.0);
    for id in ControllerId::ALL {
        let run = simulate(&scn, id).unwrap();
        assert_eq!(run.stride, 1);
        let mut bound = 0;
        for k in 0..run.len() {
            for j in 0..3 {
                // independent: the saturated command, then at most r·h away from the last step
                let target = run.tau_cmd[k][j].max(-max).min(max);
                let want = if k == 0 || r[j] == 0.0 {
                    target
                } else {
                    let prev = run.tau[k - 1][j];
                    let step = (target - prev).max(-r[j] * h).min(r[j] * h);
                    prev + step
                };
                let got = run.tau[k][j];
                assert_eq!(got.to_bits(), want.to_bits(), "{id} t {} j {j}", run.t[k]);
                if k > 0 && r[j] > 0.0 {
                    assert!((got - run.tau[k - 1][j]).abs() <= r[j] * h * (1.0 + 1e-12));
                    bound += (got != target) as usize;
                }
            }
        }
        assert!(bound > 0, "{id}: the rate limit never acts");
    }
    // A limit nothing reaches leaves SMC's and NFTSMC's E_j within 2 % of the paper's (1.0 %
    // for SMC's E2): the applied torque is then the command at the major step held over the
    // step's stages, not the command of each stage.
    let loose = paper(5.0, &[("actuator.rate_max", "1e9")]);
    let base = paper(5.0, &[]);
    for id in [ControllerId::Smc, ControllerId::Nftsmc] {
        let a = error_stats(&simulate(&loose, id).unwrap(), 0.0, 5.0).unwrap();
        let b = error_stats(&simulate(&base, id).unwrap(), 0.0, 5.0).unwrap();
        for j in 0..3 {
            assert!(
                (a.mean_abs[j] - b.mean_abs[j]).abs() < 2e-2 * b.mean_abs[j],
                "{id} E{}: {} vs {}",
                j + 1,
                a.mean_abs[j],
                b.mean_abs[j]
            );
        }
    }
    let mut bad = Scenario::paper();
    bad.set("actuator.rate_max", "-1").unwrap();
    assert_eq!(bad.validate().unwrap_err()[0].key, "actuator.rate_max");
}

/// The command of the law at a logged sample, computed here: w from the law, τ = M̂w + ĥ + Ĝ.
fn command_at(scn: &Scenario, run: &Run, k: usize) -> [f64; 3] {
    let law = scn.controller(run.controller);
    let des = scn.traj.at(run.t[k]);
    let cmd = law.command(&run.e[k], &run.de[k], &des.ddq, &run.z[k]);
    let d = Puma560::nominal().dynamics(&run.q[k], &run.dq[k]);
    (d.m * Vector3::from(cmd.w) + d.h + d.g).into()
}

#[test]
fn a_digital_controller_holds_its_command_between_samples() {
    let scn = paper(2.0, &[("control.sample_time", "0.01")]);
    for id in ControllerId::ALL {
        let run = simulate(&scn, id).unwrap();
        let mut changes = 0;
        for k in 0..run.len() {
            let k0 = k - k % 10;
            // piecewise constant over each Ts = 10 steps, torque and surface alike
            assert_eq!(run.tau_cmd[k], run.tau_cmd[k0], "{id} t {}", run.t[k]);
            assert_eq!(run.s[k], run.s[k0]);
            if k % 10 == 0 && k > 0 {
                changes += (run.tau_cmd[k] != run.tau_cmd[k - 1]) as usize;
                // at a sample, the held command is the law at that sample's state
                let want = command_at(&scn, &run, k);
                for j in 0..3 {
                    let got = run.tau_cmd[k][j];
                    assert!(
                        (got - want[j]).abs() <= 1e-9 * (1.0 + want[j].abs()),
                        "{got} {want:?}"
                    );
                }
            }
            // the super-twisting state integrates a held rate: v is linear within a sample
            if id == ControllerId::Ftsmc && k % 10 >= 2 {
                for j in 0..3 {
                    let d2 = run.z[k][j] - 2.0 * run.z[k - 1][j] + run.z[k - 2][j];
                    assert!(d2.abs() < 1e-12, "{d2}");
                }
            }
        }
        assert!(changes > 150, "{id}: {changes} changes in 200 samples");
    }
    // The continuous law changes its command at every step.
    let cont = simulate(&paper(0.1, &[]), ControllerId::Smc).unwrap();
    assert!((1..cont.len()).all(|k| cont.tau[k] != cont.tau[k - 1]));
    // Ts must be a multiple of h.
    let mut bad = Scenario::paper();
    bad.set("control.sample_time", "0.0015").unwrap();
    let errs = bad.validate().unwrap_err();
    assert!(errs[0].key == "control.sample_time" && errs[0].message.contains("multiple"));
}

#[test]
fn noise_is_reproducible_by_seed_and_has_the_set_deviation() {
    let noisy = |seed: &str| {
        paper(
            2.0,
            &[
                ("noise.theta", "1e-4"),
                ("noise.theta_dot", "2e-3"),
                ("noise.seed", seed),
            ],
        )
    };
    let a = simulate(&noisy("7"), ControllerId::Smc).unwrap();
    let b = simulate(&noisy("7"), ControllerId::Smc).unwrap();
    let c = simulate(&noisy("8"), ControllerId::Smc).unwrap();
    assert_eq!(fingerprint(&a), fingerprint(&b), "same seed, same run");
    assert_ne!(
        fingerprint(&a),
        fingerprint(&c),
        "another seed, another run"
    );
    // Recorded natively; the wasm32 build must give the same bits (the share link's promise).
    assert_eq!(
        fingerprint(&a),
        NOISY_SMC_SEED_7,
        "{:#018x}",
        fingerprint(&a)
    );
    // The controller's s is computed from the noisy measurement: s − (ė + c e) = n_θ̇ + c n_θ,
    // zero-mean with deviation √(σθ̇² + c²σθ²) = √(4e-6 + 4e-8).
    let want = (4e-6f64 + 4e-8).sqrt();
    for j in 0..3 {
        let dev: Vec<f64> = (0..a.len())
            .map(|k| a.s[k][j] - (a.de[k][j] + 2.0 * a.e[k][j]))
            .collect();
        let n = dev.len() as f64;
        let mean = dev.iter().sum::<f64>() / n;
        let sd = (dev.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n).sqrt();
        assert!(mean.abs() < 0.1 * want, "{mean}");
        assert!(
            (sd / want - 1.0).abs() < 0.05,
            "joint {}: {sd} vs {want}",
            j + 1
        );
    }
    // Noise is what the controller sees, not the plant: the logged e stays the true error, and
    // the run still tracks about as the exact one does.
    let e = error_stats(&a, 1.0, 2.0).unwrap();
    let exact = error_stats(
        &simulate(&paper(2.0, &[]), ControllerId::Smc).unwrap(),
        1.0,
        2.0,
    )
    .unwrap();
    for j in 0..3 {
        assert!(
            (e.max_abs[j] - exact.max_abs[j]).abs() < 0.1 * exact.max_abs[j],
            "{:?} vs {:?}",
            e.max_abs,
            exact.max_abs
        );
    }
    // Bad seeds are named.
    let mut bad = Scenario::paper();
    bad.set("noise.seed", "1.5").unwrap();
    assert_eq!(bad.validate().unwrap_err()[0].key, "noise.seed");
}

const NOISY_SMC_SEED_7: u64 = 0x0ab4_c5cd_8d2f_366d;

#[test]
fn a_boundary_layer_replaces_sgn_by_sat_and_calms_the_torque() {
    // The law with φ = 0.05 at a point inside and outside the layer, by hand:
    // w = θ̈d − c ė − (Σ+ξ) clamp(s/φ, −1, 1), s = ė + c e.
    let scn = paper(
        10.0,
        &[("smc.boundary", "0.05"), ("nftsmc.boundary", "0.05")],
    );
    let law = scn.controller(ControllerId::Smc);
    for &(e, de) in &[(0.01, -0.015), (0.3, 0.1), (-0.2, 0.0), (0.0, 0.0)] {
        let s: f64 = de + 2.0 * e;
        let sat = (s / 0.05).clamp(-1.0, 1.0);
        let w = law.command(&[e; 3], &[de; 3], &[0.3; 3], &[0.0; 3]).w[1];
        assert!(
            (w - (0.3 - 2.0 * de - 20.01 * sat)).abs() < 1e-12,
            "{e} {de}: {w}"
        );
    }
    let nft = scn.controller(ControllerId::Nftsmc);
    let (e, de) = (0.004f64, -0.01f64);
    let s = e + de.signum() * de.abs().powf(5.0 / 3.0) / 2.0;
    let w = nft.command(&[e; 3], &[de; 3], &[0.0; 3], &[0.0; 3]).w[0];
    let want = -2.0 * 0.6 * de.signum() * de.abs().powf(2.0 - 5.0 / 3.0) - 20.01 * (s / 0.05);
    assert!((w - want).abs() < 1e-12, "{w} {want}");
    // The chattering remedy: SMC's torque variation drops by more than 5×.
    let base = paper(10.0, &[]);
    for id in [ControllerId::Smc, ControllerId::Nftsmc] {
        let tv = |s: &Scenario| torque_total_variation(&simulate(s, id).unwrap(), 0.0, 10.0);
        let (with, without) = (tv(&scn), tv(&base));
        for j in 0..3 {
            assert!(
                with[j] * 5.0 < without[j],
                "{id} τ{}: {} vs {}",
                j + 1,
                with[j],
                without[j]
            );
        }
    }
    let mut bad = Scenario::paper();
    bad.set("smc.boundary", "-0.1").unwrap();
    assert_eq!(bad.validate().unwrap_err()[0].key, "smc.boundary");
}

#[test]
fn the_new_keys_travel_in_share_links() {
    let scn = paper(
        10.0,
        &[
            ("actuator.tau_max", "50,60,20"),
            ("actuator.rate_max", "500,0,250"),
            ("control.sample_time", "0.01"),
            ("noise.theta", "1e-4"),
            ("noise.theta_dot", "2e-3"),
            ("noise.seed", "7"),
            ("smc.boundary", "0.05"),
            ("nftsmc.boundary", "0.02"),
        ],
    );
    let frag = share::encode(&scn);
    for part in [
        "actuator.tau_max=50,60,20",
        "actuator.rate_max=500,0,250",
        "control.sample_time=0.01",
        "noise.theta=0.0001",
        "noise.theta_dot=0.002",
        "noise.seed=7",
        "smc.boundary=0.05",
        "nftsmc.boundary=0.02",
    ] {
        assert!(frag.contains(part), "{part} missing from {frag}");
    }
    let back = share::decode(&frag);
    assert!(back.rejected.is_empty(), "{:?}", back.rejected);
    assert_eq!(back.scenario, scn);
    // And a scenario file written by the app (to_json_pretty) reads back.
    let json = scn.to_json_pretty();
    assert_eq!(Scenario::from_json(&json).unwrap(), scn);
}

#[test]
fn every_key_is_documented_in_the_repository_parameters_md() {
    const DOC: &str = include_str!("../../../docs/PARAMETERS.md");
    for p in smclab_core::params::PARAMS {
        assert!(
            DOC.contains(&format!("| `{}` |", p.key)),
            "docs/PARAMETERS.md lacks {}",
            p.key
        );
    }
}
