//! Conventional sliding mode control, the paper's comparison law from ref. \[14\].
//! Table 1: c = 2, ξ = 0.01, Σ = 20 (the values are in `assets/presets/paper.json`).

use crate::controller::{Command, Controller, Equation, Gains};
use crate::math::switching;
use crate::value::{check, gain, GainKey, ParamError};
use crate::NJ;
use serde::{Deserialize, Serialize};

/// The keys of its gains (PARAMETERS.md; the gain panel, `smclab params`, share links).
#[rustfmt::skip]
pub const KEYS: &[GainKey] = &[
    gain("smc.c", "c", "1/s", (0.1, 20.0), false, "Slope of the linear surface s = ė + c e: larger converges faster on the surface."),
    gain("smc.sigma", "Σ", "rad/s²", (0.0, 100.0), false, "Switching gain: must dominate the unmodelled terms; larger chatters more."),
    gain("smc.xi", "ξ", "rad/s²", (0.0, 1.0), false, "Switching margin added to Σ (reaching speed)."),
    gain("smc.boundary", "φ", "rad/s", (0.0, 0.5), false, "Boundary layer: sat(s/φ) in place of sgn(s), the classic chattering remedy (beyond the paper); 0 = sgn(s) (the paper)."),
];

/// Gains of SMC (keys `smc.*`), per joint.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SmcGains {
    /// Surface slope c (1/s), > 0.
    #[serde(with = "crate::joint")]
    pub c: [f64; NJ],
    /// Switching gain Σ (rad/s²), ≥ 0.
    #[serde(with = "crate::joint")]
    pub sigma: [f64; NJ],
    /// Switching margin ξ (rad/s²), ≥ 0.
    #[serde(with = "crate::joint")]
    pub xi: [f64; NJ],
    /// Boundary layer φ ≥ 0: sat(s/φ) in place of sgn(s); 0 = sgn(s), the paper (absent = 0).
    #[serde(with = "crate::joint", default)]
    pub boundary: [f64; NJ],
}

impl Gains for SmcGains {
    const KEYS: &'static [GainKey] = KEYS;

    fn field_mut(&mut self, key: &str) -> Option<&mut [f64; NJ]> {
        Some(match key {
            "smc.c" => &mut self.c,
            "smc.sigma" => &mut self.sigma,
            "smc.xi" => &mut self.xi,
            "smc.boundary" => &mut self.boundary,
            _ => return None,
        })
    }

    fn validate(&self, errs: &mut Vec<ParamError>) {
        check(
            errs,
            "smc.c",
            &self.c,
            |x| x > 0.0,
            "must be > 0 (s = ė + c e needs a stable slope)",
        );
        check(errs, "smc.sigma", &self.sigma, |x| x >= 0.0, "must be ≥ 0");
        check(errs, "smc.xi", &self.xi, |x| x >= 0.0, "must be ≥ 0");
        check(
            errs,
            "smc.boundary",
            &self.boundary,
            |x| x >= 0.0,
            "must be ≥ 0 (0 = sgn(s), the paper)",
        );
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Smc {
    pub gains: SmcGains,
}

impl Smc {
    pub fn new(gains: SmcGains) -> Self {
        Smc { gains }
    }
}

impl Controller for Smc {
    #[inline]
    fn command(&self, e: &[f64; NJ], de: &[f64; NJ], ddqd: &[f64; NJ], _z: &[f64; NJ]) -> Command {
        let g = &self.gains;
        let mut out = Command::default();
        for i in 0..NJ {
            // s = ė + c e
            let s = de[i] + g.c[i] * e[i];
            // w = θ̈d − c ė − (Σ+ξ) sgn(s)   (u = −Φ⁻¹[Π + cė − θ̈d + (Σ+ξ)sgn(s)])
            out.w[i] =
                ddqd[i] - g.c[i] * de[i] - (g.sigma[i] + g.xi[i]) * switching(s, g.boundary[i]);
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
                text: "s = ė + c e",
                source: "ref. [14]",
                keys: &["smc.c"],
            },
            Equation {
                text: "w = θ̈d − c ė − (Σ + ξ) sgn(s)   (sat(s/φ) for φ > 0)",
                source: "ref. [14]",
                keys: &["smc.c", "smc.sigma", "smc.xi", "smc.boundary"],
            },
            Equation {
                text: "τ = M̂ w + Q̂ θ̇ + Ĝ",
                source: "eqs. 2–5",
                keys: &[],
            },
        ]
    }
}
