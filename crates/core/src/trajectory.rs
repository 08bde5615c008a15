//! The paper's desired trajectory family (the equation after Table 1, as decided in
//! EQUATIONS.md): θd_i = c_i + A_i sin(ω_i t + φ_i). Keys `traj.*`.

use crate::NJ;
use serde::{Deserialize, Serialize};

/// Parameters of θd_i(t) = offset_i + amplitude_i · sin(omega_i · t + phase_i).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Trajectory {
    /// c (rad)
    #[serde(with = "crate::scenario::j3")]
    pub offset: [f64; NJ],
    /// A (rad)
    #[serde(with = "crate::scenario::j3")]
    pub amplitude: [f64; NJ],
    /// ω (rad/s)
    #[serde(with = "crate::scenario::j3")]
    pub omega: [f64; NJ],
    /// φ (rad)
    #[serde(with = "crate::scenario::j3")]
    pub phase: [f64; NJ],
}

/// θd, θ̇d, θ̈d at one time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Desired {
    pub q: [f64; NJ],
    pub dq: [f64; NJ],
    pub ddq: [f64; NJ],
}

impl Trajectory {
    /// The paper's trajectory: c = (−0.4, −1, −0.4), A = (1, 0.6, 1), ω = (π/6, π/6, 0.2π),
    /// φ = π/2.
    pub fn paper() -> Self {
        use std::f64::consts::{FRAC_PI_2, PI};
        Trajectory {
            offset: [-0.4, -1.0, -0.4],
            amplitude: [1.0, 0.6, 1.0],
            omega: [PI / 6.0, PI / 6.0, 0.2 * PI],
            phase: [FRAC_PI_2; NJ],
        }
    }

    #[inline]
    pub fn at(&self, t: f64) -> Desired {
        let mut d = Desired::default();
        for i in 0..NJ {
            let (s, c) = (self.omega[i] * t + self.phase[i]).sin_cos();
            let a = self.amplitude[i];
            let w = self.omega[i];
            d.q[i] = self.offset[i] + a * s;
            d.dq[i] = a * w * c;
            d.ddq[i] = -a * w * w * s;
        }
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_trajectory_starts_where_the_paper_says() {
        let d = Trajectory::paper().at(0.0);
        let want = [0.6, -0.4, 0.6];
        for i in 0..NJ {
            assert!((d.q[i] - want[i]).abs() < 1e-15);
            assert!(d.dq[i].abs() < 1e-15);
        }
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let tr = Trajectory::paper();
        let (t, h) = (3.7, 1e-5);
        let (a, b, c) = (tr.at(t - h), tr.at(t), tr.at(t + h));
        for i in 0..NJ {
            assert!(((c.q[i] - a.q[i]) / (2.0 * h) - b.dq[i]).abs() < 1e-8);
            assert!(((c.dq[i] - a.dq[i]) / (2.0 * h) - b.ddq[i]).abs() < 1e-8);
        }
    }
}
