//! The preset table: built from `assets/presets/` without re-entering itself. A `preset` key in
//! a preset file resolves against the presets listed before it, or is refused with a message
//! naming the file; the loader is a pure function of the file list, so these tests build lists.

#![allow(clippy::unwrap_used)]
use smclab_core::preset_files::FILES;
use smclab_core::presets::{self, load_from};
use smclab_core::Scenario;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

const PAPER: &str = include_str!("../../../assets/presets/paper.json");

fn file(scenario: &str) -> String {
    format!(r#"{{"title": "t", "description": "d", "scenario": {scenario}}}"#)
}

/// Runs `f` on its own thread and fails (rather than hangs) if it does not return in time.
#[cfg(not(target_arch = "wasm32"))]
fn within_seconds<T: Send + 'static>(s: u64, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(std::time::Duration::from_secs(s))
        .expect("the preset loader did not return: re-entrant initialisation?")
}
#[cfg(target_arch = "wasm32")]
fn within_seconds<T>(_: u64, f: impl FnOnce() -> T) -> T {
    f()
}

#[test]
fn a_preset_file_copied_from_paper_json_loads() {
    // paper.json holds `"preset": "paper"`: as a later file it applies on top of the paper.
    let got = within_seconds(20, || {
        load_from(&[("paper", PAPER), ("my-copy", PAPER)]).map(|v| v[1].scenario())
    })
    .unwrap();
    let mut want = Scenario::paper();
    want.preset = "my-copy".into();
    assert_eq!(got, want);
}

#[test]
fn a_preset_key_names_an_earlier_file_of_the_same_list() {
    let mine = file(r#"{"t_end": 7, "smc": {"c": 3}}"#);
    let on_top = file(r#"{"preset": "mine", "smc": {"xi": 0.5}}"#);
    let got = within_seconds(20, move || {
        load_from(&[("paper", PAPER), ("mine", &mine), ("on-top", &on_top)])
            .map(|v| v[2].scenario())
    })
    .unwrap();
    assert_eq!(got.preset, "on-top");
    assert_eq!(
        (got.t_end, got.smc.c, got.smc.xi),
        (7.0, [3.0; 3], [0.5; 3])
    );
}

#[test]
fn a_preset_naming_itself_or_a_later_one_is_refused_with_the_file_named() {
    for (scenario, name) in [
        (r#"{"preset": "loop"}"#, "loop"),
        (r#"{"preset": "later", "t_end": 5}"#, "early"),
    ] {
        let text = file(scenario);
        let later = file(r#"{"t_end": 4}"#);
        let err = within_seconds(20, move || {
            load_from(&[("paper", PAPER), (name, &text), ("later", &later)]).map(|_| ())
        })
        .unwrap_err();
        assert!(
            err.contains(&format!("assets/presets/{name}.json"))
                && err.contains("not a preset listed before"),
            "{err}"
        );
    }
}

#[test]
fn bad_preset_files_are_errors_naming_the_file_and_key() {
    let bad_key = file(r#"{"smc": {"sigmaa": 1}}"#);
    let err = load_from(&[("paper", PAPER), ("typo", &bad_key)]).unwrap_err();
    assert!(
        err.contains("typo.json") && err.contains("smc.sigmaa"),
        "{err}"
    );
    let invalid = file(r#"{"ftsmc": {"alpha": 2}}"#);
    let err = load_from(&[("paper", PAPER), ("alpha", &invalid)]).unwrap_err();
    assert!(err.contains("ftsmc.alpha"), "{err}");
    assert!(load_from(&[]).is_err());
}

#[test]
fn the_built_in_table_is_the_loader_over_the_asset_files() {
    let all = within_seconds(20, presets::all);
    let again = load_from(FILES).unwrap();
    assert_eq!(all.len(), FILES.len());
    for (a, b) in all.iter().zip(&again) {
        assert_eq!((&a.name, a.scenario()), (&b.name, b.scenario()));
    }
    for p in all {
        assert_eq!(presets::base(&p.name), Some(p.scenario()));
        assert_eq!(p.scenario().preset, p.name);
    }
    assert_eq!(presets::base("nope"), None);
}
