//! Nonsingular fast terminal sliding mode control, the paper's comparison law from ref. \[40\].
//! Table 1: l = 5, q = 3, ϖ = 2, ξ = 0.01, Σ = 20 (the values are in `assets/presets/paper.json`).

use crate::controller::{Command, Controller, Equation, Gains};
use crate::math::{cbrt, pow, powi, sgn, switching};
use crate::value::{check, gain, GainKey, ParamError};
use crate::NJ;
use serde::{Deserialize, Serialize};

/// The keys of its gains (PARAMETERS.md; the gain panel, `smclab params`, share links).
#[rustfmt::skip]
pub const KEYS: &[GainKey] = &[
    gain("nftsmc.l", "l", "", (1.0, 15.0), false, "Numerator of the exponent l/q (odd, 1 < l/q < 2)."),
    gain("nftsmc.q", "q", "", (1.0, 15.0), false, "Denominator of the exponent l/q (odd)."),
    gain("nftsmc.varpi", "ϖ", "", (0.1, 10.0), false, "Weight of the terminal term in s = e + ϖ⁻¹ sig(ė)^(l/q)."),
    gain("nftsmc.sigma", "Σ", "rad/s²", (0.0, 100.0), false, "Switching gain: must dominate the unmodelled terms; larger chatters more."),
    gain("nftsmc.xi", "ξ", "rad/s²", (0.0, 1.0), false, "Switching margin added to Σ."),
    gain("nftsmc.boundary", "φ", "rad", (0.0, 0.5), false, "Boundary layer: sat(s/φ) in place of sgn(s), the classic chattering remedy (beyond the paper); 0 = sgn(s) (the paper)."),
];

/// Gains of NFTSMC (keys `nftsmc.*`), per joint.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NftsmcGains {
    /// l: odd positive integer with 1 < l/q < 2.
    #[serde(with = "crate::joint")]
    pub l: [f64; NJ],
    /// q: odd positive integer.
    #[serde(with = "crate::joint")]
    pub q: [f64; NJ],
    /// ϖ: weight of the ė term, > 0.
    #[serde(with = "crate::joint")]
    pub varpi: [f64; NJ],
    /// Switching gain Σ, ≥ 0.
    #[serde(with = "crate::joint")]
    pub sigma: [f64; NJ],
    /// Switching margin ξ, ≥ 0.
    #[serde(with = "crate::joint")]
    pub xi: [f64; NJ],
    /// Boundary layer φ ≥ 0: sat(s/φ) in place of sgn(s); 0 = sgn(s), the paper (absent = 0).
    #[serde(with = "crate::joint", default)]
    pub boundary: [f64; NJ],
}

fn is_odd_positive_integer(x: f64) -> bool {
    x.is_finite() && x >= 1.0 && x.fract() == 0.0 && x <= 999.0 && (x as i64) % 2 == 1
}

impl Gains for NftsmcGains {
    const KEYS: &'static [GainKey] = KEYS;

    fn field_mut(&mut self, key: &str) -> Option<&mut [f64; NJ]> {
        Some(match key {
            "nftsmc.l" => &mut self.l,
            "nftsmc.q" => &mut self.q,
            "nftsmc.varpi" => &mut self.varpi,
            "nftsmc.sigma" => &mut self.sigma,
            "nftsmc.xi" => &mut self.xi,
            "nftsmc.boundary" => &mut self.boundary,
            _ => return None,
        })
    }

    fn validate(&self, errs: &mut Vec<ParamError>) {
        check(
            errs,
            "nftsmc.l",
            &self.l,
            is_odd_positive_integer,
            "must be an odd integer in [1, 999]",
        );
        check(
            errs,
            "nftsmc.q",
            &self.q,
            is_odd_positive_integer,
            "must be an odd integer in [1, 999]",
        );
        if self
            .l
            .iter()
            .chain(&self.q)
            .all(|&x| is_odd_positive_integer(x))
        {
            for i in 0..NJ {
                let r = self.l[i] / self.q[i];
                if !(r > 1.0 && r < 2.0) {
                    errs.push(ParamError::new(
                        "nftsmc.l",
                        format!(
                            "l/q = {}/{} = {r:.4} on joint {} must satisfy 1 < l/q < 2",
                            self.l[i],
                            self.q[i],
                            i + 1
                        ),
                    ));
                    break;
                }
            }
        }
        check(
            errs,
            "nftsmc.varpi",
            &self.varpi,
            |x| x > 0.0,
            "must be > 0",
        );
        check(
            errs,
            "nftsmc.sigma",
            &self.sigma,
            |x| x >= 0.0,
            "must be ≥ 0",
        );
        check(errs, "nftsmc.xi", &self.xi, |x| x >= 0.0, "must be ≥ 0");
        check(
            errs,
            "nftsmc.boundary",
            &self.boundary,
            |x| x >= 0.0,
            "must be ≥ 0 (0 = sgn(s), the paper)",
        );
    }

    fn partners(key: &str) -> &'static [&'static str] {
        match key {
            "nftsmc.l" => &["nftsmc.q"],
            _ => &[],
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Nftsmc {
    pub gains: NftsmcGains,
    l: [u32; NJ],
    q: [u32; NJ],
}

impl Nftsmc {
    /// The controller for validated gains (l, q odd positive integers).
    pub fn new(gains: NftsmcGains) -> Self {
        Nftsmc {
            gains,
            l: gains.l.map(|x| x as u32),
            q: gains.q.map(|x| x as u32),
        }
    }
}

impl Controller for Nftsmc {
    // Out of line: inlined into `AnyController::command` beside FTSMC's law it ran 14 % slower
    // (the shared function's register allocation; docs/benchmarks.md). The same arithmetic
    // either way, so the same bits.
    #[inline(never)]
    fn command(&self, e: &[f64; NJ], de: &[f64; NJ], ddqd: &[f64; NJ], _z: &[f64; NJ]) -> Command {
        let g = &self.gains;
        // Real odd roots (never complex for ė < 0): with r = |ė|^{1/q},
        // |ė|^{l/q} = r^l and |ė|^{2−l/q} = r^{2q−l}; l, q are validated odd integers.
        // The roots of all joints first: their chains of divisions are independent, and side
        // by side the processor overlaps them (the same operations, so the same bits).
        let r: [f64; NJ] = std::array::from_fn(|i| {
            let a = de[i].abs();
            match self.q[i] {
                3 => cbrt(a),
                1 => a,
                q => pow(a, 1.0 / q as f64),
            }
        });
        let mut out = Command::default();
        for i in 0..NJ {
            let (l, q, r) = (self.l[i], self.q[i], r[i]);
            let sd = sgn(de[i]);
            // s = e + ϖ⁻¹ sig(ė)^{l/q}
            let s = e[i] + sd * powi(r, l) / g.varpi[i];
            // w = θ̈d − ϖ (q/l) sig(ė)^{2−l/q} − (Σ+ξ) sgn(s)
            out.w[i] = ddqd[i]
                - g.varpi[i] * (q as f64 / l as f64) * sd * powi(r, 2 * q - l)
                - (g.sigma[i] + g.xi[i]) * switching(s, g.boundary[i]);
            out.s[i] = s;
        }
        out
    }

    fn reaching(&self, i: usize, s: f64, _z: f64) -> f64 {
        let g = &self.gains;
        -(g.sigma[i] + g.xi[i]) * switching(s, g.boundary[i])
    }

    fn equations(&self) -> &'static [Equation] {
        &[
            Equation {
                text: "s = e + ϖ⁻¹ sig(ė)^(l/q)",
                source: "ref. [40]",
                keys: &["nftsmc.varpi", "nftsmc.l", "nftsmc.q"],
            },
            Equation {
                text: "w = θ̈d − ϖ (q/l) sig(ė)^(2 − l/q) − (Σ + ξ) sgn(s)   (sat(s/φ) for φ > 0)",
                source: "ref. [40]",
                keys: &[
                    "nftsmc.varpi",
                    "nftsmc.l",
                    "nftsmc.q",
                    "nftsmc.sigma",
                    "nftsmc.xi",
                    "nftsmc.boundary",
                ],
            },
            Equation {
                text: "τ = M̂ w + Q̂ θ̇ + Ĝ",
                source: "eqs. 2–5",
                keys: &[],
            },
        ]
    }
}
