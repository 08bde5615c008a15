//! Values printed in the paper, for comparison (inputs to tables, never used to compute).

use crate::registry::ControllerId;
use crate::NJ;

/// The paper's Table 2 row of a controller over a horizon of 10 or 30 s: E_j = mean |e_j| (rad)
/// over [0, 10 s] or [0, 30 s] (the rows are in [`crate::registry`], one per controller).
pub fn table2(id: ControllerId, horizon_s: u32) -> Option<[f64; NJ]> {
    match horizon_s {
        10 => id.info().table2_10s,
        30 => id.info().table2_30s,
        _ => None,
    }
}

/// θ(0) fitted to the paper's SMC row (EQUATIONS.md): brings the other rows within 6 %.
pub const FITTED_Q0: [f64; NJ] = [0.03172, -0.04047, 0.03161];
