//! Fixed-step explicit integrators. ode3 is Simulink's: Bogacki–Shampine (EQUATIONS.md,
//! "Integration"):
//!     k1 = f(t, y),  k2 = f(t + h/2, y + h k1/2),  k3 = f(t + 3h/4, y + 3h k2/4)
//!     y⁺ = y + h (2k1/9 + k2/3 + 4k3/9)
//! The caller supplies k1 (it evaluated f at the major step to log the sample), so the
//! controller, friction and disturbance run at every stage and nothing is evaluated twice.
//! f is called as f(c, y) with c the stage's fraction of the step (t = t0 + c·h, c ∈ {½, ¾, 1}),
//! so that the caller can reuse per-step work (the desired trajectory) across stages.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Integrator {
    /// Bogacki–Shampine, 3rd order, 3 stages (Simulink ode3; the paper's).
    #[default]
    Ode3,
    /// Classical Runge–Kutta, 4th order, 4 stages.
    Rk4,
    /// Forward Euler, 1st order, 1 stage.
    Euler,
}

impl Integrator {
    pub const ALL: [Integrator; 3] = [Integrator::Ode3, Integrator::Rk4, Integrator::Euler];

    pub fn as_str(self) -> &'static str {
        match self {
            Integrator::Ode3 => "ode3",
            Integrator::Rk4 => "rk4",
            Integrator::Euler => "euler",
        }
    }

    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|i| i.as_str().eq_ignore_ascii_case(s.trim()))
    }

    /// Order of accuracy.
    pub fn order(self) -> u32 {
        match self {
            Integrator::Ode3 => 3,
            Integrator::Rk4 => 4,
            Integrator::Euler => 1,
        }
    }

    /// Advances y by one step h from t0, given k1 = f(0, y); f(c, y) is ẏ at t0 + c·h.
    #[inline]
    pub fn step<const N: usize>(
        self,
        f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
        y: &[f64; N],
        k1: &[f64; N],
        h: f64,
    ) -> [f64; N] {
        let axpy = |a: f64, k: &[f64; N]| -> [f64; N] { std::array::from_fn(|i| y[i] + a * k[i]) };
        match self {
            Integrator::Euler => axpy(h, k1),
            Integrator::Ode3 => {
                let k2 = f(0.5, &axpy(0.5 * h, k1));
                let k3 = f(0.75, &axpy(0.75 * h, &k2));
                std::array::from_fn(|i| {
                    y[i] + h * (2.0 / 9.0 * k1[i] + 1.0 / 3.0 * k2[i] + 4.0 / 9.0 * k3[i])
                })
            }
            Integrator::Rk4 => {
                let k2 = f(0.5, &axpy(0.5 * h, k1));
                let k3 = f(0.5, &axpy(0.5 * h, &k2));
                let k4 = f(1.0, &axpy(h, &k3));
                std::array::from_fn(|i| {
                    y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
                })
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// y' = −y + sin t: global error at t = 2 must fall by 2^order when h halves.
    #[test]
    fn orders_of_accuracy() {
        let exact = |t: f64| 0.5 * (t.sin() - t.cos()) + 1.5 * (-t).exp();
        for integ in Integrator::ALL {
            let err = |h: f64| {
                let f = |t: f64, y: &[f64; 1]| [-y[0] + t.sin()];
                let mut y = [1.0];
                let n = (2.0 / h).round() as usize;
                for k in 0..n {
                    let t = k as f64 * h;
                    let k1 = f(t, &y);
                    y = integ.step(&mut |c, y| f(t + c * h, y), &y, &k1, h);
                }
                (y[0] - exact(2.0)).abs()
            };
            let ratio = err(0.02) / err(0.01);
            let want = 2f64.powi(integ.order() as i32);
            assert!(
                (ratio / want - 1.0).abs() < 0.1,
                "{integ:?}: ratio {ratio}, want {want}"
            );
        }
    }
}
