//! The pool in the browser. For now the tasks run on the page's thread, a few per frame (a
//! frame spends at most `BUDGET_MS` on them); the Web Workers replace this.

use super::pool::{Done, Task};
use std::collections::VecDeque;

const BUDGET_MS: f64 = 30.0;

pub struct Pool {
    ctx: egui::Context,
    queue: VecDeque<Task>,
}

impl Pool {
    pub fn new(ctx: &egui::Context) -> Pool {
        Pool {
            ctx: ctx.clone(),
            queue: VecDeque::new(),
        }
    }

    pub fn workers(&self) -> usize {
        1
    }

    pub fn submit(&mut self, tasks: Vec<Task>) {
        self.queue.extend(tasks);
        self.ctx.request_repaint();
    }

    pub fn poll(&mut self) -> Vec<Done> {
        let start = super::now_ms();
        let mut out = Vec::new();
        while let Some(t) = self.queue.pop_front() {
            let outcome = smclab_core::job::run(&t.fragment, t.controller);
            out.push(Done { id: t.id, outcome });
            if super::now_ms() - start > BUDGET_MS {
                break;
            }
        }
        if !self.queue.is_empty() {
            self.ctx.request_repaint();
        }
        out
    }

    pub fn cancel(&mut self) {
        self.queue.clear();
    }

    pub fn pending(&self) -> usize {
        self.queue.len()
    }

    pub fn failure(&self) -> Option<String> {
        None
    }
}
