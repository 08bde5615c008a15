//! The gain map in a link: the core's strict `sweep.x=…&sweep.y=…&sweep.metric=…`
//! (`sweep::codec`) among the view's entries. A link with a map opens the sweep window on it
//! and computes it; a map that cannot be read is rejected whole, naming the entry, and the rest
//! of the link applies.

use crate::sweeps::form::MAX_N;
use smclab_core::params::ParamError;
use smclab_core::share::SWEEP_PREFIX;
use smclab_core::sweep::{codec, Sweep};

/// Whether a view entry belongs to the map.
pub fn is_sweep_key(key: &str) -> bool {
    key.starts_with(SWEEP_PREFIX)
}

/// The map of a link's `sweep.*` entries (none: no map), or its error in `errs`.
pub fn decode(entries: &[(String, String)], errs: &mut Vec<ParamError>) -> Option<Sweep> {
    if entries.is_empty() {
        return None;
    }
    match codec::decode_entries(entries) {
        // The window computes at most 64 × 64 cells (the CLI goes to 256 per axis): a link
        // may not start more on a visitor's machine.
        Ok(s) if s.x.n > MAX_N || s.y.n > MAX_N => {
            let (key, n) = if s.x.n > MAX_N {
                ("sweep.x", s.x.n)
            } else {
                ("sweep.y", s.y.n)
            };
            errs.push(ParamError::new(
                key,
                format!("{n} values: the tuner maps at most {MAX_N} per axis (smclab sweep goes to 256)"),
            ));
            None
        }
        Ok(s) => Some(s),
        Err(e) => {
            errs.push(ParamError::new(e.field.clone(), e.to_string()));
            None
        }
    }
}

/// The entries of a map.
pub fn encode(s: &Sweep) -> String {
    codec::encode(s)
}
