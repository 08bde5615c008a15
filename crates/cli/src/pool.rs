//! Work spread over threads (the core has none): each thread takes the next item until none
//! is left, the results come back in the items' order. And the progress bar on stderr, shown
//! only when stderr is a terminal (indicatif).

use crate::fail::Fail;
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Threads to use: `jobs`, or one per core.
pub fn threads(jobs: Option<usize>) -> usize {
    jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
}

/// `f` of every item on `jobs` threads, in the items' order; the bar advances per item.
pub fn map<T: Sync, R: Send>(
    items: &[T],
    jobs: usize,
    bar: Option<&ProgressBar>,
    f: impl Fn(&T) -> R + Sync,
) -> Result<Vec<R>, Fail> {
    let next = AtomicUsize::new(0);
    let jobs = jobs.clamp(1, items.len().max(1));
    let mut done: Vec<(usize, R)> = std::thread::scope(|s| {
        let worker = || {
            let mut mine = Vec::new();
            loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(item) = items.get(i) else {
                    return mine;
                };
                mine.push((i, f(item)));
                if let Some(b) = bar {
                    b.inc(1);
                }
            }
        };
        let handles: Vec<_> = (0..jobs).map(|_| s.spawn(worker)).collect();
        let mut all = Vec::with_capacity(items.len());
        for h in handles {
            all.extend(h.join().map_err(|_| Fail {
                code: 1,
                msg: "internal error: a worker thread panicked".into(),
                problems: Vec::new(),
            })?);
        }
        Ok::<_, Fail>(all)
    })?;
    done.sort_by_key(|(i, _)| *i);
    Ok(done.into_iter().map(|(_, r)| r).collect())
}

/// A progress bar of `len` steps on stderr, or `None` when stderr is not a terminal (a log
/// file or a pipe gets no control characters).
pub fn bar(len: usize, what: &str) -> Option<ProgressBar> {
    if !std::io::stderr().is_terminal() {
        return None;
    }
    let b = ProgressBar::new(len as u64);
    let style = ProgressStyle::with_template(&format!(
        "{what} {{bar:40}} {{pos}}/{{len}} ({{elapsed}}, about {{eta}} left)"
    ));
    if let Ok(style) = style {
        b.set_style(style);
    }
    Some(b)
}
