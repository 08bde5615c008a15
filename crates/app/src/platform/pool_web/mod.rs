//! The pool in the browser: `worker_count(navigator.hardwareConcurrency)` Web Workers
//! (`crates/worker`, each its own wasm build of the core), started at the first `submit` or by
//! `warm`. The page keeps the queue and hands each worker about a tenth of a second of work
//! ahead (`pool::takes_another`), so the order of submission (a sweep's coarse-to-fine) is kept
//! and a cancel is prompt: it drops the queue, and the results of tasks already handed out come
//! back under an older epoch and are ignored.
//! The workers' `onmessage` closures put results into `Inner::done`, hand the worker its next
//! task and ask for a repaint; `poll` drains `done` each frame, unless a feeder is set: then
//! the answer goes to it at once and its tasks are queued and handed out in the same
//! `onmessage`. No run happens on the page's thread.
//!
//! A worker first says hello with its protocol and build (`pool::hello_verdict`); one of
//! another build, or one that does not load, stops the pool: `failure()` says why in words
//! and every task, queued or submitted later, comes back as an error. See `pool.rs` for the
//! contract; `worker.rs` starts a worker and routes its events.

mod worker;

use super::pool::{
    hello_verdict, load_failure, takes_another, worker_count, Done, SharedFeeder, Task,
};
use smclab_core::job::Outcome;
use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::Rc;
use wasm_bindgen::{JsCast as _, JsValue};
use worker::{get, js_text, spawn, OnError, OnMessage};

#[derive(Clone, Copy, PartialEq, Eq)]
enum State {
    /// Spawned, no hello yet.
    Starting,
    Ready,
    /// Terminated (the pool failed).
    Gone,
}

/// A task handed to a worker: the number sent with it, its epoch, the task (sent again if the
/// worker stops before it).
struct Busy {
    seq: u64,
    epoch: u64,
    task: Task,
}

struct Slot {
    worker: web_sys::Worker,
    state: State,
    /// The tasks handed to it, in the order sent (its answers come in that order).
    busy: VecDeque<Busy>,
    handlers: (OnMessage, OnError),
}

struct Inner {
    ctx: egui::Context,
    slots: Vec<Slot>,
    queue: VecDeque<Task>,
    done: Vec<Done>,
    epoch: u64,
    seq: u64,
    failure: Option<String>,
    /// The handlers of replaced workers, dropped in `poll` (never inside their own call).
    retired: Vec<(OnMessage, OnError)>,
    /// Submitted, neither returned nor cancelled.
    pending: usize,
    feeder: Option<SharedFeeder>,
}

pub struct Pool {
    inner: Rc<RefCell<Inner>>,
}

impl Pool {
    pub fn new(ctx: &egui::Context) -> Pool {
        Pool {
            inner: Rc::new(RefCell::new(Inner {
                ctx: ctx.clone(),
                slots: Vec::new(),
                queue: VecDeque::new(),
                done: Vec::new(),
                epoch: 0,
                seq: 0,
                failure: None,
                retired: Vec::new(),
                pending: 0,
                feeder: None,
            })),
        }
    }

    pub fn workers(&self) -> usize {
        let cores = web_sys::window().map_or(1.0, |w| w.navigator().hardware_concurrency());
        worker_count(if cores.is_finite() && cores > 0.0 {
            cores as usize
        } else {
            1
        })
    }

    pub fn submit(&mut self, tasks: Vec<Task>) {
        let n = self.workers();
        let Ok(mut inner) = self.inner.try_borrow_mut() else {
            return;
        };
        inner.pending += tasks.len();
        inner.queue.extend(tasks);
        inner.start(&self.inner, n);
        if let Some(why) = inner.failure.clone() {
            inner.refuse_queue(&why);
        }
        inner.dispatch_all();
        if !inner.done.is_empty() {
            // Refused at once: the caller's next frame returns them.
            inner.ctx.request_repaint();
        }
    }

    /// Starts the workers now, before any task: the sweep window does when it opens, so the
    /// first cells of a map do not wait for the workers to fetch and compile their wasm.
    pub fn warm(&mut self) {
        let n = self.workers();
        if let Ok(mut inner) = self.inner.try_borrow_mut() {
            inner.start(&self.inner, n);
        }
    }

    /// Whether the workers were started (by a task or by `warm`).
    pub fn started(&self) -> bool {
        self.inner.try_borrow().is_ok_and(|i| !i.slots.is_empty())
    }

    pub fn poll(&mut self) -> Vec<Done> {
        let Ok(mut inner) = self.inner.try_borrow_mut() else {
            return Vec::new();
        };
        inner.retired.clear();
        // Left by an answer that found the feeder borrowed.
        inner.feed();
        let out: Vec<Done> = inner.done.drain(..).collect();
        inner.pending = inner.pending.saturating_sub(out.len());
        out
    }

    /// What finishes goes to `feeder`, in the worker's answer, or to `poll` (`None`).
    pub fn set_feeder(&mut self, feeder: Option<SharedFeeder>) {
        if let Ok(mut inner) = self.inner.try_borrow_mut() {
            inner.feeder = feeder;
        }
    }

    pub fn cancel(&mut self) {
        if let Ok(mut inner) = self.inner.try_borrow_mut() {
            inner.pending = 0;
            inner.epoch += 1;
            inner.queue.clear();
            inner.done.clear();
        }
    }

    pub fn pending(&self) -> usize {
        self.inner.try_borrow().map_or(0, |i| i.pending)
    }

    /// Why the pool cannot run, in words for the user; `None` while it can (or has not
    /// started).
    pub fn failure(&self) -> Option<String> {
        self.inner.try_borrow().ok().and_then(|i| i.failure.clone())
    }
}

impl Drop for Pool {
    fn drop(&mut self) {
        if let Ok(mut inner) = self.inner.try_borrow_mut() {
            for i in 0..inner.slots.len() {
                inner.stop(i);
            }
        }
    }
}

impl Inner {
    /// Spawns the `n` workers unless they were spawned (or the pool failed).
    fn start(&mut self, rc: &Rc<RefCell<Inner>>, n: usize) {
        if !self.slots.is_empty() || self.failure.is_some() {
            return;
        }
        for i in 0..n {
            match spawn(rc, i) {
                Ok(slot) => self.slots.push(slot),
                Err(e) => {
                    self.fail(load_failure(&e));
                    break;
                }
            }
        }
    }

    fn on_message(&mut self, i: usize, data: &JsValue) {
        if self.slots.get(i).is_none_or(|s| s.state == State::Gone) {
            return;
        }
        let hello = get(data, "hello");
        if !hello.is_undefined() {
            let verdict = if hello.as_bool() == Some(true) {
                hello_verdict(
                    get(data, "protocol").as_f64(),
                    get(data, "build").as_string().as_deref(),
                )
            } else {
                Err(load_failure(
                    &get(data, "error")
                        .as_string()
                        .unwrap_or_else(|| "no reason given".into()),
                ))
            };
            match verdict {
                Ok(()) => {
                    self.slots[i].state = State::Ready;
                    self.dispatch(i);
                }
                Err(why) => self.fail(why),
            }
            return;
        }
        let Some(busy) = self.slots[i].busy.pop_front() else {
            return;
        };
        if busy.epoch == self.epoch {
            let outcome = if get(data, "id").as_f64() != Some(busy.seq as f64) {
                Err("the sweep worker answered another task".to_string())
            } else if let Some(floats) = get(data, "floats").dyn_ref::<js_sys::Float64Array>() {
                Outcome::from_floats(&floats.to_vec())
            } else {
                Err(get(data, "error")
                    .as_string()
                    .unwrap_or_else(|| "the sweep worker's answer has no outcome".into()))
            };
            self.done.push(Done {
                id: busy.task.id,
                outcome,
            });
            self.feed();
        }
        self.dispatch(i);
    }

    /// Gives what finished to the feeder, if one is set and free, and queues and hands out the
    /// tasks it returns.
    fn feed(&mut self) {
        if self.done.is_empty() {
            return;
        }
        let Some(feeder) = self.feeder.clone() else {
            return;
        };
        let Ok(mut f) = feeder.try_borrow_mut() else {
            return;
        };
        let finished = std::mem::take(&mut self.done);
        self.pending = self.pending.saturating_sub(finished.len());
        let tasks = f.feed(finished, self.failure.as_deref());
        drop(f);
        self.pending += tasks.len();
        self.queue.extend(tasks);
        if let Some(why) = self.failure.clone() {
            // Returned by the next `poll`.
            self.refuse_queue(&why);
        }
        self.dispatch_all();
    }

    /// An error event: a worker that never started stops the pool (the others load the same
    /// files); one that stopped in a task returns that task as an error and is replaced, and
    /// the tasks handed to it after that one go back to the front of the queue.
    fn on_error(&mut self, i: usize, what: &str, rc: &Rc<RefCell<Inner>>) {
        let Some(state) = self.slots.get(i).map(|s| s.state) else {
            return;
        };
        match state {
            State::Gone => {}
            State::Starting => self.fail(load_failure(what)),
            State::Ready => {
                let mut lost = std::mem::take(&mut self.slots[i].busy);
                if let Some(b) = lost.pop_front() {
                    if b.epoch == self.epoch {
                        self.done.push(Done {
                            id: b.task.id,
                            outcome: Err(format!("the sweep worker stopped: {what}")),
                        });
                    }
                }
                for b in lost.into_iter().rev() {
                    if b.epoch == self.epoch {
                        self.queue.push_front(b.task);
                    }
                }
                self.stop(i);
                match spawn(rc, i) {
                    Ok(fresh) => {
                        let old = std::mem::replace(&mut self.slots[i], fresh);
                        // This very handler is one of them: dropped later, in `poll`.
                        self.retired.push(old.handlers);
                    }
                    Err(e) => self.fail(load_failure(&e)),
                }
            }
        }
    }

    /// Hands out queued tasks one to each worker at a time, so a few tasks go to as many
    /// workers, not all to the first.
    fn dispatch_all(&mut self) {
        loop {
            let mut handed = false;
            for i in 0..self.slots.len() {
                handed |= self.hand_one(i);
            }
            if !handed {
                return;
            }
        }
    }

    /// Hands slot `i` queued tasks while it takes them.
    fn dispatch(&mut self, i: usize) {
        while self.hand_one(i) {}
    }

    /// Hands slot `i` the next queued task if it is ready and takes another
    /// (`pool::takes_another`: the next one waits in the worker's own message queue, so it
    /// starts the moment the last one ends instead of after the page's thread has run the
    /// answer's `onmessage`, which waits behind the page's own work of a frame). Whether a
    /// task left the queue.
    fn hand_one(&mut self, i: usize) -> bool {
        if self.failure.is_some() {
            return false;
        }
        let Some(slot) = self.slots.get_mut(i).filter(|s| s.state == State::Ready) else {
            return false;
        };
        let held: usize = slot
            .busy
            .iter()
            .fold(0, |n, b| n.saturating_add(b.task.steps));
        let tasks = slot.busy.len();
        let Some(task) = self
            .queue
            .pop_front_if(|next| takes_another(tasks, held, next.steps))
        else {
            return false;
        };
        self.seq += 1;
        let msg = js_sys::Object::new();
        for (k, v) in [
            ("id", JsValue::from_f64(self.seq as f64)),
            ("fragment", JsValue::from_str(&task.fragment)),
            ("controller", JsValue::from_str(task.controller)),
        ] {
            let _ = js_sys::Reflect::set(&msg, &JsValue::from_str(k), &v);
        }
        match slot.worker.post_message(&msg) {
            Ok(()) => slot.busy.push_back(Busy {
                seq: self.seq,
                epoch: self.epoch,
                task,
            }),
            Err(e) => self.done.push(Done {
                id: task.id,
                outcome: Err(format!("the sweep worker took no task: {}", js_text(&e))),
            }),
        }
        true
    }

    /// Stops the pool: every worker terminated, every task of this epoch returned as an error.
    fn fail(&mut self, why: String) {
        if self.failure.is_some() {
            return;
        }
        log::warn!("{why}");
        for i in 0..self.slots.len() {
            for b in std::mem::take(&mut self.slots[i].busy) {
                if b.epoch == self.epoch {
                    self.done.push(Done {
                        id: b.task.id,
                        outcome: Err(why.clone()),
                    });
                }
            }
            self.stop(i);
        }
        self.refuse_queue(&why);
        self.failure = Some(why);
    }

    fn refuse_queue(&mut self, why: &str) {
        let refused = self.queue.drain(..).map(|t| Done {
            id: t.id,
            outcome: Err(why.to_string()),
        });
        self.done.extend(refused);
    }

    fn stop(&mut self, i: usize) {
        let slot = &mut self.slots[i];
        slot.worker.set_onmessage(None);
        slot.worker.set_onerror(None);
        slot.worker.terminate();
        slot.state = State::Gone;
    }
}
