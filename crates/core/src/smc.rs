//! Conventional sliding mode control, the paper's comparison law from ref. [14].
//! Table 1: c = 2, ξ = 0.01, Σ = 20 (the values are in `assets/presets/paper.json`).

use crate::controller::{Command, Controller};
use crate::math::sgn;
use crate::params::{check, ParamError};
use crate::NJ;
use serde::{Deserialize, Serialize};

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
}

impl SmcGains {
    pub fn validate(&self, errs: &mut Vec<ParamError>) {
        check(
            errs,
            "smc.c",
            &self.c,
            |x| x > 0.0,
            "must be > 0 (s = ė + c e needs a stable slope)",
        );
        check(errs, "smc.sigma", &self.sigma, |x| x >= 0.0, "must be ≥ 0");
        check(errs, "smc.xi", &self.xi, |x| x >= 0.0, "must be ≥ 0");
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Smc {
    pub gains: SmcGains,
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
            out.w[i] = ddqd[i] - g.c[i] * de[i] - (g.sigma[i] + g.xi[i]) * sgn(s);
            out.s[i] = s;
        }
        out
    }
}
