//! The paper's proposed fast terminal sliding manifold with a super-twisting reaching law
//! (eqs. 8, 17, 20–23). Table 1: γ1 = γ2 = 1, μ1 = 1.2, μ2 = 1.4, α = 0.6, Σ1 = 40, Σ2 = 50 (the
//! values are in `assets/presets/paper.json`).
//!
//! ## The singular term
//! N (eq. 17) contains α B |e|^{α−1} ė, unbounded as e → 0 for α < 1. This implementation
//! evaluates it as
//!
//! * 0 when e is exactly 0 (as the reference implementation does: sgn(0) = 0, the term has no
//!   direction), and
//! * α B max(|e|, [`E_FLOOR`])^{α−1} ė otherwise, i.e. |e| is floored at 1e-12 rad.
//!
//! For α = 0.6 the floor bounds the gain |e|^{α−1} by 1e-12^{−0.4} ≈ 6·10⁴ (≤ 10¹² for any
//! α > 0), so with the validated gain magnitudes (≤ 1e6) and the divergence limits on θ̇ the
//! torque stays finite for every finite state and every valid α.
//!
//! Why 1e-12 and not the 1e-9…1e-3 of EQUATIONS.md: those floors change Table 2's E_j by less
//! than 1e-6, but in the chattering sliding phase e crosses zero every few steps and a floor of
//! 1e-10 or more visibly changes the trajectory (e2 at t = 2 s flips sign). 1e-12 is about the
//! smallest floor that keeps |e|^{α−1} finite for every valid α (without one it overflows for
//! |e| near the smallest subnormal and α near 0), so it departs least from the unguarded law.
//! The exponentials are evaluated in overflow-free form
//! (see [`crate::math`]) so that a large |e| gives B → 0 rather than ∞/∞.

use crate::controller::{Command, Controller, Equation, Gains};
use crate::math::{exp_lanes, ln, ln_lanes, logistic_pairs_from, pow, sgn};
use crate::value::{check, gain, GainKey, ParamError};
use crate::NJ;
use serde::{Deserialize, Serialize};

/// The keys of its gains (PARAMETERS.md; the gain panel, `smclab params`, share links).
#[rustfmt::skip]
pub const KEYS: &[GainKey] = &[
    gain("ftsmc.gamma1", "γ1", "1/s", (0.1, 10.0), false, "Gain of the linear part of the manifold, dominant far from the origin (eq. 8)."),
    gain("ftsmc.gamma2", "γ2", "", (0.1, 10.0), false, "Gain of the terminal part |e|^α, dominant near the origin (eq. 8)."),
    gain("ftsmc.mu1", "μ1", "1/rad", (0.1, 10.0), false, "Steepness of the blend A(e) toward the linear part."),
    gain("ftsmc.mu2", "μ2", "1/rad", (0.1, 10.0), false, "Steepness of the blend B(e) toward the terminal part."),
    gain("ftsmc.alpha", "α", "", (0.01, 0.99), false, "Terminal exponent, 0 < α < 1: smaller is faster near e = 0 but stiffer."),
    gain("ftsmc.sigma1", "Σ1", "", (0.0, 200.0), false, "Super-twisting proportional gain (eq. 20); eq. 23 asks Σ1 > 2K."),
    gain("ftsmc.sigma2", "Σ2", "", (0.0, 200.0), false, "Super-twisting integral gain (eqs. 21–22); eq. 23 gives its lower bound."),
];

/// The floor on |e| in the singular term α B |e|^{α−1} ė (rad). See the module docs.
pub const E_FLOOR: f64 = 1e-12;

/// Gains of the proposed FTSMC (keys `ftsmc.*`), per joint.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FtsmcGains {
    /// γ1 > 0: linear-part gain far from the origin.
    #[serde(with = "crate::joint")]
    pub gamma1: [f64; NJ],
    /// γ2 > 0: terminal-part gain near the origin.
    #[serde(with = "crate::joint")]
    pub gamma2: [f64; NJ],
    /// μ1 > 0: steepness of the switch to the linear part.
    #[serde(with = "crate::joint")]
    pub mu1: [f64; NJ],
    /// μ2 > 0: steepness of the switch to the terminal part.
    #[serde(with = "crate::joint")]
    pub mu2: [f64; NJ],
    /// 0 < α < 1: terminal exponent.
    #[serde(with = "crate::joint")]
    pub alpha: [f64; NJ],
    /// Σ1 ≥ 0: super-twisting proportional gain.
    #[serde(with = "crate::joint")]
    pub sigma1: [f64; NJ],
    /// Σ2 ≥ 0: super-twisting integral gain.
    #[serde(with = "crate::joint")]
    pub sigma2: [f64; NJ],
}

impl Gains for FtsmcGains {
    const KEYS: &'static [GainKey] = KEYS;

    fn field_mut(&mut self, key: &str) -> Option<&mut [f64; NJ]> {
        Some(match key {
            "ftsmc.gamma1" => &mut self.gamma1,
            "ftsmc.gamma2" => &mut self.gamma2,
            "ftsmc.mu1" => &mut self.mu1,
            "ftsmc.mu2" => &mut self.mu2,
            "ftsmc.alpha" => &mut self.alpha,
            "ftsmc.sigma1" => &mut self.sigma1,
            "ftsmc.sigma2" => &mut self.sigma2,
            _ => return None,
        })
    }

    fn validate(&self, errs: &mut Vec<ParamError>) {
        check(
            errs,
            "ftsmc.gamma1",
            &self.gamma1,
            |x| x > 0.0,
            "must be > 0",
        );
        check(
            errs,
            "ftsmc.gamma2",
            &self.gamma2,
            |x| x > 0.0,
            "must be > 0",
        );
        check(errs, "ftsmc.mu1", &self.mu1, |x| x > 0.0, "must be > 0");
        check(errs, "ftsmc.mu2", &self.mu2, |x| x > 0.0, "must be > 0");
        check(
            errs,
            "ftsmc.alpha",
            &self.alpha,
            |x| x > 0.0 && x < 1.0,
            "must satisfy 0 < α < 1",
        );
        check(
            errs,
            "ftsmc.sigma1",
            &self.sigma1,
            |x| x >= 0.0,
            "must be ≥ 0",
        );
        check(
            errs,
            "ftsmc.sigma2",
            &self.sigma2,
            |x| x >= 0.0,
            "must be ≥ 0",
        );
        if errs.iter().all(|e| !e.key.starts_with("ftsmc.")) {
            for i in 0..NJ {
                if !self.phi()[i].is_finite() {
                    errs.push(ParamError::new(
                        "ftsmc.gamma2",
                        format!("ϕ = (γ2/γ1)^(1/(1−α)) overflows on joint {}: bring γ2/γ1 closer to 1 or α away from 1", i + 1),
                    ));
                    break;
                }
            }
        }
    }

    fn partners(key: &str) -> &'static [&'static str] {
        match key {
            "ftsmc.gamma2" => &["ftsmc.gamma1", "ftsmc.alpha"],
            _ => &[],
        }
    }
}

impl FtsmcGains {
    /// ϕ = (γ2/γ1)^{1/(1−α)}, the derived crossover error (never set directly).
    pub fn phi(&self) -> [f64; NJ] {
        std::array::from_fn(|i| pow(self.gamma2[i] / self.gamma1[i], 1.0 / (1.0 - self.alpha[i])))
    }

    /// The smallest Σ1 and Σ2 that satisfy eq. 23 for a bound |D_i| ≤ K |s_i|^{1/2}:
    /// Σ1 > 2K, Σ2 > Σ1 (5KΣ1 + 4K²) / (2(Σ1 − 2K)). Returns `None` when Σ1 ≤ 2K.
    pub fn eq23_sigma2_bound(sigma1: f64, k: f64) -> Option<f64> {
        (sigma1 > 2.0 * k)
            .then(|| sigma1 * (5.0 * k * sigma1 + 4.0 * k * k) / (2.0 * (sigma1 - 2.0 * k)))
    }

    /// Does joint i satisfy the super-twisting condition (eq. 23) for the bound K?
    pub fn satisfies_eq23(&self, i: usize, k: f64) -> bool {
        Self::eq23_sigma2_bound(self.sigma1[i], k).is_some_and(|b| self.sigma2[i] > b)
    }

    /// The finite-time bound of the sliding phase (eq. 15) for joint i starting at |e(0)| > ϕ:
    /// T_s < (ln|e(0)| − ln ϕ)/γ1 + ϕ^{1−α} / (γ2 (1 − α)). `None` when |e(0)| ≤ ϕ.
    pub fn eq15_sliding_time_bound(&self, i: usize, e0: f64) -> Option<f64> {
        let phi = self.phi()[i];
        let (g1, g2, a) = (self.gamma1[i], self.gamma2[i], self.alpha[i]);
        (e0.abs() > phi)
            .then(|| (ln(e0.abs()) - ln(phi)) / g1 + pow(phi, 1.0 - a) / (g2 * (1.0 - a)))
    }
}

/// The proposed controller, with its per-joint constants precomputed.
#[derive(Clone, Debug, PartialEq)]
pub struct Ftsmc {
    pub gains: FtsmcGains,
    phi: [f64; NJ],
    floor_pow: [f64; NJ],
}

impl Ftsmc {
    pub fn new(gains: FtsmcGains) -> Self {
        let phi = gains.phi();
        let floor_pow = std::array::from_fn(|i| pow(E_FLOOR, gains.alpha[i] - 1.0));
        Ftsmc {
            gains,
            phi,
            floor_pow,
        }
    }

    /// ϕ per joint.
    pub fn phi(&self) -> [f64; NJ] {
        self.phi
    }

    /// The sliding surface alone (eq. 8), for plots and tests.
    pub fn surface(&self, e: &[f64; NJ], de: &[f64; NJ]) -> [f64; NJ] {
        self.command(e, de, &[0.0; NJ], &[0.0; NJ]).s
    }
}

impl Controller for Ftsmc {
    #[inline]
    fn command(&self, e: &[f64; NJ], de: &[f64; NJ], ddqd: &[f64; NJ], z: &[f64; NJ]) -> Command {
        let g = &self.gains;
        // The transcendental functions of all joints first, each kind in one call over every
        // joint (`math::ln_lanes`, `exp_lanes`, `logistic_pairs_from`, the last two two lanes
        // at a time): their chains of dependent operations are independent, and side by side
        // the processor overlaps them (docs/benchmarks.md). The same operations as one joint
        // at a time, so the same bits.
        let ae: [f64; NJ] = e.map(f64::abs);
        // ln|e| (−∞ at e = 0, not used there)
        let la = ln_lanes(ae);
        // x1 = −μ1 (|e| − ϕ), x2 = μ2 (|e| − ϕ): E1 = exp(x1), E2 = exp(x2), each taken as
        // exp(−|x|) by the logistic forms; |e|^α as exp(α ln|e|) with math's table-driven exp
        // and ln (each within 1 ulp of libm's): within a few ulps of pow at a fraction of its
        // cost
        let x1: [f64; NJ] = std::array::from_fn(|i| -g.mu1[i] * (ae[i] - self.phi[i]));
        let x2: [f64; NJ] = std::array::from_fn(|i| g.mu2[i] * (ae[i] - self.phi[i]));
        let ex = exp_lanes::<{ 3 * NJ }>(std::array::from_fn(|k| match k / NJ {
            0 => -x1[k % NJ].abs(),
            1 => -x2[k % NJ].abs(),
            _ => g.alpha[k % NJ] * la[k % NJ],
        }));
        // the logistic forms (1/(1+E), E/(1+E)²) of E1 and E2
        let p = logistic_pairs_from::<{ 2 * NJ }>(
            std::array::from_fn(|k| if k < NJ { x1[k] } else { x2[k - NJ] }),
            std::array::from_fn(|k| ex[k]),
        );
        // |e|^α (0 at e = 0)
        let ea: [f64; NJ] = std::array::from_fn(|i| if ae[i] > 0.0 { ex[2 * NJ + i] } else { 0.0 });
        let mut out = Command::default();
        for i in 0..NJ {
            let (ei, dei, ae, ea) = (e[i], de[i], ae[i], ea[i]);
            let se = sgn(ei);
            let (g1, g2, mu1, mu2, alpha) =
                (g.gamma1[i], g.gamma2[i], g.mu1[i], g.mu2[i], g.alpha[i]);
            let ((l1, q1), (l2, q2)) = (p[i], p[NJ + i]);
            // A(e) = 2γ1/(1+E1),  B(e) = 2γ2/(1+E2)
            let a = 2.0 * g1 * l1;
            let b = 2.0 * g2 * l2;
            // s = ė + A e + B |e|^α sgn(e)                                        (eq. 8)
            let s = dei + a * ei + b * ea * se;
            // α B |e|^{α−1} ė, guarded (module docs)
            let singular = if ae == 0.0 {
                0.0
            } else if ae >= E_FLOOR {
                alpha * b * (ea / ae) * dei
            } else {
                alpha * b * self.floor_pow[i] * dei
            };
            // N = A ė + 2γ1μ1 ė sgn(e) e E1/(1+E1)² + α B |e|^{α−1} ė
            //     − 2γ2μ2 ė |e|^α E2/(1+E2)²                                         (eq. 17)
            let n = a * dei + 2.0 * g1 * mu1 * dei * ae * q1 + singular
                - 2.0 * g2 * mu2 * dei * ea * q2;
            // w = θ̈d − N − Σ1 |s|^{1/2} sgn(s) + v,   v̇ = −Σ2 sgn(s)              (eqs. 20–22)
            out.w[i] = ddqd[i] - n - g.sigma1[i] * s.abs().sqrt() * sgn(s) + z[i];
            out.dz[i] = -g.sigma2[i] * sgn(s);
            out.s[i] = s;
        }
        out
    }

    fn reaching(&self, i: usize, s: f64, z: f64) -> f64 {
        // −Σ1 |s|^{1/2} sgn(s) + v                                                 (eq. 20)
        -self.gains.sigma1[i] * s.abs().sqrt() * sgn(s) + z
    }

    fn equations(&self) -> &'static [Equation] {
        const MANIFOLD: &[&str] = &[
            "ftsmc.gamma1",
            "ftsmc.gamma2",
            "ftsmc.mu1",
            "ftsmc.mu2",
            "ftsmc.alpha",
        ];
        &[
            Equation {
                text: "s = ė + A(e) e + B(e) |e|^α sgn(e)",
                source: "eq. 8",
                keys: MANIFOLD,
            },
            Equation {
                text: "A = 2γ1 / (1 + exp(−μ1(|e| − ϕ))),  B = 2γ2 / (1 + exp(μ2(|e| − ϕ))),  ϕ = (γ2/γ1)^(1/(1−α))",
                source: "eq. 8",
                keys: MANIFOLD,
            },
            Equation {
                text: "w = θ̈d − N − Σ1 |s|^½ sgn(s) + v   (N: ṡ = ë + N, eq. 17)",
                source: "eq. 20",
                keys: &["ftsmc.sigma1"],
            },
            Equation {
                text: "v̇ = −Σ2 sgn(s),  v(0) = 0",
                source: "eqs. 21–22",
                keys: &["ftsmc.sigma2"],
            },
            Equation {
                text: "τ = M̂ w + Q̂ θ̇ + Ĝ",
                source: "eqs. 2–5",
                keys: &[],
            },
            Equation {
                text: "Σ1 > 2K,  Σ2 > Σ1 (5KΣ1 + 4K²) / (2(Σ1 − 2K))   for |D| ≤ K |s|^½",
                source: "eq. 23",
                keys: &["ftsmc.sigma1", "ftsmc.sigma2"],
            },
            Equation {
                text: "T_s < (ln|e(0)| − ln ϕ)/γ1 + ϕ^(1−α) / (γ2 (1 − α))   for |e(0)| > ϕ",
                source: "eq. 15",
                keys: &["ftsmc.gamma1", "ftsmc.gamma2", "ftsmc.alpha"],
            },
        ]
    }
}
