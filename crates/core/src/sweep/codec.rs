//! A sweep as text, for share links: three entries beside the scenario's,
//! `sweep.x=ftsmc.sigma1:10:100:64:log&sweep.y=ftsmc.sigma2:10:100:64:lin&sweep.metric=e`.
//!
//! Decoding is strict, unlike the scenario's (which skips what it cannot use): a map is only
//! worth showing as it was sent, so any missing, repeated, unknown or malformed `sweep.` entry
//! refuses the whole sweep with an error naming the entry.

use super::axis::{Axis, Scale};
use super::error::{ErrorKind, SweepError};
use super::Sweep;
use crate::objective::Metric;
use crate::share::percent_decode;

/// The three entries' keys.
pub const KEYS: [&str; 3] = ["sweep.x", "sweep.y", "sweep.metric"];

/// `sweep.x=…&sweep.y=…&sweep.metric=…` (no leading `&`; every character is one a fragment
/// carries as it is).
pub fn encode(s: &Sweep) -> String {
    format!(
        "sweep.x={}&sweep.y={}&sweep.metric={}",
        s.x.to_text(),
        s.y.to_text(),
        s.metric
    )
}

/// Splits a link, a `#fragment` or a bare fragment into its sweep (if it has `sweep.` entries)
/// and the other entries, joined by `&` as they were (for `share::decode`).
pub fn from_fragment(input: &str) -> Result<(Option<Sweep>, String), SweepError> {
    let fragment = match input.find('#') {
        Some(i) => &input[i + 1..],
        None if input.contains("://") => "",
        None => input,
    };
    let (mut mine, mut rest) = (Vec::new(), Vec::new());
    for part in fragment.trim().split('&').filter(|p| !p.trim().is_empty()) {
        let (k, v) = part.split_once('=').unwrap_or((part, ""));
        let key = percent_decode(k).unwrap_or_else(|_| k.to_string());
        if key.trim().starts_with("sweep.") {
            let value = percent_decode(v).map_err(|e| {
                SweepError::new(
                    key.trim(),
                    ErrorKind::Malformed(format!("broken percent-encoding: {e}")),
                )
            })?;
            mine.push((key.trim().to_string(), value));
        } else {
            rest.push(part);
        }
    }
    let sweep = if mine.is_empty() {
        None
    } else {
        Some(decode_entries(&mine)?)
    };
    Ok((sweep, rest.join("&")))
}

/// The sweep of exactly the three entries of [`KEYS`], each once.
pub fn decode_entries(entries: &[(String, String)]) -> Result<Sweep, SweepError> {
    let mut found: [Option<&str>; 3] = [None; 3];
    for (k, v) in entries {
        let Some(i) = KEYS.iter().position(|key| key == k) else {
            return Err(SweepError::new(
                k.as_str(),
                ErrorKind::Malformed(format!(
                    "not an entry of a sweep (those are {})",
                    KEYS.join(", ")
                )),
            ));
        };
        if found[i].replace(v.as_str()).is_some() {
            return Err(SweepError::new(
                k.as_str(),
                ErrorKind::Malformed("given more than once".into()),
            ));
        }
    }
    let get = |i: usize| {
        found[i].ok_or_else(|| {
            SweepError::new(
                KEYS[i],
                ErrorKind::Malformed("missing from the sweep".into()),
            )
        })
    };
    let (x, y, metric) = (get(0)?, get(1)?, get(2)?);
    let axis = |field: &str, text: &str| {
        // The scale is explicit in a link: a fifth field is required.
        if text.split(':').count() != 5 {
            return Err(SweepError::new(
                field,
                ErrorKind::Malformed(format!(
                    "expected KEY:LO:HI:N:lin or KEY:LO:HI:N:log (got '{}')",
                    crate::params::clip(text)
                )),
            ));
        }
        Axis::parse(field, text, Scale::Linear)
    };
    let metric =
        Metric::parse(metric).map_err(|m| SweepError::new(KEYS[2], ErrorKind::UnknownMetric(m)))?;
    Sweep::new(axis(KEYS[0], x)?, axis(KEYS[1], y)?, metric)
}
