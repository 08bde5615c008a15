//! The command line, declared with clap's derive: commands, flags and their help text.

use clap::{Args, Parser, Subcommand};

/// smclab — sliding-mode control of a 3-DOF PUMA560 (Doan et al., Appl. Sci. 2020)
#[derive(Debug, Parser)]
#[command(name = "smclab", version)]
#[command(after_help = EXIT_CODES)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
}

pub const EXIT_CODES: &str = "\
Exit codes: 0 success; 2 bad input (unknown key, bad value, invalid scenario, missing, unreadable,
oversized or malformed file, link without a scenario, bad arguments); 1 output that could not be
written (a closed pipe, as in `smclab run | head`, ends the output quietly with 0).";

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Simulate the scenario (default: the paper preset) with each controller and print
    /// Table 2's E_j = mean |e_j| over [0, t_end] with the other metrics
    Run(RunArgs),
    /// Print the share link of the scenario the options describe
    Link(ScenarioArgs),
    /// The paper's Table 2 beside this implementation's, cell by cell
    Table2 {
        /// Print one JSON object instead of a table
        #[arg(long)]
        json: bool,
    },
    /// List the built-in scenarios
    Presets,
    /// List every key with its symbol, unit and meaning
    Params,
    /// The paper's conditions against the runs, per joint: eq. 23's admissible K beside the
    /// measured K with a verdict, eq. 15's bound beside the measured reaching and convergence
    /// times
    Theory(TheoryArgs),
}

/// Where the scenario comes from: a base (`--preset`, `--url` or `--set preset=NAME`, else
/// the paper preset), then the files, then the other `--set` keys, then `--controller`.
#[derive(Debug, Args)]
pub struct ScenarioArgs {
    /// Start from a built-in preset (see `smclab presets`)
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
    /// Start from a share link or its fragment (as the web tuner's)
    #[arg(long, value_name = "LINK")]
    pub url: Option<String>,
    /// Apply a JSON scenario file (keys as in `smclab params`; at most 2 MiB); repeatable
    #[arg(long = "scenario", value_name = "FILE.json")]
    pub files: Vec<String>,
    /// Set one key, e.g. --set ftsmc.alpha=0.75 --set q0=0.1,0,0; repeatable.
    /// `--set preset=NAME` means `--preset NAME`: it picks the base, before every other key
    #[arg(long = "set", value_name = "KEY=VALUE", value_parser = key_value)]
    pub sets: Vec<(String, String)>,
    /// smc, nftsmc or ftsmc; repeat to pick several (default: the scenario's)
    #[arg(long = "controller", value_name = "ID")]
    pub controllers: Vec<String>,
}

#[derive(Debug, Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Print one JSON object instead of a table
    #[arg(long)]
    pub json: bool,
    /// Write every logged sample of every run as CSV
    #[arg(long, value_name = "FILE.csv")]
    pub trace: Option<String>,
    /// Run on N threads (default: one per controller)
    #[arg(long, value_name = "N", value_parser = positive)]
    pub jobs: Option<usize>,
}

#[derive(Debug, Args)]
pub struct TheoryArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// The sliding criterion: a sample is in the sliding phase when |s_i| ≤ TOL
    #[arg(long, value_name = "TOL", default_value_t = smclab_core::theory::DEFAULT_SLIDING_TOL)]
    pub tol: f64,
    /// Print one JSON object instead of a table
    #[arg(long)]
    pub json: bool,
    /// Run on N threads (default: one per controller)
    #[arg(long, value_name = "N", value_parser = positive)]
    pub jobs: Option<usize>,
}

fn key_value(s: &str) -> Result<(String, String), String> {
    let (k, v) = s.split_once('=').ok_or("expected KEY=VALUE")?;
    Ok((k.trim().to_string(), v.to_string()))
}

fn positive(s: &str) -> Result<usize, String> {
    s.parse::<usize>()
        .ok()
        .filter(|&n| n >= 1)
        .ok_or_else(|| "not a positive integer".to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn the_declaration_is_consistent() {
        Cli::command().debug_assert();
    }
}
