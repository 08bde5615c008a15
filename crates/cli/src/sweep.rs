//! `smclab sweep`: the core's sweep plan (`smclab_core::sweep`), its cells (or one shard of
//! them) run on all cores, printed as a table, JSON, or written as CSV.

use crate::args::SweepArgs;
use crate::fail::Fail;
use crate::output::outln;
use smclab_core::params::fmt_num;
use smclab_core::sweep::{codec, Axis, CellResult, CellStatus, Plan, Scale, Shard, Sweep};
use smclab_core::{objective::Metric, Scenario};

pub fn cmd_sweep(a: &SweepArgs) -> Result<String, Fail> {
    let scale = if a.log { Scale::Log } else { Scale::Linear };
    let x = axis("--x", &a.x, scale)?;
    let y = axis("--y", &a.y, scale)?;
    let metric = Metric::parse(&a.metric).map_err(|m| Fail::bad(format!("--metric: {m}")))?;
    let shard = match &a.shard {
        Some(t) => Shard::parse("--shard", t).map_err(bad)?,
        None => Shard::ALL,
    };
    let sweep = Sweep::new(x, y, metric).map_err(|e| bad(rename(e)))?;
    let scn = crate::scenario::scenario(&a.scenario)?;
    let plan = Plan::new(&sweep, &scn).map_err(|e| bad(rename(e)))?;
    // The scenario the cells run, at the base's values of the swept keys.
    let mut base = scn;
    base.controllers = vec![plan.controller];
    let range = shard.range(plan.order().len());
    let cells = &plan.order()[range.clone()];
    let bar = crate::pool::bar(cells.len(), "sweep");
    let results = crate::pool::map(cells, crate::pool::threads(a.jobs), bar.as_ref(), |&c| {
        plan.evaluate(c)
    })?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let results: Vec<CellResult> = results.into_iter().collect::<Result<_, _>>().map_err(bad)?;
    let mut out = String::new();
    if let Some(path) = &a.csv {
        std::fs::write(path, csv(&plan, &results))
            .map_err(|e| Fail::output(format!("--csv {path}: {e}")))?;
    }
    if a.json {
        let doc = serde_json::json!({
            "sweep": {
                "x": axis_json(&plan.sweep.x),
                "y": axis_json(&plan.sweep.y),
                "metric": plan.sweep.metric.to_string(),
            },
            "controller": plan.controller.as_str(),
            "scenario": base,
            "fragment": fragment(&base, &plan.sweep),
            "shard": { "index": shard.index, "count": shard.count,
                       "first": range.start, "end": range.end },
            "total_cells": plan.order().len(),
            "cells": results,
        });
        outln!(
            out,
            "{}",
            serde_json::to_string_pretty(&doc).unwrap_or_default()
        );
    } else if a.csv.is_none() {
        table(&mut out, &plan, &base, shard, &results);
    }
    Ok(out)
}

/// `KEY=LO:HI:N[:log]` through the core's axis reader.
fn axis(flag: &str, text: &str, scale: Scale) -> Result<Axis, Fail> {
    let Some((key, range)) = text.split_once('=') else {
        return Err(Fail::bad(format!(
            "{flag}: expected KEY=LO:HI:N, e.g. ftsmc.sigma1=10:100:64 (got '{}')",
            smclab_core::params::clip(text)
        )));
    };
    Axis::parse(flag, &format!("{}:{range}", key.trim()), scale).map_err(bad)
}

/// The core names the axes `x`/`y`: on the command line they are `--x`/`--y`.
fn rename(mut e: smclab_core::sweep::SweepError) -> smclab_core::sweep::SweepError {
    if e.field == "x" || e.field == "y" {
        e.field = format!("--{}", e.field);
    }
    e
}

fn bad(e: smclab_core::sweep::SweepError) -> Fail {
    Fail::bad(e.to_string())
}

/// The base scenario's link fragment with the sweep's entries.
pub fn fragment(scn: &Scenario, sweep: &Sweep) -> String {
    format!(
        "{}&{}",
        smclab_core::share::encode(scn),
        codec::encode(sweep)
    )
}

fn axis_json(a: &Axis) -> serde_json::Value {
    serde_json::json!({
        "key": a.key, "lo": a.lo, "hi": a.hi, "n": a.n, "scale": a.scale.name(),
    })
}

fn opt(x: Option<f64>) -> String {
    x.map(fmt_num).unwrap_or_default()
}

/// One row per cell, in the computed order: indices, the two values, status, metric, time of
/// divergence, E_j and Σ|Δτ_j| (numbers that read back to the same f64).
fn csv(plan: &Plan, cells: &[CellResult]) -> String {
    let mut out = format!(
        "ix,iy,{},{},status,{},diverged_at,E1,E2,E3,tv1,tv2,tv3\n",
        plan.sweep.x.key, plan.sweep.y.key, plan.sweep.metric
    );
    for c in cells {
        let status = match c.status {
            CellStatus::Ok => "ok",
            CellStatus::Diverged => "diverged",
            CellStatus::Undefined => "undefined",
        };
        let three = |v: Option<[f64; 3]>| match v {
            Some(v) => v.map(fmt_num).join(","),
            None => ",,".into(),
        };
        outln!(
            out,
            "{},{},{},{},{status},{},{},{},{}",
            c.ix,
            c.iy,
            fmt_num(c.x),
            fmt_num(c.y),
            opt(c.value),
            opt(c.diverged_at),
            three(c.mean_abs_error),
            three(c.torque_total_variation)
        );
    }
    out
}

/// The default output: what was swept, the best cell and its link, and every cell row by row.
fn table(out: &mut String, plan: &Plan, scn: &Scenario, shard: Shard, cells: &[CellResult]) {
    let (x, y, m) = (&plan.sweep.x, &plan.sweep.y, plan.sweep.metric);
    outln!(
        out,
        "{} × {} ({} × {} cells{}), metric {m}, controller {}",
        x.to_text(),
        y.to_text(),
        x.n,
        y.n,
        if shard == Shard::ALL {
            String::new()
        } else {
            format!(
                ", shard {}/{}: {} of them",
                shard.index,
                shard.count,
                cells.len()
            )
        },
        plan.controller.label()
    );
    let diverged = cells
        .iter()
        .filter(|c| c.status == CellStatus::Diverged)
        .count();
    let undefined = cells
        .iter()
        .filter(|c| c.status == CellStatus::Undefined)
        .count();
    outln!(out, "diverged: {diverged}, undefined: {undefined}");
    let best = cells
        .iter()
        .filter_map(|c| c.value.map(|v| (v, c)))
        .min_by(|a, b| a.0.total_cmp(&b.0));
    if let Some((v, c)) = best {
        let mut s = scn.clone();
        let _ = s.set(x.key, &fmt_num(c.x));
        let _ = s.set(y.key, &fmt_num(c.y));
        outln!(
            out,
            "least {m} = {v:.6e} at {}={}, {}={}: {}",
            x.key,
            fmt_num(c.x),
            y.key,
            fmt_num(c.y),
            smclab_core::share::link(crate::BASE_URL, &s)
        );
    }
    outln!(out);
    outln!(out, "{:>14} {:>14} {:>14}", x.key, y.key, m.to_string());
    let mut sorted: Vec<&CellResult> = cells.iter().collect();
    sorted.sort_by_key(|c| (c.iy, c.ix));
    for c in sorted {
        let v = match (c.status, c.value) {
            (_, Some(v)) => format!("{v:.6e}"),
            (CellStatus::Diverged, _) => format!("diverged at {}", opt(c.diverged_at)),
            _ => "undefined".into(),
        };
        outln!(out, "{:>14} {:>14} {:>14}", fmt_num(c.x), fmt_num(c.y), v);
    }
}
