//! `smclab sweep`: a cell is `smclab run` of its scenario, shards concatenate to the whole
//! sweep, and every bad input exits 2 naming it.

#![allow(clippy::unwrap_used)]
mod common;
use common::*;
use serde_json::Value;

const GRID: [&str; 8] = [
    "--x",
    "ftsmc.sigma1=10:100:3",
    "--y",
    "ftsmc.alpha=0.4:0.8:2",
    "--metric",
    "e2",
    "--set",
    "t_end=1",
];

fn json_of(args: &[&str]) -> Value {
    let o = smclab(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    // No progress bar when stderr is not a terminal.
    assert_eq!(stderr(&o), "", "{args:?}");
    serde_json::from_str(&stdout(&o)).unwrap()
}

#[test]
fn every_cell_is_the_single_run_of_its_scenario_bit_for_bit() {
    let doc = json_of(&[&["sweep"], &GRID[..], &["--json"]].concat());
    let cells = doc["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 6);
    assert_eq!(doc["total_cells"], 6);
    assert_eq!(doc["controller"], "ftsmc");
    for c in cells {
        let (x, y) = (c["x"].to_string(), c["y"].to_string());
        let run = json_of(&[
            "run",
            "--set",
            "t_end=1",
            "--controller",
            "ftsmc",
            "--set",
            &format!("ftsmc.sigma1={x}"),
            "--set",
            &format!("ftsmc.alpha={y}"),
            "--json",
        ]);
        let want = &run["results"]["ftsmc"];
        // The same JSON text: the same f64, bit for bit.
        assert_eq!(
            c["mean_abs_error"].to_string(),
            want["mean_abs_error"].to_string(),
            "cell {x}, {y}"
        );
        assert_eq!(
            c["torque_total_variation"].to_string(),
            want["torque_total_variation"].to_string()
        );
        assert_eq!(
            c["value"].to_string(),
            want["mean_abs_error"][1].to_string()
        );
        assert_eq!(c["status"], "ok");
    }
    // The sweep's link names the scenario and the sweep.
    let fragment = doc["fragment"].as_str().unwrap();
    assert!(
        fragment.ends_with(
            "&sweep.x=ftsmc.sigma1:10:100:3:lin&sweep.y=ftsmc.alpha:0.4:0.8:2:lin&sweep.metric=e2"
        ),
        "{fragment}"
    );
    assert!(fragment.contains("controllers=ftsmc&t_end=1"), "{fragment}");
}

#[test]
fn shards_concatenate_to_the_whole_sweep_in_json_and_csv() {
    let whole = json_of(&[&["sweep"], &GRID[..], &["--json"]].concat());
    let whole_csv = tmp("whole.csv");
    let o = smclab(
        &[
            &["sweep"],
            &GRID[..],
            &["--csv", whole_csv.to_str().unwrap()],
        ]
        .concat(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "", "--csv alone prints nothing");
    let whole_csv = std::fs::read_to_string(whole_csv).unwrap();
    assert_eq!(whole_csv.lines().count(), 7);
    assert!(
        whole_csv.starts_with("ix,iy,ftsmc.sigma1,ftsmc.alpha,status,e2,"),
        "{whole_csv}"
    );
    let (mut cells, mut rows) = (Vec::new(), Vec::new());
    for i in 1..=4 {
        let shard = format!("{i}/4");
        let part = json_of(&[&["sweep"], &GRID[..], &["--json", "--shard", &shard]].concat());
        assert_eq!(part["shard"]["index"], i);
        cells.extend(part["cells"].as_array().unwrap().iter().cloned());
        let path = tmp(&format!("shard{i}.csv"));
        let o = smclab(
            &[
                &["sweep"],
                &GRID[..],
                &["--shard", &shard, "--csv", path.to_str().unwrap()],
            ]
            .concat(),
        );
        assert!(o.status.success(), "{}", stderr(&o));
        let text = std::fs::read_to_string(path).unwrap();
        rows.extend(text.lines().skip(1).map(str::to_string));
    }
    assert_eq!(Value::Array(cells), whole["cells"]);
    let whole_rows: Vec<String> = whole_csv.lines().skip(1).map(str::to_string).collect();
    assert_eq!(rows, whole_rows);
    // Coarse to fine: the corner cells of the 3 × 2 grid come first.
    let first: Vec<(u64, u64)> = whole["cells"].as_array().unwrap()[..2]
        .iter()
        .map(|c| (c["ix"].as_u64().unwrap(), c["iy"].as_u64().unwrap()))
        .collect();
    assert_eq!(first, [(0, 0), (2, 0)]);
}

#[test]
fn diverged_cells_are_flagged_in_the_output() {
    let doc = json_of(&[
        "sweep",
        "--x",
        "ftsmc.sigma1=10:1e5:2",
        "--y",
        "ftsmc.sigma2=40:50:1",
        "--log",
        "--set",
        "t_end=1",
        "--set",
        "dt=0.01",
        "--json",
    ]);
    assert_eq!(doc["sweep"]["metric"], "e", "the default metric");
    let cells = doc["cells"].as_array().unwrap();
    assert_eq!(cells[0]["status"], "ok");
    assert_eq!(cells[1]["status"], "diverged");
    assert_eq!(cells[1]["value"], Value::Null);
    assert!(cells[1]["diverged_at"].as_f64().unwrap() > 0.0);
}

#[test]
fn every_bad_input_exits_2_naming_it() {
    let ok_x = ["--x", "smc.c=1:2:2"];
    let ok_y = ["--y", "smc.sigma=1:2:2"];
    let ok_m = ["--metric", "e"];
    let cases: &[(&[&str], &str)] = &[
        (&["--x", "smc.gain=1:2:2"], "--x: unknown key 'smc.gain'"),
        (
            &["--x", "integrator=1:2:2"],
            "--x: the key 'integrator' is not numeric",
        ),
        (
            &["--x", "smc.c=2:1:2"],
            "--x: LO must be below HI (got LO = 2, HI = 1)",
        ),
        (&["--x", "smc.c=2:2:2"], "--x: LO must be below HI"),
        (
            &["--x", "smc.c=0:1:2", "--log"],
            "--x: a log range needs LO > 0",
        ),
        (
            &["--x", "smc.c=-1:1:2:log"],
            "--x: a log range needs LO > 0",
        ),
        (
            &["--x", "smc.c=1:2:0"],
            "--x: N must be an integer from 1 to 256 (got '0')",
        ),
        (&["--x", "smc.c=1:2:257"], "(got '257')"),
        (&["--x", "smc.c=1:2:2.5"], "(got '2.5')"),
        (&["--x", "smc.c=a:2:2"], "--x: LO: cannot read 'a'"),
        (&["--x", "smc.c=1:2"], "--x: expected KEY:LO:HI:N"),
        (&["--x", "smc.c"], "--x: expected KEY=LO:HI:N"),
        (&["--y", "smc.c=1:3:2"], "--y: 'smc.c' is given twice"),
        (&["--y", "ftsmc.sigma1=1:3:2"], "belong to two controllers"),
        (&["--metric", "rms"], "--metric: unknown metric 'rms'"),
        (&["--metric", "e4"], "--metric: unknown metric 'e4'"),
        (&["--shard", "5/4"], "--shard: expected I/N with 1 ≤ I ≤ N"),
        (&["--shard", "x"], "(got 'x')"),
        (&["--x", "smc.c=-1:1:2"], "--x: smc.c: must be"),
        (&["--set", "t_end=-1"], "t_end"),
        (&["--json", "--csv", "f.csv"], "--csv"),
        (&["--jobs", "0"], "--jobs"),
    ];
    for (extra, want) in cases {
        let mut args = vec!["sweep", "--set", "t_end=0.01"];
        let has = |flag: &str| extra.contains(&flag);
        for (flag, ok) in [("--x", ok_x), ("--y", ok_y), ("--metric", ok_m)] {
            if !has(flag) {
                args.extend(ok);
            }
        }
        args.extend(*extra);
        let o = smclab(&args);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(want), "{extra:?}: {}", stderr(&o));
        assert_eq!(stdout(&o), "", "{extra:?}");
    }
}
