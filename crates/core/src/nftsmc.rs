//! Nonsingular fast terminal sliding mode control, the paper's comparison law from ref. [40].
//! Table 1: l = 5, q = 3, ϖ = 2, ξ = 0.01, Σ = 20.

use crate::controller::{Command, Controller, ControllerId};
use crate::math::{sgn, sig};
use crate::params::{check, ParamError};
use crate::NJ;
use serde::{Deserialize, Serialize};

/// Gains of NFTSMC (keys `nftsmc.*`), per joint.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NftsmcGains {
    /// l: odd positive integer with 1 < l/q < 2.
    #[serde(with = "crate::scenario::j3")]
    pub l: [f64; NJ],
    /// q: odd positive integer.
    #[serde(with = "crate::scenario::j3")]
    pub q: [f64; NJ],
    /// ϖ: weight of the ė term, > 0.
    #[serde(with = "crate::scenario::j3")]
    pub varpi: [f64; NJ],
    /// Switching gain Σ, ≥ 0.
    #[serde(with = "crate::scenario::j3")]
    pub sigma: [f64; NJ],
    /// Switching margin ξ, ≥ 0.
    #[serde(with = "crate::scenario::j3")]
    pub xi: [f64; NJ],
}

fn is_odd_positive_integer(x: f64) -> bool {
    x.is_finite() && x >= 1.0 && x.fract() == 0.0 && x <= 1e9 && (x as i64) % 2 == 1
}

impl NftsmcGains {
    pub fn paper() -> Self {
        NftsmcGains { l: [5.0; NJ], q: [3.0; NJ], varpi: [2.0; NJ], sigma: [20.0; NJ], xi: [0.01; NJ] }
    }

    pub fn validate(&self, errs: &mut Vec<ParamError>) {
        check(errs, "nftsmc.l", &self.l, is_odd_positive_integer, "must be an odd positive integer");
        check(errs, "nftsmc.q", &self.q, is_odd_positive_integer, "must be an odd positive integer");
        if self.l.iter().chain(&self.q).all(|&x| is_odd_positive_integer(x)) {
            for i in 0..NJ {
                let r = self.l[i] / self.q[i];
                if !(r > 1.0 && r < 2.0) {
                    errs.push(ParamError::new(
                        "nftsmc.l",
                        format!("l/q = {}/{} = {r:.4} on joint {} must satisfy 1 < l/q < 2", self.l[i], self.q[i], i + 1),
                    ));
                    break;
                }
            }
        }
        check(errs, "nftsmc.varpi", &self.varpi, |x| x > 0.0, "must be > 0");
        check(errs, "nftsmc.sigma", &self.sigma, |x| x >= 0.0, "must be ≥ 0");
        check(errs, "nftsmc.xi", &self.xi, |x| x >= 0.0, "must be ≥ 0");
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Nftsmc {
    pub gains: NftsmcGains,
}

impl Controller for Nftsmc {
    fn id(&self) -> ControllerId {
        ControllerId::Nftsmc
    }

    #[inline]
    fn command(&self, e: &[f64; NJ], de: &[f64; NJ], ddqd: &[f64; NJ], _z: &[f64; NJ]) -> Command {
        let g = &self.gains;
        let mut out = Command::default();
        for i in 0..NJ {
            let p = g.l[i] / g.q[i];
            // s = e + ϖ⁻¹ sig(ė)^{l/q}   (real odd root: never complex for ė < 0)
            let s = e[i] + sig(de[i], p) / g.varpi[i];
            // w = θ̈d − ϖ (q/l) sig(ė)^{2−l/q} − (Σ+ξ) sgn(s)
            out.w[i] = ddqd[i] - g.varpi[i] / p * sig(de[i], 2.0 - p) - (g.sigma[i] + g.xi[i]) * sgn(s);
            out.s[i] = s;
        }
        out
    }
}
