//! Why a sweep (or a tuner's free gain) was refused: the field that was given, and what is wrong
//! with it.

use std::fmt;

/// A refused sweep or tuning input. `field` is where it came from (`x`, `y`, `metric`,
/// `sweep.x`, `shard`, `free`, …: the caller's name for it), `kind` what is wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepError {
    pub field: String,
    pub kind: ErrorKind,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ErrorKind {
    /// Not a key of `params::PARAMS`.
    UnknownKey(String),
    /// A key whose value is not a number (`controllers`, `integrator`, `preset`).
    NotNumeric(String),
    /// LO or HI that does not read as a number.
    BadNumber(String),
    /// LO ≥ HI.
    EmptyRange { lo: f64, hi: f64 },
    /// A log range with LO ≤ 0.
    LogNotPositive { lo: f64 },
    /// N is not an integer in 1..=MAX_STEPS.
    Steps(String),
    /// Not a metric of `objective::Metric`.
    UnknownMetric(String),
    /// Text that is not of the expected form (what was expected).
    Malformed(String),
    /// The two axes name the same key.
    SameKey(String),
    /// Which controller runs cannot be told (or the keys belong to two).
    Controller(String),
    /// A grid value the scenario refuses (the scenario's own message).
    InvalidValue { key: String, message: String },
    /// A shard I/N that is not 1 ≤ I ≤ N.
    Shard(String),
    /// The tuner's starting run cannot serve as its reference (why).
    Start(String),
}

impl SweepError {
    pub fn new(field: impl Into<String>, kind: ErrorKind) -> SweepError {
        SweepError {
            field: crate::params::escape_controls(field.into()),
            kind,
        }
    }
}

impl fmt::Display for SweepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use crate::params::{clip, escape_controls, fmt_num};
        let q = |s: &str| escape_controls(clip(s));
        write!(f, "{}: ", self.field)?;
        match &self.kind {
            ErrorKind::UnknownKey(k) => write!(f, "unknown key '{}' (see `smclab params`)", q(k)),
            ErrorKind::NotNumeric(k) => write!(f, "the key '{}' is not numeric", q(k)),
            ErrorKind::BadNumber(m) => write!(f, "{}", escape_controls(m.clone())),
            ErrorKind::EmptyRange { lo, hi } => write!(
                f,
                "LO must be below HI (got LO = {}, HI = {})",
                fmt_num(*lo),
                fmt_num(*hi)
            ),
            ErrorKind::LogNotPositive { lo } => {
                write!(f, "a log range needs LO > 0 (got LO = {})", fmt_num(*lo))
            }
            ErrorKind::Steps(t) => write!(
                f,
                "N must be an integer from 1 to {} (got '{}')",
                super::MAX_STEPS,
                q(t)
            ),
            ErrorKind::UnknownMetric(m) => write!(f, "{}", escape_controls(m.clone())),
            ErrorKind::Malformed(m) => write!(f, "{}", escape_controls(m.clone())),
            ErrorKind::SameKey(k) => write!(
                f,
                "'{}' is given twice: each axis or free gain needs its own key",
                q(k)
            ),
            ErrorKind::Controller(m) => write!(f, "{}", escape_controls(m.clone())),
            ErrorKind::InvalidValue { key, message } => {
                write!(f, "{}: {}", q(key), escape_controls(message.clone()))
            }
            ErrorKind::Start(m) => write!(f, "{}", escape_controls(m.clone())),
            ErrorKind::Shard(t) => {
                write!(f, "expected I/N with 1 ≤ I ≤ N, e.g. 2/8 (got '{}')", q(t))
            }
        }
    }
}

impl std::error::Error for SweepError {}
