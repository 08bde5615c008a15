//! The PUMA560 model against the spec: structure (M SPD, h = Christoffel symbols of M, energy
//! conservation) and values (reference/dynamics.json within 1e-9), and ode3's order.

#![allow(clippy::unwrap_used)]
mod common;
use common::*;
use nalgebra::{Matrix3, Vector3};
use smclab_core::integrator::Integrator;
use smclab_core::model::{solve_sym3, Puma560, Trig};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

#[test]
fn matches_reference_dynamics_within_1e9() {
    let doc = json(DYNAMICS_JSON);
    let cases = doc["cases"].as_array().unwrap();
    assert!(cases.len() >= 5);
    let model = Puma560::nominal();
    for c in cases {
        let q = v3(&c["theta"]);
        let dq = v3(&c["theta_dot"]);
        let d = model.dynamics(&q, &dq);
        for i in 0..3 {
            let mrow = v3(&c["M"][i]);
            for j in 0..3 {
                assert!(
                    (d.m[(i, j)] - mrow[j]).abs() < 1e-9,
                    "M[{i}][{j}] at {q:?}: {} vs {}",
                    d.m[(i, j)],
                    mrow[j]
                );
            }
            assert!(
                (d.h[i] - v3(&c["h"])[i]).abs() < 1e-9,
                "h[{i}] at {q:?}: {} vs {}",
                d.h[i],
                v3(&c["h"])[i]
            );
            assert!((d.g[i] - v3(&c["G"])[i]).abs() < 1e-9, "G[{i}] at {q:?}");
        }
    }
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let model = Puma560::nominal();
    let mut rng = Lcg(7);
    for _ in 0..500 {
        let q = rng.v3(-std::f64::consts::PI, std::f64::consts::PI);
        let m = model.mass_matrix(&Trig::new(&q));
        assert_eq!(m, m.transpose());
        // Sylvester's criterion.
        let m1 = m[(0, 0)];
        let m2 = m[(0, 0)] * m[(1, 1)] - m[(0, 1)] * m[(1, 0)];
        assert!(
            m1 > 0.0 && m2 > 0.0 && m.determinant() > 0.0,
            "not SPD at {q:?}: {m}"
        );
    }
}

fn mass(q: &[f64; 3]) -> Matrix3<f64> {
    Puma560::nominal().mass_matrix(&Trig::new(q))
}

#[test]
fn coriolis_equals_christoffel_symbols_of_m() {
    // h_i = Σ_jk c_ijk θ̇j θ̇k with c_ijk = ½(∂M_ij/∂θk + ∂M_ik/∂θj − ∂M_jk/∂θi).
    let model = Puma560::nominal();
    let mut rng = Lcg(11);
    let eps = 1e-6;
    for _ in 0..50 {
        let q = rng.v3(-3.0, 3.0);
        let dq = rng.v3(-2.0, 2.0);
        let dm: Vec<Matrix3<f64>> = (0..3)
            .map(|k| {
                let (mut qp, mut qm) = (q, q);
                qp[k] += eps;
                qm[k] -= eps;
                (mass(&qp) - mass(&qm)) / (2.0 * eps)
            })
            .collect();
        let mut h = Vector3::zeros();
        for i in 0..3 {
            for j in 0..3 {
                for k in 0..3 {
                    let c = 0.5 * (dm[k][(i, j)] + dm[j][(i, k)] - dm[i][(j, k)]);
                    h[i] += c * dq[j] * dq[k];
                }
            }
        }
        let got = model.coriolis(&Trig::new(&q), &dq);
        assert!(
            (got - h).norm() < 1e-7,
            "at q={q:?} dq={dq:?}: {got} vs {h}"
        );
    }
}

#[test]
fn gravity_is_the_gradient_of_the_potential() {
    let model = Puma560::nominal();
    let mut rng = Lcg(3);
    for _ in 0..50 {
        let q = rng.v3(-3.0, 3.0);
        let g = model.gravity(&Trig::new(&q));
        for k in 0..3 {
            let (mut qp, mut qm) = (q, q);
            qp[k] += 1e-6;
            qm[k] -= 1e-6;
            let num = (model.potential(&qp) - model.potential(&qm)) / 2e-6;
            assert!(
                (num - g[k]).abs() < 1e-6,
                "∂V/∂θ{} = {num} vs G = {}",
                k + 1,
                g[k]
            );
        }
    }
}

/// Free motion: M θ̈ + h + G = 0, state (θ, θ̇).
fn free_motion(t_end: f64, h: f64, integ: Integrator, y0: [f64; 6]) -> [f64; 6] {
    let model = Puma560::nominal();
    let mut f = |_c: f64, y: &[f64; 6]| -> [f64; 6] {
        let q = [y[0], y[1], y[2]];
        let dq = [y[3], y[4], y[5]];
        let d = model.dynamics(&q, &dq);
        let ddq = solve_sym3(&d.m, &(-d.h - d.g));
        [dq[0], dq[1], dq[2], ddq[0], ddq[1], ddq[2]]
    };
    let mut y = y0;
    let n = (t_end / h).round() as usize;
    for k in 0..n {
        let _ = k;
        let k1 = f(0.0, &y);
        y = integ.step(&mut f, &y, &k1, h);
    }
    y
}

fn energy(y: &[f64; 6]) -> f64 {
    let model = Puma560::nominal();
    let q = [y[0], y[1], y[2]];
    let dq = Vector3::new(y[3], y[4], y[5]);
    0.5 * dq.dot(&(mass(&q) * dq)) + model.potential(&q)
}

#[test]
fn energy_is_conserved_in_free_motion() {
    let y0 = [0.3, -0.8, 0.5, 1.0, -0.5, 0.8];
    let e0 = energy(&y0);
    let y = free_motion(5.0, 1e-3, Integrator::Ode3, y0);
    // The arm swings through a large range (several joules of exchange) while E stays put.
    let rel = (energy(&y) - e0).abs() / e0.abs();
    assert!(rel < 1e-6, "relative energy drift {rel}");
    assert!((y[1] - y0[1]).abs() > 0.1, "the arm must have moved");
}

#[test]
fn ode3_error_falls_about_8x_when_h_halves() {
    let y0 = [0.3, -0.8, 0.5, 1.0, -0.5, 0.8];
    let t_end = 1.0;
    let exact = free_motion(t_end, 1e-4, Integrator::Rk4, y0);
    let err = |h: f64| {
        let y = free_motion(t_end, h, Integrator::Ode3, y0);
        (0..6).map(|i| (y[i] - exact[i]).abs()).fold(0.0, f64::max)
    };
    let (e1, e2) = (err(0.02), err(0.01));
    let ratio = e1 / e2;
    assert!(
        (6.5..10.0).contains(&ratio),
        "error ratio {ratio} ({e1:e} → {e2:e}), want ≈ 8"
    );
}
