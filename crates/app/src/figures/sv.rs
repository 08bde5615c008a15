//! FTSMC's (s_j, v_j) plane per joint: the sliding variable against the super-twisting
//! integral v (eqs. 20–22: v̇ = −Σ2 sgn(s)), which spirals onto s = 0 while v settles at the
//! perturbation it cancels. FTSMC only (the other laws have no v); pale in the reaching
//! phase, full in the sliding phase (|s_j| ≤ 0.02 rad/s, `theory::phase`).

use super::plane::Plane;
use smclab_core::{ControllerId, Run};

fn s_v(r: &Run, k: usize, j: usize) -> [f64; 2] {
    [r.s[k][j], r.z[k][j]]
}

pub static FIGURE: Plane = Plane {
    key: "sv",
    title: "FTSMC only: (s, v) super-twisting",
    short: "s–v",
    about: "FTSMC's sliding variable s against its super-twisting integral v over the time \
            window. Pale: reaching phase; full: sliding phase, |s| ≤ 0.02 (theory::phase). \
            The dot is the playback time. Zoom the time series to the first second to see the \
            spiral onto s = 0.",
    x_label: "s (rad/s)",
    y_label: "v (rad/s²)",
    value: s_v,
    only: Some((ControllerId::Ftsmc, "The (s, v) plane of super-twisting")),
    curve: None,
};
