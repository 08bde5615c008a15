//! Values printed in the paper, for comparison (inputs to tables, never used to compute).

use crate::controller::ControllerId;
use crate::NJ;

/// Table 2 of the paper: E_j = mean |e_j| (rad) over [0, 10 s] and [0, 30 s], per controller
/// (rows in [`ControllerId::ALL`] order: SMC, NFTSMC, FTSMC).
pub const TABLE2_10S: [[f64; NJ]; 3] = [
    [0.03102, 0.01946, 0.03113],
    [0.02322, 0.01284, 0.02208],
    [0.01939, 0.01037, 0.01793],
];
pub const TABLE2_30S: [[f64; NJ]; 3] = [
    [0.01077, 0.00671, 0.01082],
    [0.00774, 0.00428, 0.00737],
    [0.00646, 0.00345, 0.00597],
];

/// The paper's Table 2 row of a controller over a horizon of 10 or 30 s.
pub fn table2(id: ControllerId, horizon_s: u32) -> Option<[f64; NJ]> {
    match horizon_s {
        10 => Some(TABLE2_10S[id.index()]),
        30 => Some(TABLE2_30S[id.index()]),
        _ => None,
    }
}

/// θ(0) fitted to the paper's SMC row (EQUATIONS.md): brings the other rows within 6 %.
pub const FITTED_Q0: [f64; NJ] = [0.03172, -0.04047, 0.03161];
