//! Native UI tests (egui_kittest) of the share-link strip, the presets window and the banner
//! (`work.rs`). The address bar is simulated natively: `FragmentSync` keeps what it would hold.

mod common;
use common::settle;
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use smclab_app::work::Work;
use smclab_app::TunerApp;
use smclab_core::params::ParamError;
use smclab_core::Scenario;

fn harness(fragment: &str) -> Harness<'static, TunerApp> {
    let (mut work, mut scn) =
        Work::startup(Box::new(smclab_app::storage::Memory::default()), fragment);
    work.set_browser(true);
    scn.t_end = scn.t_end.min(1.0);
    let mut app = TunerApp::with_scenario(scn, "test".into());
    app.work = work;
    common::harness_for(app)
}

#[test]
fn a_link_runs_and_the_address_bar_becomes_canonical() {
    let mut h = harness("v=1&ftsmc.alpha=0.75&preset=paper&bogus=1&t_end=1");
    settle(&mut h);
    assert_eq!(h.state().runs.scenario.ftsmc.alpha, [0.75; 3]);
    assert_eq!(
        h.state().work.fragment(),
        "v=1&preset=paper&t_end=1&ftsmc.alpha=0.75"
    );
    assert_eq!(
        h.state().work.history_counts(),
        (0, 1),
        "one replaceState, no entry"
    );
    // The banner names the rejected key and can be dismissed.
    assert!(
        h.query_by_label_contains("bogus").is_some(),
        "banner line for the unknown key"
    );
    h.get_by_label("Dismiss").click();
    h.step();
    h.step();
    assert!(h.state().work.banner.is_empty());
    assert!(h.query_by_label_contains("bogus").is_none());
}

#[test]
fn edits_replace_after_the_debounce_and_a_preset_pushes() {
    let mut h = harness("v=1&preset=paper&t_end=1");
    settle(&mut h);
    let (p0, r0) = h.state().work.history_counts();
    // An edit (as a slider makes): written only once the value rests.
    h.state_mut().edit.smc.c = [3.0; 3];
    h.step();
    h.step();
    assert_eq!(
        h.state().work.fragment(),
        "v=1&preset=paper&t_end=1",
        "not yet"
    );
    std::thread::sleep(std::time::Duration::from_millis(350));
    h.step();
    assert_eq!(
        h.state().work.fragment(),
        "v=1&preset=paper&t_end=1&smc.c=3"
    );
    assert_eq!(h.state().work.history_counts(), (p0, r0 + 1));
    // A preset from the presets window: one pushed entry.
    h.get_by_label("Presets & files").click();
    h.step();
    h.step();
    h.get_by_label_contains("Chattering").click();
    for _ in 0..3 {
        h.step();
    }
    assert_eq!(h.state().runs.scenario.preset, "chattering");
    assert_eq!(h.state().work.fragment(), "v=1&preset=chattering");
    assert_eq!(h.state().work.history_counts(), (p0 + 1, r0 + 1));
}

#[test]
fn saving_a_named_preset_and_a_banner_from_an_import() {
    let mut h = harness("");
    settle(&mut h);
    h.get_by_label("Presets & files").click();
    h.step();
    h.step();
    h.get_by_label("Save current scenario").click();
    h.step();
    assert_eq!(h.state().work.store.saved().presets.len(), 1);
    assert_eq!(h.state().work.store.saved().presets[0].name, "untitled");
    let mut edit = h.state().edit.clone();
    let mut bad = Scenario::paper();
    bad.smc.xi = [0.02; 3];
    let text = bad
        .to_json_pretty()
        .replace("\"sigma2\": 50.0", "\"sigma2\": \"banana\"");
    assert!(h.state_mut().work.import_text("x.json", &text, &mut edit));
    assert_eq!(edit.smc.xi, [0.02; 3]);
    h.state_mut()
        .work
        .notify("link", vec![ParamError::new("q0", "not a finite number")]);
    h.step();
    h.step();
    assert!(h
        .query_by_label_contains("q0: not a finite number")
        .is_some());
}

#[test]
fn strip_window_and_banner_text_use_available_glyphs() {
    let mut text = String::new();
    for src in [
        include_str!("../src/work.rs"),
        include_str!("../src/share.rs"),
        include_str!("../src/storage/mod.rs"),
        include_str!("../src/storage/document.rs"),
        include_str!("../src/storage/backend.rs"),
        include_str!("../src/export.rs"),
    ] {
        for line in src
            .lines()
            .filter(|l| !l.trim_start().starts_with("//") && !l.contains("assert"))
        {
            text.push_str(&smclab_app::format::drawable(line));
        }
    }
    for p in smclab_core::presets::all() {
        text.push_str(&smclab_app::format::drawable(&p.title));
    }
    let missing = common::missing_glyphs(&text);
    assert!(
        missing.is_empty(),
        "glyphs missing from egui's fonts: {missing:?}"
    );
}
