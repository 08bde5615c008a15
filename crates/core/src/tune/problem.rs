//! A tuning problem: a point u of the box [0, 1]^d ↔ the free gains' values ↔ the scenarios to
//! run (one per plant), and the cost of their runs.
//!
//! Cost of one run: Σ w_k · m_k / m_k(starting run), so the starting gains cost Σ w_k on the
//! base plant. A metric that is undefined (a joint that never settles) counts as the horizon T.
//! A diverged run costs Σ w_k · (100 + 100 · (1 − t_div/T)): more than any run that finishes
//! close to the start, and more the earlier it diverges, so the search is led away from it.
//! Over perturbed plants the costs are aggregated by their mean or their worst.

use super::robust::Perturbation;
use super::{Aggregate, TuneSpec, MAX_BUDGET, MAX_PLANTS};
use crate::job::Outcome;
use crate::metrics::Summary;
use crate::objective::Metric;
use crate::params::{fmt_num, parse_joint, ParamError};
use crate::registry::ControllerId;
use crate::run::Run;
use crate::scenario::Scenario;
use crate::sweep::{ErrorKind, SweepError};
use serde::Serialize;

/// The divergence penalty's base, per unit of weight.
pub const DIVERGENCE_PENALTY: f64 = 100.0;

/// The cost of one point.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Evaluation {
    /// What the optimiser minimises (the mean or the worst over the plants).
    pub cost: f64,
    pub mean: f64,
    pub worst: f64,
    /// Runs that diverged (or whose scenario was invalid).
    pub diverged: usize,
}

/// A checked tuning problem on a base scenario.
#[derive(Clone, Debug)]
pub struct Problem {
    pub spec: TuneSpec,
    /// The one controller that runs (the free keys', else the base's only one).
    pub controller: ControllerId,
    /// The base with `controllers` set to it.
    pub base: Scenario,
    pub plants: Vec<Perturbation>,
    /// Each cost term's value on the starting run (the base's gains, the base's plant).
    pub reference: Vec<f64>,
    /// The starting point and the free keys' values there (the base's, clamped into the
    /// bounds), so that the start runs exactly those values (u → value → u is not exact).
    start: (Vec<f64>, Vec<f64>),
}

impl Problem {
    /// Checks the spec against the base and runs the starting scenario for the reference values
    /// (one run, on the calling thread).
    pub fn new(spec: &TuneSpec, base: &Scenario) -> Result<Problem, SweepError> {
        let (p, start) = Problem::prepare(spec, base)?;
        let run = crate::sim::simulate_metrics(&start, p.controller).map_err(|e| invalid(&e))?;
        p.with_start(&Outcome::of(&run))
    }

    /// [`Problem::new`] in two halves, for a caller that runs the starting scenario elsewhere
    /// (the browser's workers): everything checked, and the scenario to run for the reference
    /// values; then [`Problem::with_start`] with its outcome.
    pub fn prepare(spec: &TuneSpec, base: &Scenario) -> Result<(Problem, Scenario), SweepError> {
        let err = |field: &str, kind| Err(SweepError::new(field, kind));
        if spec.free.is_empty() {
            return err(
                "free",
                ErrorKind::Malformed("give at least one free gain".into()),
            );
        }
        for (i, f) in spec.free.iter().enumerate() {
            if spec.free[..i].iter().any(|g| g.key == f.key) {
                return err("free", ErrorKind::SameKey(f.key.to_string()));
            }
        }
        if spec.budget == 0 || spec.budget > MAX_BUDGET {
            return err(
                "budget",
                ErrorKind::Malformed(format!("must be from 1 to {MAX_BUDGET}")),
            );
        }
        if spec.robust.is_some_and(|n| n == 0 || n > MAX_PLANTS) {
            return err(
                "robust",
                ErrorKind::Malformed(format!("must be from 1 to {MAX_PLANTS}")),
            );
        }
        let controller = controller_of(spec, base)?;
        let mut base = base.clone();
        base.controllers = vec![controller];
        let plants = spec
            .robust
            .map_or_else(Vec::new, |n| Perturbation::draw(n, spec.seed));
        let mut p = Problem {
            spec: spec.clone(),
            controller,
            base,
            plants,
            reference: Vec::new(),
            start: (Vec::new(), Vec::new()),
        };
        let values: Vec<f64> = p
            .spec
            .free
            .iter()
            .map(|f| {
                p.base
                    .get(f.key)
                    .and_then(|t| parse_joint(&t).ok())
                    .map_or(f.lo, |v| v[0])
                    .clamp(f.lo, f.hi)
            })
            .collect();
        let u = p
            .spec
            .free
            .iter()
            .zip(&values)
            .map(|(f, &v)| f.position(v))
            .collect();
        p.start = (u, values);
        // Every corner of the box and every plant must be a valid scenario.
        let d = p.spec.free.len();
        for corner in 0..(1usize << d.min(10)) {
            let u: Vec<f64> = (0..d).map(|i| ((corner >> i) & 1) as f64).collect();
            for s in p.scenarios(&u) {
                s.validate().map_err(|e| invalid(&e))?;
            }
        }
        let start = p.scenario(&p.start());
        start.validate().map_err(|e| invalid(&e))?;
        Ok((p, start))
    }

    /// The problem with its reference values, from the outcome of the starting scenario's run.
    pub fn with_start(mut self, start: &Outcome) -> Result<Problem, SweepError> {
        let err = |field: &str, kind| Err(SweepError::new(field, kind));
        let summary = match (&start.summary, start.diverged_at) {
            (Some(s), None) => s,
            _ => {
                return err(
                    "scenario",
                    ErrorKind::Start(
                        "the starting gains diverge: start from gains that run (the cost is \
                         relative to the starting run)"
                            .into(),
                    ),
                )
            }
        };
        self.reference.clear();
        for (m, _) in &self.spec.cost.terms {
            let v = value_or_horizon(*m, summary, start.t_last);
            if !(v > 0.0 && v.is_finite()) {
                return err(
                    "cost",
                    ErrorKind::Start(format!(
                        "{m} of the starting run is {}: a cost term cannot be relative to it",
                        fmt_num(v)
                    )),
                );
            }
            self.reference.push(v);
        }
        Ok(self)
    }

    /// The point of the base's gains (a per-joint key: its first joint's value), clamped into
    /// the bounds.
    pub fn start(&self) -> Vec<f64> {
        self.start.0.clone()
    }

    /// The free keys' values at u.
    pub fn gains(&self, u: &[f64]) -> Vec<(&'static str, f64)> {
        self.spec
            .free
            .iter()
            .zip(u)
            .enumerate()
            .map(|(i, (f, &u))| {
                let at_start = self
                    .start
                    .0
                    .get(i)
                    .is_some_and(|s| s.to_bits() == u.to_bits());
                let v = if at_start {
                    self.start.1[i]
                } else {
                    f.value(u)
                };
                (f.key, v)
            })
            .collect()
    }

    /// The base with the gains at u (on the base's plant), as `--set KEY=VALUE` sets them.
    pub fn scenario(&self, u: &[f64]) -> Scenario {
        let mut s = self.base.clone();
        for (k, v) in self.gains(u) {
            // A numeric key and a finite value: `set` cannot refuse it.
            let _ = s.set(k, &fmt_num(v));
        }
        s
    }

    /// How many runs one evaluation takes: `scenarios(u).len()` for every u.
    pub fn runs_per_point(&self) -> usize {
        self.plants.len().max(1)
    }

    /// The scenarios one evaluation of u runs: the base's plant, or each perturbed plant.
    pub fn scenarios(&self, u: &[f64]) -> Vec<Scenario> {
        let s = self.scenario(u);
        if self.plants.is_empty() {
            vec![s]
        } else {
            self.plants.iter().map(|p| p.apply(&s)).collect()
        }
    }

    /// The cost of one run (see the module's doc).
    pub fn run_cost(&self, run: &Run) -> f64 {
        self.outcome_cost(&Outcome::of(run)).0
    }

    /// The cost of one run from its [`Outcome`] (what a worker sends back) and whether it
    /// diverged.
    pub fn outcome_cost(&self, o: &Outcome) -> (f64, bool) {
        let w = self.spec.cost.total_weight();
        let t_end = self.base.steps() as f64 * self.base.dt;
        let cost = match (o.diverged_at, &o.summary) {
            (None, Some(s)) => self
                .spec
                .cost
                .terms
                .iter()
                .zip(&self.reference)
                .map(|((m, wk), r)| wk * value_or_horizon(*m, s, t_end) / r)
                .sum(),
            (Some(t), _) => w * DIVERGENCE_PENALTY * (2.0 - (t / t_end).clamp(0.0, 1.0)),
            (None, None) => w * DIVERGENCE_PENALTY * 2.0,
        };
        (cost, o.diverged_at.is_some())
    }

    /// The cost of a run that could not start (its scenario failed validation): Σ w_k · 300,
    /// more than any divergence; it counts as diverged.
    pub fn invalid_cost(&self) -> (f64, bool) {
        (
            self.spec.cost.total_weight() * DIVERGENCE_PENALTY * 3.0,
            true,
        )
    }

    /// The cost of one of a point's runs and whether it diverged. A scenario that failed
    /// validation (a value between valid bounds may be invalid, e.g. an even `nftsmc.l`)
    /// costs Σ w_k · 300, more than any divergence, and counts as diverged.
    pub fn outcome(&self, run: &Result<Run, Vec<ParamError>>) -> (f64, bool) {
        match run {
            Ok(r) => self.outcome_cost(&Outcome::of(r)),
            Err(_) => self.invalid_cost(),
        }
    }

    /// The cost of a point from the [`Problem::outcome`]s of its runs (one per plant).
    pub fn aggregate(&self, outcomes: &[(f64, bool)]) -> Evaluation {
        let mean = outcomes.iter().map(|o| o.0).sum::<f64>() / outcomes.len().max(1) as f64;
        let worst = outcomes
            .iter()
            .map(|o| o.0)
            .fold(f64::NEG_INFINITY, f64::max);
        Evaluation {
            cost: match self.spec.aggregate {
                Aggregate::Mean => mean,
                Aggregate::Worst => worst,
            },
            mean,
            worst,
            diverged: outcomes.iter().filter(|o| o.1).count(),
        }
    }

    /// Runs u's scenarios on the calling thread and returns their cost.
    pub fn evaluate(&self, u: &[f64]) -> Evaluation {
        let outcomes: Vec<(f64, bool)> = self
            .scenarios(u)
            .iter()
            .map(|s| self.outcome(&crate::sim::simulate_metrics(s, self.controller)))
            .collect();
        self.aggregate(&outcomes)
    }

    /// The optimiser's settings for this problem.
    pub fn options(&self) -> super::nelder_mead::Options {
        super::nelder_mead::Options {
            budget: self.spec.budget,
            seed: self.spec.seed,
            ..Default::default()
        }
    }
}

fn value_or_horizon(m: Metric, s: &Summary, t_end: f64) -> f64 {
    m.value(s).unwrap_or(t_end)
}

fn invalid(e: &[ParamError]) -> SweepError {
    let first = e.first();
    SweepError::new(
        "free",
        ErrorKind::InvalidValue {
            key: first.map_or_else(String::new, |e| e.key.clone()),
            message: first.map_or_else(String::new, |e| e.message.clone()),
        },
    )
}

/// The free keys' controller, else the base's only one.
fn controller_of(spec: &TuneSpec, base: &Scenario) -> Result<ControllerId, SweepError> {
    let owner = |key: &str| {
        ControllerId::ALL.into_iter().find(|c| {
            key.strip_prefix(c.as_str())
                .is_some_and(|rest| rest.starts_with('.'))
        })
    };
    let mut owners: Vec<ControllerId> = spec.free.iter().filter_map(|f| owner(f.key)).collect();
    owners.dedup();
    match (&owners[..], &base.controllers[..]) {
        ([one], _) => Ok(*one),
        ([], [one]) => Ok(*one),
        ([], _) => Err(SweepError::new(
            "free",
            ErrorKind::Controller(format!(
                "no free key is a controller's, and the scenario runs {} controllers: set \
                 controllers to one ({})",
                base.controllers.len(),
                ControllerId::list_text("or")
            )),
        )),
        _ => Err(SweepError::new(
            "free",
            ErrorKind::Controller(
                "the free keys belong to several controllers: a run has one".into(),
            ),
        )),
    }
}
