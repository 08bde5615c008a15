//! Gain maps and the auto-tuner in the app, without UI: the map's form (`form.rs`), a map being
//! computed by the pool of workers (`job.rs`), the tracking-vs-chattering trade-off of a map's
//! cells (`pareto.rs`), an auto-tune on the same pool (`tune.rs`), and [`Sweeps`], which owns
//! the pool, the map and the tune and advances them once per frame. One of the two computes at
//! a time: starting one cancels the other's runs (a stopped tune sends its missing runs again
//! when resumed).

pub mod form;
pub mod job;
pub mod pareto;
pub mod tune;
pub mod tune_form;

use crate::platform::Pool;
use job::{State, SweepJob};
use smclab_core::sweep::Sweep;
use smclab_core::Scenario;

/// The pool (started with the first map) and the map last asked for.
#[derive(Default)]
pub struct Sweeps {
    pool: Option<Pool>,
    pub job: Option<SweepJob>,
    pub tune: Option<tune::TuneJob>,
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
        pool.cancel();
        if let Some(t) = &mut self.tune {
            t.interrupted();
        }
        self.job = Some(job);
        Ok(())
    }

    /// Starts an auto-tune on `base` (the running scenario), stopping a map being computed.
    pub fn start_tune(
        &mut self,
        spec: &smclab_core::tune::TuneSpec,
        base: &Scenario,
        ctx: &egui::Context,
    ) -> Result<(), String> {
        let pool = self.pool.get_or_insert_with(|| Pool::new(ctx));
        if let Some(j) = &mut self.job {
            j.cancel(pool);
        }
        pool.cancel();
        self.tune = Some(tune::TuneJob::new(spec, base, pool)?);
        Ok(())
    }

    /// Resumes a stopped tune (stopping a map being computed).
    pub fn resume_tune(&mut self) {
        if let (Some(t), Some(pool)) = (&mut self.tune, &mut self.pool) {
            if let Some(j) = &mut self.job {
                if j.state == State::Running {
                    j.cancel(pool);
                    t.interrupted();
                }
            }
            t.resume();
        }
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

    /// Whether a tune is being computed.
    pub fn tuning(&self) -> bool {
        use tune::TuneState::{Running, Starting};
        self.tune
            .as_ref()
            .is_some_and(|t| matches!(t.state, Starting | Running))
    }

    /// Once per frame: what the workers finished goes into the map, and they get more cells.
    pub fn frame(&mut self, now: f64) {
        let Some(pool) = &mut self.pool else { return };
        let finished = pool.poll();
        // The ids of the one computing: the map's when it runs, else the tune's.
        match (&mut self.job, &mut self.tune) {
            (Some(job), _) if job.state == State::Running => job.pump(pool, finished, now),
            (_, Some(t)) => t.pump(pool, finished),
            _ => {}
        }
    }

    /// Starts the workers ahead of the first map or tune (the window is open: a Run is
    /// likely), so its first cells do not wait for the workers' start.
    pub fn warm(&mut self, ctx: &egui::Context) {
        self.pool.get_or_insert_with(|| Pool::new(ctx)).warm();
    }

    /// Whether the workers were started.
    pub fn started(&self) -> bool {
        self.pool.as_ref().is_some_and(Pool::started)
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
