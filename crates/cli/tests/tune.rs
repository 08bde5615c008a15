//! `smclab tune`: the best gains, their link (which `smclab run` reproduces, cost and all), the
//! history, determinism for a seed, and every bad input exits 2 naming it.

#![allow(clippy::unwrap_used)]
mod common;
use common::*;
use serde_json::Value;

fn tune(extra: &[&str]) -> Value {
    let mut args = vec![
        "tune",
        "--free",
        "ftsmc.sigma1=5:200",
        "--free",
        "ftsmc.gamma1=0.2:5",
        "--set",
        "t_end=1",
        "--budget",
        "12",
        "--json",
    ];
    args.extend(extra);
    let o = smclab(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        stderr(&o),
        "",
        "no progress bar when stderr is not a terminal"
    );
    serde_json::from_str(&stdout(&o)).unwrap()
}

#[test]
fn the_best_gains_link_reproduces_their_cost_with_smclab_run() {
    let doc = tune(&["--seed", "3"]);
    assert_eq!(doc["evaluations"], 12);
    let history = doc["history"].as_array().unwrap();
    assert_eq!(history.len(), 12);
    // The first evaluation is the start: the paper's gains, cost 1 (relative to itself).
    assert_eq!(doc["start"]["gains"]["ftsmc.sigma1"], 40.0);
    assert_eq!(doc["start"]["cost"]["cost"], 1.0);
    // "best so far" never rises and ends at the best.
    let bests: Vec<f64> = history
        .iter()
        .map(|h| h["best"].as_f64().unwrap())
        .collect();
    assert!(bests.windows(2).all(|w| w[1] <= w[0]), "{bests:?}");
    let best = &doc["best"];
    assert_eq!(best["cost"]["cost"].as_f64(), bests.last().copied());
    assert!(best["cost"]["cost"].as_f64().unwrap() < 1.0, "{best}");
    // Run the link: the gains are the reported ones and the cost is E / E(start), bit for bit.
    let link = best["link"].as_str().unwrap();
    let o = smclab(&["run", "--url", link, "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let run: Value = serde_json::from_str(&stdout(&o)).unwrap();
    for key in ["sigma1", "gamma1"] {
        // One number for all joints (or three).
        let v = &run["scenario"]["ftsmc"][key];
        let got = if v.is_array() { &v[0] } else { v };
        let want = &best["gains"][format!("ftsmc.{key}")];
        assert_eq!(got, want, "{key}");
    }
    let e: Vec<f64> = run["results"]["ftsmc"]["mean_abs_error"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let reference = doc["cost"][0]["start_value"].as_f64().unwrap();
    let cost = 1.0 * ((e[0] + e[1] + e[2]) / 3.0) / reference;
    assert_eq!(best["cost"]["cost"].as_f64(), Some(cost));
}

#[test]
fn the_same_seed_gives_the_same_output_and_another_seed_another_search() {
    let a = tune(&["--seed", "8"]);
    assert_eq!(a, tune(&["--seed", "8"]));
    let b = tune(&["--seed", "9"]);
    assert_ne!(a["history"], b["history"]);
    // Robust: the plants are drawn with the seed too, and the aggregate is reported.
    let r = tune(&["--seed", "8", "--robust", "3", "--aggregate", "worst"]);
    assert_eq!(
        (r["robust"].clone(), r["aggregate"].clone()),
        (3.into(), "worst".into())
    );
    let c = &r["history"][0]["cost"];
    assert_eq!(c["cost"], c["worst"]);
    assert!(c["worst"].as_f64() >= c["mean"].as_f64());
    assert_eq!(
        r,
        tune(&["--seed", "8", "--robust", "3", "--aggregate", "worst"])
    );
}

#[test]
fn the_text_output_names_the_best_gains_their_link_and_the_history() {
    let o = smclab(&[
        "tune",
        "--free",
        "ftsmc.sigma1=5:200",
        "--set",
        "t_end=1",
        "--budget",
        "5",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("best:  cost "), "{out}");
    assert!(out.contains("  ftsmc.sigma1 = "), "{out}");
    assert!(
        out.contains("link: http://127.0.0.1:8080/#v=1&preset=paper&controllers=ftsmc"),
        "{out}"
    );
    let rows = out
        .lines()
        .skip_while(|l| !l.contains("best so far"))
        .skip(1);
    assert_eq!(rows.count(), 5, "{out}");
}

#[test]
fn every_bad_input_exits_2_naming_it() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["--free", "ftsmc.sigma=1:2"],
            "--free: unknown key 'ftsmc.sigma'",
        ),
        (
            &["--free", "controllers=1:2"],
            "--free: the key 'controllers' is not numeric",
        ),
        (
            &["--free", "smc.c=3:1"],
            "--free: LO must be below HI (got LO = 3, HI = 1)",
        ),
        (&["--free", "smc.c=3"], "--free: expected KEY=LO:HI"),
        (&["--free", "smc.c=a:3"], "--free: LO: cannot read 'a'"),
        (&["--free", "smc.c"], "--free"),
        (
            &["--free", "smc.c=1:3", "--free", "smc.c=1:4"],
            "--free: 'smc.c' is given twice",
        ),
        (
            &["--free", "smc.c=1:3", "--free", "ftsmc.sigma1=1:4"],
            "several controllers",
        ),
        (&["--free", "ftsmc.alpha=0.5:1.5"], "ftsmc.alpha"),
        (
            &["--free", "smc.c=1:3", "--cost", "rms=1"],
            "--cost: unknown metric 'rms'",
        ),
        (
            &["--free", "smc.c=1:3", "--cost", "e=-2"],
            "--cost: the weight of e",
        ),
        (
            &["--free", "smc.c=1:3", "--cost", "e=0"],
            "--cost: at least one weight",
        ),
        (
            &["--free", "smc.c=1:3", "--aggregate", "median"],
            "--aggregate: expected mean or worst",
        ),
        (&["--free", "smc.c=1:3", "--budget", "0"], "--budget"),
        (
            &["--free", "smc.c=1:3", "--budget", "1000000"],
            "--budget: must be from 1 to 100000",
        ),
        (&["--free", "smc.c=1:3", "--robust", "0"], "--robust"),
        (
            &["--free", "smc.c=1:3", "--robust", "1000"],
            "--robust: must be from 1 to 256",
        ),
        (&["--free", "smc.c=1:3", "--seed", "-1"], "'-1'"),
        (&["--cost", "e"], "--free"),
    ];
    for (extra, want) in cases {
        let mut args = vec!["tune", "--set", "t_end=0.01"];
        args.extend(*extra);
        let o = smclab(&args);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(want), "{extra:?}: {}", stderr(&o));
        assert_eq!(stdout(&o), "", "{extra:?}");
    }
}
