//! The true plant of eq. 1: M(θ)θ̈ + Q(θ,θ̇)θ̇ + G(θ) + fr(θ̇) + δd = τ, with the model error
//! (`plant.inertia_scale`, `plant.gravity_scale`), friction and disturbance.
//!
//! Because the model error scales whole groups of constants, the true model is
//! M = k_I·M̂, h = k_I·ĥ, G = k_G·Ĝ: the nominal terms the controller computes are reused, and
//! no second model is evaluated per stage.

use crate::math::sgn;
use crate::NJ;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// fr_i = a_i θ̇_i + b_i sgn(θ̇_i) (eq. 1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Friction {
    /// a (N·m·s/rad)
    #[serde(with = "crate::joint")]
    pub viscous: [f64; NJ],
    /// b (N·m)
    #[serde(with = "crate::joint")]
    pub coulomb: [f64; NJ],
}

/// δd_i = d_i sin(θ̇_i) (eq. 1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Disturbance {
    /// d (N·m)
    #[serde(with = "crate::joint")]
    pub amplitude: [f64; NJ],
}

/// Model error of the true plant relative to the controllers' nominal model.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantError {
    /// True I1..I23, Im1..Im3 = nominal × this.
    pub inertia_scale: f64,
    /// True g1..g5 = nominal × this.
    pub gravity_scale: f64,
}

impl Friction {
    pub fn none() -> Self {
        Friction {
            viscous: [0.0; NJ],
            coulomb: [0.0; NJ],
        }
    }
}

impl Disturbance {
    pub fn none() -> Self {
        Disturbance {
            amplitude: [0.0; NJ],
        }
    }
}

impl Default for PlantError {
    fn default() -> Self {
        PlantError {
            inertia_scale: 1.0,
            gravity_scale: 1.0,
        }
    }
}

/// fr(θ̇) + δd(θ̇): the torques the controller does not model.
#[inline]
pub fn friction_and_disturbance(f: &Friction, d: &Disturbance, dq: &[f64; NJ]) -> Vector3<f64> {
    Vector3::from_fn(|i, _| {
        f.viscous[i] * dq[i] + f.coulomb[i] * sgn(dq[i]) + d.amplitude[i] * crate::math::sin(dq[i])
    })
}
