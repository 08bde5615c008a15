//! What the sweep window's form holds: two axes (a numeric key, LO, HI as typed, N values,
//! log or linear) and a metric, read into the core's `Sweep` with its named errors.

use smclab_core::objective::Metric;
use smclab_core::params::{fmt_num, parse_number};
use smclab_core::sweep::{Axis, ErrorKind, Scale, Sweep, SweepError};

/// The largest grid the window offers on one axis (the core allows 256 for the CLI).
pub const MAX_N: usize = 64;

#[derive(Clone, Debug, PartialEq)]
pub struct AxisForm {
    pub key: String,
    pub lo: String,
    pub hi: String,
    pub n: usize,
    pub log: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct SweepForm {
    pub x: AxisForm,
    pub y: AxisForm,
    /// A metric's name (`e`, `e1`, `tv`, …: `objective::Metric::parse`).
    pub metric: String,
}

impl Default for SweepForm {
    /// FTSMC's Σ1 × Σ2 over 10…100 on log axes, 16 × 16, Table 2's E over all joints.
    fn default() -> Self {
        let axis = |key: &str| AxisForm {
            key: key.into(),
            lo: "10".into(),
            hi: "100".into(),
            n: 16,
            log: true,
        };
        SweepForm {
            x: axis("ftsmc.sigma1"),
            y: axis("ftsmc.sigma2"),
            metric: "e".into(),
        }
    }
}

impl AxisForm {
    fn axis(&self, field: &str) -> Result<Axis, SweepError> {
        let num = |what: &str, t: &str| {
            parse_number(t.trim())
                .map_err(|m| SweepError::new(field, ErrorKind::BadNumber(format!("{what}: {m}"))))
        };
        if self.n > MAX_N {
            return Err(SweepError::new(field, ErrorKind::Steps(self.n.to_string())));
        }
        let scale = if self.log { Scale::Log } else { Scale::Linear };
        Axis::new(
            field,
            self.key.trim(),
            num("LO", &self.lo)?,
            num("HI", &self.hi)?,
            self.n,
            scale,
        )
    }

    fn of(a: &Axis) -> AxisForm {
        AxisForm {
            key: a.key.into(),
            lo: fmt_num(a.lo),
            hi: fmt_num(a.hi),
            n: a.n,
            log: a.scale == Scale::Log,
        }
    }
}

impl SweepForm {
    /// The sweep the form describes, or the first thing wrong with it (by field: x, y, metric).
    pub fn sweep(&self) -> Result<Sweep, SweepError> {
        let metric = Metric::parse(self.metric.trim())
            .map_err(|m| SweepError::new("metric", ErrorKind::UnknownMetric(m)))?;
        Sweep::new(self.x.axis("x")?, self.y.axis("y")?, metric)
    }

    /// The form showing a sweep (a link's); a grid finer than the window offers is kept.
    pub fn of(s: &Sweep) -> SweepForm {
        SweepForm {
            x: AxisForm::of(&s.x),
            y: AxisForm::of(&s.y),
            metric: s.metric.to_string(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_form_is_a_valid_sweep_and_round_trips() {
        let s = SweepForm::default().sweep().unwrap();
        assert_eq!(
            (s.x.key, s.y.key, s.cells()),
            ("ftsmc.sigma1", "ftsmc.sigma2", 256)
        );
        assert_eq!(SweepForm::of(&s).sweep().unwrap(), s);
    }

    #[test]
    fn each_wrong_field_is_named() {
        let mut f = SweepForm::default();
        f.x.lo = "abc".into();
        assert_eq!(f.sweep().unwrap_err().field, "x");
        let mut f = SweepForm::default();
        f.y.key = "preset".into();
        let e = f.sweep().unwrap_err();
        assert_eq!(e.field, "y");
        assert!(e.to_string().contains("preset"), "{e}");
        let f = SweepForm {
            metric: "nope".into(),
            ..Default::default()
        };
        assert_eq!(f.sweep().unwrap_err().field, "metric");
        let mut f = SweepForm::default();
        f.x.n = MAX_N + 1;
        assert_eq!(f.sweep().unwrap_err().field, "x");
        let mut f = SweepForm::default();
        (f.y.lo, f.y.hi) = ("5".into(), "5".into());
        assert_eq!(f.sweep().unwrap_err().field, "y");
        let mut f = SweepForm::default();
        f.y.key = f.x.key.clone();
        assert_eq!(f.sweep().unwrap_err().field, "y");
    }
}
