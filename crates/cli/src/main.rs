//! `smclab`: run the paper's scenarios from the command line, reproduce Table 2, export traces.
//!
//! Exit codes: 0 success, 2 bad input (unknown key, bad value, invalid scenario, missing or
//! malformed file, bad arguments), 1 failure to write output.

use smclab_core::metrics::{error_stats, Summary};
use smclab_core::params::{fmt_num, join_errors, ParamError, PARAMS};
use smclab_core::run::runs_to_csv;
use smclab_core::{paper, presets, simulate, Run, Scenario};
use std::process::ExitCode;

const USAGE: &str = "\
smclab — sliding-mode control of a 3-DOF PUMA560 (Doan et al., Appl. Sci. 2020)

USAGE:
    smclab run [--preset NAME] [--scenario FILE.json] [--set KEY=VALUE]... [--controller ID]...
               [--json] [--trace FILE.csv] [--jobs N]
    smclab link [same options as run]
    smclab table2 [--json]
    smclab presets
    smclab params
    smclab help

run       simulate the scenario (default: the paper preset) with each controller and print
          Table 2's E_j = mean |e_j| over [0, t_end] with the other metrics
          --preset NAME        start from a built-in preset (see `smclab presets`)
          --url LINK           start from a share link or its fragment (as the web tuner's)
          --scenario FILE      apply a JSON scenario file (keys as in `smclab params`)
          --set KEY=VALUE      set one key, e.g. --set ftsmc.alpha=0.75 --set q0=0.1,0,0
          --controller ID      smc, nftsmc or ftsmc; repeat to pick several (default: the scenario's)
          --json               print one JSON object instead of a table
          --trace FILE.csv     write every logged sample of every run as CSV
          --jobs N             run on N threads (default: one per controller)
link      print the share link of the scenario the options describe
table2    the paper's Table 2 beside this implementation's, cell by cell
presets   list the built-in scenarios
params    list every key with its symbol, unit and meaning
";

thread_local! {
    /// Everything for stdout, written at the end in one go: a closed pipe (`smclab … | head`)
    /// then ends the output quietly instead of panicking inside `println!`.
    static OUT: std::cell::RefCell<String> = const { std::cell::RefCell::new(String::new()) };
}

fn out_push(s: &str) {
    OUT.with(|o| o.borrow_mut().push_str(s));
}

macro_rules! outln {
    () => {
        out_push("\n")
    };
    ($($t:tt)*) => {
        out_push(&format!("{}\n", format_args!($($t)*)))
    };
}

/// Writes the buffered stdout; a broken pipe is not an error worth reporting.
fn flush_out() -> Result<(), std::io::Error> {
    use std::io::Write;
    let text = OUT.with(|o| std::mem::take(&mut *o.borrow_mut()));
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|_| stdout.flush())
    {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        r => r,
    }
}

/// A failure with its exit code.
struct Fail {
    code: u8,
    msg: String,
}

fn bad(msg: impl Into<String>) -> Fail {
    Fail {
        code: 2,
        msg: msg.into(),
    }
}

fn bad_params(errs: &[ParamError]) -> Fail {
    bad(join_errors(errs))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = real_main(&args).and_then(|()| {
        flush_out().map_err(|e| Fail {
            code: 1,
            msg: format!("writing stdout: {e}"),
        })
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            for line in f.msg.lines() {
                eprintln!("smclab: error: {line}");
            }
            if f.code == 2 {
                eprintln!("(see `smclab help`)");
            }
            ExitCode::from(f.code)
        }
    }
}

fn real_main(args: &[String]) -> Result<(), Fail> {
    let (cmd, rest) = match args.split_first() {
        Some((c, r)) => (c.as_str(), r),
        None => ("help", &[][..]),
    };
    match cmd {
        "run" => cmd_run(rest),
        "link" => {
            let a = parse_run_args(rest)?;
            outln!("{}", smclab_core::share::link(BASE_URL, &a.scenario));
            Ok(())
        }
        "table2" => cmd_table2(rest),
        "presets" => {
            for p in presets::all() {
                outln!("{:<14} {}\n{:<14} {}\n", p.name, p.title, "", p.description);
            }
            Ok(())
        }
        "params" => {
            for p in PARAMS {
                let unit = if p.unit.is_empty() {
                    String::new()
                } else {
                    format!(" [{}]", p.unit)
                };
                let def = Scenario::paper().get(p.key).unwrap_or_default();
                outln!(
                    "{:<22} {:<5}{unit}  (paper: {def})\n{:<22} {}",
                    p.key,
                    p.symbol,
                    "",
                    p.doc
                );
            }
            Ok(())
        }
        "help" | "--help" | "-h" => {
            out_push(USAGE);
            Ok(())
        }
        other => Err(bad(format!("unknown command '{other}'"))),
    }
}

/// Where `scripts/serve.sh` serves the tuner.
const BASE_URL: &str = "http://127.0.0.1:8080/";

struct RunArgs {
    scenario: Scenario,
    json: bool,
    trace: Option<String>,
    jobs: Option<usize>,
}

fn parse_run_args(args: &[String]) -> Result<RunArgs, Fail> {
    let mut preset: Option<String> = None;
    let mut url: Option<String> = None;
    let mut files = Vec::new();
    let mut sets = Vec::new();
    let mut controllers = Vec::new();
    let (mut json, mut trace, mut jobs) = (false, None, None);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let (flag, inline) = match a.split_once('=') {
            Some((f, v)) if f.starts_with("--") => (f, Some(v.to_string())),
            _ => (a.as_str(), None),
        };
        let mut value = |name: &str| -> Result<String, Fail> {
            inline
                .clone()
                .or_else(|| it.next().cloned())
                .ok_or_else(|| bad(format!("{name} needs a value")))
        };
        match flag {
            "--preset" => preset = Some(value("--preset")?),
            "--url" => url = Some(value("--url")?),
            "--scenario" => files.push(value("--scenario")?),
            "--set" => sets.push(value("--set")?),
            "--controller" => controllers.push(value("--controller")?),
            "--trace" => trace = Some(value("--trace")?),
            "--json" => json = true,
            "--jobs" => {
                let v = value("--jobs")?;
                jobs = Some(
                    v.parse::<usize>()
                        .ok()
                        .filter(|&n| n >= 1)
                        .ok_or_else(|| bad(format!("--jobs: '{v}' is not a positive integer")))?,
                );
            }
            _ => return Err(bad(format!("unknown argument '{a}'"))),
        }
    }
    let mut scn = match (&preset, &url) {
        (Some(_), Some(_)) => return Err(bad("--preset and --url both choose the base: give one")),
        (None, Some(link)) => {
            let d = smclab_core::share::decode(link);
            if !d.rejected.is_empty() {
                return Err(bad(format!(
                    "--url: the link was not used as given:\n{}",
                    join_errors(&d.rejected)
                )));
            }
            d.scenario
        }
        (None, None) => Scenario::paper(),
        (Some(name), None) => presets::get(name).map(|p| p.scenario()).ok_or_else(|| {
            bad(format!(
                "--preset: unknown preset '{name}' (one of: {})",
                presets::names().join(", ")
            ))
        })?,
    };
    for f in &files {
        let text = std::fs::read_to_string(f).map_err(|e| bad(format!("--scenario {f}: {e}")))?;
        let value: serde_json::Value = serde_json::from_str(&text)
            .map_err(|e| bad(format!("--scenario {f}: malformed JSON: {e}")))?;
        if !value.is_object() {
            return Err(bad(format!(
                "--scenario {f}: expected a JSON object of keys and values"
            )));
        }
        let mut errs = Vec::new();
        scn.apply_json_value(&value, &mut errs);
        if !errs.is_empty() {
            return Err(bad(format!("--scenario {f}:\n{}", join_errors(&errs))));
        }
    }
    for kv in &sets {
        let (k, v) = kv
            .split_once('=')
            .ok_or_else(|| bad(format!("--set '{kv}': expected KEY=VALUE")))?;
        let k = k.trim();
        if k == "preset" {
            let base = presets::get(v.trim()).ok_or_else(|| {
                bad(format!(
                    "preset: unknown preset '{v}' (one of: {})",
                    presets::names().join(", ")
                ))
            })?;
            scn = base.scenario();
            continue;
        }
        scn.set(k, v).map_err(|e| bad_params(&[e]))?;
    }
    if !controllers.is_empty() {
        scn.set("controllers", &controllers.join(","))
            .map_err(|e| bad(format!("--controller: {}", e.message)))?;
    }
    scn.validate().map_err(|e| bad_params(&e))?;
    Ok(RunArgs {
        scenario: scn,
        json,
        trace,
        jobs,
    })
}

/// Runs the scenario's controllers, in parallel on `jobs` threads (default: one thread per
/// controller, which the OS time-slices evenly over the cores; the core has no threads).
fn run_all(scn: &Scenario, jobs: Option<usize>) -> Result<Vec<Run>, Fail> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    let n = scn.controllers.len();
    let jobs = jobs.unwrap_or(n).clamp(1, n.max(1));
    let next = AtomicUsize::new(0);
    let mut all: Vec<(usize, Result<Run, Vec<ParamError>>)> = std::thread::scope(|s| {
        let worker = || {
            let mut mine = Vec::new();
            while let Some(&id) = scn.controllers.get(next.fetch_add(1, Ordering::Relaxed)) {
                let i = scn.controllers.iter().position(|&c| c == id).unwrap_or(0);
                mine.push((i, simulate(scn, id)));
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
        .map(|(_, r)| r.map_err(|e| bad_params(&e)))
        .collect()
}

fn cmd_run(args: &[String]) -> Result<(), Fail> {
    let a = parse_run_args(args)?;
    let runs = run_all(&a.scenario, a.jobs)?;
    if let Some(path) = &a.trace {
        std::fs::write(path, runs_to_csv(&runs)).map_err(|e| Fail {
            code: 1,
            msg: format!("--trace {path}: {e}"),
        })?;
    }
    if a.json {
        let mut results = serde_json::Map::new();
        for r in &runs {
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
            "scenario": a.scenario,
            "fragment": smclab_core::share::encode(&a.scenario),
            "results": results,
        });
        outln!("{}", serde_json::to_string_pretty(&doc).unwrap_or_default());
    } else {
        print_table(&a.scenario, &runs);
    }
    Ok(())
}

fn fmt_e(x: f64) -> String {
    format!("{x:.5e}")
}

fn print_table(scn: &Scenario, runs: &[Run]) {
    let t_end = scn.steps() as f64 * scn.dt;
    outln!(
        "preset {} · T = {} s · h = {} s · {} · θ(0) = {}",
        scn.preset,
        fmt_num(t_end),
        fmt_num(scn.dt),
        scn.integrator.as_str(),
        scn.get("q0").unwrap_or_default()
    );
    outln!();
    outln!(
        "{:<18} {:>12} {:>12} {:>12}   {:>12} {:>12} {:>12}",
        "controller",
        "E1 [rad]",
        "E2 [rad]",
        "E3 [rad]",
        "ss max|e1|",
        "ss max|e2|",
        "ss max|e3|"
    );
    for r in runs {
        let Some(s) = Summary::of(r) else { continue };
        outln!(
            "{:<18} {:>12} {:>12} {:>12}   {:>12} {:>12} {:>12}",
            r.controller.label(),
            fmt_e(s.mean_abs_error[0]),
            fmt_e(s.mean_abs_error[1]),
            fmt_e(s.mean_abs_error[2]),
            fmt_e(s.steady_max_abs_error[0]),
            fmt_e(s.steady_max_abs_error[1]),
            fmt_e(s.steady_max_abs_error[2]),
        );
    }
    outln!();
    outln!(
        "{:<18} {:>38}   {:>38}",
        "controller",
        "torque total variation τ1 τ2 τ3 [N·m]",
        "peak |τ| [N·m]"
    );
    for r in runs {
        let Some(s) = Summary::of(r) else { continue };
        let tv = s
            .torque_total_variation
            .map(|x| format!("{x:.4e}"))
            .join(" ");
        let pk = s.peak_torque.map(|x| format!("{x:.2}")).join(" ");
        outln!("{:<18} {:>38}   {:>38}", r.controller.label(), tv, pk);
    }
    outln!();
    for r in runs {
        let Some(s) = Summary::of(r) else { continue };
        let settle = s
            .settling_time
            .map(|t| t.map_or("never".to_string(), |t| format!("{t:.3} s")))
            .join(", ");
        let status = match r.diverged() {
            Some((t, why)) => format!("DIVERGED at t = {t:.3} s: {why}"),
            None => "finished".into(),
        };
        outln!(
            "{:<18} |e| < {} rad from: {settle}; {status}",
            r.controller.label(),
            fmt_num(s.settle_tol)
        );
    }
    outln!(
        "\nsteady state (ss) = [{}, {}] s",
        fmt_num(metrics_ss(t_end)),
        fmt_num(t_end)
    );
}

fn metrics_ss(t_end: f64) -> f64 {
    smclab_core::metrics::steady_start(t_end)
}

fn cmd_table2(args: &[String]) -> Result<(), Fail> {
    let json = match args {
        [] => false,
        [a] if a == "--json" => true,
        _ => return Err(bad(format!("table2: unexpected arguments {args:?}"))),
    };
    let scn = Scenario::paper();
    let runs = run_all(&scn, None)?;
    let mut fitted = scn.clone();
    fitted.q0 = paper::FITTED_Q0;
    let fitted_runs = run_all(&fitted, None)?;
    let e = |r: &Run, t: f64| {
        error_stats(r, 0.0, t)
            .map(|s| s.mean_abs)
            .unwrap_or([f64::NAN; 3])
    };
    let max_rel = |rs: &[Run]| {
        rs.iter()
            .flat_map(|r| {
                [10u32, 30].into_iter().flat_map(move |h| {
                    let p = paper::table2(r.controller, h).unwrap_or([f64::NAN; 3]);
                    let o = e(r, h as f64);
                    (0..3).map(move |j| ((o[j] - p[j]) / p[j]).abs())
                })
            })
            .fold(0.0, f64::max)
    };
    if json {
        let mut rows = Vec::new();
        for r in &runs {
            for h in [10u32, 30] {
                rows.push(serde_json::json!({
                    "controller": r.controller.as_str(),
                    "horizon_s": h,
                    "paper": paper::table2(r.controller, h),
                    "this": e(r, h as f64),
                }));
            }
        }
        let doc = serde_json::json!({
            "rows": rows,
            "q0": scn.q0,
            "max_relative_difference": max_rel(&runs),
            "fitted_q0": paper::FITTED_Q0,
            "fitted_max_relative_difference": max_rel(&fitted_runs),
        });
        outln!("{}", serde_json::to_string_pretty(&doc).unwrap_or_default());
        return Ok(());
    }
    outln!("Table 2: E_j = mean |e_j| (rad) over the logged samples of [0, T]; paper preset, θ(0) = 0\n");
    outln!(
        "{:<8} {:>4}  {:>8} {:>8} {:>7}  {:>8} {:>8} {:>7}  {:>8} {:>8} {:>7}",
        "",
        "T",
        "E1 paper",
        "E1 here",
        "Δ",
        "E2 paper",
        "E2 here",
        "Δ",
        "E3 paper",
        "E3 here",
        "Δ"
    );
    for r in &runs {
        for h in [10u32, 30] {
            let p = paper::table2(r.controller, h).unwrap_or([f64::NAN; 3]);
            let o = e(r, h as f64);
            let mut line = format!("{:<8} {:>3}s", r.controller.as_str().to_uppercase(), h);
            for j in 0..3 {
                line.push_str(&format!(
                    "  {:>8.5} {:>8.5} {:>+6.1}%",
                    p[j],
                    o[j],
                    100.0 * (o[j] - p[j]) / p[j]
                ));
            }
            outln!("{line}");
        }
    }
    let q = paper::FITTED_Q0;
    outln!(
        "\nThe paper does not state θ(0): 0 is used, and every cell is {:.0}–{:.0} % above the paper's with its ordering \
FTSMC < NFTSMC < SMC; θ(0) = ({}, {}, {}) rad, fitted to the SMC row, brings the largest difference down to {:.1} %.",
        100.0 * min_rel(&runs, &e),
        100.0 * max_rel(&runs),
        q[0],
        q[1],
        q[2],
        100.0 * max_rel(&fitted_runs)
    );
    Ok(())
}

fn min_rel(runs: &[Run], e: &dyn Fn(&Run, f64) -> [f64; 3]) -> f64 {
    let mut m = f64::INFINITY;
    for r in runs {
        for h in [10u32, 30] {
            let p = paper::table2(r.controller, h).unwrap_or([f64::NAN; 3]);
            let o = e(r, h as f64);
            for j in 0..3 {
                m = m.min(((o[j] - p[j]) / p[j]).abs());
            }
        }
    }
    m
}
