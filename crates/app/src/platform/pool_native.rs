//! The pool natively: `worker_count` threads over one queue (what the CLI does with its
//! threads, here feeding the frame loop). See `pool.rs` for the contract.

use super::pool::{worker_count, Done, SharedFeeder, Task};
use std::collections::VecDeque;
use std::sync::{Arc, Condvar, Mutex};

#[derive(Default)]
struct Shared {
    queue: VecDeque<(u64, Task)>,
    done: Vec<(u64, Done)>,
    /// Tasks of an older epoch are cancelled: not started, their results dropped.
    epoch: u64,
    closed: bool,
}

pub struct Pool {
    ctx: egui::Context,
    shared: Arc<(Mutex<Shared>, Condvar)>,
    threads: Vec<std::thread::JoinHandle<()>>,
    pending: usize,
    epoch: u64,
    feeder: Option<SharedFeeder>,
}

impl Pool {
    pub fn new(ctx: &egui::Context) -> Pool {
        Pool {
            ctx: ctx.clone(),
            shared: Arc::default(),
            threads: Vec::new(),
            pending: 0,
            epoch: 0,
            feeder: None,
        }
    }

    pub fn workers(&self) -> usize {
        worker_count(std::thread::available_parallelism().map_or(1, |n| n.get()))
    }

    pub fn submit(&mut self, tasks: Vec<Task>) {
        self.warm();
        self.pending += tasks.len();
        let (lock, cv) = &*self.shared;
        if let Ok(mut s) = lock.lock() {
            s.queue.extend(tasks.into_iter().map(|t| (self.epoch, t)));
        }
        cv.notify_all();
    }

    /// Starts the threads now, before any task (idempotent).
    pub fn warm(&mut self) {
        if !self.threads.is_empty() {
            return;
        }
        for _ in 0..self.workers() {
            let shared = Arc::clone(&self.shared);
            let ctx = self.ctx.clone();
            self.threads
                .push(std::thread::spawn(move || work(&shared, &ctx)));
        }
    }

    /// Whether the threads were started (by a task or by `warm`).
    pub fn started(&self) -> bool {
        !self.threads.is_empty()
    }

    pub fn poll(&mut self) -> Vec<Done> {
        let (lock, _) = &*self.shared;
        let Ok(mut s) = lock.lock() else {
            return Vec::new();
        };
        let epoch = self.epoch;
        let out: Vec<Done> = s
            .done
            .drain(..)
            .filter(|(e, _)| *e == epoch)
            .map(|(_, d)| d)
            .collect();
        drop(s);
        self.pending = self.pending.saturating_sub(out.len());
        if out.is_empty() {
            return out;
        }
        let Some(feeder) = self.feeder.clone() else {
            return out;
        };
        let Ok(mut f) = feeder.try_borrow_mut() else {
            return out;
        };
        let tasks = f.feed(out, None);
        drop(f);
        if !tasks.is_empty() {
            self.submit(tasks);
        }
        Vec::new()
    }

    /// What finishes goes to `feeder` (natively: in `poll`), or to `poll`'s caller (`None`).
    pub fn set_feeder(&mut self, feeder: Option<SharedFeeder>) {
        self.feeder = feeder;
    }

    pub fn cancel(&mut self) {
        self.epoch += 1;
        self.pending = 0;
        let (lock, _) = &*self.shared;
        if let Ok(mut s) = lock.lock() {
            s.queue.clear();
            s.done.clear();
            s.epoch = self.epoch;
        }
    }

    pub fn pending(&self) -> usize {
        self.pending
    }

    /// Threads always start natively.
    pub fn failure(&self) -> Option<String> {
        None
    }
}

fn work(shared: &(Mutex<Shared>, Condvar), ctx: &egui::Context) {
    let (lock, cv) = shared;
    loop {
        let (epoch, task) = {
            let Ok(mut s) = lock.lock() else { return };
            loop {
                if s.closed {
                    return;
                }
                if let Some(t) = s.queue.pop_front() {
                    break t;
                }
                s = match cv.wait(s) {
                    Ok(s) => s,
                    Err(_) => return,
                };
            }
        };
        let outcome = smclab_core::job::run(&task.fragment, task.controller);
        if let Ok(mut s) = lock.lock() {
            if s.epoch == epoch {
                s.done.push((
                    epoch,
                    Done {
                        id: task.id,
                        outcome,
                    },
                ));
            }
        }
        ctx.request_repaint();
    }
}

impl Drop for Pool {
    fn drop(&mut self) {
        let (lock, cv) = &*self.shared;
        if let Ok(mut s) = lock.lock() {
            s.closed = true;
            s.queue.clear();
        }
        cv.notify_all();
        // The threads finish their current run and return; they are not joined (a run is
        // short, and a frame must not wait for one).
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use smclab_core::{job, ControllerId, Scenario};

    fn task(id: u64, t_end: &str) -> Task {
        let mut scn = Scenario::paper();
        scn.set("t_end", t_end).unwrap();
        Task::new(id, &scn, ControllerId::Smc)
    }

    fn wait(pool: &mut Pool, n: usize) -> Vec<Done> {
        let mut got = Vec::new();
        for _ in 0..2000 {
            got.extend(pool.poll());
            if got.len() >= n {
                break;
            }
            std::thread::sleep(std::time::Duration::from_millis(5));
        }
        got
    }

    #[test]
    fn every_task_comes_back_once_with_the_outcome_of_its_scenario() {
        let mut pool = Pool::new(&egui::Context::default());
        pool.submit((0..5).map(|i| task(i, "0.2")).collect());
        assert_eq!(pool.pending(), 5);
        let mut got = wait(&mut pool, 5);
        got.sort_by_key(|d| d.id);
        assert_eq!(
            got.iter().map(|d| d.id).collect::<Vec<_>>(),
            [0, 1, 2, 3, 4]
        );
        assert_eq!(pool.pending(), 0);
        let t = task(9, "0.2");
        let direct = job::run(&t.fragment, t.controller);
        assert_eq!(got[0].outcome, direct);
    }

    #[test]
    fn a_cancel_drops_the_queue_and_the_running_tasks_results() {
        let mut pool = Pool::new(&egui::Context::default());
        pool.submit((0..50).map(|i| task(i, "1")).collect());
        pool.cancel();
        assert_eq!(pool.pending(), 0);
        pool.submit(vec![task(100, "0.1")]);
        let got = wait(&mut pool, 1);
        std::thread::sleep(std::time::Duration::from_millis(100));
        let late = pool.poll();
        let ids: Vec<u64> = got.iter().chain(&late).map(|d| d.id).collect();
        assert_eq!(ids, [100], "nothing from before the cancel");
    }
}
