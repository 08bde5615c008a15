//! The options of `smclab sweep` and `smclab tune` (clap derive; the values are checked by the
//! core's parsers, which name what is wrong).

use crate::args::{key_value, positive, ScenarioArgs};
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
