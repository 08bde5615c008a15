//! What the pool of workers takes and gives, on both platforms: a [`Task`] is one run (the
//! scenario's fragment and a controller, `smclab_core::job`), a [`Done`] its outcome. The pool
//! itself is `pool_native.rs` (threads) or `pool_web/` (Web Workers, each with its own wasm
//! build of the core), with the same methods:
//!
//! - `Pool::new(ctx)`: nothing starts until the first task or `warm()`, which starts the
//!   workers ahead of it (`started()` tells whether they were);
//! - `submit(tasks)`: queued in the given order, handed to workers as they are free;
//! - `poll() -> Vec<Done>`: what finished since the last call (the caller's frame);
//! - `cancel()`: the queue is dropped and the results of tasks already running are discarded;
//! - `pending()`: submitted, neither returned nor cancelled; `workers()`: how many run at once;
//! - `failure()`: why the pool cannot run (a worker of another version, one that failed to
//!   load), in words for the user; tasks submitted meanwhile are returned as errors;
//! - `set_feeder(Some(f))`: what finishes goes to the [`Feeder`] instead of `poll`, and the
//!   tasks it returns are queued at once. In the browser that happens in the worker's answer,
//!   between frames, so a search whose next runs depend on the last ones (the auto-tune) does
//!   not wait for a frame per step (a frame drawn in software takes hundreds of milliseconds,
//!   docs/benchmarks.md); natively, in `poll`. A result that lands while the feeder is borrowed
//!   goes to `poll` as usual. `set_feeder(None)` before another caller's tasks.

use smclab_core::job::{self, BUILD, PROTOCOL};
use smclab_core::{ControllerId, Scenario};
use std::cell::RefCell;
use std::rc::Rc;

/// One run for a worker.
#[derive(Clone, Debug, PartialEq)]
pub struct Task {
    /// The caller's number for it (returned with its outcome).
    pub id: u64,
    /// `share::encode` of the scenario (`smclab_core::job::request`).
    pub fragment: String,
    pub controller: &'static str,
    /// Its integration steps (`Scenario::steps`), what it costs a worker: how many tasks a
    /// worker is handed at once ([`takes_another`]). `usize::MAX` when unknown.
    pub steps: usize,
}

impl Task {
    /// The run of `controller` on `scn`.
    pub fn new(id: u64, scn: &Scenario, controller: ControllerId) -> Task {
        let (fragment, controller) = job::request(scn, controller);
        Task {
            id,
            fragment,
            controller,
            steps: scn.steps(),
        }
    }
}

/// Steps of work a worker is handed ahead (what it runs and what waits in its own message
/// queue): ≈ 0.1 s of a worker in wasm (≈ 1 µs a step). Enough that the worker never waits
/// for the page's thread, which runs answers only between its own work of each frame (30–100
/// ms in software rendering, docs/benchmarks.md); little enough that after a cancel a worker
/// spends at most about that on tasks whose results are dropped.
pub const AHEAD_STEPS: usize = 100_000;

/// The most tasks a worker is handed ahead, however short (messages, not work, then dominate).
pub const AHEAD_TASKS: usize = 32;

/// Whether a worker holding `held` tasks of `held_steps` steps in all is handed another of
/// `steps`: always up to two (the next one starts the moment the last one ends), then while
/// the work handed stays within [`AHEAD_STEPS`] and [`AHEAD_TASKS`].
pub fn takes_another(held: usize, held_steps: usize, steps: usize) -> bool {
    held < 2 || (held < AHEAD_TASKS && held_steps.saturating_add(steps) <= AHEAD_STEPS)
}

/// A task's outcome, or why it has none.
#[derive(Clone, Debug, PartialEq)]
pub struct Done {
    pub id: u64,
    pub outcome: Result<smclab_core::job::Outcome, String>,
}

/// Makes the next tasks from finished ones (`set_feeder`).
pub trait Feeder {
    /// Takes what finished (`failure`: the pool's, if it failed) and returns the tasks to queue.
    fn feed(&mut self, finished: Vec<Done>, failure: Option<&str>) -> Vec<Task>;
}

/// A feeder as the pool holds it (the caller keeps it too, to read its state).
pub type SharedFeeder = Rc<RefCell<dyn Feeder>>;

/// How many workers a machine with `cores` logical cores gets: one core stays with the page.
pub fn worker_count(cores: usize) -> usize {
    cores.saturating_sub(1).clamp(1, 8)
}

/// What the page makes of a worker's hello (`crates/worker`: its `job::PROTOCOL` and
/// `job::BUILD`, `None` for a field it did not send): a worker of this very build is taken;
/// any other is refused with a sentence for the user (a cached old worker beside a new page).
pub fn hello_verdict(protocol: Option<f64>, build: Option<&str>) -> Result<(), String> {
    let which = match (protocol, build) {
        (Some(p), Some(b)) if p == f64::from(PROTOCOL) && b == BUILD => return Ok(()),
        (Some(p), _) if p != f64::from(PROTOCOL) => {
            format!("it speaks protocol {p}, this page {PROTOCOL}")
        }
        (Some(_), Some(b)) => format!("build {}, this page {BUILD}", clip(b)),
        _ => "it does not say which".to_string(),
    };
    Err(format!(
        "The sweep worker is from another build of SMC Lab ({which}); reload the page."
    ))
}

/// The sentence for a worker that did not start (its script or its wasm did not load).
pub fn load_failure(detail: &str) -> String {
    format!(
        "The sweep worker did not start ({}); reload the page.",
        clip(detail)
    )
}

/// A worker's text in a message: at most 120 characters, control characters dropped.
fn clip(s: &str) -> String {
    let t: String = s.chars().filter(|c| !c.is_control()).take(120).collect();
    if t.chars().count() < s.chars().count() {
        format!("{t}…")
    } else {
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_worker_of_this_build_is_taken_any_other_is_refused_in_words() {
        assert_eq!(
            hello_verdict(Some(f64::from(PROTOCOL)), Some(BUILD)),
            Ok(())
        );
        let old = hello_verdict(Some(f64::from(PROTOCOL)), Some("0123456789abcdef")).unwrap_err();
        assert!(old.contains("another build of SMC Lab"), "{old}");
        assert!(
            old.contains("0123456789abcdef") && old.contains(BUILD),
            "{old}"
        );
        assert!(old.ends_with("reload the page."), "{old}");
        let proto = hello_verdict(Some(f64::from(PROTOCOL) + 1.0), Some(BUILD)).unwrap_err();
        assert!(
            proto.contains(&format!("protocol {}", PROTOCOL + 1)),
            "{proto}"
        );
        let mute = hello_verdict(None, None).unwrap_err();
        assert!(mute.contains("does not say"), "{mute}");
        let long = hello_verdict(Some(f64::from(PROTOCOL)), Some(&"x\n".repeat(200))).unwrap_err();
        assert!(long.len() < 300 && !long.contains('\n'), "{long}");
    }

    #[test]
    fn a_worker_that_did_not_start_says_why() {
        let m = load_failure("NetworkError: 404");
        assert!(m.contains("did not start (NetworkError: 404)"), "{m}");
    }

    #[test]
    fn a_worker_is_handed_about_a_tenth_of_a_second_of_work_and_never_fewer_than_two_tasks() {
        // The 10 s cells at h = 1 ms: ten of them.
        let cell = 10_000;
        let held = (0..)
            .take_while(|&n| takes_another(n, n * cell, cell))
            .count();
        assert_eq!(held, 10);
        // Long runs (a robust tune's 100 s evaluations, a link's 10⁶ steps): two, as before.
        for long in [100_000, 1_000_000, usize::MAX] {
            assert!(takes_another(0, 0, long) && takes_another(1, long, long));
            assert!(!takes_another(2, long.saturating_mul(2), long));
        }
        // Short ones stop at the task limit, not at the steps.
        let short = 10;
        let held = (0..)
            .take_while(|&n| takes_another(n, n * short, short))
            .count();
        assert_eq!(held, AHEAD_TASKS);
        let t = Task::new(7, &Scenario::paper(), ControllerId::Ftsmc);
        assert_eq!((t.id, t.controller, t.steps), (7, "ftsmc", 30_000));
    }

    #[test]
    fn one_core_stays_with_the_page_and_at_least_one_worker_runs() {
        assert_eq!(worker_count(0), 1);
        assert_eq!(worker_count(1), 1);
        assert_eq!(worker_count(2), 1);
        assert_eq!(worker_count(4), 3);
        assert_eq!(worker_count(64), 8);
    }
}
