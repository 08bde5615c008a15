//! A gain map being computed: the core's `Plan` (every cell's scenario checked up front), its
//! cells handed to the pool coarse to fine, [`LOOKAHEAD`] ahead of the results (so the map
//! fills in progressively, the workers never wait for a frame, and a cancel drops little),
//! their results as they come back. No UI.

use crate::platform::pool::{Done, Task};
use crate::platform::Pool;
use smclab_core::params::fmt_num;
use smclab_core::sweep::{CellResult, GridCell, Plan, Sweep, SweepError};
use smclab_core::Scenario;
use std::collections::HashMap;

/// Cells handed to the pool ahead of the ones done (their fragments are a few hundred bytes
/// each; a cancel drops them at once).
pub const LOOKAHEAD: usize = 256;

/// Cells encoded before they are handed to the pool, while a frame tops the look-ahead up.
const SUBMIT_EVERY: usize = 16;

/// Where a map stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Running,
    Done,
    Cancelled,
    /// The pool could not run it (`SweepJob::error` says why).
    Failed,
}

pub struct SweepJob {
    pub plan: Plan,
    /// The scenario it maps (all its controllers): a cell is it with the two keys set.
    pub base: Scenario,
    cells: Vec<Option<CellResult>>,
    /// The next cell of `plan.order()` to hand out.
    next: usize,
    done: usize,
    /// Task id → index in `plan.order()`.
    in_flight: HashMap<u64, usize>,
    /// Ids are `id_base + order index`, unique across jobs.
    id_base: u64,
    /// The first `coarse` cells of the order are the first map of about 8 × 8.
    coarse: usize,
    coarse_done: usize,
    pub state: State,
    pub error: Option<String>,
    /// Frame times (ms): started, the coarse map complete, every cell complete.
    pub started_ms: f64,
    pub coarse_ms: Option<f64>,
    pub finished_ms: Option<f64>,
    /// Grows with every result (caches key on it).
    pub version: u64,
}

impl SweepJob {
    /// Checks the sweep on `base` (every cell's scenario; errors name the field and the cell).
    pub fn new(sweep: &Sweep, base: &Scenario, id_base: u64, now: f64) -> Result<Self, SweepError> {
        let plan = Plan::new(sweep, base)?;
        let coarse = coarse_len(sweep.x.n, sweep.y.n);
        Ok(SweepJob {
            cells: vec![None; sweep.cells()],
            plan,
            base: base.clone(),
            next: 0,
            done: 0,
            in_flight: HashMap::new(),
            id_base,
            coarse,
            coarse_done: 0,
            state: State::Running,
            error: None,
            started_ms: now,
            coarse_ms: None,
            finished_ms: None,
            version: 0,
        })
    }

    /// The sweep.
    pub fn sweep(&self) -> &Sweep {
        &self.plan.sweep
    }

    /// Takes what the pool finished, then hands it more cells (about two per worker waiting).
    pub fn pump(&mut self, pool: &mut Pool, finished: Vec<Done>, now: f64) {
        for d in finished {
            self.receive(d, now);
        }
        if self.state != State::Running {
            return;
        }
        if let Some(f) = pool.failure() {
            self.fail(pool, f);
            return;
        }
        // Far enough ahead that the workers never wait for a frame: the pool hands a free
        // worker its next task from its own queue at once, but this tops the queue up only
        // once a frame (a few frames a second in a background tab or a software renderer).
        let want = (2 * pool.workers() + 2).max(LOOKAHEAD);
        let mut tasks = Vec::new();
        while self.in_flight.len() < want && self.next < self.plan.order().len() {
            let i = self.next;
            self.next += 1;
            let id = self.id_base + i as u64;
            self.in_flight.insert(id, i);
            tasks.push(Task::new(
                id,
                &self.plan.scenario(self.plan.order()[i]),
                self.plan.controller,
            ));
            // The first ones go out before the rest are encoded: the workers start on them
            // while the page encodes the look-ahead (≈ 20 ms for 256 cells in the browser).
            if tasks.len() == SUBMIT_EVERY {
                pool.submit(std::mem::take(&mut tasks));
            }
        }
        if !tasks.is_empty() {
            pool.submit(tasks);
        }
        if self.done == self.cells.len() {
            self.state = State::Done;
            self.finished_ms = Some(now);
        }
    }

    fn receive(&mut self, d: Done, now: f64) {
        let Some(i) = self.in_flight.remove(&d.id) else {
            return;
        };
        let cell = self.plan.order()[i];
        match d.outcome {
            Ok(o) => {
                let r = self.plan.result_from(cell, &o);
                let k = self.index(cell);
                if self.cells[k].replace(r).is_none() {
                    self.done += 1;
                    self.version += 1;
                    if i < self.coarse {
                        self.coarse_done += 1;
                        if self.coarse_done == self.coarse {
                            self.coarse_ms = Some(now);
                        }
                    }
                }
            }
            Err(e) => {
                self.state = State::Failed;
                self.error = Some(e);
            }
        }
    }

    fn fail(&mut self, pool: &mut Pool, why: String) {
        pool.cancel();
        self.in_flight.clear();
        self.state = State::Failed;
        self.error = Some(why);
    }

    /// Stops: the pool drops the rest; the cells computed so far stay.
    pub fn cancel(&mut self, pool: &mut Pool) {
        if self.state == State::Running {
            pool.cancel();
            self.in_flight.clear();
            self.state = State::Cancelled;
        }
    }

    /// Cells computed, of all.
    pub fn progress(&self) -> (usize, usize) {
        (self.done, self.cells.len())
    }

    fn index(&self, c: GridCell) -> usize {
        c.iy * self.plan.sweep.x.n + c.ix
    }

    /// A computed cell.
    pub fn cell(&self, ix: usize, iy: usize) -> Option<&CellResult> {
        let nx = self.plan.sweep.x.n;
        (ix < nx && iy < self.plan.sweep.y.n)
            .then(|| self.cells[iy * nx + ix].as_ref())
            .flatten()
    }

    /// What the map shows at a cell: its own result, else (while the map fills in) the
    /// nearest coarser computed cell it belongs to, flagged `false`.
    pub fn shown(&self, ix: usize, iy: usize) -> Option<(&CellResult, bool)> {
        if let Some(c) = self.cell(ix, iy) {
            return Some((c, true));
        }
        let mut s = 2;
        while s < 2 * self.plan.sweep.x.n.max(self.plan.sweep.y.n) {
            if let Some(c) = self.cell(ix / s * s, iy / s * s) {
                return Some((c, false));
            }
            s *= 2;
        }
        None
    }

    /// Every computed cell.
    pub fn results(&self) -> impl Iterator<Item = &CellResult> {
        self.cells.iter().flatten()
    }

    /// The scenario a cell ran, with every controller of the base: what a click loads. The
    /// two keys are set from the same text as the cell's (`fmt_num`), so its run is the cell's.
    pub fn cell_scenario(&self, ix: usize, iy: usize) -> Scenario {
        let s = &self.plan.sweep;
        let mut scn = self.base.clone();
        // The plan set and validated these values for every cell: they cannot fail.
        let _ = scn.set(s.x.key, &fmt_num(s.x.value(ix)));
        let _ = scn.set(s.y.key, &fmt_num(s.y.value(iy)));
        scn
    }
}

/// How many cells of the coarse-to-fine order make the first map of about 8 × 8: the cells
/// whose indices are both multiples of the stride s with ⌈max(nx, ny)/s⌉ ≥ 8.
pub fn coarse_len(nx: usize, ny: usize) -> usize {
    let n = nx.max(ny);
    let mut s = 1;
    while n.div_ceil(s * 2) >= 8 {
        s *= 2;
    }
    nx.div_ceil(s) * ny.div_ceil(s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use smclab_core::job;
    use smclab_core::objective::Metric;
    use smclab_core::sweep::{Axis, CellStatus, Scale};

    fn base() -> Scenario {
        let mut s = Scenario::paper();
        s.set("t_end", "0.3").unwrap();
        s
    }

    fn sweep(n: usize) -> Sweep {
        let a = |k| Axis::new("x", k, 10.0, 100.0, n, Scale::Log).unwrap();
        Sweep::new(
            a("ftsmc.sigma1"),
            a("ftsmc.sigma2"),
            Metric::parse("e").unwrap(),
        )
        .unwrap()
    }

    fn run_to_end(job: &mut SweepJob, pool: &mut Pool) {
        for _ in 0..20_000 {
            let got = pool.poll();
            job.pump(pool, got, 0.0);
            if job.state != State::Running {
                return;
            }
            std::thread::sleep(std::time::Duration::from_millis(1));
        }
        panic!("the sweep did not finish");
    }

    #[test]
    fn the_first_map_is_about_8_by_8() {
        assert_eq!(coarse_len(32, 32), 64);
        assert_eq!(coarse_len(64, 64), 64);
        assert_eq!(coarse_len(16, 16), 64);
        assert_eq!(coarse_len(8, 8), 64);
        assert_eq!(coarse_len(4, 4), 16);
        assert_eq!(coarse_len(33, 5), 9 * 2);
        // They are the first cells of the order.
        let order = smclab_core::sweep::coarse_to_fine(32, 32);
        assert!(order[..64].iter().all(|c| c.ix % 4 == 0 && c.iy % 4 == 0));
    }

    #[test]
    fn a_frame_hands_the_pool_the_whole_look_ahead_and_no_more() {
        let mut pool = Pool::new(&egui::Context::default());
        let mut job = SweepJob::new(&sweep(32), &base(), 0, 0.0).unwrap();
        job.pump(&mut pool, Vec::new(), 0.0);
        assert_eq!(
            (job.in_flight.len(), pool.pending()),
            (LOOKAHEAD, LOOKAHEAD)
        );
        // In the order, coarse first.
        assert_eq!(job.next, LOOKAHEAD);
        job.pump(&mut pool, Vec::new(), 0.0);
        assert_eq!(pool.pending(), LOOKAHEAD);
        job.cancel(&mut pool);
        assert_eq!(pool.pending(), 0);
    }

    #[test]
    fn every_cell_is_the_plans_own_cell_and_a_click_loads_its_run() {
        let mut pool = Pool::new(&egui::Context::default());
        let mut job = SweepJob::new(&sweep(4), &base(), 1000, 0.0).unwrap();
        run_to_end(&mut job, &mut pool);
        assert_eq!(job.state, State::Done);
        assert_eq!(job.progress(), (16, 16));
        assert!(job.coarse_ms.is_some());
        for &c in job.plan.order() {
            assert_eq!(job.cell(c.ix, c.iy), Some(&job.plan.evaluate(c).unwrap()));
        }
        // The loaded scenario's FTSMC run gives the cell's E (all controllers kept).
        let scn = job.cell_scenario(2, 1);
        assert_eq!(scn.controllers, base().controllers);
        let run = smclab_core::simulate(&scn, smclab_core::ControllerId::Ftsmc).unwrap();
        let s = smclab_core::Summary::of(&run).unwrap();
        let cell = job.cell(2, 1).unwrap();
        assert_eq!(cell.status, CellStatus::Ok);
        assert_eq!(Some(s.mean_abs_error), cell.mean_abs_error);
    }

    #[test]
    fn a_filling_map_shows_the_coarser_cell_and_a_cancel_keeps_what_is_done() {
        let mut pool = Pool::new(&egui::Context::default());
        let mut job = SweepJob::new(&sweep(8), &base(), 0, 0.0).unwrap();
        // Only the first cell, (0, 0), by hand: every cell shows it, as not its own.
        let c0 = job.plan.order()[0];
        let o = job::run(
            &job::request(&job.plan.scenario(c0), job.plan.controller).0,
            "ftsmc",
        );
        job.in_flight.insert(0, 0);
        job.receive(Done { id: 0, outcome: o }, 0.0);
        assert_eq!(job.shown(0, 0).map(|(_, own)| own), Some(true));
        assert_eq!(
            job.shown(7, 5).map(|(c, own)| (c.ix, c.iy, own)),
            Some((0, 0, false))
        );
        job.pump(&mut pool, Vec::new(), 0.0);
        job.cancel(&mut pool);
        assert_eq!(job.state, State::Cancelled);
        assert_eq!(pool.pending(), 0);
        assert_eq!(job.progress().0, 1);
    }
}
