//! The controller interface shared by SMC, NFTSMC and FTSMC (the list of controllers and their
//! dispatch are in `registry`).
//!
//! Every law has the form τ = M̂ w + Q̂θ̇ + Ĝ (EQUATIONS.md, "State space (eqs. 2–5)"): a
//! controller returns the commanded acceleration w, its sliding surface s and the derivative of
//! its own state z (the super-twisting integral v; unused by SMC and NFTSMC). The simulation owns
//! the nominal model and forms τ, so the model terms are evaluated once per stage.

use crate::NJ;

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
    /// The command for tracking error e = θ − θd, ė = θ̇ − θ̇d, desired acceleration θ̈d and
    /// controller state z. Must return finite values for finite inputs.
    fn command(&self, e: &[f64; NJ], de: &[f64; NJ], ddqd: &[f64; NJ], z: &[f64; NJ]) -> Command;
}
