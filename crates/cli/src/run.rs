//! `smclab run`: the scenario's controllers, on threads, as a table, JSON and a CSV trace.

use crate::args::RunArgs;
use crate::fail::Fail;
use crate::output::outln;
use smclab_core::metrics::Summary;
use smclab_core::params::ParamError;
use smclab_core::run::runs_to_csv;
use smclab_core::sim::{simulate_logging, Logging};
use smclab_core::{Run, Scenario};

pub fn cmd_run(a: &RunArgs) -> Result<String, Fail> {
    let scn = crate::scenario::scenario(&a.scenario)?;
    // Without --trace only the metrics are printed: the runs log no more than they read.
    let logging = if a.trace.is_some() {
        Logging::Full
    } else {
        Logging::Metrics
    };
    let runs = run_all(&scn, a.jobs, logging)?;
    if let Some(path) = &a.trace {
        std::fs::write(path, runs_to_csv(&runs))
            .map_err(|e| Fail::output(format!("--trace {path}: {e}")))?;
    }
    let mut out = String::new();
    if a.json {
        outln!(out, "{}", json(&scn, &runs));
    } else {
        crate::table::print_table(&mut out, &scn, &runs);
    }
    Ok(out)
}

/// The scenario, its link fragment and every run's metrics with its status (the browser tests
/// compare these with the app's, digit for digit).
fn json(scn: &Scenario, runs: &[Run]) -> String {
    let mut results = serde_json::Map::new();
    for r in runs {
        let mut v = serde_json::to_value(Summary::of(r)).unwrap_or_default();
        if let Some(o) = v.as_object_mut() {
            o.insert(
                "status".into(),
                serde_json::to_value(&r.status).unwrap_or_default(),
            );
        }
        results.insert(r.controller.as_str().into(), v);
    }
    let doc = serde_json::json!({
        "scenario": scn,
        "fragment": smclab_core::share::encode(scn),
        "results": results,
    });
    serde_json::to_string_pretty(&doc).unwrap_or_default()
}

/// Runs the scenario's controllers, in parallel on `jobs` threads (default: one thread per
/// controller, which the OS time-slices evenly over the cores; the core has no threads).
pub fn run_all(scn: &Scenario, jobs: Option<usize>, logging: Logging) -> Result<Vec<Run>, Fail> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    let n = scn.controllers.len();
    let jobs = jobs.unwrap_or(n).clamp(1, n.max(1));
    let next = AtomicUsize::new(0);
    let mut all: Vec<(usize, Result<Run, Vec<ParamError>>)> = std::thread::scope(|s| {
        let worker = || {
            let mut mine = Vec::new();
            while let Some(&id) = scn.controllers.get(next.fetch_add(1, Ordering::Relaxed)) {
                let i = scn.controllers.iter().position(|&c| c == id).unwrap_or(0);
                mine.push((i, simulate_logging(scn, id, logging)));
            }
            mine
        };
        let handles: Vec<_> = (0..jobs).map(|_| s.spawn(worker)).collect();
        handles
            .into_iter()
            .flat_map(|h| {
                h.join().unwrap_or_else(|_| {
                    vec![(
                        usize::MAX,
                        Err(vec![ParamError::new("run", "simulation thread panicked")]),
                    )]
                })
            })
            .collect()
    });
    all.sort_by_key(|(i, _)| *i);
    all.into_iter()
        .map(|(_, r)| r.map_err(|e| Fail::params("", e)))
        .collect()
}
