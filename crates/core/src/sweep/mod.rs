//! Gain sweeps: two numeric keys of `params::PARAMS` over a grid of values, one metric
//! (`objective::Metric`) of one run per cell. Pure: a [`Plan`] says which scenario each cell
//! runs and turns a finished run into the cell's result; who runs the cells (threads in the
//! CLI, workers in a browser) is the caller's business. A cell's run is exactly the single run
//! of its scenario (`smclab run --set X=x --set Y=y --set controllers=C`), bit for bit.

mod axis;
pub mod codec;
mod error;
mod order;

pub use axis::{numeric_key, Axis, Scale};
pub use error::{ErrorKind, SweepError};
pub use order::{coarse_to_fine, GridCell, Shard};

use crate::job::Outcome;
use crate::objective::Metric;
use crate::params::{fmt_num, ParamError};
use crate::registry::ControllerId;
use crate::run::Run;
use crate::scenario::Scenario;
use crate::NJ;
use serde::Serialize;

/// Most values on one axis (a 256 × 256 grid is 65 536 runs).
pub const MAX_STEPS: usize = 256;

/// What a sweep maps: two axes and a metric.
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    pub x: Axis,
    pub y: Axis,
    pub metric: Metric,
}

impl Sweep {
    /// Refuses two axes on the same key.
    pub fn new(x: Axis, y: Axis, metric: Metric) -> Result<Sweep, SweepError> {
        if x.key == y.key {
            return Err(SweepError::new("y", ErrorKind::SameKey(y.key.to_string())));
        }
        Ok(Sweep { x, y, metric })
    }

    /// Cells in the grid.
    pub fn cells(&self) -> usize {
        self.x.n * self.y.n
    }
}

/// How a cell's run ended, for its value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum CellStatus {
    /// Finished; `value` is the metric.
    Ok,
    /// The run diverged at `diverged_at`: no value.
    Diverged,
    /// Finished, but the metric is undefined (a joint never settles): no value.
    Undefined,
}

/// One cell's result.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CellResult {
    pub ix: usize,
    pub iy: usize,
    /// The values of the x and y keys.
    pub x: f64,
    pub y: f64,
    pub status: CellStatus,
    /// The metric; `None` unless `status` is ok.
    pub value: Option<f64>,
    pub diverged_at: Option<f64>,
    /// Table 2's E_j and Σ|Δτ_j| of the run (for a tracking-vs-chattering view); `None` for a
    /// diverged run.
    pub mean_abs_error: Option<[f64; NJ]>,
    pub torque_total_variation: Option<[f64; NJ]>,
}

/// A sweep on a base scenario, checked: every cell's scenario is valid.
#[derive(Clone, Debug)]
pub struct Plan {
    pub sweep: Sweep,
    /// The one controller every cell runs.
    pub controller: ControllerId,
    /// The base with `controllers` set to that one.
    base: Scenario,
    order: Vec<GridCell>,
}

impl Plan {
    /// The controller is the one whose keys are swept (`ftsmc.sigma1` → FTSMC), else the base's
    /// only controller. Every cell's scenario is validated here, so a sweep that would run an
    /// invalid value is refused before it starts, naming the key and the cell.
    pub fn new(sweep: &Sweep, base: &Scenario) -> Result<Plan, SweepError> {
        let controller = controller_of(sweep, base)?;
        let mut base = base.clone();
        base.controllers = vec![controller];
        base.validate()
            .map_err(|e| invalid("scenario", &first(e), ""))?;
        let mut plan = Plan {
            sweep: sweep.clone(),
            controller,
            base,
            order: coarse_to_fine(sweep.x.n, sweep.y.n),
        };
        let mut scn = plan.base.clone();
        for iy in 0..sweep.y.n {
            for ix in 0..sweep.x.n {
                let cell = GridCell { ix, iy };
                let checked = plan
                    .set_cell(&mut scn, cell)
                    .and_then(|()| scn.validate().map_err(first));
                if let Err(e) = checked {
                    let field = if e.key == sweep.x.key {
                        "x"
                    } else if e.key == sweep.y.key {
                        "y"
                    } else {
                        "grid"
                    };
                    let at = format!(
                        " (at {}={}, {}={})",
                        sweep.x.key,
                        fmt_num(sweep.x.value(ix)),
                        sweep.y.key,
                        fmt_num(sweep.y.value(iy))
                    );
                    return Err(invalid(field, &e, &at));
                }
            }
        }
        plan.order.shrink_to_fit();
        Ok(plan)
    }

    /// Every cell, coarse to fine ([`coarse_to_fine`]).
    pub fn order(&self) -> &[GridCell] {
        &self.order
    }

    /// The scenario of a cell: the base with the two keys set (a per-joint key to the same
    /// value on every joint), as `--set KEY=VALUE` would.
    pub fn scenario(&self, cell: GridCell) -> Scenario {
        let mut scn = self.base.clone();
        // Every cell was set and validated in `Plan::new`: this cannot fail.
        let _ = self.set_cell(&mut scn, cell);
        scn
    }

    fn set_cell(&self, scn: &mut Scenario, cell: GridCell) -> Result<(), ParamError> {
        let (x, y) = (&self.sweep.x, &self.sweep.y);
        scn.set(x.key, &fmt_num(x.value(cell.ix)))?;
        scn.set(y.key, &fmt_num(y.value(cell.iy)))
    }

    /// The result of a cell from its finished (or diverged) run.
    pub fn result_of(&self, cell: GridCell, run: &Run) -> CellResult {
        self.result_from(cell, &Outcome::of(run))
    }

    /// The result of a cell from its run's [`Outcome`] (what a worker sends back).
    pub fn result_from(&self, cell: GridCell, outcome: &Outcome) -> CellResult {
        let summary = outcome.summary.as_ref();
        let diverged_at = match (outcome.diverged_at, summary) {
            (Some(t), _) => Some(t),
            (None, None) => Some(0.0),
            (None, Some(_)) => None,
        };
        let finished = summary.filter(|_| diverged_at.is_none());
        let value = finished.and_then(|s| self.sweep.metric.value(s));
        let status = match (diverged_at, value) {
            (Some(_), _) => CellStatus::Diverged,
            (None, Some(_)) => CellStatus::Ok,
            (None, None) => CellStatus::Undefined,
        };
        CellResult {
            ix: cell.ix,
            iy: cell.iy,
            x: self.sweep.x.value(cell.ix),
            y: self.sweep.y.value(cell.iy),
            status,
            value,
            diverged_at,
            mean_abs_error: finished.map(|s| s.mean_abs_error),
            torque_total_variation: finished.map(|s| s.torque_total_variation),
        }
    }

    /// Runs one cell (the whole horizon, on the calling thread). An error only if the cell's
    /// scenario is invalid, which `Plan::new` has ruled out.
    pub fn evaluate(&self, cell: GridCell) -> Result<CellResult, SweepError> {
        let run = crate::sim::simulate_metrics(&self.scenario(cell), self.controller)
            .map_err(|e| invalid("grid", &first(e), ""))?;
        Ok(self.result_of(cell, &run))
    }
}

/// The controller of a sweep on a base scenario (see [`Plan::new`]).
fn controller_of(sweep: &Sweep, base: &Scenario) -> Result<ControllerId, SweepError> {
    let owner = |key: &str| {
        ControllerId::ALL.into_iter().find(|c| {
            key.strip_prefix(c.as_str())
                .is_some_and(|rest| rest.starts_with('.'))
        })
    };
    match (owner(sweep.x.key), owner(sweep.y.key)) {
        (Some(a), Some(b)) if a != b => Err(SweepError::new(
            "y",
            ErrorKind::Controller(format!(
                "'{}' and '{}' belong to two controllers ({a} and {b}): a cell runs one",
                sweep.x.key, sweep.y.key
            )),
        )),
        (Some(a), _) | (None, Some(a)) => Ok(a),
        (None, None) => match base.controllers[..] {
            [one] => Ok(one),
            _ => Err(SweepError::new(
                "controllers",
                ErrorKind::Controller(format!(
                    "neither '{}' nor '{}' is a controller's key, and the scenario runs {} \
                     controllers: set controllers to one ({})",
                    sweep.x.key,
                    sweep.y.key,
                    base.controllers.len(),
                    ControllerId::list_text("or")
                )),
            )),
        },
    }
}

fn invalid(field: &str, e: &ParamError, at: &str) -> SweepError {
    SweepError::new(
        field,
        ErrorKind::InvalidValue {
            key: e.key.clone(),
            message: format!("{}{at}", e.message),
        },
    )
}

/// The first of a validation's errors.
fn first(errs: Vec<ParamError>) -> ParamError {
    errs.into_iter()
        .next()
        .unwrap_or_else(|| ParamError::new("scenario", "invalid"))
}
