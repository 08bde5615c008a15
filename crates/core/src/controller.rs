//! The controller interface shared by SMC, NFTSMC and FTSMC (the list of controllers and their
//! dispatch are in `registry`).
//!
//! Every law has the form τ = M̂ w + Q̂θ̇ + Ĝ (EQUATIONS.md, "State space (eqs. 2–5)"): a
//! controller returns the commanded acceleration w, its sliding surface s and the derivative of
//! its own state z (the super-twisting integral v; unused by SMC and NFTSMC). The simulation owns
//! the nominal model and forms τ, so the model terms are evaluated once per stage.

use crate::value::{GainKey, ParamError};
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

/// One of a law's equations, as the app's equations panel shows it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Equation {
    /// The formula, in characters the app's math font draws (M̂, θ̈, ė, Σ, ϖ, ϕ, ½, ²).
    pub text: &'static str,
    /// Where it comes from: the paper's number (`eq. 8`) or the reference it cites.
    pub source: &'static str,
    /// The gain keys it uses (`<prefix>.<name>`, each one of the law's `Gains::KEYS`).
    pub keys: &'static [&'static str],
}

/// A sliding-mode tracking law.
pub trait Controller {
    /// The command for tracking error e = θ − θd, ė = θ̇ − θ̇d, desired acceleration θ̈d and
    /// controller state z. Must return finite values for finite inputs.
    fn command(&self, e: &[f64; NJ], de: &[f64; NJ], ddqd: &[f64; NJ], z: &[f64; NJ]) -> Command;

    /// The reaching term of w at joint `i` for the surface `s` and state `z`: the part of w
    /// that drives s to 0 (with ė = 0 every other term of w but θ̈d vanishes, so there
    /// w = θ̈d + reaching; checked for every law in `tests/controllers.rs`).
    fn reaching(&self, i: usize, s: f64, z: f64) -> f64;

    /// Its equations, numbered as in the paper (or the reference it takes the law from).
    fn equations(&self) -> &'static [Equation];
}

/// A law's gains as the scenario holds them (`Scenario::<prefix>`): its keys, each a per-joint
/// value reached by key, and their validation. The registry's row of a controller names its
/// gains type; the scenario's key table, `set`/`get`, validation and repair go through this.
pub trait Gains {
    /// Its keys, `<prefix>.<name>` (the row's prefix), in PARAMETERS.md's order.
    const KEYS: &'static [GainKey];

    /// The value behind one of [`Gains::KEYS`] (`None` for any other key).
    fn field_mut(&mut self, key: &str) -> Option<&mut [f64; NJ]>;

    /// Checks ranges and combinations; every error names its key.
    fn validate(&self, errs: &mut Vec<ParamError>);

    /// The keys reset together with `key` when it fails validation (a combination such as
    /// 1 < l/q < 2); none by default.
    fn partners(_key: &str) -> &'static [&'static str] {
        &[]
    }
}
