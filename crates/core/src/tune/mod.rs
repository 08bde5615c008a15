//! The auto-tuner: free gains with bounds, searched on log scales by a seeded Nelder–Mead
//! ([`nelder_mead`]) for the least cost, a weighted sum of metrics each divided by its value on
//! the starting run, plus a penalty for divergence; optionally over N perturbed plants
//! ([`robust`]). Pure like the rest of the core: [`Problem`] turns a point of the search box
//! into the scenarios to run and their runs into a cost; the caller runs them.

pub mod nelder_mead;
mod problem;
pub mod rng;
pub mod robust;

pub use problem::{Evaluation, Problem};

use crate::objective::Metric;
use crate::params::{clip, parse_number};
use crate::sweep::{numeric_key, ErrorKind, SweepError};

/// A free gain: a numeric key searched over [lo, hi], on a log scale when lo > 0 (a per-joint
/// key takes one value for all joints).
#[derive(Clone, Debug, PartialEq)]
pub struct Free {
    pub key: &'static str,
    pub lo: f64,
    pub hi: f64,
}

impl Free {
    /// Reads the range `LO:HI` of `key` (`field` names the input in errors).
    pub fn parse(field: &str, key: &str, range: &str) -> Result<Free, SweepError> {
        let spec = numeric_key(field, key.trim())?;
        let err = |kind| SweepError::new(field, kind);
        let Some((lo, hi)) = range.split_once(':') else {
            return Err(err(ErrorKind::Malformed(format!(
                "expected KEY=LO:HI, e.g. ftsmc.sigma1=5:200 (got '{}')",
                clip(range)
            ))));
        };
        let num = |what: &str, t: &str| {
            parse_number(t).map_err(|m| err(ErrorKind::BadNumber(format!("{what}: {m}"))))
        };
        let (lo, hi) = (num("LO", lo)?, num("HI", hi)?);
        if lo >= hi {
            return Err(err(ErrorKind::EmptyRange { lo, hi }));
        }
        Ok(Free {
            key: spec.key,
            lo,
            hi,
        })
    }

    pub fn is_log(&self) -> bool {
        self.lo > 0.0
    }

    /// The value at u ∈ [0, 1]: lo·(hi/lo)^u (log), or lo + (hi − lo)·u.
    pub fn value(&self, u: f64) -> f64 {
        let u = u.clamp(0.0, 1.0);
        if u == 0.0 {
            return self.lo;
        }
        if u == 1.0 {
            return self.hi;
        }
        if self.is_log() {
            let (a, b) = (crate::math::ln(self.lo), crate::math::ln(self.hi));
            crate::math::exp(a + (b - a) * u)
        } else {
            self.lo + (self.hi - self.lo) * u
        }
    }

    /// The u ∈ [0, 1] of a value (clamped into the bounds).
    pub fn position(&self, v: f64) -> f64 {
        let v = v.clamp(self.lo, self.hi);
        let u = if self.is_log() {
            let (a, b) = (crate::math::ln(self.lo), crate::math::ln(self.hi));
            (crate::math::ln(v) - a) / (b - a)
        } else {
            (v - self.lo) / (self.hi - self.lo)
        };
        u.clamp(0.0, 1.0)
    }
}

/// The cost of a run: Σ w_k · m_k / m_k(starting run).
#[derive(Clone, Debug, PartialEq)]
pub struct Cost {
    pub terms: Vec<(Metric, f64)>,
}

impl Cost {
    /// Reads `METRIC=WEIGHT,…` (e.g. `e=1,tv=0.1`; a metric alone weighs 1). Weights are
    /// finite and ≥ 0, at least one > 0; a metric at most once.
    pub fn parse(field: &str, text: &str) -> Result<Cost, SweepError> {
        let err = |kind| SweepError::new(field, kind);
        let mut terms: Vec<(Metric, f64)> = Vec::new();
        for part in text.split(',') {
            let (m, w) = part.split_once('=').unwrap_or((part, "1"));
            let metric = Metric::parse(m.trim()).map_err(|e| err(ErrorKind::UnknownMetric(e)))?;
            let w = parse_number(w).ok().filter(|w| *w >= 0.0).ok_or_else(|| {
                err(ErrorKind::BadNumber(format!(
                    "the weight of {metric} must be a number ≥ 0 (got '{}')",
                    clip(w)
                )))
            })?;
            if terms.iter().any(|(t, _)| *t == metric) {
                return Err(err(ErrorKind::Malformed(format!(
                    "{metric} is given twice"
                ))));
            }
            terms.push((metric, w));
        }
        if terms.iter().all(|(_, w)| *w == 0.0) {
            return Err(err(ErrorKind::Malformed(
                "at least one weight must be above 0".into(),
            )));
        }
        Ok(Cost { terms })
    }

    pub fn total_weight(&self) -> f64 {
        self.terms.iter().map(|(_, w)| w).sum()
    }
}

/// How the costs of the perturbed plants are combined.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Aggregate {
    Mean,
    Worst,
}

impl Aggregate {
    pub fn parse(field: &str, text: &str) -> Result<Aggregate, SweepError> {
        match text {
            "mean" => Ok(Aggregate::Mean),
            "worst" => Ok(Aggregate::Worst),
            _ => Err(SweepError::new(
                field,
                ErrorKind::Malformed(format!("expected mean or worst (got '{}')", clip(text))),
            )),
        }
    }
}

/// Everything a tuning run is given besides the base scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct TuneSpec {
    pub free: Vec<Free>,
    pub cost: Cost,
    pub seed: u64,
    /// Cost evaluations (each one run, or `robust` runs).
    pub budget: usize,
    /// Number of perturbed plants (`None`: the base's plant only).
    pub robust: Option<usize>,
    pub aggregate: Aggregate,
}

/// Most perturbed plants (each evaluation costs that many runs).
pub const MAX_PLANTS: usize = 256;
/// Most cost evaluations.
pub const MAX_BUDGET: usize = 100_000;
