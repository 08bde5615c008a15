//! End-to-end tests of the `smclab` binary.

#![allow(clippy::unwrap_used)]
use std::process::{Command, Output};

const REFERENCE: &str = include_str!("../../core/tests/reference/paper-preset.json");

fn smclab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_smclab"))
        .args(args)
        .output()
        .expect("smclab runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn tmp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("smclab-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn run_json_gives_the_reference_table2_values_at_10_s() {
    let o = smclab(&["run", "--preset", "paper", "--set", "t_end=10", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let doc: serde_json::Value =
        serde_json::from_str(&stdout(&o)).expect("one JSON object on stdout");
    let reference: serde_json::Value = serde_json::from_str(REFERENCE).unwrap();
    for id in ["smc", "nftsmc", "ftsmc"] {
        let got = &doc["results"][id];
        assert_eq!(got["diverged"], false);
        assert_eq!(got["status"]["state"], "finished");
        for j in 0..3 {
            let g = got["mean_abs_error"][j].as_f64().unwrap();
            let w = reference["controllers"][id]["mean_abs_error_10s"][j]
                .as_f64()
                .unwrap();
            assert!((g - w).abs() <= 1e-6 * w, "{id} E{}: {g} vs {w}", j + 1);
        }
        for key in [
            "rms_error",
            "max_abs_error",
            "steady_max_abs_error",
            "torque_total_variation",
            "peak_torque",
            "settling_time",
        ] {
            assert!(got[key].is_array(), "{id}: {key} missing");
        }
    }
    assert_eq!(doc["scenario"]["t_end"], 10.0);
}

#[test]
fn run_picks_controllers_and_prints_a_table_by_default() {
    let o = smclab(&["run", "--controller", "ftsmc", "--set", "t_end=2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.contains("FTSMC") && !out.contains("NFTSMC") && out.contains("E1 [rad]"),
        "{out}"
    );
}

#[test]
fn table2_prints_the_paper_beside_this_implementation() {
    let o = smclab(&["table2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    // The paper's printed values and this implementation's, e.g. SMC E1 at 10 s.
    assert!(out.contains("0.03102") && out.contains("0.03281"), "{out}");
    assert!(out.contains("0.00597") && out.contains("0.00682"), "{out}");
    assert!(out.contains("θ(0)"), "{out}");
    let o = smclab(&["table2", "--json"]);
    let doc: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(doc["rows"].as_array().unwrap().len(), 6);
    let fitted = doc["fitted_max_relative_difference"].as_f64().unwrap();
    let plain = doc["max_relative_difference"].as_f64().unwrap();
    assert!(
        fitted < plain && fitted < 0.07 && plain > 0.10,
        "{fitted} {plain}"
    );
}

#[test]
fn trace_writes_every_sample_with_units() {
    let path = tmp("trace.csv");
    let o = smclab(&[
        "run",
        "--set",
        "t_end=0.5",
        "--trace",
        path.to_str().unwrap(),
        "--controller",
        "smc",
        "--controller",
        "ftsmc",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    assert!(
        header.starts_with("controller,t [s],theta_d1 [rad]"),
        "{header}"
    );
    assert!(header.contains("tau3 [N m]") && header.contains("s1 [1]"));
    let cols = header.split(',').count();
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 2 * 501);
    assert!(rows[0].starts_with("smc,0,"));
    assert!(rows[501].starts_with("ftsmc,0,"));
    assert!(rows[500].starts_with("smc,0.5,"));
    for r in &rows {
        let f: Vec<&str> = r.split(',').collect();
        assert_eq!(f.len(), cols);
        assert!(
            f[1..]
                .iter()
                .all(|x| x.parse::<f64>().is_ok_and(f64::is_finite)),
            "{r}"
        );
    }
    // e = θ − θd in every row.
    let f: Vec<f64> = rows[300]
        .split(',')
        .skip(1)
        .map(|x| x.parse().unwrap())
        .collect();
    assert!((f[1 + 6] - f[1] - f[1 + 12]).abs() < 1e-15);
}

fn expect_bad(args: &[&str], needle: &str) {
    let o = smclab(args);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
    let err = stderr(&o);
    assert!(
        err.contains(needle),
        "{args:?}: stderr does not name '{needle}':\n{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    assert!(stdout(&o).is_empty());
}

#[test]
fn bad_input_exits_2_and_names_the_key_or_field() {
    expect_bad(&["run", "--set", "ftsmc.alpah=0.5"], "ftsmc.alpah");
    expect_bad(&["run", "--set", "smc.c=two"], "smc.c");
    expect_bad(&["run", "--set", "q0=1e400"], "q0");
    expect_bad(&["run", "--set", "ftsmc.alpha=1.2"], "ftsmc.alpha");
    expect_bad(&["run", "--set", "nftsmc.l=4"], "nftsmc.l");
    expect_bad(&["run", "--set", "noequals"], "KEY=VALUE");
    expect_bad(&["run", "--controller", "pid"], "pid");
    expect_bad(&["run", "--preset", "nonesuch"], "nonesuch");
    expect_bad(
        &["run", "--scenario", "/nonexistent/scenario.json"],
        "/nonexistent/scenario.json",
    );
    expect_bad(&["run", "--bogus"], "--bogus");
    expect_bad(&["frobnicate"], "frobnicate");
    let bad_json = tmp("bad.json");
    std::fs::write(&bad_json, "{\"ftsmc\": {\"alpha\": 0.7,,}").unwrap();
    expect_bad(
        &["run", "--scenario", bad_json.to_str().unwrap()],
        "malformed JSON",
    );
    let bad_key = tmp("badkey.json");
    std::fs::write(&bad_key, r#"{"ftsmc": {"alfa": 0.7}}"#).unwrap();
    expect_bad(
        &["run", "--scenario", bad_key.to_str().unwrap()],
        "ftsmc.alfa",
    );
}

#[test]
fn a_scenario_file_applies_on_top_of_the_preset() {
    let f = tmp("good.json");
    std::fs::write(
        &f,
        r#"{"t_end": 1, "controllers": ["ftsmc"], "ftsmc": {"alpha": 0.75}}"#,
    )
    .unwrap();
    let o = smclab(&["run", "--scenario", f.to_str().unwrap(), "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let doc: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(doc["scenario"]["ftsmc"]["alpha"], 0.75);
    assert_eq!(doc["scenario"]["smc"]["c"], 2.0);
    assert!(doc["results"]["smc"].is_null() && doc["results"]["ftsmc"].is_object());
}

#[test]
fn a_diverging_run_is_reported_not_a_crash() {
    let o = smclab(&[
        "run",
        "--controller",
        "smc",
        "--set",
        "smc.sigma=0",
        "--set",
        "smc.xi=0",
        "--set",
        "smc.c=0.001",
        "--set",
        "disturbance.amplitude=10000",
        "--set",
        "plant.inertia_scale=0.1",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let doc: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(doc["results"]["smc"]["diverged"], true);
    assert!(doc["results"]["smc"]["diverged_at"].as_f64().unwrap() > 0.0);
}

#[test]
fn url_and_link_use_the_share_codec() {
    let o = smclab(&[
        "link",
        "--set",
        "ftsmc.alpha=0.75",
        "--set",
        "q0=0.2,-0.3,0.1",
    ]);
    assert!(o.status.success());
    let link = stdout(&o).trim().to_string();
    assert_eq!(
        link,
        "http://127.0.0.1:8080/#v=1&preset=paper&q0=0.2,-0.3,0.1&ftsmc.alpha=0.75"
    );
    let a = smclab(&["run", "--url", &link, "--set", "t_end=1", "--json"]);
    let b = smclab(&[
        "run",
        "--set",
        "ftsmc.alpha=0.75",
        "--set",
        "q0=0.2,-0.3,0.1",
        "--set",
        "t_end=1",
        "--json",
    ]);
    assert!(a.status.success() && b.status.success(), "{}", stderr(&a));
    let (a, b): (serde_json::Value, serde_json::Value) = (
        serde_json::from_str(&stdout(&a)).unwrap(),
        serde_json::from_str(&stdout(&b)).unwrap(),
    );
    assert_eq!(a["results"], b["results"]);
    assert_eq!(
        a["fragment"],
        "v=1&preset=paper&t_end=1&q0=0.2,-0.3,0.1&ftsmc.alpha=0.75"
    );
    expect_bad(&["run", "--url", "#v=1&ftsmc.alpha=banana"], "ftsmc.alpha");
    expect_bad(&["run", "--url", "#v=1&bogus=1"], "bogus");
    expect_bad(
        &["run", "--url", "#x", "--preset", "paper"],
        "--preset and --url",
    );
}
