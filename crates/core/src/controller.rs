//! The controller interface shared by SMC, NFTSMC and FTSMC.
//!
//! Every law has the form τ = M̂ w + Q̂θ̇ + Ĝ (EQUATIONS.md, "State space (eqs. 2–5)"): a
//! controller returns the commanded acceleration w, its sliding surface s and the derivative of
//! its own state z (the super-twisting integral v; unused by SMC and NFTSMC). The simulation owns
//! the nominal model and forms τ, so the model terms are evaluated once per stage.

use crate::{ftsmc::Ftsmc, nftsmc::Nftsmc, smc::Smc, NJ};
use serde::{Deserialize, Serialize};
use std::fmt;

/// What a controller commands at one stage.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Command {
    /// Commanded joint acceleration w (rad/s²).
    pub w: [f64; NJ],
    /// Sliding surface s.
    pub s: [f64; NJ],
    /// Derivative of the controller state z.
    pub dz: [f64; NJ],
}

/// A sliding-mode tracking law.
pub trait Controller {
    fn id(&self) -> ControllerId;
    /// The command for tracking error e = θ − θd, ė = θ̇ − θ̇d, desired acceleration θ̈d and
    /// controller state z. Must return finite values for finite inputs.
    fn command(&self, e: &[f64; NJ], de: &[f64; NJ], ddqd: &[f64; NJ], z: &[f64; NJ]) -> Command;
}

/// The three controllers of the paper.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ControllerId {
    Smc,
    Nftsmc,
    Ftsmc,
}

impl ControllerId {
    pub const ALL: [ControllerId; 3] =
        [ControllerId::Smc, ControllerId::Nftsmc, ControllerId::Ftsmc];

    /// The key prefix and the id in JSON, URLs and on the CLI.
    pub fn as_str(self) -> &'static str {
        match self {
            ControllerId::Smc => "smc",
            ControllerId::Nftsmc => "nftsmc",
            ControllerId::Ftsmc => "ftsmc",
        }
    }

    /// The name shown to users.
    pub fn label(self) -> &'static str {
        match self {
            ControllerId::Smc => "SMC",
            ControllerId::Nftsmc => "NFTSMC",
            ControllerId::Ftsmc => "FTSMC (proposed)",
        }
    }

    pub fn index(self) -> usize {
        self as usize
    }

    pub fn parse(s: &str) -> Option<Self> {
        ControllerId::ALL
            .into_iter()
            .find(|c| c.as_str().eq_ignore_ascii_case(s.trim()))
    }
}

impl fmt::Display for ControllerId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Static dispatch over the three laws (no trait object in the step loop).
#[derive(Clone, Debug, PartialEq)]
pub enum AnyController {
    Smc(Smc),
    Nftsmc(Nftsmc),
    Ftsmc(Ftsmc),
}

impl Controller for AnyController {
    fn id(&self) -> ControllerId {
        match self {
            AnyController::Smc(c) => c.id(),
            AnyController::Nftsmc(c) => c.id(),
            AnyController::Ftsmc(c) => c.id(),
        }
    }

    #[inline]
    fn command(&self, e: &[f64; NJ], de: &[f64; NJ], ddqd: &[f64; NJ], z: &[f64; NJ]) -> Command {
        match self {
            AnyController::Smc(c) => c.command(e, de, ddqd, z),
            AnyController::Nftsmc(c) => c.command(e, de, ddqd, z),
            AnyController::Ftsmc(c) => c.command(e, de, ddqd, z),
        }
    }
}
