//! Perturbed plants for a robust cost: each draws, from the seed, factors that multiply the
//! base scenario's plant (what the controllers do not know):
//!
//! | key | factor |
//! |---|---|
//! | `plant.inertia_scale`, `plant.gravity_scale` | U[0.8, 1.2] each |
//! | `friction.viscous`, `friction.coulomb` | U[0.5, 1.5] per joint |
//! | `disturbance.amplitude` | U[0.5, 1.5] per joint |
//!
//! The same seed gives the same plants on every platform (SplitMix64, see [`super::rng`]).

use super::rng::SplitMix64;
use crate::scenario::Scenario;
use crate::NJ;

/// Range of the model-error factors.
pub const MODEL_FACTOR: (f64, f64) = (0.8, 1.2);
/// Range of the friction and disturbance factors.
pub const TORQUE_FACTOR: (f64, f64) = (0.5, 1.5);

/// One drawn plant: the factors applied to the base.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Perturbation {
    pub inertia: f64,
    pub gravity: f64,
    pub viscous: [f64; NJ],
    pub coulomb: [f64; NJ],
    pub disturbance: [f64; NJ],
}

impl Perturbation {
    /// `n` plants drawn from `seed` (a stream apart from the optimiser's).
    pub fn draw(n: usize, seed: u64) -> Vec<Perturbation> {
        let mut rng = SplitMix64::new(seed ^ 0x5eed_0f91_a47c_0d11);
        (0..n)
            .map(|_| {
                let mut m = || rng.uniform(MODEL_FACTOR.0, MODEL_FACTOR.1);
                let (inertia, gravity) = (m(), m());
                let mut t =
                    || std::array::from_fn(|_| rng.uniform(TORQUE_FACTOR.0, TORQUE_FACTOR.1));
                let (viscous, coulomb, disturbance) = (t(), t(), t());
                Perturbation {
                    inertia,
                    gravity,
                    viscous,
                    coulomb,
                    disturbance,
                }
            })
            .collect()
    }

    /// `scn` with its plant perturbed.
    pub fn apply(&self, scn: &Scenario) -> Scenario {
        let mut s = scn.clone();
        s.plant.inertia_scale *= self.inertia;
        s.plant.gravity_scale *= self.gravity;
        for j in 0..NJ {
            s.friction.viscous[j] *= self.viscous[j];
            s.friction.coulomb[j] *= self.coulomb[j];
            s.disturbance.amplitude[j] *= self.disturbance[j];
        }
        s
    }
}
