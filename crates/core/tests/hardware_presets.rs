//! The presets that teach the effects beyond the paper say what their runs show: each claim of
//! their descriptions, against the paper preset's runs (all three controllers, 30 s).

#![allow(clippy::unwrap_used)]
use smclab_core::metrics::Summary;
use smclab_core::{presets, simulate, ControllerId, Scenario};
use std::sync::OnceLock;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

const SMC: ControllerId = ControllerId::Smc;
const NFT: ControllerId = ControllerId::Nftsmc;
const FT: ControllerId = ControllerId::Ftsmc;

fn summaries(scn: &Scenario) -> [Summary; 3] {
    [SMC, NFT, FT].map(|id| Summary::of(&simulate(scn, id).unwrap()).unwrap())
}

fn paper() -> &'static [Summary; 3] {
    static P: OnceLock<[Summary; 3]> = OnceLock::new();
    P.get_or_init(|| summaries(&Scenario::paper()))
}

fn preset(name: &str) -> (Scenario, [Summary; 3]) {
    let scn = presets::get(name).unwrap().scenario();
    assert_eq!(
        scn.controllers,
        [SMC, NFT, FT],
        "{name} keeps the paper's references"
    );
    let s = summaries(&scn);
    (scn, s)
}

#[test]
fn torque_limit_40_ftsmc_winds_up_on_joint_2() {
    let (scn, [smc, nft, ft]) = preset("torque-limit-40");
    assert_eq!(scn.actuator.tau_max, [40.0; 3]);
    for s in [&smc, &nft, &ft] {
        assert!(
            s.peak_torque.iter().all(|&t| t <= 40.0),
            "{:?}",
            s.peak_torque
        );
        assert!(!s.diverged);
    }
    assert!(smc.settling_time[1].unwrap() < 29.0 && nft.settling_time[1].unwrap() < 6.0);
    assert!(ft.mean_abs_error[1] > 4.0 * smc.mean_abs_error[1].max(nft.mean_abs_error[1]));
    let run = simulate(&scn, FT).unwrap();
    let v_min = run.z.iter().map(|z| z[1]).fold(0.0, f64::min);
    let e_min = run.e.iter().map(|e| e[1]).fold(0.0, f64::min);
    assert!(v_min < -100.0 && e_min < -3.0, "{v_min} {e_min}");
    assert!(ft.settling_time[1].unwrap() < 10.0, "caught again");
}

#[test]
fn torque_rate_limit_1000_slews_the_switching_laws_and_ftsmc_loses_the_arm() {
    let (scn, [smc, nft, ft]) = preset("torque-rate-limit-1000");
    assert_eq!(scn.actuator.rate_max, [1000.0; 3]);
    assert_eq!(scn.actuator.tau_max, [0.0; 3], "no torque limit");
    let [_, p_nft, _] = paper();
    // At the limit nearly all the time: above 90 % of 1000 N·m/s × 30 s.
    for s in [&smc, &nft] {
        assert!(
            s.torque_total_variation
                .iter()
                .all(|&tv| tv > 0.9 * 1000.0 * 30.0),
            "{:?}",
            s.torque_total_variation
        );
    }
    assert!(
        smc.mean_abs_error.iter().all(|&e| e < 0.02),
        "{:?}",
        smc.mean_abs_error
    );
    let grows = nft.mean_abs_error[1] / p_nft.mean_abs_error[1];
    assert!((15.0..25.0).contains(&grows), "NFTSMC's E2 ×{grows}");
    assert!(
        ft.mean_abs_error.iter().all(|&e| e > 10.0),
        "{:?}",
        ft.mean_abs_error
    );
    assert!(!ft.diverged, "a lost arm, not a diverged simulation");
    // At 5000 N·m/s FTSMC is the best again on every joint.
    let mut fast = scn.clone();
    fast.set("actuator.rate_max", "5000").unwrap();
    let [smc, nft, ft] = summaries(&fast);
    for j in 0..3 {
        let e = ft.mean_abs_error[j];
        assert!(
            e < smc.mean_abs_error[j] && e < nft.mean_abs_error[j],
            "joint {}",
            j + 1
        );
    }
}

#[test]
fn digital_10ms_widens_every_band_and_ftsmc_stays_best() {
    let (_, got) = preset("digital-10ms");
    let p = paper();
    for (g, b) in got.iter().zip(p) {
        for j in 0..3 {
            assert!(g.steady_max_abs_error[j] > 5.0 * b.steady_max_abs_error[j]);
        }
    }
    for j in 0..3 {
        assert!(got[2].steady_max_abs_error[j] < got[1].steady_max_abs_error[j]);
        assert!(got[1].steady_max_abs_error[j] < got[0].steady_max_abs_error[j]);
        assert!(got[2].torque_total_variation[j] * 2.0 < got[0].torque_total_variation[j]);
    }
}

#[test]
fn sensor_noise_makes_the_super_twisting_torque_chatter() {
    let (_, [smc, nft, ft]) = preset("sensor-noise");
    let p = paper();
    for j in 0..3 {
        let r = smc.torque_total_variation[j] / p[0].torque_total_variation[j];
        assert!((0.7..1.2).contains(&r), "SMC τ{} variation ×{r}", j + 1);
        assert!(ft.torque_total_variation[j] > 4.0 * p[2].torque_total_variation[j]);
        assert!(ft.steady_max_abs_error[j] > 10.0 * p[2].steady_max_abs_error[j]);
        assert!(ft.steady_max_abs_error[j] < 3e-4 && nft.steady_max_abs_error[j] < 3e-4);
    }
}

#[test]
fn boundary_layer_smooths_the_torque_at_the_cost_of_accuracy() {
    let (_, [smc, nft, ft]) = preset("boundary-layer");
    let p = paper();
    for j in 0..3 {
        for (g, b) in [(&smc, &p[0]), (&nft, &p[1])] {
            assert!(
                g.torque_total_variation[j] < 1e3,
                "{:?}",
                g.torque_total_variation
            );
            assert!(g.steady_max_abs_error[j] > b.steady_max_abs_error[j]);
        }
        assert!(smc.torque_total_variation[j] < ft.torque_total_variation[j]);
        assert_eq!(ft.torque_total_variation[j], p[2].torque_total_variation[j]);
    }
}
