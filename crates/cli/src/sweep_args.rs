//! The options of `smclab sweep` (clap derive; the values are checked by the
//! core's parsers, which name what is wrong).

use crate::args::{positive, ScenarioArgs};
use clap::Args;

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
    #[arg(long, value_name = "M")]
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
