//! Every built-in preset keeps a reference: at least one controller it runs has exactly the
//! paper's gains (Table 1), so what the preset changes can be compared with it on screen and
//! in the CLI's output. A preset that cannot (none of its controllers keeps the paper's gains)
//! must say so in its description ("no reference").

#![allow(clippy::unwrap_used)]
use smclab_core::{presets, Scenario};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

#[test]
fn every_preset_keeps_a_controller_with_the_papers_gains() {
    let paper = Scenario::paper();
    for p in presets::all() {
        let scn = p.scenario();
        let changed: Vec<&str> = scn.diff(&paper).into_iter().map(|(k, _)| k).collect();
        let reference: Vec<&str> = scn
            .controllers
            .iter()
            .map(|c| c.as_str())
            .filter(|c| !changed.iter().any(|k| k.starts_with(&format!("{c}."))))
            .collect();
        assert!(
            !reference.is_empty() || p.description.contains("no reference"),
            "preset {}: runs {:?}, and every one has gains other than the paper's ({changed:?})",
            p.name,
            scn.controllers
        );
        if p.name != "paper" {
            assert!(
                scn.controllers.len() > 1 || p.description.contains("no reference"),
                "preset {} runs only {:?}: nothing to compare with",
                p.name,
                scn.controllers
            );
        }
    }
}
