//! Long horizons (issue 12): above `MAX_SAMPLES` a run logs every k-th step, so memory is
//! bounded, while the whole-run metrics are accumulated over every step and stay exact.

#![allow(clippy::unwrap_used)]
use smclab_core::metrics::Summary;
use smclab_core::sim::MAX_SAMPLES;
use smclab_core::{ControllerId, RunStatus, Scenario, Simulator};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

fn run(scn: &Scenario, id: ControllerId, cap: usize) -> smclab_core::Run {
    let mut sim = Simulator::with_sample_cap(scn, id, cap).unwrap();
    sim.advance(usize::MAX);
    sim.into_run()
}

#[test]
fn a_capped_run_logs_every_kth_step_and_its_metrics_are_those_of_every_step() {
    let mut scn = Scenario::paper();
    scn.t_end = 10.0; // 10 000 steps
    for id in ControllerId::ALL {
        let full = run(&scn, id, usize::MAX);
        let capped = run(&scn, id, 1_001);
        assert_eq!((full.stride, capped.stride), (1, 10), "{id}");
        assert_eq!(full.len(), 10_001);
        assert_eq!(capped.len(), 1_001);
        assert_eq!(capped.status, RunStatus::Finished);
        assert!((capped.dt - 0.01).abs() < 1e-15, "samples 10 ms apart");
        for k in [0, 1, 500, 1_000] {
            assert_eq!(capped.t[k], full.t[10 * k]);
            assert_eq!(capped.e[k], full.e[10 * k]);
            assert_eq!(capped.tau[k], full.tau[10 * k]);
        }
        // Whole-run metrics over every step, bit for bit.
        let (a, b) = (Summary::of(&full).unwrap(), Summary::of(&capped).unwrap());
        assert_eq!(a.mean_abs_error, b.mean_abs_error, "{id}");
        assert_eq!(a.mean_square_error, b.mean_square_error);
        assert_eq!(a.rms_error, b.rms_error);
        assert_eq!(a.max_abs_error, b.max_abs_error);
        assert_eq!(a.torque_total_variation, b.torque_total_variation);
        assert_eq!(a.peak_torque, b.peak_torque);
        assert_eq!(a.settling_time, b.settling_time);
        assert_eq!(a.samples, b.samples);
        assert_eq!(capped.index_at(5.0), 500);
    }
}

#[test]
fn whole_run_metrics_from_the_steps_equal_those_from_the_logged_samples() {
    // Uncapped (the paper's 30 s), the online totals and the per-sample metrics agree exactly.
    let scn = Scenario::paper();
    let r = run(&scn, ControllerId::Ftsmc, MAX_SAMPLES);
    assert_eq!(r.stride, 1);
    let s = Summary::of(&r).unwrap();
    let all = smclab_core::metrics::error_stats(&r, 0.0, r.t_last()).unwrap();
    assert_eq!(s.mean_abs_error, all.mean_abs);
    assert_eq!(s.max_abs_error, all.max_abs);
    let tv = smclab_core::metrics::torque_total_variation(&r, 0.0, r.t_last());
    assert_eq!(s.torque_total_variation, tv);
    assert_eq!(
        s.settling_time,
        smclab_core::metrics::settling_time(&r, smclab_core::metrics::SETTLE_TOL)
    );
}

#[test]
fn the_longest_horizon_keeps_at_most_max_samples() {
    let mut scn = Scenario::paper();
    scn.t_end = 600.0; // 600 000 steps at 1 ms, the longest accepted
    scn.controllers = vec![ControllerId::Smc];
    let sim = Simulator::new(&scn, ControllerId::Smc).unwrap();
    assert!(sim.run().planned_samples <= MAX_SAMPLES);
    assert!(
        sim.run().t.capacity() <= MAX_SAMPLES,
        "reserved up front, bounded"
    );
    let mut sim = sim;
    sim.advance(usize::MAX);
    let r = sim.into_run();
    assert_eq!(r.status, RunStatus::Finished);
    assert!(
        r.len() <= MAX_SAMPLES && r.len() > MAX_SAMPLES / 2,
        "{}",
        r.len()
    );
    assert_eq!(Summary::of(&r).unwrap().samples, 600_001);
}
