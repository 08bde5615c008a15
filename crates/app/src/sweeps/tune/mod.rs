//! An auto-tune being computed: the core's `Problem` (checked up front; its starting run on the
//! pool first, for the reference values) and its seeded Nelder–Mead, asked for a batch of
//! points, each point's runs (one per plant) handed to the pool, the batch's costs told back
//! when all are in. It is the pool's feeder while it runs (`Sweeps`), so in the browser the
//! next batch goes out in the worker's answer, not a frame later; the frame's `pump` does the
//! same for whatever the feeder did not take. Stop keeps the state (a batch already out still
//! lands); Resume asks on. The
//! same costs reach the optimiser as in `smclab tune` (the same outcomes, aggregated by the
//! same `Problem`), so the same seed gives the same gains. No UI.

use crate::platform::pool::{Done, Feeder, Task};
use crate::platform::Pool;
use smclab_core::params::fmt_num;
use smclab_core::tune::nelder_mead::NelderMead;
use smclab_core::tune::{Evaluation, Problem, TuneSpec};
use smclab_core::Scenario;
use std::collections::HashMap;

/// What the tune panel asks the app for.
#[derive(Clone, Debug, PartialEq)]
pub enum TuneAsk {
    Start(smclab_core::tune::TuneSpec),
    Stop,
    Resume,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TuneState {
    /// The starting run is out (for the reference values).
    Starting,
    Running,
    Stopped,
    Done,
    Failed,
}

/// A batch of points being evaluated: each point's outcomes, one per plant.
struct Batch {
    points: Vec<Vec<f64>>,
    outcomes: Vec<Vec<Option<(f64, bool)>>>,
    missing: usize,
}

pub struct TuneJob {
    /// Before the starting run landed: the problem without reference values.
    problem: Problem,
    nm: Option<NelderMead>,
    batch: Option<Batch>,
    /// Task id → (point, plant) of the batch.
    in_flight: HashMap<u64, (usize, usize)>,
    next_id: u64,
    /// The pool dropped the batch's runs (a map was started meanwhile): sent again on resume.
    resend: bool,
    /// The scenario a best point is loaded into (every controller of the running one).
    pub base: Scenario,
    /// The best cost after each batch (a generation).
    pub history: Vec<f64>,
    pub evaluations: Vec<Evaluation>,
    pub state: TuneState,
    pub error: Option<String>,
}

/// The id of the starting run.
const START: u64 = u64::MAX;

impl TuneJob {
    /// Checks the spec on `base` and sends its starting run to the pool.
    pub fn new(spec: &TuneSpec, base: &Scenario, pool: &mut Pool) -> Result<TuneJob, String> {
        let (problem, start) = Problem::prepare(spec, base).map_err(|e| e.to_string())?;
        pool.submit(vec![Task::new(START, &start, problem.controller)]);
        Ok(TuneJob {
            problem,
            nm: None,
            batch: None,
            in_flight: HashMap::new(),
            next_id: 0,
            resend: false,
            base: base.clone(),
            history: Vec::new(),
            evaluations: Vec::new(),
            state: TuneState::Starting,
            error: None,
        })
    }

    /// The free keys, their bounds and the budget.
    pub fn spec(&self) -> &TuneSpec {
        &self.problem.spec
    }

    /// Takes what the pool finished; tells a complete batch; asks for the next one.
    pub fn pump(&mut self, pool: &mut Pool, finished: Vec<Done>) {
        let tasks = self.step(finished, pool.failure().as_deref());
        if !tasks.is_empty() {
            pool.submit(tasks);
        }
    }

    /// [`Self::pump`] without the pool: the runs to send next.
    fn step(&mut self, finished: Vec<Done>, failure: Option<&str>) -> Vec<Task> {
        for d in finished {
            self.receive(d);
        }
        if let Some(f) = failure {
            if matches!(self.state, TuneState::Starting | TuneState::Running) {
                self.fail(f.to_string());
            }
            return Vec::new();
        }
        self.tell_if_complete();
        if self.state != TuneState::Running {
            return Vec::new();
        }
        if self.resend {
            self.resend = false;
            return self.missing_runs();
        }
        if self.batch.is_some() {
            return Vec::new();
        }
        let Some(nm) = &mut self.nm else {
            return Vec::new();
        };
        let points = nm.ask();
        if points.is_empty() {
            self.state = TuneState::Done;
            return Vec::new();
        }
        let outcomes: Vec<Vec<Option<(f64, bool)>>> = points
            .iter()
            .map(|_| vec![None; self.problem.runs_per_point()])
            .collect();
        let missing = outcomes.iter().map(Vec::len).sum();
        self.batch = Some(Batch {
            points,
            outcomes,
            missing,
        });
        self.missing_runs()
    }

    /// The batch's runs that have no outcome yet, as tasks.
    fn missing_runs(&mut self) -> Vec<Task> {
        let Some(b) = &self.batch else {
            return Vec::new();
        };
        let mut tasks = Vec::new();
        for (i, u) in b.points.iter().enumerate() {
            for (k, s) in self.problem.scenarios(u).iter().enumerate() {
                if b.outcomes[i][k].is_some() {
                    continue;
                }
                let id = self.next_id;
                self.next_id += 1;
                self.in_flight.insert(id, (i, k));
                tasks.push(Task::new(id, s, self.problem.controller));
            }
        }
        tasks
    }

    /// The pool dropped every task (a map started): the starting run or the batch's missing
    /// runs are sent again when the tune goes on.
    pub fn interrupted(&mut self) {
        self.in_flight.clear();
        match self.state {
            TuneState::Failed | TuneState::Done => {}
            TuneState::Starting => {
                self.state = TuneState::Failed;
                self.error = Some("interrupted by a gain map: run it again".into());
            }
            TuneState::Running | TuneState::Stopped => {
                self.state = TuneState::Stopped;
                self.resend = self.batch.is_some();
            }
        }
    }

    fn receive(&mut self, d: Done) {
        if d.id == START && self.state == TuneState::Starting {
            let started = d.outcome.and_then(|o| {
                self.problem
                    .clone()
                    .with_start(&o)
                    .map_err(|e| e.to_string())
            });
            match started {
                Ok(p) => {
                    self.nm = Some(NelderMead::new(&p.start(), p.options()));
                    self.problem = p;
                    self.state = TuneState::Running;
                }
                Err(e) => self.fail(e),
            }
            return;
        }
        let Some((i, k)) = self.in_flight.remove(&d.id) else {
            return;
        };
        let Some(b) = &mut self.batch else { return };
        // A run that could not start (an invalid scenario between valid bounds) costs what the
        // CLI gives it; any other error (a worker that failed) stops the tune.
        let o = match &d.outcome {
            Ok(o) => self.problem.outcome_cost(o),
            Err(e) => {
                let scn = &self.problem.scenarios(&b.points[i])[k];
                if scn.validate().is_ok() {
                    let e = e.clone();
                    self.fail(e);
                    return;
                }
                self.problem.invalid_cost()
            }
        };
        if b.outcomes[i][k].replace(o).is_none() {
            b.missing -= 1;
        }
    }

    fn tell_if_complete(&mut self) {
        if self.batch.as_ref().is_none_or(|b| b.missing != 0) {
            return;
        }
        let (Some(b), Some(nm)) = (self.batch.take(), &mut self.nm) else {
            return;
        };
        let evals: Vec<Evaluation> = b
            .outcomes
            .iter()
            .map(|o| {
                self.problem
                    .aggregate(&o.iter().flatten().copied().collect::<Vec<_>>())
            })
            .collect();
        nm.tell(&evals.iter().map(|e| e.cost).collect::<Vec<_>>());
        self.evaluations.extend(evals);
        if let Some((_, c)) = nm.best() {
            self.history.push(c);
        }
        if nm.is_done() {
            self.state = TuneState::Done;
        }
    }

    fn fail(&mut self, why: String) {
        self.state = TuneState::Failed;
        self.error = Some(why);
    }

    /// Stops asking (a batch already out still lands).
    pub fn stop(&mut self) {
        if self.state == TuneState::Running {
            self.state = TuneState::Stopped;
        }
    }

    /// Goes on after a stop.
    pub fn resume(&mut self) {
        if self.state == TuneState::Stopped {
            self.state = TuneState::Running;
        }
    }

    /// Evaluations done, of the budget.
    pub fn progress(&self) -> (usize, usize) {
        (self.evaluations.len(), self.problem.spec.budget)
    }

    /// The best gains so far and their cost.
    pub fn best(&self) -> Option<(Vec<(&'static str, f64)>, f64)> {
        let (u, c) = self.nm.as_ref()?.best()?;
        Some((self.problem.gains(u), c))
    }

    /// The running scenario with the best gains, as `--set KEY=VALUE` sets them.
    pub fn best_scenario(&self) -> Option<Scenario> {
        let (gains, _) = self.best()?;
        let mut s = self.base.clone();
        for (k, v) in gains {
            // Inside the bounds the problem checked: cannot fail.
            let _ = s.set(k, &fmt_num(v));
        }
        Some(s)
    }
}

impl Feeder for TuneJob {
    fn feed(&mut self, finished: Vec<Done>, failure: Option<&str>) -> Vec<Task> {
        self.step(finished, failure)
    }
}

#[cfg(test)]
pub(super) mod tests;
