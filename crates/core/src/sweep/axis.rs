//! One axis of a sweep: a numeric key of `params::PARAMS`, a range LO..HI and N values spaced
//! linearly or logarithmically (both ends included).

use super::error::{ErrorKind, SweepError};
use crate::params::{self, fmt_num, parse_number, Kind};

/// How the N values of an axis are spaced.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scale {
    Linear,
    Log,
}

impl Scale {
    pub fn name(self) -> &'static str {
        match self {
            Scale::Linear => "lin",
            Scale::Log => "log",
        }
    }

    pub fn parse(text: &str) -> Option<Scale> {
        match text {
            "lin" => Some(Scale::Linear),
            "log" => Some(Scale::Log),
            _ => None,
        }
    }
}

/// A key swept over `n` values from `lo` to `hi`.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// A numeric key of `params::PARAMS` (a per-joint key is set to the same value for all
    /// three joints).
    pub key: &'static str,
    pub lo: f64,
    pub hi: f64,
    pub n: usize,
    pub scale: Scale,
}

impl Axis {
    /// Checks a key, a range and a step count (`field` names the input in errors).
    pub fn new(
        field: &str,
        key: &str,
        lo: f64,
        hi: f64,
        n: usize,
        scale: Scale,
    ) -> Result<Axis, SweepError> {
        let err = |kind| SweepError::new(field, kind);
        let spec = numeric_key(field, key)?;
        if !lo.is_finite() || !hi.is_finite() {
            return Err(err(ErrorKind::BadNumber("LO and HI must be finite".into())));
        }
        if lo.partial_cmp(&hi) != Some(std::cmp::Ordering::Less) {
            return Err(err(ErrorKind::EmptyRange { lo, hi }));
        }
        if scale == Scale::Log && lo.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return Err(err(ErrorKind::LogNotPositive { lo }));
        }
        if n == 0 || n > super::MAX_STEPS {
            return Err(err(ErrorKind::Steps(n.to_string())));
        }
        Ok(Axis {
            key: spec.key,
            lo,
            hi,
            n,
            scale,
        })
    }

    /// Reads `KEY:LO:HI:N` or `KEY:LO:HI:N:SCALE` (SCALE `lin` or `log`; `default` when
    /// absent). LO and HI are numbers as `--set` reads them (`0.5`, `1e-3`, `pi/6`).
    pub fn parse(field: &str, text: &str, default: Scale) -> Result<Axis, SweepError> {
        let malformed = || {
            SweepError::new(
                field,
                ErrorKind::Malformed(format!(
                    "expected KEY:LO:HI:N or KEY:LO:HI:N:log, e.g. ftsmc.sigma1:10:100:64 (got '{}')",
                    params::clip(text)
                )),
            )
        };
        let parts: Vec<&str> = text.split(':').collect();
        let (key, lo, hi, n, scale) = match parts[..] {
            [k, lo, hi, n] => (k, lo, hi, n, default),
            [k, lo, hi, n, s] => (k, lo, hi, n, Scale::parse(s).ok_or_else(malformed)?),
            _ => return Err(malformed()),
        };
        numeric_key(field, key)?;
        let num = |what: &str, t: &str| {
            parse_number(t)
                .map_err(|m| SweepError::new(field, ErrorKind::BadNumber(format!("{what}: {m}"))))
        };
        let (lo, hi) = (num("LO", lo)?, num("HI", hi)?);
        let n = parse_steps(n).ok_or_else(|| SweepError::new(field, ErrorKind::Steps(n.into())))?;
        Axis::new(field, key, lo, hi, n, scale)
    }

    /// `KEY:LO:HI:N:SCALE`, the form [`Axis::parse`] reads back to the same axis.
    pub fn to_text(&self) -> String {
        format!(
            "{}:{}:{}:{}:{}",
            self.key,
            fmt_num(self.lo),
            fmt_num(self.hi),
            self.n,
            self.scale.name()
        )
    }

    /// The i-th value (0 ≤ i < n): lo + (hi − lo)·i/(n − 1), or lo·(hi/lo)^(i/(n − 1)) on a
    /// log scale (through `math::exp`/`ln`, the same bits natively and in wasm32). The ends
    /// are exactly lo and hi; one value is lo.
    pub fn value(&self, i: usize) -> f64 {
        if i == 0 || self.n == 1 {
            return self.lo;
        }
        if i + 1 >= self.n {
            return self.hi;
        }
        let t = i as f64 / (self.n - 1) as f64;
        match self.scale {
            Scale::Linear => self.lo + (self.hi - self.lo) * t,
            Scale::Log => {
                let (a, b) = (crate::math::ln(self.lo), crate::math::ln(self.hi));
                crate::math::exp(a + (b - a) * t)
            }
        }
    }

    /// All n values.
    pub fn values(&self) -> Vec<f64> {
        (0..self.n).map(|i| self.value(i)).collect()
    }
}

/// The spec of a numeric key, or the error naming it.
pub fn numeric_key(field: &str, key: &str) -> Result<&'static params::ParamSpec, SweepError> {
    let spec = params::spec(key)
        .ok_or_else(|| SweepError::new(field, ErrorKind::UnknownKey(key.to_string())))?;
    if spec.kind == Kind::Text {
        return Err(SweepError::new(
            field,
            ErrorKind::NotNumeric(key.to_string()),
        ));
    }
    Ok(spec)
}

/// A step count: decimal digits only (no sign, no exponent), at most 6 of them.
fn parse_steps(t: &str) -> Option<usize> {
    (!t.is_empty() && t.len() <= 6 && t.bytes().all(|b| b.is_ascii_digit()))
        .then(|| t.parse().ok())
        .flatten()
}
