//! The paper's desired trajectory family (the equation after Table 1, as decided in
//! EQUATIONS.md): θd_i = c_i + A_i sin(ω_i t + φ_i). Keys `traj.*`.

use crate::NJ;
use serde::{Deserialize, Serialize};

/// Parameters of θd_i(t) = offset_i + amplitude_i · sin(omega_i · t + phase_i).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Trajectory {
    /// c (rad)
    #[serde(with = "crate::joint")]
    pub offset: [f64; NJ],
    /// A (rad)
    #[serde(with = "crate::joint")]
    pub amplitude: [f64; NJ],
    /// ω (rad/s)
    #[serde(with = "crate::joint")]
    pub omega: [f64; NJ],
    /// φ (rad)
    #[serde(with = "crate::joint")]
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
    /// θd, θ̇d, θ̈d at t.
    #[inline]
    pub fn at(&self, t: f64) -> Desired {
        self.from_phase(&self.phase_at(t))
    }

    /// sin and cos of ω_i t + φ_i.
    #[inline]
    pub fn phase_at(&self, t: f64) -> Phase {
        let mut p = Phase::default();
        for i in 0..NJ {
            (p.sin[i], p.cos[i]) = crate::math::sin_cos(self.omega[i] * t + self.phase[i]);
        }
        p
    }

    /// θd, θ̇d, θ̈d from sin and cos of ω_i t + φ_i.
    #[inline]
    pub fn from_phase(&self, p: &Phase) -> Desired {
        let mut d = Desired::default();
        for i in 0..NJ {
            let (s, c) = (p.sin[i], p.cos[i]);
            let a = self.amplitude[i];
            let w = self.omega[i];
            d.q[i] = self.offset[i] + a * s;
            d.dq[i] = a * w * c;
            d.ddq[i] = -a * w * w * s;
        }
        d
    }
}

/// sin and cos of the sinusoids' arguments ω_i t + φ_i at one time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Phase {
    pub sin: [f64; NJ],
    pub cos: [f64; NJ],
}

/// The rotations by ω_i·c·h for the integrators' stage fractions c ∈ {½, ¾, 1}: the desired
/// values at a stage follow from those at the step's start by the angle-addition formula, so a
/// step costs one sin_cos per joint instead of one per stage (the values agree with direct
/// evaluation to a few ulps).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StageRotations {
    rot: [Phase; 3],
}

impl StageRotations {
    pub const FRACTIONS: [f64; 3] = [0.5, 0.75, 1.0];

    pub fn new(traj: &Trajectory, h: f64) -> Self {
        StageRotations {
            rot: Self::FRACTIONS.map(|c| {
                Trajectory {
                    phase: [0.0; NJ],
                    ..*traj
                }
                .phase_at(c * h)
            }),
        }
    }

    /// The phase at t0 + c·h from the phase at t0 (c = 0 or one of [`Self::FRACTIONS`]; any
    /// other c falls back to direct evaluation).
    #[inline]
    pub fn advance(&self, traj: &Trajectory, base: &Phase, t0: f64, h: f64, c: f64) -> Phase {
        let r = match c {
            0.0 => return *base,
            0.5 => &self.rot[0],
            0.75 => &self.rot[1],
            1.0 => &self.rot[2],
            _ => return traj.phase_at(t0 + c * h),
        };
        let mut p = Phase::default();
        for i in 0..NJ {
            p.sin[i] = base.sin[i] * r.cos[i] + base.cos[i] * r.sin[i];
            p.cos[i] = base.cos[i] * r.cos[i] - base.sin[i] * r.sin[i];
        }
        p
    }
}
