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
    /// Map a metric over a grid of two keys' values, one run per cell, on all cores
    Sweep(SweepArgs),
    /// Search free gains for the least cost (seeded Nelder–Mead on log-gains)
    Tune(TuneArgs),
    /// The lessons (assets/lessons/): list them, or check every step and claim
    #[command(subcommand)]
    Lesson(LessonCommand),
}

#[derive(Debug, Subcommand)]
pub enum LessonCommand {
    /// List the shipped lessons
    List,
    /// Check that every step's scenario is valid and every claim holds (exit 2 naming the
    /// lesson, step and claim that fails); all shipped lessons, one by name, or a lesson file
    Check {
        /// A shipped lesson's name (see `smclab lesson list`) or a lesson FILE.json
        #[arg(value_name = "NAME|FILE.json")]
        name: Option<String>,
    },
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

// `smclab sweep` and `smclab tune` (values checked by the core's parsers, which name what is
// wrong).

#[derive(Debug, Args)]
pub struct SweepArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// The x axis: a numeric key, its range and number of values (1–256), e.g.
    /// ftsmc.sigma1=10:100:64; append :log for a log scale on this axis only
    #[arg(long, value_name = "KEY=LO:HI:N")]
    pub x: String,
    /// The y axis, as --x
    #[arg(long, value_name = "KEY=LO:HI:N")]
    pub y: String,
    /// Space both axes' values logarithmically (LO > 0)
    #[arg(long)]
    pub log: bool,
    /// What each cell shows: e (Table 2's E_j, mean of the joints), mse, ss_max (steady-state
    /// max |e|), settle (convergence time), tv (torque total variation, chattering), peak
    /// (peak torque); append a joint 1–3 for one joint (e2, tv1)
    #[arg(long, value_name = "M", default_value = "e")]
    pub metric: String,
    /// Print one JSON object (the cells in computation order, coarse to fine)
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// Write the cells as CSV to FILE (one row per cell, in computation order)
    #[arg(long, value_name = "FILE.csv")]
    pub csv: Option<String>,
    /// Compute only the I-th of N equal slices of the cells (1 ≤ I ≤ N); the N outputs'
    /// cells, in order, are the whole sweep's
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// Run on N threads (default: one per core)
    #[arg(long, value_name = "N", value_parser = positive)]
    pub jobs: Option<usize>,
}

#[derive(Debug, Args)]
pub struct TuneArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// A free gain and its bounds, e.g. ftsmc.sigma1=5:200 (searched on a log scale when
    /// LO > 0); repeatable. The other keys keep the scenario's values
    #[arg(long = "free", value_name = "KEY=LO:HI", value_parser = key_value, required = true)]
    pub free: Vec<(String, String)>,
    /// The cost: metric=weight pairs (metrics as `smclab sweep --metric`), each metric divided
    /// by its value on the starting run, e.g. e=1,tv=0.1
    #[arg(long, value_name = "M=W,…", default_value = "e=1")]
    pub cost: String,
    /// Seed of the initial simplex, the restarts and the perturbed plants
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// The cost over N perturbed plants drawn with the seed: plant.inertia_scale and
    /// plant.gravity_scale × U[0.8, 1.2], friction and disturbance × U[0.5, 1.5] per joint
    #[arg(long, value_name = "N", value_parser = positive)]
    pub robust: Option<usize>,
    /// How --robust aggregates the plants' costs: mean or worst
    #[arg(long, value_name = "HOW", default_value = "mean")]
    pub aggregate: String,
    /// Cost evaluations allowed (each is one run, or N with --robust)
    #[arg(long, value_name = "N", value_parser = positive, default_value_t = 100)]
    pub budget: usize,
    /// Print one JSON object instead of text
    #[arg(long)]
    pub json: bool,
    /// Run on N threads (default: one per core)
    #[arg(long, value_name = "N", value_parser = positive)]
    pub jobs: Option<usize>,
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
