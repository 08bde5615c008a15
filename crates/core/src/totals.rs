//! Whole-run metrics accumulated online over every integration step, so they stay exact when a
//! long run logs only every k-th step (`sim::MAX_SAMPLES`). The operations and their order are
//! those of `metrics` over the logged samples: with every step logged the results are the same
//! bit for bit.

use crate::NJ;

/// The tolerance of the settling time (rad): |e_j| stays below it from then on.
pub const SETTLE_TOL: f64 = 1e-3;

/// Sums, maxima and the settling time over every step of a run so far.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Totals {
    /// Steps accumulated (t = 0 included).
    pub count: usize,
    /// Σ |e_j|, Σ e_j², max |e_j|.
    pub sum_abs_e: [f64; NJ],
    pub sum_sq_e: [f64; NJ],
    pub max_abs_e: [f64; NJ],
    /// Σ |τ_j(k+1) − τ_j(k)| and max |τ_j| (N·m).
    pub torque_variation: [f64; NJ],
    pub peak_torque: [f64; NJ],
    /// The time from which |e_j| < [`SETTLE_TOL`] at every step since (`None` while the latest
    /// step is not below it).
    pub settled_since: [Option<f64>; NJ],
    last_tau: Option<[f64; NJ]>,
}

impl Totals {
    /// Adds the step at time t with error e and torque τ.
    #[inline]
    pub fn add(&mut self, t: f64, e: &[f64; NJ], tau: &[f64; NJ]) {
        for j in 0..NJ {
            let a = e[j].abs();
            self.sum_abs_e[j] += a;
            self.sum_sq_e[j] += a * a;
            self.max_abs_e[j] = self.max_abs_e[j].max(a);
            if let Some(prev) = self.last_tau {
                self.torque_variation[j] += (tau[j] - prev[j]).abs();
            }
            self.peak_torque[j] = f64::max(self.peak_torque[j], tau[j].abs());
            if a >= SETTLE_TOL || a.is_nan() {
                self.settled_since[j] = None;
            } else if self.settled_since[j].is_none() {
                self.settled_since[j] = Some(t);
            }
        }
        self.last_tau = Some(*tau);
        self.count += 1;
    }

    /// mean |e_j| (Table 2's E_j) over every step.
    pub fn mean_abs(&self) -> [f64; NJ] {
        self.sum_abs_e.map(|s| s / self.count.max(1) as f64)
    }

    /// mean e_j² over every step.
    pub fn mean_square(&self) -> [f64; NJ] {
        self.sum_sq_e.map(|s| s / self.count.max(1) as f64)
    }
}
