//! What the pool of workers takes and gives, on both platforms: a [`Task`] is one run (the
//! scenario's fragment and a controller, `smclab_core::job`), a [`Done`] its outcome. The pool
//! itself is `pool_native.rs` (threads) or `pool_web.rs` (Web Workers, each with its own wasm
//! build of the core), with the same methods:
//!
//! - `Pool::new(ctx)`: nothing starts until the first task;
//! - `submit(tasks)`: queued in the given order, handed to workers as they are free;
//! - `poll() -> Vec<Done>`: what finished since the last call (the caller's frame);
//! - `cancel()`: the queue is dropped and the results of tasks already running are discarded;
//! - `pending()`: submitted, neither returned nor cancelled; `workers()`: how many run at once;
//! - `failure()`: why the pool cannot run (a worker of another version, one that failed to
//!   load), in words for the user; tasks submitted meanwhile are returned as errors.

/// One run for a worker.
#[derive(Clone, Debug, PartialEq)]
pub struct Task {
    /// The caller's number for it (returned with its outcome).
    pub id: u64,
    /// `share::encode` of the scenario (`smclab_core::job::request`).
    pub fragment: String,
    pub controller: &'static str,
}

/// A task's outcome, or why it has none.
#[derive(Clone, Debug, PartialEq)]
pub struct Done {
    pub id: u64,
    pub outcome: Result<smclab_core::job::Outcome, String>,
}

/// How many workers a machine with `cores` logical cores gets: one core stays with the page.
pub fn worker_count(cores: usize) -> usize {
    cores.saturating_sub(1).clamp(1, 8)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_core_stays_with_the_page_and_at_least_one_worker_runs() {
        assert_eq!(worker_count(0), 1);
        assert_eq!(worker_count(1), 1);
        assert_eq!(worker_count(2), 1);
        assert_eq!(worker_count(4), 3);
        assert_eq!(worker_count(64), 8);
    }
}
