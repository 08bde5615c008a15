//! End-to-end tests of the `smclab` binary.

#![allow(clippy::unwrap_used)]
mod common;
use common::*;

#[test]
fn run_json_gives_the_reference_table2_values_at_10_s() {
    let o = smclab(&["run", "--preset", "paper", "--set", "t_end=10", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let doc: serde_json::Value =
        serde_json::from_str(&stdout(&o)).expect("one JSON object on stdout");
    let reference = reference();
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
    let o = smclab(&["run", "--controller", "ftsmc", "--set", "t_end=10"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.contains("FTSMC") && !out.contains("NFTSMC") && out.contains("E1 [rad]"),
        "{out}"
    );
    // The FTSMC row prints the reference E_j at 10 s.
    let want = reference()["controllers"]["ftsmc"]["mean_abs_error_10s"].clone();
    let row = out
        .lines()
        .find(|l| l.starts_with("FTSMC") && l.contains("e-"))
        .unwrap_or_else(|| panic!("no FTSMC row:\n{out}"));
    for j in 0..3 {
        let cell = format!("{:.5e}", want[j].as_f64().unwrap());
        assert!(
            row.contains(&cell),
            "E{} = {cell} missing from: {row}",
            j + 1
        );
    }
}

/// The paper's printed Table 2 rows from `shared/spec/EQUATIONS.md`, if the spec is present:
/// (controller id, [E1 E2 E3 at 10 s, E1 E2 E3 at 30 s]).
fn paper_rows_from_spec() -> Option<Vec<(String, [f64; 6])>> {
    let text = std::fs::read_to_string(spec_dir()?.join("EQUATIONS.md")).ok()?;
    let rows: Vec<(String, [f64; 6])> = text
        .lines()
        .filter_map(|l| {
            let cells: Vec<&str> = l.split('|').map(str::trim).collect();
            let id = cells.get(1)?.strip_suffix(", paper")?.to_lowercase();
            let mut v = [0.0; 6];
            for (k, x) in v.iter_mut().enumerate() {
                *x = cells.get(2 + k)?.parse().ok()?;
            }
            Some((id, v))
        })
        .collect();
    assert_eq!(rows.len(), 3, "EQUATIONS.md's Table 2 has three paper rows");
    Some(rows)
}

#[test]
fn table2_prints_the_paper_beside_this_implementation() {
    let reference = reference();
    let o = smclab(&["table2", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let doc: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let rows = doc["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 6);
    let spec = paper_rows_from_spec();
    if spec.is_none() {
        eprintln!("shared/spec not present: the paper's values are not checked against it");
    }
    let o = smclab(&["table2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let mut max_rel: f64 = 0.0;
    for row in rows {
        let id = row["controller"].as_str().unwrap();
        let h = row["horizon_s"].as_u64().unwrap();
        let want = &reference["controllers"][id][format!("mean_abs_error_{h}s")];
        let paper: Vec<f64> = (0..3).map(|j| row["paper"][j].as_f64().unwrap()).collect();
        if let Some(spec) = &spec {
            let (_, v) = spec.iter().find(|(c, _)| c == id).unwrap();
            let off = if h == 10 { 0 } else { 3 };
            assert_eq!(paper, v[off..off + 3], "{id} {h} s: the paper's row");
        }
        // This implementation's E_j are the reference values; the text prints them with the
        // paper's and the difference.
        let line = text
            .lines()
            .find(|l| l.starts_with(&format!("{:<8} {:>3}s", id.to_uppercase(), h)))
            .unwrap_or_else(|| panic!("no {id} {h}s line:\n{text}"));
        for j in 0..3 {
            let (p, w) = (paper[j], want[j].as_f64().unwrap());
            let got = row["this"][j].as_f64().unwrap();
            assert!(
                (got - w).abs() <= 1e-6 * w,
                "{id} {h} s E{}: {got} vs {w}",
                j + 1
            );
            let cell = format!("{p:>8.5} {w:>8.5} {:>+6.1}%", 100.0 * (w - p) / p);
            assert!(line.contains(&cell), "'{cell}' missing from: {line}");
            max_rel = max_rel.max(((w - p) / p).abs());
        }
    }
    assert!(text.contains("θ(0)"), "{text}");
    let plain = doc["max_relative_difference"].as_f64().unwrap();
    assert!((plain - max_rel).abs() < 1e-6, "{plain} vs {max_rel}");
    let fitted = doc["fitted_max_relative_difference"].as_f64().unwrap();
    assert!(fitted < plain && fitted < 0.07, "{fitted} {plain}");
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

fn bad(args: &[&str], needle: &str) {
    expect_bad(args, &[needle]);
}

#[test]
fn bad_input_exits_2_and_names_the_key_or_field() {
    bad(&["run", "--set", "ftsmc.alpah=0.5"], "ftsmc.alpah");
    bad(&["run", "--set", "smc.c=two"], "smc.c");
    bad(&["run", "--set", "q0=1e400"], "q0");
    bad(&["run", "--set", "ftsmc.alpha=1.2"], "ftsmc.alpha");
    bad(&["run", "--set", "nftsmc.l=4"], "nftsmc.l");
    bad(&["run", "--set", "noequals"], "KEY=VALUE");
    bad(&["run", "--controller", "pid"], "pid");
    bad(&["run", "--preset", "nonesuch"], "nonesuch");
    bad(
        &["run", "--scenario", "/nonexistent/scenario.json"],
        "/nonexistent/scenario.json",
    );
    bad(&["run", "--bogus"], "--bogus");
    bad(&["frobnicate"], "frobnicate");
    let bad_json = tmp("bad.json");
    std::fs::write(&bad_json, "{\"ftsmc\": {\"alpha\": 0.7,,}").unwrap();
    bad(
        &["run", "--scenario", bad_json.to_str().unwrap()],
        "malformed JSON",
    );
    let bad_key = tmp("badkey.json");
    std::fs::write(&bad_key, r#"{"ftsmc": {"alfa": 0.7}}"#).unwrap();
    bad(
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
    bad(&["run", "--url", "#v=1&ftsmc.alpha=banana"], "ftsmc.alpha");
    bad(&["run", "--url", "#v=1&bogus=1"], "bogus");
    bad(
        &["run", "--url", "#x", "--preset", "paper"],
        "--preset and --url",
    );
}

#[test]
fn help_lists_every_command_and_flag() {
    let o = smclab(&[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    for c in ["run", "link", "table2", "presets", "params", "Exit codes"] {
        assert!(out.contains(c), "no '{c}' in:\n{out}");
    }
    let o = smclab(&["run", "--help"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    for f in [
        "--preset <NAME>",
        "--url <LINK>",
        "--scenario <FILE.json>",
        "--set <KEY=VALUE>",
        "--controller <ID>",
        "--json",
        "--trace <FILE.csv>",
        "--jobs <N>",
    ] {
        assert!(out.contains(f), "no '{f}' in:\n{out}");
    }
    bad(&["run", "--jobs", "0"], "--jobs");
    bad(&["link", "--json"], "--json");
}

#[test]
fn a_links_view_keys_are_named_in_one_note_and_ignored() {
    let plain = "#v=1&preset=paper&t_end=0.2&smc.c=3";
    let viewed =
        "#v=1&view.figures=theta,tau&preset=paper&t_end=0.2&view.t=0.1&smc.c=3&view.j%01=2";
    let a = smclab(&["run", "--url", plain, "--json"]);
    let b = smclab(&["run", "--url", viewed, "--json"]);
    assert!(a.status.success() && b.status.success(), "{}", stderr(&b));
    assert_eq!(
        stdout(&a),
        stdout(&b),
        "the view changes nothing of the run"
    );
    assert!(stderr(&a).is_empty(), "{}", stderr(&a));
    let note = stderr(&b);
    assert_eq!(note.lines().count(), 1, "{note}");
    assert!(
        note.contains("note") && note.contains("view.figures, view.t, view.j\\u{1}"),
        "{note}"
    );
    // `link` writes the canonical link without them, with the same note.
    let l = smclab(&["link", "--url", viewed]);
    assert!(l.status.success(), "{}", stderr(&l));
    assert!(
        stdout(&l).ends_with("#v=1&preset=paper&t_end=0.2&smc.c=3\n"),
        "{}",
        stdout(&l)
    );
    assert_eq!(stderr(&l), note);
}
