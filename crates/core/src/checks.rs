//! The paper's claims checked against one run, per joint: the measured reaching time and how
//! much of the rest stays sliding (`theory::phase`), the convergence time, eq. 15's bound and
//! eq. 23's verdict (`perturbation`). One plain value for the CLI's `smclab theory` and the app.

use crate::metrics::SETTLE_TOL;
use crate::perturbation::{eq23_check, Eq23Check};
use crate::registry::{AnyController, ControllerId};
use crate::run::Run;
use crate::theory::{eq15, reaching_time, sliding_fraction, Eq15};
use crate::NJ;
use serde::Serialize;

/// The checks of one joint.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct JointChecks {
    /// e(0) (rad).
    pub e0: f64,
    /// First logged time with |s| ≤ tol (s), `None` if never.
    pub reaching_time: Option<f64>,
    /// Fraction of the samples from the reaching time on with |s| ≤ tol.
    pub sliding_fraction: Option<f64>,
    /// The time from which |e| < [`SETTLE_TOL`] to the end (s), `None` if not at the end.
    pub converged_at: Option<f64>,
    /// Eq. 15 for e(0) (FTSMC only).
    pub eq15: Option<Eq15>,
    pub eq23: Eq23Check,
}

/// The checks of one run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunChecks {
    pub controller: ControllerId,
    /// The sliding criterion's tolerance: sliding iff |s| ≤ tol.
    pub tol: f64,
    /// |e| below this counts as converged (rad).
    pub settle_tol: f64,
    pub joints: [JointChecks; NJ],
}

/// The checks of `run`, computed with `law` (the law of the scenario the run came from:
/// `scenario.controller(run.controller)`).
pub fn run_checks(law: &AnyController, run: &Run, tol: f64) -> RunChecks {
    let eq23 = eq23_check(law, run, tol);
    let joints = std::array::from_fn(|j| {
        let e0 = run.e.first().map_or(0.0, |e| e[j]);
        JointChecks {
            e0,
            reaching_time: reaching_time(run, j, tol),
            sliding_fraction: sliding_fraction(run, j, tol),
            converged_at: run.totals.settled_since[j],
            eq15: match law {
                AnyController::Ftsmc(f) => Some(eq15(&f.gains, j, e0)),
                _ => None,
            },
            eq23: eq23[j].clone(),
        }
    });
    RunChecks {
        controller: run.controller,
        tol,
        settle_tol: SETTLE_TOL,
        joints,
    }
}
