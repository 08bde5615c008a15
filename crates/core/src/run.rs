//! A run: the logged traces of one controller on one scenario, and how it ended.

use crate::registry::ControllerId;
use crate::totals::Totals;
use crate::NJ;
use serde::{Deserialize, Serialize};

/// How a run ended (or that it is still being computed).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "state", rename_all = "lowercase")]
pub enum RunStatus {
    /// Being computed (`Simulator::advance` resumes it).
    Running,
    /// Reached t_end.
    Finished,
    /// Left the finite, physically meaningful state space at `t`; samples stop before it.
    Diverged { t: f64, reason: String },
}

/// What a run logs at each of its samples (`sim::Simulator::with_logging`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Logging {
    /// Every column of [`Run`]: for the views, the exports and the theory checks.
    Full,
    /// Only `t` and `e`, what the metrics (`Summary::of`) read besides the whole-run totals;
    /// the other columns stay empty. For the callers that show metrics and no trace (the CLI's
    /// tables, sweeps, the tuner, the browser's workers): a 30 s run keeps 1 MB instead of
    /// 9 MB. What is integrated does not depend on it, so the metrics are the same bits as
    /// [`Logging::Full`]'s (tested).
    Metrics,
}

/// Logged samples at every `stride`-th major step t = 0, k·h, 2k·h, … (columnar, one entry per
/// sample). `stride` is 1 (every step) unless the horizon has more than `sim::MAX_SAMPLES`
/// steps; [`Run::totals`] covers every step either way. A run simulated with
/// [`Logging::Metrics`] logs only `t` and `e` (its other columns are empty).
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    pub controller: ControllerId,
    /// Time between logged samples (s): the integration step h × `stride`.
    pub dt: f64,
    /// Integration steps per logged sample (1 up to `sim::MAX_SAMPLES` steps).
    pub stride: usize,
    /// Samples the run will have when finished (⌊T/(h·stride)⌋ + 1).
    pub planned_samples: usize,
    pub t: Vec<f64>,
    /// θd, θ̇d (rad, rad/s)
    pub qd: Vec<[f64; NJ]>,
    pub dqd: Vec<[f64; NJ]>,
    /// θ, θ̇ (rad, rad/s)
    pub q: Vec<[f64; NJ]>,
    pub dq: Vec<[f64; NJ]>,
    /// e = θ − θd, ė = θ̇ − θ̇d
    pub e: Vec<[f64; NJ]>,
    pub de: Vec<[f64; NJ]>,
    /// τ (N·m), evaluated at the sample (the first stage of the step that starts there)
    pub tau: Vec<[f64; NJ]>,
    /// Sliding surface s (as the controller computed it: from its measurements, at its sample)
    pub s: Vec<[f64; NJ]>,
    /// Controller state z (FTSMC: the super-twisting integral v; 0 otherwise)
    pub z: Vec<[f64; NJ]>,
    /// The lumped perturbation D = −M̂⁻¹Δu the run met (eqs. 2–5; rad/s²): θ̈ = w + D, where w
    /// is the acceleration the applied torque commands through the nominal model
    pub d: Vec<[f64; NJ]>,
    /// The controller's commanded torque (N·m); `tau` is the applied one, after the actuator
    /// limit (`actuator.tau_max`; equal without it)
    pub tau_cmd: Vec<[f64; NJ]>,
    /// Whole-run metrics over every integration step, logged or not (exact for any stride).
    pub totals: Totals,
    pub status: RunStatus,
}

impl Run {
    /// An empty run with room for `n` samples of what `logging` keeps.
    pub(crate) fn with_capacity(
        controller: ControllerId,
        dt: f64,
        stride: usize,
        n: usize,
        logging: Logging,
    ) -> Run {
        let full = if logging == Logging::Full { n } else { 0 };
        let v = || Vec::with_capacity(full);
        Run {
            controller,
            dt,
            stride,
            planned_samples: n,
            t: Vec::with_capacity(n),
            qd: v(),
            dqd: v(),
            q: v(),
            dq: v(),
            e: Vec::with_capacity(n),
            de: v(),
            tau: v(),
            s: v(),
            z: v(),
            d: v(),
            tau_cmd: v(),
            totals: Totals::default(),
            status: RunStatus::Running,
        }
    }

    pub fn len(&self) -> usize {
        self.t.len()
    }

    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Time of the last logged sample.
    pub fn t_last(&self) -> f64 {
        self.t.last().copied().unwrap_or(0.0)
    }

    pub fn diverged(&self) -> Option<(f64, &str)> {
        match &self.status {
            RunStatus::Diverged { t, reason } => Some((*t, reason.as_str())),
            _ => None,
        }
    }

    pub fn is_done(&self) -> bool {
        !matches!(self.status, RunStatus::Running)
    }

    /// Index of the sample nearest to time t (clamped to the logged range).
    pub fn index_at(&self, t: f64) -> usize {
        if self.t.is_empty() {
            return 0;
        }
        let k = (t / self.dt).round();
        if k.is_nan() || k <= 0.0 {
            0
        } else {
            (k as usize).min(self.t.len() - 1)
        }
    }

    /// Fraction of the planned samples computed so far.
    pub fn progress(&self) -> f64 {
        if self.planned_samples == 0 {
            1.0
        } else {
            self.t.len() as f64 / self.planned_samples as f64
        }
    }

    /// One named signal, for tables and exports.
    pub fn signal(&self, s: Signal) -> &[[f64; NJ]] {
        match s {
            Signal::Qd => &self.qd,
            Signal::Dqd => &self.dqd,
            Signal::Q => &self.q,
            Signal::Dq => &self.dq,
            Signal::E => &self.e,
            Signal::De => &self.de,
            Signal::Tau => &self.tau,
            Signal::S => &self.s,
            Signal::Z => &self.z,
            Signal::D => &self.d,
            Signal::TauCmd => &self.tau_cmd,
        }
    }
}

/// The per-joint signals of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Signal {
    Qd,
    Dqd,
    Q,
    Dq,
    E,
    De,
    Tau,
    S,
    Z,
    D,
    TauCmd,
}

impl Signal {
    pub const ALL: [Signal; 11] = [
        Signal::Qd,
        Signal::Dqd,
        Signal::Q,
        Signal::Dq,
        Signal::E,
        Signal::De,
        Signal::Tau,
        Signal::S,
        Signal::Z,
        Signal::D,
        Signal::TauCmd,
    ];

    /// Column name stem and unit (CSV headers).
    pub fn name_unit(self) -> (&'static str, &'static str) {
        match self {
            Signal::Qd => ("theta_d", "rad"),
            Signal::Dqd => ("theta_dot_d", "rad/s"),
            Signal::Q => ("theta", "rad"),
            Signal::Dq => ("theta_dot", "rad/s"),
            Signal::E => ("e", "rad"),
            Signal::De => ("e_dot", "rad/s"),
            Signal::Tau => ("tau", "N m"),
            Signal::S => ("s", "1"),
            Signal::Z => ("v", "rad/s^2"),
            Signal::D => ("D", "rad/s^2"),
            Signal::TauCmd => ("tau_cmd", "N m"),
        }
    }
}

/// The CSV header of [`write_csv_rows`]: `controller,t [s],theta_d1 [rad],…` (units in brackets).
pub fn csv_header() -> String {
    use std::fmt::Write;
    let mut out = String::from("controller,t [s]");
    for s in Signal::ALL {
        let (n, u) = s.name_unit();
        for j in 1..=NJ {
            let _ = write!(out, ",{n}{j} [{u}]");
        }
    }
    out.push('\n');
    out
}

/// Appends one CSV row per logged sample of `run` (see [`csv_header`]). Numbers use text that
/// reads back to the same f64.
pub fn write_csv_rows(run: &Run, out: &mut String) {
    use std::fmt::Write;
    for k in 0..run.len() {
        let _ = write!(
            out,
            "{},{}",
            run.controller,
            crate::value::fmt_num(run.t[k])
        );
        for s in Signal::ALL {
            for v in run.signal(s)[k] {
                out.push(',');
                out.push_str(&crate::value::fmt_num(v));
            }
        }
        out.push('\n');
    }
}

/// Several runs as one CSV document.
pub fn runs_to_csv<'a>(runs: impl IntoIterator<Item = &'a Run>) -> String {
    let mut out = csv_header();
    for r in runs {
        write_csv_rows(r, &mut out);
    }
    out
}
