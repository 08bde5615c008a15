//! `smclab presets` and `smclab params`: what there is to choose from.

use crate::output::outln;
use smclab_core::params::PARAMS;
use smclab_core::{presets, Scenario};

pub fn cmd_presets() -> String {
    let mut out = String::new();
    for p in presets::all() {
        outln!(
            out,
            "{:<14} {}\n{:<14} {}\n",
            p.name,
            p.title,
            "",
            p.description
        );
    }
    out
}

pub fn cmd_params() -> String {
    let mut out = String::new();
    let paper = Scenario::paper();
    for p in PARAMS {
        let unit = if p.unit.is_empty() {
            String::new()
        } else {
            format!(" [{}]", p.unit)
        };
        let def = paper.get(p.key).unwrap_or_default();
        outln!(
            out,
            "{:<22} {:<5}{unit}  (paper: {def})\n{:<22} {}",
            p.key,
            p.symbol,
            "",
            p.doc
        );
    }
    out
}
