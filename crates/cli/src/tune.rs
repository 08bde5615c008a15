//! `smclab tune`: the core's tuning problem (`smclab_core::tune`) searched by its seeded
//! Nelder–Mead; each batch of points (and, with --robust, each point's plants) runs on all
//! cores. Prints the best gains, their link and the cost history.

use crate::args::TuneArgs;
use crate::fail::Fail;
use crate::output::outln;
use smclab_core::params::fmt_num;
use smclab_core::sweep::SweepError;
use smclab_core::tune::nelder_mead::NelderMead;
use smclab_core::tune::{Aggregate, Cost, Evaluation, Free, Problem, TuneSpec};
use smclab_core::{simulate_metrics, Scenario};

/// One evaluation: the point and its cost.
struct Step {
    u: Vec<f64>,
    eval: Evaluation,
}

pub fn cmd_tune(a: &TuneArgs) -> Result<String, Fail> {
    let free = a
        .free
        .iter()
        .map(|(k, r)| Free::parse("--free", k, r))
        .collect::<Result<Vec<_>, _>>()
        .map_err(bad)?;
    let spec = TuneSpec {
        free,
        cost: Cost::parse("--cost", &a.cost).map_err(bad)?,
        seed: a.seed,
        budget: a.budget,
        robust: a.robust,
        aggregate: Aggregate::parse("--aggregate", &a.aggregate).map_err(bad)?,
    };
    let scn = crate::scenario::scenario(&a.scenario)?;
    let problem = Problem::new(&spec, &scn).map_err(bad)?;
    let start = problem.start();
    let mut nm = NelderMead::new(&start, problem.options());
    let jobs = crate::pool::threads(a.jobs);
    let bar = crate::pool::bar(spec.budget, "tune");
    let mut steps: Vec<Step> = Vec::new();
    loop {
        let points = nm.ask();
        if points.is_empty() {
            break;
        }
        // Every run of the batch (point × plant) on the pool; a run is reduced to its cost there.
        let work: Vec<(usize, Scenario)> = points
            .iter()
            .enumerate()
            .flat_map(|(i, u)| problem.scenarios(u).into_iter().map(move |s| (i, s)))
            .collect();
        let outcomes = crate::pool::map(&work, jobs, None, |(_, s)| {
            problem.outcome(&simulate_metrics(s, problem.controller))
        })?;
        let mut per_point: Vec<Vec<(f64, bool)>> = vec![Vec::new(); points.len()];
        for ((i, _), o) in work.iter().zip(outcomes) {
            per_point[*i].push(o);
        }
        let evals: Vec<Evaluation> = per_point.iter().map(|o| problem.aggregate(o)).collect();
        nm.tell(&evals.iter().map(|e| e.cost).collect::<Vec<_>>());
        if let Some(b) = &bar {
            b.inc(points.len() as u64);
        }
        steps.extend(
            points
                .into_iter()
                .zip(evals)
                .map(|(u, eval)| Step { u, eval }),
        );
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    Ok(if a.json {
        json(&problem, &nm, &steps)
    } else {
        text(&problem, &nm, &steps)
    })
}

fn bad(mut e: SweepError) -> Fail {
    if ["free", "cost", "budget", "robust"].contains(&e.field.as_str()) {
        e.field = format!("--{}", e.field);
    }
    Fail::bad(e.to_string())
}

/// The first evaluation of the least cost (the optimiser's best).
fn best(steps: &[Step]) -> usize {
    let mut b = 0;
    for (i, s) in steps.iter().enumerate() {
        if s.eval.cost < steps[b].eval.cost {
            b = i;
        }
    }
    b
}

fn gains_text(p: &Problem, u: &[f64]) -> String {
    p.gains(u)
        .iter()
        .map(|(k, v)| format!("{k}={}", fmt_num(*v)))
        .collect::<Vec<_>>()
        .join(" ")
}

fn cost_text(p: &Problem) -> String {
    p.spec
        .cost
        .terms
        .iter()
        .map(|(m, w)| format!("{m}={}", fmt_num(*w)))
        .collect::<Vec<_>>()
        .join(",")
}

fn text(p: &Problem, nm: &NelderMead, steps: &[Step]) -> String {
    let mut out = String::new();
    let b = best(steps);
    let robust = match p.plants.len() {
        0 => String::new(),
        n => format!(
            ", {n} perturbed plants ({})",
            match p.spec.aggregate {
                Aggregate::Mean => "mean",
                Aggregate::Worst => "worst case",
            }
        ),
    };
    outln!(
        out,
        "{}: {} free gains, cost {}{robust}, seed {}, {} evaluations, {} restarts",
        p.controller.label(),
        p.spec.free.len(),
        cost_text(p),
        p.spec.seed,
        nm.evaluations(),
        nm.restarts()
    );
    if let Some(s) = steps.first() {
        outln!(
            out,
            "start: cost {:.6} (mean {:.6}, worst {:.6}) at {}",
            s.eval.cost,
            s.eval.mean,
            s.eval.worst,
            gains_text(p, &s.u)
        );
    }
    if let Some(s) = steps.get(b) {
        outln!(
            out,
            "best:  cost {:.6} (mean {:.6}, worst {:.6}, {} diverged) at evaluation {}",
            s.eval.cost,
            s.eval.mean,
            s.eval.worst,
            s.eval.diverged,
            b + 1
        );
        for (k, v) in p.gains(&s.u) {
            outln!(out, "  {k} = {}", fmt_num(v));
        }
        outln!(
            out,
            "link: {}",
            smclab_core::share::link(crate::BASE_URL, &p.scenario(&s.u))
        );
    }
    outln!(out);
    outln!(out, "{:>5} {:>14} {:>14}", "eval", "cost", "best so far");
    let mut so_far = f64::INFINITY;
    for (i, s) in steps.iter().enumerate() {
        so_far = so_far.min(s.eval.cost);
        outln!(out, "{:>5} {:>14.6e} {:>14.6e}", i + 1, s.eval.cost, so_far);
    }
    out
}

fn json(p: &Problem, nm: &NelderMead, steps: &[Step]) -> String {
    use serde_json::json;
    let gains = |u: &[f64]| {
        p.gains(u)
            .into_iter()
            .map(|(k, v)| (k.to_string(), json!(v)))
            .collect::<serde_json::Map<_, _>>()
    };
    let b = best(steps);
    let best = steps.get(b).map(|s| {
        let scn = p.scenario(&s.u);
        json!({
            "evaluation": b + 1,
            "gains": gains(&s.u),
            "cost": s.eval,
            "fragment": smclab_core::share::encode(&scn),
            "link": smclab_core::share::link(crate::BASE_URL, &scn),
        })
    });
    let mut so_far = f64::INFINITY;
    let history: Vec<_> = steps
        .iter()
        .map(|s| {
            so_far = so_far.min(s.eval.cost);
            json!({ "cost": s.eval, "best": so_far, "gains": gains(&s.u) })
        })
        .collect();
    let doc = json!({
        "controller": p.controller.as_str(),
        "free": p.spec.free.iter().map(|f| json!({
            "key": f.key, "lo": f.lo, "hi": f.hi, "scale": if f.is_log() { "log" } else { "lin" },
        })).collect::<Vec<_>>(),
        "cost": p.spec.cost.terms.iter().zip(&p.reference).map(|((m, w), r)| json!({
            "metric": m.to_string(), "weight": w, "start_value": r,
        })).collect::<Vec<_>>(),
        "seed": p.spec.seed,
        "budget": p.spec.budget,
        "robust": p.plants.len(),
        "aggregate": match p.spec.aggregate { Aggregate::Mean => "mean", Aggregate::Worst => "worst" },
        "evaluations": nm.evaluations(),
        "restarts": nm.restarts(),
        "start": steps.first().map(|s| json!({ "gains": gains(&s.u), "cost": s.eval })),
        "best": best,
        "history": history,
    });
    let mut out = serde_json::to_string_pretty(&doc).unwrap_or_default();
    out.push('\n');
    out
}
