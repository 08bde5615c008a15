//! `smclab theory`: eq. 23 and eq. 15 against the runs, per joint.

#![allow(clippy::unwrap_used)]
mod common;
use common::*;

fn theory_json(args: &[&str]) -> serde_json::Value {
    let mut all = vec!["theory", "--json"];
    all.extend_from_slice(args);
    let o = smclab(&all);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    serde_json::from_str(&stdout(&o)).expect("one JSON object on stdout")
}

#[test]
fn eq23_is_reported_violated_on_the_eq23_violated_preset() {
    let doc = theory_json(&["--preset", "eq23-violated"]);
    let checks = doc["checks"].as_array().unwrap();
    // The preset runs the paper's SMC and NFTSMC beside FTSMC, as references.
    let ids: Vec<&str> = checks
        .iter()
        .map(|c| c["controller"].as_str().unwrap())
        .collect();
    assert_eq!(ids, ["smc", "nftsmc", "ftsmc"]);
    let ftsmc = &checks[2];
    for j in 0..3 {
        let e = &ftsmc["joints"][j]["eq23"];
        // Σ1 = 3, Σ2 = 2: K* = (−53 + √3385)/24 (the rearranged eq. 23, see core theory.rs)
        let k = e["k_admissible"].as_f64().unwrap();
        assert!((k - (-53.0 + 3385f64.sqrt()) / 24.0).abs() < 1e-12, "{k}");
        assert_eq!(e["verdict"]["verdict"], "violated", "joint {}", j + 1);
        assert!(e["measured"]["k"].as_f64().unwrap() > k);
    }
    assert_eq!(doc["fragment"], "v=1&preset=eq23-violated");
    // The table says so too, in capitals, with the admissible K.
    let o = smclab(&["theory", "--preset", "eq23-violated"]);
    let out = stdout(&o);
    assert_eq!(out.matches("VIOLATED").count(), 3, "{out}");
    assert!(out.contains("0.21586"), "{out}");
}

#[test]
fn eq15_applies_beyond_phi_and_is_not_applicable_within() {
    let doc = theory_json(&["--preset", "large-initial-error", "--controller", "ftsmc"]);
    for (j, e0) in [1.6f64, 1.4, 1.6].iter().enumerate() {
        let jc = &doc["checks"][0]["joints"][j];
        assert_eq!(jc["eq15"]["state"], "bound");
        // ϕ = 1, γ1 = γ2 = 1, α = 0.6: T_s < ln|e(0)| + 2.5
        let total = jc["eq15"]["total"].as_f64().unwrap();
        assert!((total - (e0.ln() + 2.5)).abs() < 1e-12, "{total}");
        let tr = jc["reaching_time"].as_f64().unwrap();
        let conv = jc["converged_at"].as_f64().unwrap();
        assert!(tr < 0.2 && conv < tr + total, "{tr} {conv} {total}");
    }
    let o = smclab(&["theory", "--set", "t_end=2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert_eq!(
        out.matches("not applicable — |e(0)| = 0.6000 rad ≤ ϕ = 1.0000 rad")
            .count(),
        2,
        "{out}"
    );
    assert!(out.contains("eq. 23: not applicable") && out.contains("SMC"));
    // SMC and NFTSMC have no eq. 15 or eq. 23 rows in the JSON either.
    let doc = theory_json(&["--set", "t_end=2", "--controller", "smc"]);
    let jc = &doc["checks"][0]["joints"][0];
    assert!(jc["eq15"].is_null());
    assert_eq!(jc["eq23"]["verdict"]["verdict"], "not_applicable");
}

#[test]
fn the_sliding_tolerance_is_an_option_and_bad_values_are_refused() {
    let doc = theory_json(&[
        "--set",
        "t_end=1",
        "--controller",
        "ftsmc",
        "--tol",
        "1e-300",
    ]);
    let jc = &doc["checks"][0]["joints"][0];
    assert!(jc["reaching_time"].is_null());
    assert_eq!(jc["eq23"]["verdict"]["verdict"], "not_applicable");
    assert_eq!(doc["checks"][0]["tol"], 1e-300);
    for bad in ["--tol=0", "--tol=-1", "--tol=nan", "--tol=inf"] {
        expect_bad(&["theory", bad], &["--tol", "positive"]);
    }
    expect_bad(&["theory", "--tol", "x"], &["--tol"]);
    expect_bad(&["theory", "--set", "ftsmc.sigma1=-1"], &["ftsmc.sigma1"]);
    let o = smclab(&["theory", "--help"]);
    let out = stdout(&o);
    for f in [
        "--tol <TOL>",
        "--json",
        "--preset <NAME>",
        "--set <KEY=VALUE>",
    ] {
        assert!(out.contains(f), "no '{f}' in:\n{out}");
    }
    assert!(stdout(&smclab(&[])).contains("theory"));
}

#[test]
fn the_keys_beyond_the_paper_are_listed_set_and_linked() {
    let out = stdout(&smclab(&["params"]));
    for key in [
        "actuator.tau_max",
        "actuator.rate_max",
        "control.sample_time",
        "noise.theta ",
        "noise.theta_dot",
        "noise.seed",
        "smc.boundary",
        "nftsmc.boundary",
    ] {
        assert!(out.contains(key), "no {key} in smclab params:\n{out}");
    }
    assert!(out.contains("(paper: 0)"));
    // --set reaches the simulation: the applied torque never exceeds the limit.
    let sets = [
        "--set",
        "t_end=1",
        "--set",
        "actuator.tau_max=40",
        "--set",
        "actuator.rate_max=2000",
        "--set",
        "noise.theta=1e-4",
        "--set",
        "noise.seed=3",
        "--controller",
        "ftsmc",
    ];
    let mut args = vec!["run", "--json"];
    args.extend_from_slice(&sets);
    let o = smclab(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let doc: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let peak = doc["results"]["ftsmc"]["peak_torque"].as_array().unwrap();
    assert!(peak.iter().all(|p| p.as_f64().unwrap() <= 40.0), "{peak:?}");
    let frag = doc["fragment"].as_str().unwrap();
    assert!(
        frag.contains("actuator.tau_max=40")
            && frag.contains("actuator.rate_max=2000")
            && frag.contains("noise.seed=3"),
        "{frag}"
    );
    // The link carries them: running it gives the same numbers, digit for digit.
    let mut link_args = vec!["link"];
    link_args.extend_from_slice(&sets);
    let link = stdout(&smclab(&link_args)).trim().to_string();
    let o = smclab(&["run", "--json", "--url", &link]);
    assert!(o.status.success(), "{}", stderr(&o));
    let again: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(again["results"], doc["results"]);
    expect_bad(
        &["run", "--set", "control.sample_time=0.0015"],
        &["control.sample_time", "multiple"],
    );
    expect_bad(
        &["run", "--set", "nftsmc.boundary=-1"],
        &["nftsmc.boundary"],
    );
}
