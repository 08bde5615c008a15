//! # smclab-core
//!
//! The physics and the control of Doan et al., "A Novel Fast Terminal Sliding Mode Tracking
//! Control Methodology for Robot Manipulators" (Appl. Sci. 2020), written once for native and
//! `wasm32-unknown-unknown`. Equation numbers in comments are the paper's; the signs follow
//! `shared/spec/EQUATIONS.md`.
//!
//! Data flow: [`Scenario`] → [`Simulator`] (one per controller) → [`Run`] → [`metrics`].
//! No UI, no I/O, no clocks, no threads: the same scenario gives the same run, bit for bit.

pub mod checks;
pub mod controller;
pub mod flat;
pub mod ftsmc;
pub mod gauss;
pub mod hardware;
pub mod integrator;
pub mod job;
pub mod joint;
pub mod json;
pub mod kinematics;
pub mod lesson;
pub mod load;
pub mod math;
pub mod metrics;
pub mod model;
pub mod nftsmc;
pub mod objective;
pub mod paper;
pub mod params;
pub mod perturbation;
pub mod plant;
pub mod preset_files;
pub mod presets;
pub mod registry;
pub mod run;
pub mod scenario;
pub mod share;
pub mod sim;
pub mod smc;
pub mod sweep;
pub mod theory;
pub mod totals;
pub mod trajectory;
pub mod tune;
pub mod value;

pub use controller::{Command, Controller};
pub use integrator::Integrator;
pub use joint::J3;
pub use metrics::{JointStats, Summary};
pub use model::{Dynamics, Puma560};
pub use registry::{AnyController, ControllerId, ControllerInfo, GainsMut, GainsRef};
pub use run::{Run, RunStatus};
pub use scenario::Scenario;
pub use sim::{simulate, simulate_metrics, Simulator};

/// Number of actuated joints of the model (PUMA560 joints 1–3; the wrist is locked at 0).
pub const NJ: usize = 3;
