//! Gain maps and the auto-tuner in the app, without UI: the map's form (`form.rs`), a map being
//! computed by the pool of workers (`job.rs`), the tracking-vs-chattering trade-off of a map's
//! cells (`pareto.rs`), an auto-tune on the same pool (`tune/`), and [`Sweeps`], which owns
//! the pool, the map and the tune and advances them once per frame. One of the two computes at
//! a time: starting one cancels the other's runs (a stopped tune sends its missing runs again
//! when resumed). A tune is also the pool's feeder while it may compute, so its steps do not
//! wait for frames (`platform/pool.rs`); a map takes the feeder away.

pub mod form;
pub mod job;
pub mod pareto;
pub mod tune;
pub mod tune_form;

use crate::platform::pool::SharedFeeder;
use crate::platform::Pool;
use job::{State, SweepJob};
use smclab_core::sweep::Sweep;
use smclab_core::Scenario;
use std::cell::{Ref, RefCell};
use std::rc::Rc;
use tune::TuneJob;

/// The pool (started with the first map) and the map last asked for.
#[derive(Default)]
pub struct Sweeps {
    pool: Option<Pool>,
    pub job: Option<SweepJob>,
    /// Shared with the pool while it is the pool's feeder.
    tune: Option<Rc<RefCell<TuneJob>>>,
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
        pool.set_feeder(None);
        pool.cancel();
        if let Some(mut t) = self.tune.as_ref().and_then(|t| t.try_borrow_mut().ok()) {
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
        let t = Rc::new(RefCell::new(TuneJob::new(spec, base, pool)?));
        pool.set_feeder(Some(Rc::clone(&t) as SharedFeeder));
        self.tune = Some(t);
        Ok(())
    }

    /// Resumes a stopped tune (stopping a map being computed).
    pub fn resume_tune(&mut self) {
        let (Some(rc), Some(pool)) = (&self.tune, &mut self.pool) else {
            return;
        };
        let Ok(mut t) = rc.try_borrow_mut() else {
            return;
        };
        if let Some(j) = &mut self.job {
            if j.state == State::Running {
                j.cancel(pool);
                t.interrupted();
            }
        }
        t.resume();
        pool.set_feeder(Some(Rc::clone(rc) as SharedFeeder));
    }

    /// Stops the tune from asking for more runs (a batch already out still lands).
    pub fn stop_tune(&mut self) {
        if let Some(mut t) = self.tune.as_ref().and_then(|t| t.try_borrow_mut().ok()) {
            t.stop();
        }
    }

    /// The last tune asked for.
    pub fn tune(&self) -> Option<Ref<'_, TuneJob>> {
        self.tune.as_ref().and_then(|t| t.try_borrow().ok())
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
        self.tune()
            .is_some_and(|t| matches!(t.state, Starting | Running))
    }

    /// Once per frame: what the workers finished goes into the map, and they get more cells.
    pub fn frame(&mut self, now: f64) {
        let Some(pool) = &mut self.pool else { return };
        let finished = pool.poll();
        // The ids of the one computing: the map's when it runs, else the tune's.
        match (&mut self.job, &self.tune) {
            (Some(job), _) if job.state == State::Running => job.pump(pool, finished, now),
            (_, Some(t)) => {
                if let Ok(mut t) = t.try_borrow_mut() {
                    t.pump(pool, finished);
                }
            }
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

#[cfg(test)]
mod tests {
    use super::*;
    use smclab_core::objective::Metric;
    use smclab_core::sweep::{Axis, Scale};
    use smclab_core::tune::{Aggregate, Cost, Free, TuneSpec};
    use tune::tests::{base, reference};
    use tune::TuneState;

    fn spec() -> TuneSpec {
        TuneSpec {
            free: vec![Free::parse("free", "ftsmc.sigma1", "10:100").unwrap()],
            cost: Cost::parse("cost", "e=1").unwrap(),
            seed: 3,
            budget: 10,
            robust: None,
            aggregate: Aggregate::Mean,
        }
    }

    fn frames_until(sweeps: &mut Sweeps, done: impl Fn(&Sweeps) -> bool) {
        for _ in 0..20_000 {
            sweeps.frame(0.0);
            if done(sweeps) {
                return;
            }
            std::thread::sleep(std::time::Duration::from_millis(1));
        }
        panic!("not done");
    }

    /// A map started mid-tune takes the pool's feeder away (its cells reach the map, not the
    /// tune), and the resumed tune ends where an uninterrupted one does.
    #[test]
    fn a_map_started_mid_tune_gets_its_cells_and_the_tune_resumes_to_the_same_end() {
        let ctx = egui::Context::default();
        let (costs, _) = reference(&spec());
        let mut sweeps = Sweeps::default();
        sweeps.start_tune(&spec(), &base(), &ctx).unwrap();
        frames_until(&mut sweeps, |s| {
            s.tune().is_some_and(|t| !t.history.is_empty())
        });
        let a = |k| Axis::new("x", k, 10.0, 100.0, 3, Scale::Log).unwrap();
        let map = Sweep::new(
            a("ftsmc.sigma1"),
            a("ftsmc.sigma2"),
            Metric::parse("e").unwrap(),
        )
        .unwrap();
        sweeps.start(&map, &base(), &ctx, 0.0).unwrap();
        assert!(!sweeps.tuning(), "the tune waits while the map computes");
        frames_until(&mut sweeps, |s| !s.running());
        let job = sweeps.job.as_ref().unwrap();
        assert_eq!(job.state, State::Done);
        assert_eq!(job.progress(), (9, 9));
        assert_eq!(sweeps.tune().unwrap().state, TuneState::Stopped);
        sweeps.resume_tune();
        frames_until(&mut sweeps, |s| !s.tuning());
        let t = sweeps.tune().unwrap();
        assert_eq!(t.state, TuneState::Done, "{:?}", t.error);
        let got: Vec<f64> = t.evaluations.iter().map(|e| e.cost).collect();
        assert_eq!(got, costs);
    }
}
