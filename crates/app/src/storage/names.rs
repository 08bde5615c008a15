//! Unique preset names: `name`, else `name (2)`, `name (3)`, …
//!
//! Importing thousands of presets that share a name must stay linear: a set of the names taken
//! and, per base name, the next suffix to try (probing from `(2)` for every newcomer is
//! quadratic in the number of repeats, and was: 4 000 presets named `dup` froze the tab).

use super::document::clip_name;
use super::UserPreset;
use std::collections::{HashMap, HashSet};

fn base_name(name: &str) -> String {
    let base = clip_name(name.trim());
    if base.trim().is_empty() {
        "untitled".to_string()
    } else {
        base
    }
}

/// Hands out names not yet taken, in one pass over the names already there.
pub struct Namer {
    taken: HashSet<String>,
    next: HashMap<String, u64>,
}

impl Namer {
    pub fn new<'a>(existing: impl IntoIterator<Item = &'a str>) -> Namer {
        Namer {
            taken: existing.into_iter().map(str::to_string).collect(),
            next: HashMap::new(),
        }
    }

    /// A free name for `name` (trimmed, clipped, `untitled` when empty), now taken.
    pub fn claim(&mut self, name: &str) -> String {
        let base = base_name(name);
        if self.taken.insert(base.clone()) {
            return base;
        }
        let k = self.next.entry(base.clone()).or_insert(2);
        loop {
            let candidate = format!("{base} ({k})");
            *k += 1;
            if self.taken.insert(candidate.clone()) {
                return candidate;
            }
        }
    }
}

/// A name not yet taken by the other presets (`except`: the one being renamed).
pub fn unique_name(presets: &[UserPreset], name: &str, except: Option<usize>) -> String {
    let others = presets
        .iter()
        .enumerate()
        .filter(|(i, _)| Some(*i) != except)
        .map(|(_, p)| p.name.as_str());
    Namer::new(others).claim(name)
}

#[cfg(test)]
mod tests {
    use super::*;
    use smclab_core::Scenario;

    fn p(n: &str) -> UserPreset {
        UserPreset {
            name: n.into(),
            scenario: Scenario::paper(),
        }
    }

    #[test]
    fn names_are_made_unique() {
        let list = vec![p("a"), p("a (2)"), p("b")];
        assert_eq!(unique_name(&list, "a", None), "a (3)");
        assert_eq!(unique_name(&list, " c ", None), "c");
        assert_eq!(
            unique_name(&list, "b", Some(2)),
            "b",
            "renaming to its own name"
        );
        assert_eq!(unique_name(&list, "  ", None), "untitled");
        assert_eq!(unique_name(&list, "\u{7}\u{8}", None), "untitled");
    }

    #[test]
    fn many_repeats_get_consecutive_suffixes() {
        let mut n = Namer::new(["dup", "dup (3)"]);
        let got: Vec<String> = (0..5).map(|_| n.claim("dup")).collect();
        assert_eq!(
            got,
            ["dup (2)", "dup (4)", "dup (5)", "dup (6)", "dup (7)"],
            "skips the suffix already taken"
        );
        // 20 000 repeats of two names: every name distinct (a quadratic probe would take
        // minutes here; this is a correctness check, the speed is in docs/benchmarks.md).
        let long = "x".repeat(200);
        let mut n = Namer::new(std::iter::empty());
        let mut all = HashSet::new();
        for i in 0..20_000 {
            let name = n.claim(if i % 2 == 0 { "dup" } else { &long });
            assert!(name.chars().count() <= 80 + 8, "{name}");
            assert!(all.insert(name), "a name was handed out twice");
        }
    }
}
