//! Fig. 3's marks of the paper's times (reaching, convergence, eq. 15's T_s) and Fig. 5's
//! commanded torque beside the applied one, driven headless (egui_kittest) and read back from
//! the hook's curves and traces.

mod common;
use common::settle;
use egui_kittest::Harness;
use smclab_app::TunerApp;
use smclab_core::checks::run_checks;
use smclab_core::theory::DEFAULT_SLIDING_TOL;
use smclab_core::{presets, ControllerId, Scenario};

fn harness(scn: Scenario) -> Harness<'static, TunerApp> {
    let mut h = common::harness_for(TunerApp::with_scenario(scn, "test".into()));
    settle(&mut h);
    h.state_mut().playback.playing = false;
    h.state_mut().plots.joints = [true; 3];
    for _ in 0..3 {
        h.step();
    }
    h
}

fn preset(name: &str, t_end: f64) -> Scenario {
    let mut scn = presets::get(name).expect("a preset").scenario();
    scn.t_end = t_end;
    scn
}

/// The marks drawn on Fig. 3 equal `run_checks`' times, mark for mark, and nothing else is
/// marked: what the Theory tab shows.
fn marks_equal_the_checks(h: &Harness<'static, TunerApp>) -> usize {
    let state = h.state();
    let scn = &state.runs.scenario;
    let mut eq15 = 0;
    for j in 0..3 {
        let row = &state.plots.drawn[&format!("e:{}", j + 1)];
        let marks: Vec<&String> = row
            .curves
            .keys()
            .filter(|k| k.starts_with("mark:"))
            .collect();
        let mut want = 0;
        for c in ControllerId::ALL {
            let run = state.runs.slot(c).run.clone().expect("a run");
            let rc = run_checks(&scn.controller(c), &run, DEFAULT_SLIDING_TOL);
            let jc = &rc.joints[j];
            for (kind, t) in [
                ("reach", jc.reaching_time),
                ("converged", jc.converged_at),
                ("eq15", jc.eq15.as_ref().and_then(|e| e.total())),
            ] {
                let key = format!("mark:{kind}:{}", c.as_str());
                match (t.filter(|&t| t <= scn.t_end), row.curves.get(&key)) {
                    (Some(t), Some(p)) => {
                        assert_eq!(p[0][0].to_bits(), t.to_bits(), "{key} joint {}", j + 1);
                        // Its label at the plot's top edge.
                        let [_, _, y0, y1] = row.bounds;
                        assert!(p[0][1] > y0 + 0.5 * (y1 - y0), "{key}: {p:?} in {y0}..{y1}");
                        want += 1;
                        eq15 += (kind == "eq15") as usize;
                    }
                    (None, None) => {}
                    (t, p) => panic!("{key} joint {}: checks {t:?}, drawn {p:?}", j + 1),
                }
            }
            assert!(
                jc.reaching_time.is_some(),
                "{c} reaches s = 0 on joint {}",
                j + 1
            );
        }
        assert_eq!(marks.len(), want, "joint {}: {marks:?}", j + 1);
    }
    eq15
}

#[test]
fn fig_3_marks_the_reaching_and_convergence_times_and_eq_15s_bound() {
    // |e(0)| = (1.6, 1.4, 1.6) rad > ϕ = 1: eq. 15 applies to FTSMC on every joint.
    let h = harness(preset("large-initial-error", 6.0));
    assert_eq!(marks_equal_the_checks(&h), 3, "T_s on every joint");
    let row = &h.state().plots.drawn["e:1"];
    assert!(row.curves.contains_key("mark:eq15:ftsmc"));
    assert!(row.curves.contains_key("mark:reach:smc"));
    // Only on Fig. 3.
    for fig in ["theta", "tau", "s"] {
        let row = &h.state().plots.drawn[&format!("{fig}:1")];
        assert!(!row.curves.keys().any(|k| k.starts_with("mark:")), "{fig}");
    }
}

#[test]
fn without_eq_15_no_bound_is_drawn() {
    // The paper preset: |e(0)| = (0.6, 0.4, 0.6) rad ≤ ϕ = 1, so eq. 15 does not apply.
    let h = harness(preset("paper", 3.0));
    assert_eq!(marks_equal_the_checks(&h), 0);
    for j in 1..=3 {
        let row = &h.state().plots.drawn[&format!("e:{j}")];
        assert!(!row.curves.contains_key("mark:eq15:ftsmc"), "joint {j}");
        assert!(row.curves.contains_key("mark:reach:ftsmc"), "joint {j}");
    }
}

#[test]
fn fig_5_draws_the_commanded_torque_only_where_the_limit_clipped_it() {
    let h = harness(preset("torque-limit-40", 2.0));
    let mut drawn = 0;
    for j in 0..3 {
        let row = &h.state().plots.drawn[&format!("tau:{}", j + 1)];
        for c in ControllerId::ALL {
            // Drawn exactly where some sample's commanded torque differs from the applied one.
            let run = h.state().runs.slot(c).run.clone().expect("a run");
            let clipped = (0..run.len()).any(|k| run.tau_cmd[k][j] != run.tau[k][j]);
            let shown = row.traces.contains(&format!("commanded:{}", c.as_str()));
            assert_eq!(shown, clipped, "{c} joint {}: {:?}", j + 1, row.traces);
            drawn += shown as usize;
        }
    }
    // Joints 1 and 2 of every law ask more than 40 N·m at the start.
    assert!(drawn >= 6, "{drawn}");
    // No actuator limit: τ_cmd = τ everywhere, no second trace (the paper's figure unchanged).
    let h = harness(preset("paper", 2.0));
    for j in 1..=3 {
        let row = &h.state().plots.drawn[&format!("tau:{j}")];
        assert_eq!(row.traces.len(), 3, "joint {j}: {:?}", row.traces);
        assert!(!row.traces.iter().any(|t| t.starts_with("commanded")));
    }
}
