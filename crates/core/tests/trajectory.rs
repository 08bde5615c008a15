//! The desired trajectory of the paper preset: where it starts, the per-stage angle addition
//! and its derivatives.

use smclab_core::trajectory::StageRotations;
use smclab_core::{Scenario, NJ};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

#[test]
fn paper_trajectory_starts_where_the_paper_says() {
    let d = Scenario::paper().traj.at(0.0);
    let want = [0.6, -0.4, 0.6];
    for i in 0..NJ {
        assert!((d.q[i] - want[i]).abs() < 1e-15);
        assert!(d.dq[i].abs() < 1e-15);
    }
}

#[test]
fn stage_rotations_agree_with_direct_evaluation() {
    let tr = Scenario::paper().traj;
    let h = 1e-3;
    let rot = StageRotations::new(&tr, h);
    for k in [0usize, 1, 777, 29_999] {
        let t0 = k as f64 * h;
        let base = tr.phase_at(t0);
        for c in [0.0, 0.5, 0.75, 1.0, 0.3] {
            let a = tr.from_phase(&rot.advance(&tr, &base, t0, h, c));
            let b = tr.at(t0 + c * h);
            for i in 0..NJ {
                assert!((a.q[i] - b.q[i]).abs() < 1e-14 && (a.dq[i] - b.dq[i]).abs() < 1e-14);
            }
        }
    }
}

#[test]
fn derivatives_match_finite_differences() {
    let tr = Scenario::paper().traj;
    let (t, h) = (3.7, 1e-5);
    let (a, b, c) = (tr.at(t - h), tr.at(t), tr.at(t + h));
    for i in 0..NJ {
        assert!(((c.q[i] - a.q[i]) / (2.0 * h) - b.dq[i]).abs() < 1e-8);
        assert!(((c.dq[i] - a.dq[i]) / (2.0 * h) - b.ddq[i]).abs() < 1e-8);
    }
}
