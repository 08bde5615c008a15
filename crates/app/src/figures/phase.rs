//! The phase portrait (e_j, ė_j) per joint, with each controller's manifold s = 0 drawn dashed
//! from the running scenario's gains through the law's own s (`theory::manifold_curve`:
//! SMC's line ė = −c e, NFTSMC's e + ϖ⁻¹ sig(ė)^{l/q} = 0, FTSMC's ė = −A(e)e − B(e)|e|^α sgn(e)
//! of eq. 10), so it moves when a gain changes. The trajectory is pale in the reaching phase
//! and full in the sliding phase: a sample slides when |s_j| ≤ 0.02 (the run's logged s,
//! `theory::phase` with `DEFAULT_SLIDING_TOL`, in s's units: rad/s for SMC and FTSMC, rad for
//! NFTSMC), the criterion `smclab theory` uses.

use super::plane::Plane;
use smclab_core::registry::AnyController;
use smclab_core::theory::manifold_curve;
use smclab_core::Run;

fn e_de(r: &Run, k: usize, j: usize) -> [f64; 2] {
    [r.e[k][j], r.de[k][j]]
}

/// Points of the manifold over the plot's e range, dense near e = 0 where NFTSMC's and
/// FTSMC's curves are steepest.
fn manifold(law: &AnyController, j: usize, lo: f64, hi: f64) -> Vec<[f64; 2]> {
    manifold_curve(law, j, lo, hi, 257)
}

pub static FIGURE: Plane = Plane {
    key: "phase",
    title: "Phase portrait (e, ė); dashed: s = 0",
    short: "e–ė",
    about: "Each controller's trajectory (e, ė) over the time window, and its manifold s = 0 \
            (dashed) from the current gains. Pale: reaching phase; full: sliding phase, \
            |s| ≤ 0.02 (theory::phase). The dot is the playback time.",
    x_label: "e (rad)",
    y_label: "ė (rad/s)",
    value: e_de,
    only: None,
    curve: Some(("manifold", manifold)),
};
