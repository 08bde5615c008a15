//! Compare runs, without UI: the runs on screen pinned as a reference (their `Arc<Run>`s, the
//! scenario they came from and their Table 2 values), drawn faded by the figures and compared
//! value by value in Table 2 (Δ and %, lower E being better).
//!
//! The reference survives every change that a before/after comparison is for — gains, plant,
//! trajectory, θ(0), step, integrator, preset, which controllers run — and is dropped, with a
//! notice, when the horizon T changes: the runs would no longer share a time axis and Table 2's
//! [0, T] row would compare different windows.

use crate::figures::{self, Shown};
use crate::format::fmt_sig;
use crate::runs::Runs;
use smclab_core::{ControllerId, Scenario, NJ};

/// Table 2's values of one pinned controller.
#[derive(Clone, Debug, PartialEq)]
pub struct Pinned {
    pub id: ControllerId,
    /// E_j over [0, T], [0, 10 s], [0, 30 s] (rad).
    pub e: [f64; NJ],
    pub e10: Option<[f64; NJ]>,
    pub e30: Option<[f64; NJ]>,
}

/// The pinned runs.
#[derive(Clone, Debug)]
pub struct Reference {
    /// The scenario the runs came from.
    pub scenario: Scenario,
    /// The runs, as the figures take them.
    pub shown: Vec<Shown>,
    pub metrics: Vec<Pinned>,
}

impl Reference {
    /// The pinned values of a controller.
    pub fn of(&self, id: ControllerId) -> Option<&Pinned> {
        self.metrics.iter().find(|m| m.id == id)
    }
}

/// The reference, if one is pinned, and the notice of why the last one was dropped.
#[derive(Clone, Debug, Default)]
pub struct Compare {
    pub pinned: Option<Reference>,
    pub notice: Option<String>,
    /// A view link asked for a reference (`view.ref=1`): the link's own runs are pinned as soon
    /// as they are computed (a link cannot carry runs, only that a comparison is under way).
    pub pin_when_ready: bool,
}

impl Compare {
    /// Pins the runs on screen; refused (with the reason) while runs are being recomputed
    /// (what is on screen would mix two scenarios) or before the first run.
    pub fn pin(&mut self, runs: &Runs) -> Result<(), String> {
        if runs.busy() {
            return Err("wait for the runs to finish".into());
        }
        let shown = figures::shown(runs);
        if shown.is_empty() {
            return Err("no run to pin".into());
        }
        let metrics = shown
            .iter()
            .filter_map(|(id, _, _)| {
                let s = runs.slot(*id);
                s.summary.as_ref().map(|m| Pinned {
                    id: *id,
                    e: m.mean_abs_error,
                    e10: s.e10,
                    e30: s.e30,
                })
            })
            .collect();
        self.pinned = Some(Reference {
            scenario: runs.scenario.clone(),
            shown,
            metrics,
        });
        self.notice = None;
        Ok(())
    }

    /// Drops the reference (and any notice).
    pub fn unpin(&mut self) {
        self.pinned = None;
        self.notice = None;
        self.pin_when_ready = false;
    }

    /// Whether a reference is pinned or about to be (for the view link).
    pub fn is_on(&self) -> bool {
        self.pinned.is_some() || self.pin_when_ready
    }

    /// Once per frame after the runs worked: pins them if a view link asked for it and they
    /// are all computed.
    pub fn pin_if_asked(&mut self, runs: &Runs) {
        if self.pin_when_ready && self.pin(runs).is_ok() {
            self.pin_when_ready = false;
        }
    }

    /// The running scenario is `running`: drops the reference, with a notice, when they can
    /// no longer be compared.
    pub fn follow(&mut self, running: &Scenario) {
        if let Some(why) = self
            .pinned
            .as_ref()
            .and_then(|r| incomparable(&r.scenario, running))
        {
            self.pinned = None;
            self.notice = Some(format!("Reference dropped: {why}"));
        }
    }

    /// The runs to draw faded (empty when none is pinned).
    pub fn shown(&self) -> &[Shown] {
        self.pinned.as_ref().map_or(&[], |r| r.shown.as_slice())
    }
}

/// Why runs of `reference` and `running` cannot be compared, if they cannot.
pub fn incomparable(reference: &Scenario, running: &Scenario) -> Option<String> {
    (reference.t_end != running.t_end).then(|| {
        format!(
            "the horizon changed (T = {} s → {} s)",
            fmt_sig(reference.t_end),
            fmt_sig(running.t_end)
        )
    })
}

/// A value against its reference.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Delta {
    /// value − reference.
    pub abs: f64,
    /// The change in % of the reference (`None` when the reference is 0 or not finite).
    pub pct: Option<f64>,
}

/// Whether a change is for the better (for a quantity where lower is better).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    Better,
    Worse,
    Same,
}

impl Delta {
    pub fn of(value: f64, reference: f64) -> Delta {
        let abs = value - reference;
        let pct =
            (reference != 0.0 && reference.is_finite()).then(|| 100.0 * abs / reference.abs());
        Delta { abs, pct }
    }

    /// For a quantity where lower is better (E_j).
    pub fn verdict(&self) -> Verdict {
        if self.abs < 0.0 {
            Verdict::Better
        } else if self.abs > 0.0 {
            Verdict::Worse
        } else {
            Verdict::Same
        }
    }
}

/// A Table 2 value: three significant digits with an exponent, always the same width for the
/// same sign of the exponent (`7.79e-3`), so a column of them lines up.
pub fn fmt_e(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.2e}")
    } else {
        "—".into()
    }
}

/// A change: signed, three significant digits with an exponent (`+1.20e-4`, `-3.05e-3`, `0`).
pub fn fmt_delta(d: f64) -> String {
    if !d.is_finite() {
        "—".into()
    } else if d == 0.0 {
        "0".into()
    } else {
        format!("{d:+.2e}")
    }
}

/// A change in %: signed, at most 7 characters for any value below 1e5 % (`+1.6%`,
/// `-13.3%`, `+250%`), then with an exponent (`+1.2e5%`); `—` without a percentage.
pub fn fmt_pct(p: Option<f64>) -> String {
    match p {
        Some(p) if p.is_finite() => {
            let a = p.abs();
            if a == 0.0 {
                "0%".into()
            } else if a < 99.95 {
                format!("{p:+.1}%")
            } else if a < 99_999.5 {
                format!("{p:+.0}%")
            } else {
                format!("{p:+.1e}%")
            }
        }
        _ => "—".into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deltas_and_percentages_are_signed_and_narrow() {
        let d = Delta::of(0.0078, 0.0080);
        assert!((d.abs + 2e-4).abs() < 1e-15);
        assert_eq!(fmt_delta(d.abs), "-2.00e-4");
        assert_eq!(fmt_pct(d.pct), "-2.5%");
        assert_eq!(d.verdict(), Verdict::Better);
        let w = Delta::of(0.03, 0.01);
        assert_eq!(
            (fmt_delta(w.abs), fmt_pct(w.pct)),
            ("+2.00e-2".into(), "+200%".into())
        );
        assert_eq!(w.verdict(), Verdict::Worse);
        let same = Delta::of(0.5, 0.5);
        assert_eq!(
            (fmt_delta(same.abs), fmt_pct(same.pct)),
            ("0".into(), "0%".into())
        );
        assert_eq!(same.verdict(), Verdict::Same);
        assert_eq!(fmt_pct(Delta::of(1.0, 0.0).pct), "—", "no % of zero");
        assert_eq!(fmt_pct(Some(1.64)), "+1.6%", "a rise is signed");
        assert_eq!(fmt_pct(Some(123_456.0)), "+1.2e5%");
        assert_eq!(fmt_pct(Some(-99.96)), "-100%");
        assert_eq!(fmt_e(0.0077864), "7.79e-3");
        assert_eq!(fmt_e(f64::NAN), "—");
        // Every form fits the table's columns (`ui::metrics::NUMBER_CHARS`).
        for x in [1e-300, -3.3e-3, 0.0333, 7.0, -1e300] {
            assert!(fmt_delta(x).chars().count() <= 10, "{}", fmt_delta(x));
            assert!(fmt_e(x).chars().count() <= 10, "{}", fmt_e(x));
            assert!(
                fmt_pct(Some(x)).chars().count() <= 10,
                "{}",
                fmt_pct(Some(x))
            );
        }
    }

    #[test]
    fn the_reference_survives_edits_and_goes_with_the_horizon() {
        let mut scn = Scenario::paper();
        scn.t_end = 0.2;
        let mut runs = Runs::new(scn.clone());
        let mut c = Compare::default();
        assert!(c.pin(&runs).is_err(), "refused while computing");
        while runs.work(50.0) {}
        c.pin(&runs).expect("pinned");
        assert_eq!(c.shown().len(), 3);
        let pinned_e = runs
            .slot(ControllerId::Ftsmc)
            .summary
            .as_ref()
            .map(|m| m.mean_abs_error);
        assert_eq!(
            c.pinned
                .as_ref()
                .and_then(|r| r.of(ControllerId::Ftsmc))
                .map(|p| p.e),
            pinned_e
        );
        let mut edited = scn.clone();
        edited.ftsmc.alpha = [0.75; 3];
        edited.friction.viscous = [1.0; 3];
        edited.controllers.retain(|&c| c != ControllerId::Smc);
        c.follow(&edited);
        assert!(c.pinned.is_some() && c.notice.is_none());
        edited.t_end = 0.3;
        c.follow(&edited);
        assert!(c.pinned.is_none());
        assert_eq!(
            c.notice.as_deref(),
            Some("Reference dropped: the horizon changed (T = 0.200 s → 0.300 s)")
        );
        assert!(c.shown().is_empty());
    }
}
