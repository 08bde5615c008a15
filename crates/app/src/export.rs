//! Export: the current runs' traces as CSV (exactly what `smclab run --trace` writes for the
//! same scenario: `smclab_core::run::runs_to_csv`), the scenario as JSON, and a PNG of the
//! window. How a file leaves the app (a download on the web, a file in the working directory
//! natively) is `platform::save_file`.

use crate::runs::Runs;
use smclab_core::Run;

/// The CSV of the runs on screen, in the scenario's controller order. `None` while a run is
/// being recomputed (the traces would mix two scenarios).
pub fn csv(runs: &Runs) -> Option<String> {
    if runs.busy() {
        return None;
    }
    let list: Vec<&Run> = runs
        .scenario
        .controllers
        .iter()
        .filter_map(|&c| runs.slot(c).run.as_deref())
        .collect();
    if list.len() != runs.scenario.controllers.len() {
        return None;
    }
    Some(smclab_core::run::runs_to_csv(list))
}

/// A file name stem from a preset name (letters, digits, `-`, `_`).
pub fn file_stem(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '-'
            }
        })
        .collect();
    let s = s.trim_matches('-').to_string();
    if s.is_empty() {
        "scenario".into()
    } else {
        s.chars().take(60).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use smclab_core::{ControllerId, Scenario, Simulator};

    #[test]
    fn the_csv_is_the_cli_trace_of_the_same_scenario() {
        let mut scn = Scenario::paper();
        scn.t_end = 0.2;
        scn.controllers = vec![ControllerId::Ftsmc, ControllerId::Smc];
        let mut runs = Runs::new(scn.clone());
        assert_eq!(csv(&runs), None, "not while computing");
        while runs.work(50.0) {}
        let got = csv(&runs).expect("csv");
        // What the CLI does: one simulation per controller, in the scenario's order.
        let want: Vec<Run> = scn
            .controllers
            .iter()
            .map(|&c| {
                let mut s = Simulator::new(&scn, c).expect("valid");
                while !s.advance(10_000) {}
                s.into_run()
            })
            .collect();
        assert_eq!(got, smclab_core::run::runs_to_csv(&want));
        assert_eq!(
            got.lines().count(),
            1 + 2 * 201,
            "header + 201 samples per run"
        );
    }

    #[test]
    fn names() {
        assert_eq!(file_stem("my gains: α=0.7"), "my-gains----0-7");
        assert_eq!(file_stem("///"), "scenario");
    }
}
