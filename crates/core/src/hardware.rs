//! What the paper idealises away, as scenario data (keys `actuator.*`, `control.*`, `noise.*`):
//! actuator torque and torque-rate limits, a digital controller with its own sample time, and
//! measurement noise.
//! Every default is "off", i.e. the paper: no limit, the law evaluated at every ode3 stage,
//! exact measurements. The simulation reads them in `sim` (the general closed loop is in
//! `sim::realistic`).

use crate::value::{check, ParamError};
use crate::NJ;
use serde::{Deserialize, Serialize};

/// Actuator limits between controller and plant (keys `actuator.tau_max`, `actuator.rate_max`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Actuator {
    /// |τ_i| ≤ τmax_i (N·m); 0 = no limit (the paper).
    #[serde(with = "crate::joint")]
    pub tau_max: [f64; NJ],
    /// |τ_i(t_k) − τ_i(t_{k−1})| ≤ rmax_i h (N·m/s), after the saturation; 0 = no limit (the
    /// paper). A rate-limited actuator has a state, the torque it applies: see
    /// `sim::realistic::Extras::at_step` for when it is updated.
    #[serde(with = "crate::joint")]
    pub rate_max: [f64; NJ],
}

/// The controller's sampling (key `control.sample_time`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Sampling {
    /// Ts (s): the law is evaluated every Ts, a multiple of the step h, and its torque and the
    /// rate of its state are held in between (zero-order hold); 0 = continuous, evaluated at
    /// every ode3 stage (the paper).
    pub sample_time: f64,
}

/// Gaussian measurement noise on what the controller sees (keys `noise.*`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Noise {
    /// Standard deviation of the noise on θ_i (rad); 0 = exact (the paper).
    #[serde(with = "crate::joint")]
    pub theta: [f64; NJ],
    /// Standard deviation of the noise on θ̇_i (rad/s); 0 = exact.
    #[serde(with = "crate::joint")]
    pub theta_dot: [f64; NJ],
    /// Seed of the generator (an integer in [0, 2⁵³]): the same seed gives the same run.
    pub seed: f64,
}

/// Largest seed (every integer up to it is exact in f64 and in a share link's text).
pub const MAX_SEED: f64 = 9_007_199_254_740_992.0;

impl Actuator {
    pub fn is_off(&self) -> bool {
        self.tau_max.iter().all(|&x| x == 0.0) && !self.is_rate_limited()
    }

    /// Whether a joint's torque rate is limited (`actuator.rate_max` not all 0).
    pub fn is_rate_limited(&self) -> bool {
        self.rate_max.iter().any(|&x| x != 0.0)
    }

    pub fn validate(&self, errs: &mut Vec<ParamError>) {
        check(
            errs,
            "actuator.tau_max",
            &self.tau_max,
            |x| (0.0..=1e6).contains(&x),
            "must be in [0, 1e6] N·m (0 = no limit)",
        );
        check(
            errs,
            "actuator.rate_max",
            &self.rate_max,
            |x| (0.0..=1e9).contains(&x),
            "must be in [0, 1e9] N·m/s (0 = no limit)",
        );
    }
}

/// The rate limit of one joint over one step h: the applied torque moves from `prev` towards
/// `target` (the saturated command) by at most `rate_max`·h; `rate_max` = 0 means no limit
/// (`target` itself).
#[inline]
pub fn rate_limit(prev: f64, target: f64, rate_max: f64, h: f64) -> f64 {
    if rate_max > 0.0 {
        let d = rate_max * h;
        prev + (target - prev).clamp(-d, d)
    } else {
        target
    }
}

impl Sampling {
    pub fn is_off(&self) -> bool {
        self.sample_time == 0.0
    }

    /// Integration steps per controller sample for step `dt` (1 when continuous).
    pub fn steps_per_sample(&self, dt: f64) -> usize {
        if self.is_off() {
            1
        } else {
            let n = (self.sample_time / dt).round();
            if n.is_finite() && n >= 1.0 {
                n as usize
            } else {
                1
            }
        }
    }

    pub fn validate(&self, dt: f64, errs: &mut Vec<ParamError>) {
        let ts = self.sample_time;
        if self.is_off() {
            return;
        }
        if !(ts > 0.0 && ts <= 1.0) {
            check(
                errs,
                "control.sample_time",
                &[ts],
                |_| false,
                "must be 0 (continuous) or in (0, 1] s",
            );
            return;
        }
        let n = (ts / dt).round();
        if !(n >= 1.0 && (n * dt - ts).abs() <= 1e-9 * ts) {
            errs.push(ParamError::new(
                "control.sample_time",
                format!(
                    "Ts = {ts} s must be a whole multiple of the step h = {dt} s (e.g. {} s)",
                    crate::value::fmt_num(n.max(1.0) * dt)
                ),
            ));
        }
    }
}

impl Noise {
    pub fn is_off(&self) -> bool {
        self.theta.iter().chain(&self.theta_dot).all(|&x| x == 0.0)
    }

    pub fn validate(&self, errs: &mut Vec<ParamError>) {
        check(
            errs,
            "noise.theta",
            &self.theta,
            |x| (0.0..=1.0).contains(&x),
            "must be in [0, 1] rad",
        );
        check(
            errs,
            "noise.theta_dot",
            &self.theta_dot,
            |x| (0.0..=10.0).contains(&x),
            "must be in [0, 10] rad/s",
        );
        check(
            errs,
            "noise.seed",
            &[self.seed],
            |x| (0.0..=MAX_SEED).contains(&x) && x.fract() == 0.0,
            "must be a whole number in [0, 2^53]",
        );
    }
}
