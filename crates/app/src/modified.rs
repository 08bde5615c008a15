//! How the running scenario differs, without UI: from its preset (the strip's "— modified"
//! label and its tooltip) and from the paper's Table 1 scenario (whether the paper's printed
//! Table 2 rows apply to a controller). Both use the core's differences
//! (`Scenario::diff`, what a share link encodes) against `presets::base`.

use crate::controllers;
use smclab_core::params;
use smclab_core::{presets, ControllerId, Scenario};

/// One key that differs from the preset.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Change {
    pub key: &'static str,
    /// The preset's value and the running one, in the key's own syntax (as in links).
    pub preset: String,
    pub current: String,
}

/// The base a scenario's differences are taken against: its preset (the paper's for an
/// unknown one, as share links do).
fn base(scn: &Scenario) -> Scenario {
    presets::base(&scn.preset).unwrap_or_else(Scenario::paper)
}

/// The keys where `scn` differs from its preset, in PARAMETERS.md's order.
pub fn from_preset(scn: &Scenario) -> Vec<Change> {
    let base = base(scn);
    scn.diff(&base)
        .into_iter()
        .map(|(key, current)| Change {
            key,
            preset: base.get(key).unwrap_or_default(),
            current,
        })
        .collect()
}

/// The strip's label: the preset's `<title>`, with ` — modified` once the scenario left it (its
/// tooltip says it is the preset).
pub fn label(title: &str, changes: &[Change]) -> String {
    if changes.is_empty() {
        title.to_string()
    } else {
        format!("{title} — modified")
    }
}

/// The tooltip's lines: `key: preset value → current value`.
pub fn lines(changes: &[Change]) -> Vec<String> {
    changes
        .iter()
        .map(|c| format!("{}: {} → {}", c.key, c.preset, c.current))
        .collect()
}

/// Keys that never change what the paper's printed rows of a controller describe: which
/// controllers run, and the horizon (the rows are E_j over [0, 10 s] and [0, 30 s], which a
/// longer or shorter run does not change; a window the run does not reach shows no value).
pub const PAPER_ROWS_IGNORE: [&str; 2] = ["controllers", "t_end"];

/// The keys, differing from the paper's Table 1 scenario, that `id`'s run depends on: the
/// paper's printed rows of `id` apply when this is empty. The other controllers' gains do not
/// matter (they do not change `id`'s run, as in `runs::affects`); everything else does
/// (step, integrator, θ(0), trajectory, plant, `id`'s own gains).
pub fn paper_rows_differ(scn: &Scenario, id: ControllerId) -> Vec<&'static str> {
    scn.diff(&Scenario::paper())
        .into_iter()
        .map(|(k, _)| k)
        .filter(|k| !PAPER_ROWS_IGNORE.contains(k))
        .filter(|k| {
            params::spec(k)
                .and_then(|s| controllers::of_group(s.group))
                .is_none_or(|owner| owner == id)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runs;

    #[test]
    fn a_preset_is_modified_once_a_value_leaves_it_and_the_tooltip_says_how() {
        let paper = Scenario::paper();
        assert!(from_preset(&paper).is_empty());
        assert_eq!(label("Paper (Table 1)", &[]), "Paper (Table 1)");
        let mut s = paper.clone();
        s.ftsmc.alpha = [0.75; 3];
        s.q0 = [0.2, -0.3, 0.1];
        let ch = from_preset(&s);
        assert_eq!(label("Paper (Table 1)", &ch), "Paper (Table 1) — modified");
        assert_eq!(
            lines(&ch),
            vec!["q0: 0 → 0.2,-0.3,0.1", "ftsmc.alpha: 0.6 → 0.75"]
        );
        // Against its own preset, not the paper's.
        let chat = presets::base("chattering").expect("chattering preset");
        assert!(from_preset(&chat).is_empty());
        let mut c2 = chat.clone();
        c2.smc.c = [3.0; 3];
        assert_eq!(from_preset(&c2).len(), 1);
        assert_eq!(from_preset(&c2)[0].key, "smc.c");
        // Back to the preset's value: not modified.
        c2.smc.c = chat.smc.c;
        assert!(from_preset(&c2).is_empty());
    }

    #[test]
    fn the_paper_rows_apply_to_the_controllers_whose_runs_are_the_papers() {
        let paper = Scenario::paper();
        for c in ControllerId::ALL {
            assert!(paper_rows_differ(&paper, c).is_empty());
        }
        let mut s = paper.clone();
        s.ftsmc.alpha = [0.75; 3];
        s.t_end = 12.0;
        s.controllers = vec![ControllerId::Smc, ControllerId::Ftsmc];
        assert_eq!(
            paper_rows_differ(&s, ControllerId::Ftsmc),
            vec!["ftsmc.alpha"]
        );
        assert!(paper_rows_differ(&s, ControllerId::Smc).is_empty());
        assert!(paper_rows_differ(&s, ControllerId::Nftsmc).is_empty());
        s.friction.coulomb = [0.0; 3];
        for c in ControllerId::ALL {
            assert!(paper_rows_differ(&s, c).contains(&"friction.coulomb"));
        }
        // The same split as the runs' own dependencies (apart from the horizon).
        let mut p30 = paper.clone();
        p30.t_end = s.t_end;
        for c in ControllerId::ALL {
            assert_eq!(
                paper_rows_differ(&s, c).is_empty(),
                !runs::affects(&p30, &s, c),
                "{c:?}"
            );
        }
    }
}
