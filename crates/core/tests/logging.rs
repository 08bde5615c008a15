//! A run that logs only what the metrics read (`sim::Logging::Metrics`: the CLI's tables,
//! sweeps, the tuner, the browser's workers) has the same metrics as a fully logged one, bit for
//! bit, on the paper's path and on the realistic one (actuator limits, sampling, noise), for a
//! run that diverges, and for a horizon that logs every k-th step; its other columns are empty.

#![allow(clippy::unwrap_used)]
use smclab_core::job::Outcome;
use smclab_core::metrics::Summary;
use smclab_core::sim::{simulate_logging, Logging};
use smclab_core::{presets, ControllerId, Run, RunStatus, Scenario, Simulator};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

fn both(scn: &Scenario, id: ControllerId, cap: usize) -> (Run, Run) {
    let run = |logging| {
        let mut sim = Simulator::with_logging(scn, id, cap, logging).unwrap();
        sim.advance(usize::MAX);
        sim.into_run()
    };
    (run(Logging::Full), run(Logging::Metrics))
}

/// The metrics run agrees with the full one on everything it keeps and keeps nothing else.
fn same_metrics(full: &Run, lean: &Run, what: &str) {
    assert!(!full.is_empty(), "{what}");
    assert_eq!(Summary::of(full), Summary::of(lean), "{what}");
    assert_eq!(Outcome::of(full), Outcome::of(lean), "{what}");
    assert_eq!(full.status, lean.status, "{what}");
    assert_eq!(full.totals, lean.totals, "{what}");
    assert_eq!(
        (full.t.as_slice(), full.e.as_slice()),
        (lean.t.as_slice(), lean.e.as_slice()),
        "{what}"
    );
    assert_eq!(
        (full.stride, full.dt, full.planned_samples),
        (lean.stride, lean.dt, lean.planned_samples)
    );
    for (name, col) in [
        ("qd", &lean.qd),
        ("dqd", &lean.dqd),
        ("q", &lean.q),
        ("dq", &lean.dq),
        ("de", &lean.de),
        ("tau", &lean.tau),
        ("s", &lean.s),
        ("z", &lean.z),
        ("d", &lean.d),
        ("tau_cmd", &lean.tau_cmd),
    ] {
        assert!(
            col.is_empty() && col.capacity() == 0,
            "{what}: {name} is kept"
        );
    }
}

#[test]
fn the_paper_and_the_hardware_presets_give_the_same_metrics_logging_only_t_and_e() {
    let mut paper = Scenario::paper();
    paper.t_end = 4.0;
    let mut scenarios = vec![("paper".to_string(), paper)];
    for name in [
        "torque-rate-limit-1000",
        "sensor-noise",
        "digital-10ms",
        "inertia-error-30",
    ] {
        let mut scn = presets::get(name).unwrap().scenario();
        scn.t_end = 4.0;
        scenarios.push((name.to_string(), scn));
    }
    for (name, scn) in &scenarios {
        for id in ControllerId::ALL {
            let (full, lean) = both(scn, id, usize::MAX);
            assert_eq!(full.status, RunStatus::Finished, "{name} {id}");
            same_metrics(&full, &lean, &format!("{name} {id}"));
        }
    }
}

#[test]
fn a_diverging_run_and_a_capped_one_too() {
    let mut scn = Scenario::paper();
    (scn.t_end, scn.dt) = (1.0, 0.01);
    scn.set("ftsmc.sigma1", "1e5").unwrap();
    let (full, lean) = both(&scn, ControllerId::Ftsmc, usize::MAX);
    assert!(full.diverged().is_some(), "{:?}", full.status);
    same_metrics(&full, &lean, "diverged");
    let mut scn = Scenario::paper();
    scn.t_end = 3.0;
    let (full, lean) = both(&scn, ControllerId::Nftsmc, 101);
    assert_eq!(full.stride, 30);
    same_metrics(&full, &lean, "every 30th step");
    // The public shorthand is the same run.
    let short = simulate_logging(&scn, ControllerId::Smc, Logging::Metrics).unwrap();
    let lean = smclab_core::simulate_metrics(&scn, ControllerId::Smc).unwrap();
    assert_eq!(short, lean);
    same_metrics(
        &smclab_core::simulate(&scn, ControllerId::Smc).unwrap(),
        &lean,
        "simulate",
    );
}
