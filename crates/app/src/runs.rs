//! The cache of runs: one per controller, recomputed only when what it depends on changes, in
//! slices of a few milliseconds per frame so the tab never freezes. The last complete run of a
//! controller stays on screen until its replacement is ready.

use crate::platform::now_ms;
use smclab_core::metrics::{self, Summary};
use smclab_core::{ControllerId, Run, Scenario, Simulator, NJ};
use std::sync::Arc;

/// Steps simulated between two looks at the clock.
const CHUNK: usize = 400;

/// What the UI shows of one controller.
pub struct Slot {
    pub id: ControllerId,
    /// The last complete run (finished or diverged) and its metrics.
    pub run: Option<Arc<Run>>,
    pub summary: Option<Summary>,
    /// Table 2's E_j over [0, 10 s] and [0, 30 s] (when the run reaches that far).
    pub e10: Option<[f64; NJ]>,
    pub e30: Option<[f64; NJ]>,
    /// The run being computed, if any.
    pub job: Option<Simulator>,
    /// Milliseconds of computation spent on the current job so far, and of the last job.
    pub job_ms: f64,
    pub last_ms: Option<f64>,
    /// Frames the last job was spread over.
    pub last_frames: u32,
    job_frames: u32,
    /// Bumped whenever `run` is replaced (plot caches key on it).
    pub version: u64,
}

impl Slot {
    fn new(id: ControllerId) -> Slot {
        Slot {
            id,
            run: None,
            summary: None,
            e10: None,
            e30: None,
            job: None,
            job_ms: 0.0,
            last_ms: None,
            last_frames: 0,
            job_frames: 0,
            version: 0,
        }
    }

    /// Fraction of the current job done (1 when idle).
    pub fn progress(&self) -> f64 {
        self.job.as_ref().map_or(1.0, |j| j.run().progress())
    }

    fn finish(&mut self, run: Run) {
        self.summary = Summary::of(&run);
        let e = |t: f64| {
            (run.t_last() + 0.5 * run.dt >= t)
                .then(|| metrics::error_stats(&run, 0.0, t).map(|s| s.mean_abs))
                .flatten()
        };
        self.e10 = e(10.0);
        self.e30 = e(30.0);
        self.run = Some(Arc::new(run));
        self.version += 1;
        self.last_ms = Some(self.job_ms);
        self.last_frames = self.job_frames;
    }
}

/// The runs of every controller for the last valid scenario.
pub struct Runs {
    pub slots: [Slot; ControllerId::ALL.len()],
    /// The scenario the runs belong to (always valid).
    pub scenario: Scenario,
    /// Milliseconds spent simulating in the last frame.
    pub last_frame_ms: f64,
}

impl Runs {
    /// Starts every enabled controller of a valid scenario.
    pub fn new(scn: Scenario) -> Runs {
        let mut r = Runs {
            slots: ControllerId::ALL.map(Slot::new),
            scenario: scn,
            last_frame_ms: 0.0,
        };
        for id in r.scenario.controllers.clone() {
            r.start(id);
        }
        r
    }

    fn start(&mut self, id: ControllerId) {
        let slot = &mut self.slots[id.index()];
        slot.job = Simulator::new(&self.scenario, id).ok();
        slot.job_ms = 0.0;
        slot.job_frames = 0;
    }

    pub fn slot(&self, id: ControllerId) -> &Slot {
        &self.slots[id.index()]
    }

    /// Switches to a new valid scenario, restarting only the controllers it affects.
    /// Returns the controllers restarted.
    pub fn set_scenario(&mut self, new: &Scenario) -> Vec<ControllerId> {
        let old = std::mem::replace(&mut self.scenario, new.clone());
        let mut restarted = Vec::new();
        for id in ControllerId::ALL {
            let enabled = new.controllers.contains(&id);
            let slot = &self.slots[id.index()];
            let never_ran = slot.run.is_none() && slot.job.is_none();
            if !enabled {
                self.slots[id.index()].job = None;
            } else if never_ran || affects(&old, new, id) {
                self.start(id);
                restarted.push(id);
            }
        }
        restarted
    }

    /// Whether any run is being computed.
    pub fn busy(&self) -> bool {
        self.slots.iter().any(|s| s.job.is_some())
    }

    /// Overall progress of the pending jobs (0..1) and which controllers are pending.
    pub fn progress(&self) -> Option<(f64, Vec<ControllerId>)> {
        let pending: Vec<&Slot> = self.slots.iter().filter(|s| s.job.is_some()).collect();
        if pending.is_empty() {
            return None;
        }
        let p = pending.iter().map(|s| s.progress()).sum::<f64>() / pending.len() as f64;
        Some((p, pending.iter().map(|s| s.id).collect()))
    }

    /// Computes for about `budget_ms`, one job at a time in display order (so the first
    /// controller's result appears as early as possible). Returns true while work remains.
    pub fn work(&mut self, budget_ms: f64) -> bool {
        let t0 = now_ms();
        let order = self.scenario.controllers.clone();
        for id in order {
            let slot = &mut self.slots[id.index()];
            let Some(job) = slot.job.as_mut() else {
                continue;
            };
            slot.job_frames += 1;
            loop {
                let s = now_ms();
                let done = job.advance(CHUNK);
                let e = now_ms();
                slot.job_ms += e - s;
                if done {
                    let finished = slot.job.take().map(Simulator::into_run);
                    if let Some(run) = finished {
                        slot.finish(run);
                    }
                    break;
                }
                if e - t0 >= budget_ms {
                    self.last_frame_ms = e - t0;
                    return true;
                }
            }
        }
        self.last_frame_ms = now_ms() - t0;
        self.busy()
    }
}

/// Whether changing the scenario from `old` to `new` changes controller `id`'s run: the gains
/// of the other controllers and the list of enabled controllers do not; anything else does.
pub fn affects(old: &Scenario, new: &Scenario, id: ControllerId) -> bool {
    let mut a = old.clone();
    a.controllers = new.controllers.clone();
    a.preset = new.preset.clone();
    for other in ControllerId::ALL.into_iter().filter(|&c| c != id) {
        a = crate::controllers::with_gains_of(a, new, other);
    }
    a != *new
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gains_affect_only_their_controller() {
        let old = Scenario::paper();
        let mut new = old.clone();
        new.ftsmc.alpha = [0.7; 3];
        assert!(affects(&old, &new, ControllerId::Ftsmc));
        assert!(!affects(&old, &new, ControllerId::Smc));
        assert!(!affects(&old, &new, ControllerId::Nftsmc));
        let mut plant = old.clone();
        plant.friction.viscous[1] = 1.0;
        assert!(ControllerId::ALL.iter().all(|&c| affects(&old, &plant, c)));
    }

    #[test]
    fn runs_complete_in_slices_and_restart_selectively() {
        let mut scn = Scenario::paper();
        scn.t_end = 1.0;
        let mut runs = Runs::new(scn.clone());
        let mut frames = 0;
        while runs.work(2.0) {
            frames += 1;
            assert!(frames < 10_000);
        }
        for &id in &scn.controllers {
            let s = runs.slot(id);
            assert_eq!(s.run.as_ref().map(|r| r.len()), Some(1001));
            assert!(s.summary.is_some());
            assert_eq!(s.e10, None);
        }
        let v_smc = runs.slot(ControllerId::Smc).version;
        scn.ftsmc.sigma1 = [30.0; 3];
        assert_eq!(runs.set_scenario(&scn), vec![ControllerId::Ftsmc]);
        // The old FTSMC run stays visible while the new one is computed.
        assert!(runs.slot(ControllerId::Ftsmc).run.is_some());
        while runs.work(5.0) {}
        assert_eq!(runs.slot(ControllerId::Smc).version, v_smc);
        assert_eq!(runs.slot(ControllerId::Ftsmc).version, 2);
    }
}
