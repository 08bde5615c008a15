//! The scalar metrics a sweep maps and the auto-tuner weighs: one number from a run's
//! [`Summary`], named as on the command line and in sweep links (`e`, `e2`, `tv`, …).
//!
//! Each metric is of one joint (`e1`…`e3`, `tv2`, …) or of all three, aggregated as stated in
//! [`Measure::doc`]: means for the error averages, the sum for the torque variation, the
//! largest value for maxima and times.

use crate::metrics::Summary;
use crate::NJ;
use std::fmt;

/// What is measured.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Measure {
    /// Table 2's E_j = mean |e_j| over [0, T].
    MeanAbs,
    /// mean e_j² over [0, T].
    MeanSquare,
    /// max |e_j| over the steady-state window (`metrics::steady_start`).
    SteadyMax,
    /// The time after which |e_j| < `metrics::SETTLE_TOL` for good (convergence time).
    Settle,
    /// Σ |Δτ_j| over [0, T]: chattering.
    TorqueVariation,
    /// max |τ_j| over [0, T].
    PeakTorque,
}

impl Measure {
    pub const ALL: [Measure; 6] = [
        Measure::MeanAbs,
        Measure::MeanSquare,
        Measure::SteadyMax,
        Measure::Settle,
        Measure::TorqueVariation,
        Measure::PeakTorque,
    ];

    /// The name on the command line and in links.
    pub fn name(self) -> &'static str {
        match self {
            Measure::MeanAbs => "e",
            Measure::MeanSquare => "mse",
            Measure::SteadyMax => "ss_max",
            Measure::Settle => "settle",
            Measure::TorqueVariation => "tv",
            Measure::PeakTorque => "peak",
        }
    }

    /// What it is, with its unit and how the joints are aggregated.
    pub fn doc(self) -> &'static str {
        match self {
            Measure::MeanAbs => "Table 2's E_j = mean |e_j| over [0, T] (rad); all joints: the mean",
            Measure::MeanSquare => "mean e_j² over [0, T] (rad²); all joints: the mean",
            Measure::SteadyMax => "steady-state max |e_j| (rad); all joints: the largest",
            Measure::Settle => "convergence time: |e_j| < 1e-3 rad from then on (s); all joints: the latest; none if a joint never settles",
            Measure::TorqueVariation => "chattering: Σ |Δτ_j| over [0, T] (N·m); all joints: the sum",
            Measure::PeakTorque => "max |τ_j| over [0, T] (N·m); all joints: the largest",
        }
    }
}

/// A metric: a measure of one joint (0-based) or of all.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Metric {
    pub measure: Measure,
    pub joint: Option<usize>,
}

impl Metric {
    pub const fn all(measure: Measure) -> Metric {
        Metric {
            measure,
            joint: None,
        }
    }

    /// Reads `e`, `e1`, `tv3`, `settle`, … (exactly: no spaces, lowercase).
    pub fn parse(text: &str) -> Result<Metric, String> {
        let (stem, joint) = match text.as_bytes().last() {
            Some(d @ b'1'..=b'3') => (&text[..text.len() - 1], Some((d - b'1') as usize)),
            _ => (text, None),
        };
        Measure::ALL
            .into_iter()
            .find(|m| m.name() == stem)
            .map(|measure| Metric { measure, joint })
            .ok_or_else(|| {
                format!(
                    "unknown metric '{}' (one of {}, each alone for all joints or with a joint 1–3, e.g. e2)",
                    crate::params::clip(text),
                    Measure::ALL.map(Measure::name).join(", ")
                )
            })
    }

    /// The value for a run's summary; `None` when it is undefined (a joint that never settles).
    /// The caller handles diverged runs.
    pub fn value(self, s: &Summary) -> Option<f64> {
        let per: [Option<f64>; NJ] = match self.measure {
            Measure::MeanAbs => s.mean_abs_error.map(Some),
            Measure::MeanSquare => s.mean_square_error.map(Some),
            Measure::SteadyMax => s.steady_max_abs_error.map(Some),
            Measure::Settle => s.settling_time,
            Measure::TorqueVariation => s.torque_total_variation.map(Some),
            Measure::PeakTorque => s.peak_torque.map(Some),
        };
        if let Some(j) = self.joint {
            return per[j];
        }
        let v: [f64; NJ] = [per[0]?, per[1]?, per[2]?];
        Some(match self.measure {
            Measure::MeanAbs | Measure::MeanSquare => (v[0] + v[1] + v[2]) / NJ as f64,
            Measure::TorqueVariation => v[0] + v[1] + v[2],
            Measure::SteadyMax | Measure::Settle | Measure::PeakTorque => v[0].max(v[1]).max(v[2]),
        })
    }
}

impl fmt::Display for Metric {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.measure.name())?;
        match self.joint {
            Some(j) => write!(f, "{}", j + 1),
            None => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn names_read_back_and_bad_ones_are_named() {
        for m in Measure::ALL {
            for joint in [None, Some(0), Some(1), Some(2)] {
                let metric = Metric { measure: m, joint };
                assert_eq!(Metric::parse(&metric.to_string()), Ok(metric));
            }
        }
        for bad in ["", "E1", "e0", "e4", "tv12", " e", "rms", "peak "] {
            let err = Metric::parse(bad).unwrap_err();
            assert!(
                err.contains("unknown metric") && err.contains("ss_max"),
                "{err}"
            );
        }
    }
}
