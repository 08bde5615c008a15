//! A lesson's numeric claims: `{"claim": "FTSMC's E1 is below SMC's", "lt": ["ftsmc.E1",
//! "smc.E1"]}`, optionally `"factor": k` (a < k·b, a > k·b). An operand is a number or a metric
//! of one controller of the step's scenario, `<controller>.<metric><joint>`:
//!
//! | metric | meaning |
//! |---|---|
//! | `E1`…`E3` | Table 2's E_j = mean \|e_j\| over [0, T] (rad) |
//! | `max_e1`… | max \|e_j\| over [0, T] (rad) |
//! | `ss_max_e1`… | max \|e_j\| over the steady window (rad) |
//! | `tv1`… | torque total variation Σ\|Δτ_j\| over [0, T] (N·m): chattering |
//! | `peak_tau1`… | peak \|τ_j\| (N·m) |
//! | `settle1`… | time after which \|e_j\| < 1 mrad for good (s; never = ∞) |
//! | `eq23_k1`… | FTSMC only, from the gains: the largest disturbance bound K for which Σ1, Σ2 satisfy eq. 23 |
//!
//! Evaluating simulates the scenario once per controller the claims name (pure: the core's
//! [`crate::simulate`]).

use super::Errors;
use crate::ftsmc::FtsmcGains;
use crate::metrics::Summary;
use crate::{ControllerId, Scenario};
use serde_json::Value;
use std::collections::BTreeMap;

/// A quantity a claim can name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Metric {
    MeanAbsError,
    MaxAbsError,
    SteadyMaxAbsError,
    TorqueVariation,
    PeakTorque,
    SettlingTime,
    Eq23KMax,
}

/// The metric names, without the joint digit.
const METRICS: &[(&str, Metric)] = &[
    ("E", Metric::MeanAbsError),
    ("max_e", Metric::MaxAbsError),
    ("ss_max_e", Metric::SteadyMaxAbsError),
    ("tv", Metric::TorqueVariation),
    ("peak_tau", Metric::PeakTorque),
    ("settle", Metric::SettlingTime),
    ("eq23_k", Metric::Eq23KMax),
];

/// `smc.E1`: one metric of one controller at one joint (0-based here).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MetricRef {
    pub controller: ControllerId,
    pub metric: Metric,
    pub joint: usize,
}

/// An operand of a claim.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Operand {
    Number(f64),
    Metric(MetricRef),
}

/// `lt`: a < factor·b; `gt`: a > factor·b.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cmp {
    Lt,
    Gt,
}

/// One claim of a step.
#[derive(Clone, Debug, PartialEq)]
pub struct Check {
    /// What the step states, in words.
    pub claim: String,
    pub cmp: Cmp,
    pub a: Operand,
    pub b: Operand,
    pub factor: f64,
}

/// A claim evaluated: its words, the comparison with the numbers, and whether it holds.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    pub claim: String,
    pub detail: String,
    pub holds: bool,
}

impl MetricRef {
    fn parse(s: &str) -> Result<MetricRef, String> {
        let (c, m) = s
            .split_once('.')
            .ok_or("expected <controller>.<metric><joint>, e.g. ftsmc.E1")?;
        let controller = ControllerId::parse(c).ok_or_else(|| {
            format!(
                "unknown controller '{}' ({})",
                crate::params::clip(c),
                ControllerId::list_text("or")
            )
        })?;
        let known = || {
            METRICS
                .iter()
                .map(|(n, _)| format!("{n}1"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let (name, digit) = m.split_at(m.len().saturating_sub(1));
        let joint = match digit {
            "1" | "2" | "3" => digit.as_bytes()[0] as usize - b'1' as usize,
            _ => {
                return Err(format!(
                    "'{}': a metric ends with its joint 1, 2 or 3 ({})",
                    crate::params::clip(m),
                    known()
                ))
            }
        };
        let metric = METRICS
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, m)| *m)
            .ok_or_else(|| {
                format!(
                    "unknown metric '{}' (one of: {})",
                    crate::params::clip(name),
                    known()
                )
            })?;
        if metric == Metric::Eq23KMax && controller != ControllerId::Ftsmc {
            return Err("eq23_k is a property of FTSMC's gains".into());
        }
        Ok(MetricRef {
            controller,
            metric,
            joint,
        })
    }

    fn name(&self) -> String {
        let m = METRICS
            .iter()
            .find(|(_, m)| *m == self.metric)
            .map_or("?", |(n, _)| n);
        format!("{}.{m}{}", self.controller.as_str(), self.joint + 1)
    }
}

impl Check {
    /// Decodes one claim; its metrics must name controllers `scn` runs.
    pub(super) fn decode(
        path: &str,
        v: &Value,
        scn: &Scenario,
        errs: &mut Errors<'_>,
    ) -> Option<Check> {
        let mut f = super::Fields::of(path, v, errs)?;
        let claim = f.text("claim", true, errs);
        let factor = match f.get("factor") {
            None => 1.0,
            Some(x) => match x.as_f64() {
                Some(k) if k.is_finite() && k > 0.0 => k,
                _ => {
                    errs.push(f.at("factor"), "expected a positive number");
                    1.0
                }
            },
        };
        let lt = f.get("lt");
        let gt = f.get("gt");
        let (cmp, key, args) = match (lt, gt) {
            (Some(a), None) => (Cmp::Lt, "lt", a),
            (None, Some(a)) => (Cmp::Gt, "gt", a),
            _ => {
                errs.push(path, "give exactly one of lt, gt");
                f.finish(errs);
                return None;
            }
        };
        let at = f.at(key);
        f.finish(errs);
        let ops: Vec<Option<Operand>> = match args {
            Value::Array(items) if items.len() == 2 => items
                .iter()
                .enumerate()
                .map(|(i, x)| operand(&format!("{at}[{i}]"), x, scn, errs))
                .collect(),
            _ => {
                errs.push(at, "expected two operands [a, b]");
                return None;
            }
        };
        match ops[..] {
            [Some(a), Some(b)] => Some(Check {
                claim,
                cmp,
                a,
                b,
                factor,
            }),
            _ => None,
        }
    }

    /// Evaluates the claim with the metrics of `runs`.
    fn outcome(&self, scn: &Scenario, runs: &BTreeMap<ControllerId, Option<Summary>>) -> Outcome {
        let a = value(&self.a, scn, runs);
        let b = value(&self.b, scn, runs);
        let (op, holds) = match self.cmp {
            Cmp::Lt => ("<", a < self.factor * b),
            Cmp::Gt => (">", a > self.factor * b),
        };
        let factor = if self.factor == 1.0 {
            String::new()
        } else {
            format!("{} × ", self.factor)
        };
        Outcome {
            claim: self.claim.clone(),
            detail: format!("{} {op} {factor}{}", show(&self.a, a), show(&self.b, b)),
            holds,
        }
    }
}

fn operand(path: &str, v: &Value, scn: &Scenario, errs: &mut Errors<'_>) -> Option<Operand> {
    match v {
        Value::Number(n) => match n.as_f64() {
            Some(x) if x.is_finite() => Some(Operand::Number(x)),
            _ => {
                errs.push(path, "not a finite number");
                None
            }
        },
        Value::String(s) => match MetricRef::parse(s) {
            Ok(m) if m.metric != Metric::Eq23KMax && !scn.controllers.contains(&m.controller) => {
                errs.push(
                    path,
                    format!(
                        "'{}': {} is not among the step's controllers",
                        m.name(),
                        m.controller.label()
                    ),
                );
                None
            }
            Ok(m) => Some(Operand::Metric(m)),
            Err(e) => {
                errs.push(path, e);
                None
            }
        },
        _ => {
            errs.push(path, "expected a number or a metric such as ftsmc.E1");
            None
        }
    }
}

fn show(op: &Operand, v: f64) -> String {
    match op {
        Operand::Number(x) => format!("{x}"),
        Operand::Metric(m) => format!("{} = {v:.4e}", m.name()),
    }
}

/// The largest K for which Σ1, Σ2 of joint `i` satisfy eq. 23 (0 if none): the bound on Σ2 grows
/// with K, so bisection over [0, Σ1/2).
pub fn eq23_k_max(g: &FtsmcGains, i: usize) -> f64 {
    let holds =
        |k: f64| FtsmcGains::eq23_sigma2_bound(g.sigma1[i], k).is_some_and(|b| g.sigma2[i] > b);
    let (mut lo, mut hi) = (0.0, g.sigma1[i] / 2.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if holds(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

fn value(op: &Operand, scn: &Scenario, runs: &BTreeMap<ControllerId, Option<Summary>>) -> f64 {
    let m = match op {
        Operand::Number(x) => return *x,
        Operand::Metric(m) => m,
    };
    let j = m.joint;
    // No sample logged: NaN, and every comparison with NaN is false.
    let summary = runs.get(&m.controller).and_then(Option::as_ref);
    match (m.metric, summary) {
        (Metric::Eq23KMax, _) => eq23_k_max(&scn.ftsmc, j),
        (_, None) => f64::NAN,
        (Metric::MeanAbsError, Some(s)) => s.mean_abs_error[j],
        (Metric::MaxAbsError, Some(s)) => s.max_abs_error[j],
        (Metric::SteadyMaxAbsError, Some(s)) => s.steady_max_abs_error[j],
        (Metric::TorqueVariation, Some(s)) => s.torque_total_variation[j],
        (Metric::PeakTorque, Some(s)) => s.peak_torque[j],
        (Metric::SettlingTime, Some(s)) => s.settling_time[j].unwrap_or(f64::INFINITY),
    }
}

/// Evaluates `checks` on `scn`: simulates each controller they name once.
pub fn evaluate(checks: &[Check], scn: &Scenario) -> Vec<Outcome> {
    let mut runs: BTreeMap<ControllerId, Option<Summary>> = BTreeMap::new();
    for c in checks {
        for op in [&c.a, &c.b] {
            if let Operand::Metric(m) = op {
                if m.metric != Metric::Eq23KMax && !runs.contains_key(&m.controller) {
                    let s = crate::simulate(scn, m.controller)
                        .ok()
                        .and_then(|r| Summary::of(&r));
                    runs.insert(m.controller, s);
                }
            }
        }
    }
    checks.iter().map(|c| c.outcome(scn, &runs)).collect()
}
