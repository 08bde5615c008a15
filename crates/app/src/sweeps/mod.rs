//! Gain maps in the app, without UI: the form (`form.rs`), a map being computed by the pool of
//! workers (`job.rs`), the tracking-vs-chattering trade-off of a map's cells (`pareto.rs`), and
//! [`Sweeps`], which owns the pool and the map and advances it once per frame.

pub mod form;
pub mod job;
pub mod pareto;

use crate::platform::Pool;
use job::{State, SweepJob};
use smclab_core::sweep::Sweep;
use smclab_core::Scenario;

/// The pool (started with the first map) and the map last asked for.
#[derive(Default)]
pub struct Sweeps {
    pool: Option<Pool>,
    pub job: Option<SweepJob>,
    /// The first task id of the next map (ids never repeat, so a late result of an old map
    /// is never taken for a new one's).
    next_id: u64,
}

impl Sweeps {
    /// Starts a map of `sweep` on `base` (the running scenario), dropping the one before.
    /// An error names what is wrong with the sweep on that scenario.
    pub fn start(
        &mut self,
        sweep: &Sweep,
        base: &Scenario,
        ctx: &egui::Context,
        now: f64,
    ) -> Result<(), String> {
        let job = SweepJob::new(sweep, base, self.next_id, now).map_err(|e| e.to_string())?;
        self.next_id += sweep.cells() as u64;
        let pool = self.pool.get_or_insert_with(|| Pool::new(ctx));
        if let Some(old) = &mut self.job {
            old.cancel(pool);
        }
        self.job = Some(job);
        Ok(())
    }

    /// Stops the map (its computed cells stay on screen).
    pub fn cancel(&mut self) {
        if let (Some(job), Some(pool)) = (&mut self.job, &mut self.pool) {
            job.cancel(pool);
        }
    }

    /// Whether a map is being computed.
    pub fn running(&self) -> bool {
        self.job.as_ref().is_some_and(|j| j.state == State::Running)
    }

    /// Once per frame: what the workers finished goes into the map, and they get more cells.
    pub fn frame(&mut self, now: f64) {
        let (Some(job), Some(pool)) = (&mut self.job, &mut self.pool) else {
            return;
        };
        let finished = pool.poll();
        if job.state == State::Running || !finished.is_empty() {
            job.pump(pool, finished, now);
        }
    }

    /// How many workers compute (0 before the first map).
    pub fn workers(&self) -> usize {
        self.pool.as_ref().map_or(0, Pool::workers)
    }

    /// Why the pool cannot compute, if it cannot.
    pub fn failure(&self) -> Option<String> {
        self.pool.as_ref().and_then(Pool::failure)
    }
}
