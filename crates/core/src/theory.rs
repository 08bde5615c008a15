//! The paper's conditions as pure functions of the gains: the largest perturbation bound K the
//! super-twisting gains admit (eq. 23), the finite-time bound of the sliding phase (eq. 15), each
//! controller's manifold s = 0 as a curve ė(e), and the criterion that tells the reaching phase
//! from the sliding phase. The perturbation a run actually met is in `perturbation`.

use crate::controller::Controller;
use crate::ftsmc::FtsmcGains;
use crate::math::{ln, pow, sig};
use crate::registry::AnyController;
use crate::run::Run;
use crate::NJ;
use serde::Serialize;

/// The largest K for which the super-twisting gains (Σ1, Σ2) satisfy eq. 23, i.e. the supremum
/// of the bounds |D_i| ≤ K |s_i|^{1/2} (eq. 19) they are proven for: eq. 23 holds exactly for
/// 0 ≤ K < K*. 0 when no K > 0 is admitted (Σ1 ≤ 0 or Σ2 ≤ 0).
///
/// Derivation, from eq. 23
///
/// ```text
///   (i)  Σ1 > 2K,      (ii)  Σ2 > Σ1 (5KΣ1 + 4K²) / (2(Σ1 − 2K)).
/// ```
///
/// For 0 ≤ K < Σ1/2, (i) holds and 2(Σ1 − 2K) > 0, so (ii) multiplied by it reads
/// 2Σ2(Σ1 − 2K) > 5KΣ1² + 4Σ1K², i.e.
///
/// ```text
///   f(K) := 4Σ1 K² + (5Σ1² + 4Σ2) K − 2Σ1Σ2 < 0.
/// ```
///
/// For Σ1, Σ2 > 0, f is a convex parabola with f(0) = −2Σ1Σ2 < 0, so {K ≥ 0 : f(K) < 0} is
/// [0, K*) with K* the positive root. And f(Σ1/2) = Σ1³ + (5Σ1² + 4Σ2)Σ1/2 − 2Σ1Σ2 = 3.5Σ1³ > 0,
/// so K* < Σ1/2: on [0, K*) condition (i) holds by itself, and for K ≥ Σ1/2 eq. 23 fails by
/// (i). Hence eq. 23 ⇔ 0 ≤ K < K* with, b = 5Σ1² + 4Σ2,
///
/// ```text
///   K* = (−b + √(b² + 32Σ1²Σ2)) / (8Σ1) = 4Σ1Σ2 / (b + √(b² + 32Σ1²Σ2)),
/// ```
///
/// the second form (numerator and denominator times the conjugate) free of cancellation; it is
/// the one computed, and it gives 0 for Σ1 = 0 or Σ2 = 0, where no K > 0 is admitted.
/// The paper's Table 1 gains Σ1 = 40, Σ2 = 50: b = 8200, K* = 8000 / (8200 + √69 800 000)
/// ≈ 0.48325.
pub fn eq23_k_admissible(sigma1: f64, sigma2: f64) -> f64 {
    if !(sigma1 > 0.0 && sigma2 > 0.0) {
        return 0.0;
    }
    let b = 5.0 * sigma1 * sigma1 + 4.0 * sigma2;
    4.0 * sigma1 * sigma2 / (b + (b * b + 32.0 * sigma1 * sigma1 * sigma2).sqrt())
}

/// The finite-time bound of eq. 15 for one joint, or why it does not apply.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(tag = "state", rename_all = "snake_case")]
pub enum Eq15 {
    /// |e(0)| > ϕ: T_s < t1 + t2.
    Bound {
        /// First phase, |e(0)| → ϕ: t1 < (ln|e(0)| − ln ϕ)/γ1 (s).
        t1: f64,
        /// Second phase, ϕ → 0: t2 < ϕ^{1−α}/(γ2(1 − α)) (s).
        t2: f64,
        /// T_s < t1 + t2 (s).
        total: f64,
    },
    /// |e(0)| ≤ ϕ: the paper states eq. 15 only for |e(0)| > ϕ (two phases).
    NotApplicable {
        /// |e(0)| (rad)
        e0: f64,
        /// ϕ = (γ2/γ1)^{1/(1−α)} (rad)
        phi: f64,
        /// What the paper's second-phase integral alone gives from |e(0)|:
        /// ∫₀^{|e(0)|} d|e| / (γ2 |e|^α) = |e(0)|^{1−α}/(γ2(1 − α)) (s). Not the paper's claim;
        /// shown beside the reason.
        second_phase_alone: f64,
    },
}

impl Eq15 {
    /// The reason it does not apply, as text (`None` when it does).
    pub fn reason(&self) -> Option<String> {
        match self {
            Eq15::Bound { .. } => None,
            Eq15::NotApplicable { e0, phi, .. } => Some(format!(
                "|e(0)| = {e0:.4} rad ≤ ϕ = {phi:.4} rad: eq. 15 is stated for |e(0)| > ϕ"
            )),
        }
    }

    /// T_s's bound when it applies.
    pub fn total(&self) -> Option<f64> {
        match self {
            Eq15::Bound { total, .. } => Some(*total),
            Eq15::NotApplicable { .. } => None,
        }
    }
}

/// Eq. 15 for joint `i` of the FTSMC gains and the error e(0) at which the sliding motion starts.
///
/// The paper's proof (between eqs. 10 and 15): on s = 0, ė = −A(e)e − B(e)|e|^α sgn(e). For
/// |e| > ϕ, E1 = exp(−μ1(|e| − ϕ)) < 1 so A = 2γ1/(1 + E1) > γ1, and d|e|/dt < −γ1|e|: the
/// time to go from |e(0)| to ϕ is below ∫_ϕ^{|e(0)|} d|e|/(γ1|e|) = (ln|e(0)| − ln ϕ)/γ1. For
/// |e| < ϕ, E2 = exp(μ2(|e| − ϕ)) < 1 so B > γ2 and d|e|/dt < −γ2|e|^α: from ϕ to 0 in less than
/// ∫₀^ϕ d|e|/(γ2|e|^α) = ϕ^{1−α}/(γ2(1 − α)). The same as EQUATIONS.md.
pub fn eq15(g: &FtsmcGains, i: usize, e0: f64) -> Eq15 {
    let phi = g.phi()[i];
    let (g1, g2, a) = (g.gamma1[i], g.gamma2[i], g.alpha[i]);
    let e0 = e0.abs();
    if e0 > phi {
        let t1 = (ln(e0) - ln(phi)) / g1;
        let t2 = pow(phi, 1.0 - a) / (g2 * (1.0 - a));
        Eq15::Bound {
            t1,
            t2,
            total: t1 + t2,
        }
    } else {
        Eq15::NotApplicable {
            e0,
            phi,
            second_phase_alone: pow(e0, 1.0 - a) / (g2 * (1.0 - a)),
        }
    }
}

/// The sliding surface s_i of a controller at one joint's (e, ė): the law's own `command`, so
/// that every curve drawn from it is the s the simulation uses.
pub fn surface(c: &AnyController, i: usize, e: f64, de: f64) -> f64 {
    let (mut ev, mut dev) = ([0.0; NJ], [0.0; NJ]);
    ev[i] = e;
    dev[i] = de;
    c.command(&ev, &dev, &[0.0; NJ], &[0.0; NJ]).s[i]
}

/// The manifold s_i = 0 of a controller as ė(e): the rate on the manifold at error e.
///
/// * SMC, s = ė + c e, and FTSMC, s = ė + A(e)e + B(e)|e|^α sgn(e) (eq. 8), are ė plus a
///   function of e alone, so s = 0 ⇔ ė = −s(e, 0): the law's own surface at ė = 0
///   (SMC: ė = −c e; FTSMC: ė = −A(e)e − B(e)|e|^α sgn(e), eq. 10).
/// * NFTSMC, s = e + ϖ⁻¹ sig(ė)^{l/q}: s = 0 ⇔ sig(ė)^{l/q} = −ϖ e ⇔ ė = sig(−ϖ e)^{q/l} (sig is
///   odd and increasing, so its inverse power is the real odd root).
///
/// Tests check s(e, ė(e)) ≈ 0 through [`surface`].
pub fn manifold_rate(c: &AnyController, i: usize, e: f64) -> f64 {
    match c {
        AnyController::Smc(_) | AnyController::Ftsmc(_) => -surface(c, i, e, 0.0),
        AnyController::Nftsmc(n) => {
            let g = &n.gains;
            sig(-g.varpi[i] * e, g.q[i] / g.l[i])
        }
    }
}

/// `n` ≥ 2 points (e, ė) of the manifold of joint `i` for e from `e_min` to `e_max`, denser near
/// e = 0 where FTSMC's and NFTSMC's curves are steepest (e = e_min + (e_max − e_min)·u with u
/// spaced evenly in a cubic stretch around 0 when the range contains 0).
pub fn manifold_curve(
    c: &AnyController,
    i: usize,
    e_min: f64,
    e_max: f64,
    n: usize,
) -> Vec<[f64; 2]> {
    let n = n.max(2);
    let (lo, hi) = if e_min <= e_max {
        (e_min, e_max)
    } else {
        (e_max, e_min)
    };
    (0..n)
        .map(|k| {
            let u = k as f64 / (n - 1) as f64;
            let e = if lo < 0.0 && hi > 0.0 {
                // map u ∈ [0, 1] to [lo, hi] through x³ around the zero crossing
                let x = -1.0 + 2.0 * u;
                let x3 = x * x * x;
                if x3 < 0.0 {
                    -lo * x3
                } else {
                    hi * x3
                }
            } else {
                lo + (hi - lo) * u
            };
            [e, manifold_rate(c, i, e)]
        })
        .collect()
}

/// The default tolerance of the sliding criterion: a sample is in the sliding phase when
/// |s_i| ≤ 0.02 (in s's units: rad/s for SMC and FTSMC, rad for NFTSMC).
///
/// Why 0.02: a switching law at step h moves s by about (Σ+ξ)h per step, 0.02 at the paper's
/// SMC gains and 1 ms, so SMC's discrete sliding stays within about that band (its |s| stays
/// below 0.014 after reaching in the paper preset); NFTSMC's and FTSMC's stay far inside it
/// (≤ 5e-4 and ≤ 3e-3). The paper preset reaches it within 0.04–0.08 s on every joint and never
/// leaves it again, while the `eq23-violated` preset leaves it for long stretches.
pub const DEFAULT_SLIDING_TOL: f64 = 0.02;

/// Which phase a sample is in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Phase {
    /// |s| > tol (or s is not finite).
    Reaching,
    /// |s| ≤ tol.
    Sliding,
}

/// The criterion: sliding iff |s| ≤ tol.
pub fn phase(s: f64, tol: f64) -> Phase {
    if s.abs() <= tol {
        Phase::Sliding
    } else {
        Phase::Reaching
    }
}

/// The time of the first logged sample of joint `j` in the sliding phase (the measured reaching
/// time), `None` if there is none.
pub fn reaching_time(run: &Run, j: usize, tol: f64) -> Option<f64> {
    run.s
        .iter()
        .position(|s| phase(s[j], tol) == Phase::Sliding)
        .map(|k| run.t[k])
}

/// The fraction of the logged samples of joint `j` after the reaching time that are in the
/// sliding phase (1 = the sliding variable never left the band once it got there).
pub fn sliding_fraction(run: &Run, j: usize, tol: f64) -> Option<f64> {
    let k0 = run
        .s
        .iter()
        .position(|s| phase(s[j], tol) == Phase::Sliding)?;
    let rest = &run.s[k0..];
    let n = rest
        .iter()
        .filter(|s| phase(s[j], tol) == Phase::Sliding)
        .count();
    Some(n as f64 / rest.len() as f64)
}
