//! The pool's probe for the browser tests, until the sweep and tuning UI submits work: tasks a
//! test puts in `window.__smclab_pool_probe` (`[{id, fragment, controller}]`, taken and removed
//! by `platform::take_pool_probe`) go to a [`Pool`] made at the first of them, and the hook's
//! `pool` shows the pool's state and what came back. Harmless in a release build: nothing
//! exists until a page script asks, and it only computes runs of scenarios it is given.

use crate::platform::pool::{Done, Task};
use crate::platform::{self, Pool};
use serde::Serialize;
use smclab_core::ControllerId;

/// At most this many returned tasks are listed (the latest).
const MAX_DONE: usize = 64;

/// The hook's `pool`.
#[derive(Clone, Debug, Default, Serialize)]
pub struct PoolHook {
    /// Whether the probe made a pool (at its first task).
    pub started: bool,
    pub workers: usize,
    pub pending: usize,
    pub failure: Option<String>,
    /// Returned so far, in order: E_j of the run, or why none.
    pub done: Vec<DoneHook>,
}

#[derive(Clone, Debug, Serialize)]
pub struct DoneHook {
    pub id: u64,
    pub e: Option<[f64; 3]>,
    pub error: Option<String>,
}

#[derive(Default)]
pub struct Probe {
    pool: Option<Pool>,
    done: Vec<DoneHook>,
}

impl Probe {
    /// Submits what a page script asked for and collects what returned (each frame).
    pub fn frame(&mut self, ctx: &egui::Context) {
        let mut tasks = Vec::new();
        for (id, fragment, controller) in platform::take_pool_probe() {
            match ControllerId::ALL
                .into_iter()
                .find(|c| c.as_str() == controller)
            {
                Some(c) => tasks.push(Task {
                    id,
                    fragment,
                    controller: c.as_str(),
                    // A page script's fragment: its cost is not known here.
                    steps: usize::MAX,
                }),
                None => self.record(Done {
                    id,
                    outcome: Err(format!("no controller '{controller}'")),
                }),
            }
        }
        if !tasks.is_empty() {
            self.pool
                .get_or_insert_with(|| Pool::new(ctx))
                .submit(tasks);
        }
        let done = self.pool.as_mut().map(Pool::poll).unwrap_or_default();
        for d in done {
            self.record(d);
        }
    }

    fn record(&mut self, d: Done) {
        let (e, error) = match d.outcome {
            Ok(o) => (o.summary.map(|s| s.mean_abs_error), None),
            Err(e) => (None, Some(e)),
        };
        self.done.push(DoneHook { id: d.id, e, error });
        if self.done.len() > MAX_DONE {
            self.done.remove(0);
        }
    }

    pub fn hook(&self) -> PoolHook {
        PoolHook {
            started: self.pool.is_some(),
            workers: self.pool.as_ref().map_or(0, Pool::workers),
            pending: self.pool.as_ref().map_or(0, Pool::pending),
            failure: self.pool.as_ref().and_then(Pool::failure),
            done: self.done.clone(),
        }
    }
}
