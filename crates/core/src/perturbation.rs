//! The perturbation a run met against the bound the super-twisting gains admit (eqs. 19, 23).
//!
//! The simulation logs D = −M̂⁻¹Δu at every logged sample ([`Run::d`]). The paper assumes
//! |D_i| ≤ K_i |s_i|^{1/2} (eq. 19, Assumption 1) and chooses Σ1, Σ2 by eq. 23 for that K; the
//! run's own K is the smallest one for which the assumption holds on its sliding phase:
//!
//! ```text
//!   K_meas,i = max { |D_i(k)| / |s_i(k)|^{1/2} : sample k with S_FLOOR ≤ |s_i(k)| ≤ tol }
//! ```
//!
//! — the sliding phase being the samples the criterion of `theory::phase` calls sliding
//! (|s_i| ≤ tol), and samples with |s_i| < [`S_FLOOR`] left out (the guard against s → 0, where
//! the ratio has a pole whenever D does not vanish with s). eq. 23 is then *satisfied* when
//! K_meas < K* (`theory::eq23_k_admissible`), *violated* otherwise, and *not applicable* for a
//! law without super-twisting gains or a run with no sliding sample above the floor.
//!
//! What this shows on the paper's own scenario: D is dominated by the Coulomb friction
//! b sgn(θ̇) and the disturbance d sin(θ̇), which do not vanish when s does, so |D|/|s|^{1/2}
//! grows as |s| shrinks and K_meas is in the hundreds to thousands, while the paper's
//! Σ1 = 40, Σ2 = 50 admit K < 0.483: eq. 19 does not hold for the paper's plant, and eq. 23 does
//! not cover its simulation, although FTSMC converges there.

use crate::registry::AnyController;
use crate::run::Run;
use crate::theory::{eq23_k_admissible, phase, Phase};
use crate::NJ;
use serde::Serialize;

/// Samples with |s_i| below this are left out of K_meas (the guard against the pole at s = 0).
/// 1e-9 is five decades below the smallest |s| the paper preset's sliding phases reach
/// (≈ 1e-6) and far above the rounding of s (≈ 1e-16 of its O(1) terms).
pub const S_FLOOR: f64 = 1e-9;

/// The run's K on one joint, and where it was attained.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct KMeasured {
    /// K_meas = max |D|/|s|^{1/2} over the sliding samples with |s| ≥ S_FLOOR.
    pub k: f64,
    /// Time, s and D of the sample that attains it.
    pub t: f64,
    pub s: f64,
    pub d: f64,
    /// max |D| over the same samples (rad/s²).
    pub d_max: f64,
    /// Sliding samples used, and sliding samples left out below S_FLOOR.
    pub samples: usize,
    pub below_floor: usize,
}

/// K_meas of joint `j` of a run (see the module docs). `None` when no sample qualifies.
pub fn k_measured(run: &Run, j: usize, tol: f64) -> Option<KMeasured> {
    let mut best: Option<KMeasured> = None;
    let (mut samples, mut below_floor, mut d_max) = (0usize, 0usize, 0.0f64);
    for ((s, d), t) in run.s.iter().zip(&run.d).zip(&run.t) {
        let (s, d) = (s[j], d[j]);
        if phase(s, tol) != Phase::Sliding || !d.is_finite() {
            continue;
        }
        if s.abs() < S_FLOOR {
            below_floor += 1;
            continue;
        }
        samples += 1;
        d_max = d_max.max(d.abs());
        let k = d.abs() / s.abs().sqrt();
        if best.is_none_or(|b| k > b.k) {
            best = Some(KMeasured {
                k,
                t: *t,
                s,
                d,
                d_max: 0.0,
                samples: 0,
                below_floor: 0,
            });
        }
    }
    best.map(|b| KMeasured {
        d_max,
        samples,
        below_floor,
        ..b
    })
}

/// The verdict of eq. 23 on one joint.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "verdict", content = "reason", rename_all = "snake_case")]
pub enum Verdict {
    /// K_meas < K*: the gains are proven for the perturbation the run met.
    Satisfied,
    /// K_meas ≥ K*.
    Violated,
    /// Why the check does not apply.
    NotApplicable(String),
}

impl Verdict {
    /// The badge text: `satisfied`, `violated`, `n/a`.
    pub fn badge(&self) -> &'static str {
        match self {
            Verdict::Satisfied => "satisfied",
            Verdict::Violated => "violated",
            Verdict::NotApplicable(_) => "n/a",
        }
    }
}

/// Eq. 23 on one joint of one run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Eq23Check {
    /// K* of the gains (`None` for a law without super-twisting gains).
    pub k_admissible: Option<f64>,
    pub measured: Option<KMeasured>,
    pub verdict: Verdict,
}

/// Eq. 23 on every joint of a run of `law` (the law the run was computed with).
pub fn eq23_check(law: &AnyController, run: &Run, tol: f64) -> [Eq23Check; NJ] {
    std::array::from_fn(|j| {
        let measured = k_measured(run, j, tol);
        let AnyController::Ftsmc(f) = law else {
            return Eq23Check {
                k_admissible: None,
                measured,
                verdict: Verdict::NotApplicable(
                    "eq. 23 is the super-twisting gain condition (FTSMC only)".into(),
                ),
            };
        };
        let k_adm = eq23_k_admissible(f.gains.sigma1[j], f.gains.sigma2[j]);
        let verdict = match &measured {
            None => Verdict::NotApplicable(format!(
                "no sliding sample (|s| ≤ {tol}) with |s| ≥ {S_FLOOR:e} to measure K on"
            )),
            Some(m) if m.k < k_adm => Verdict::Satisfied,
            Some(_) => Verdict::Violated,
        };
        Eq23Check {
            k_admissible: Some(k_adm),
            measured,
            verdict,
        }
    })
}
