//! Native UI tests (egui_kittest) of the share-link strip, the presets window and the banner
//! (`session/`, `ui/strip.rs`, `ui/presets.rs`, `ui/banner.rs`). The address bar is simulated
//! natively: `FragmentSync` keeps what it would hold. Time is egui's frame time: each step is
//! [`STEP_S`] long, whatever the real clock does.

mod common;
use common::{drop_file, settle};
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use smclab_app::session::Session;
use smclab_app::TunerApp;
use smclab_core::Scenario;

/// Frame time per step (s).
const STEP_S: f32 = 0.1;

fn harness(fragment: &str) -> Harness<'static, TunerApp> {
    let (mut session, mut scn) =
        Session::startup(Box::new(smclab_app::storage::Memory::default()), fragment);
    session.set_browser(true);
    scn.t_end = scn.t_end.min(1.0);
    let app = TunerApp::with_session(scn, session, "test".into());
    Harness::builder()
        .with_size(egui::vec2(1280.0, 720.0))
        .with_step_dt(STEP_S)
        .build_ui_state(|ui, app: &mut TunerApp| app.frame_ui(ui), app)
}

#[test]
fn a_link_runs_and_the_address_bar_becomes_canonical() {
    let mut h = harness("v=1&ftsmc.alpha=0.75&preset=paper&bogus=1&t_end=1");
    settle(&mut h);
    assert_eq!(h.state().runs.scenario.ftsmc.alpha, [0.75; 3]);
    assert_eq!(
        h.state().session.fragment(),
        "v=1&preset=paper&t_end=1&ftsmc.alpha=0.75"
    );
    assert_eq!(
        h.state().session.history_counts(),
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
    assert!(h.state().session.banner.is_empty());
    assert!(h.query_by_label_contains("bogus").is_none());
}

#[test]
fn edits_replace_after_the_debounce_and_a_preset_pushes() {
    let mut h = harness("v=1&preset=paper&t_end=1");
    settle(&mut h);
    let (p0, r0) = h.state().session.history_counts();
    // An edit (as a slider makes): written only once the value rests, 300 ms of frame time
    // later (no real time passes: the steps take microseconds).
    h.state_mut().edit.smc.c = [3.0; 3];
    let real = std::time::Instant::now();
    h.step();
    h.step();
    h.step();
    assert_eq!(
        h.state().session.fragment(),
        "v=1&preset=paper&t_end=1",
        "not yet: 200 ms after the change"
    );
    h.step();
    assert!(real.elapsed().as_millis() < 300, "the test did not wait");
    assert_eq!(
        h.state().session.fragment(),
        "v=1&preset=paper&t_end=1&smc.c=3"
    );
    assert_eq!(h.state().session.history_counts(), (p0, r0 + 1));
    // A preset from the presets window: one pushed entry.
    h.get_by_label("Presets").click();
    h.step();
    h.step();
    h.get_by_label_contains("Chattering").click();
    // The frame that takes the click runs the new scenario and pushes its entry: the address
    // bar does not catch up a frame later.
    h.step();
    assert_eq!(h.state().runs.scenario.preset, "chattering");
    assert_eq!(h.state().session.fragment(), "v=1&preset=chattering");
    assert_eq!(h.state().session.history_counts(), (p0 + 1, r0 + 1));
    assert!(!h.state().hook().work.fragment_pending);
    for _ in 0..3 {
        h.step();
    }
    assert_eq!(h.state().session.history_counts(), (p0 + 1, r0 + 1));
}

#[test]
fn saving_a_named_preset_and_a_banner_from_an_import() {
    let mut h = harness("");
    settle(&mut h);
    h.get_by_label("Presets").click();
    h.step();
    h.step();
    h.get_by_label("Save current scenario").click();
    h.step();
    assert_eq!(h.state().session.store.saved().presets.len(), 1);
    assert_eq!(h.state().session.store.saved().presets[0].name, "untitled");
    // A scenario file with one bad value, dropped on the window: it applies, and the banner
    // names what it could not use.
    let mut bad = Scenario::paper();
    bad.smc.xi = [0.02; 3];
    let text = bad
        .to_json_pretty()
        .replace("\"sigma2\": 50.0", "\"sigma2\": \"banana\"");
    assert!(text.contains("banana"));
    assert!(h.state().session.banner.is_empty());
    drop_file(&mut h, "x.json", text);
    // The file arrives, is taken up (parsed) in the next frame, and its one slice applies it.
    for _ in 0..4 {
        h.step();
    }
    assert_eq!(h.state().edit.smc.xi, [0.02; 3], "the rest applies");
    let sources: Vec<_> = h.state().session.banner.iter().map(|n| n.source).collect();
    assert_eq!(sources, [smclab_app::session::banner::Source::Import]);
    assert!(
        h.query_by_label_contains("• ftsmc.sigma2").is_some(),
        "the banner shows the rejected key"
    );
    assert!(h
        .query_by_label_contains("Imported file: 1 entry")
        .is_some());
}

#[test]
fn strip_window_and_banner_text_use_available_glyphs() {
    let mut text = String::new();
    for src in [
        include_str!("../src/session/mod.rs"),
        include_str!("../src/session/banner.rs"),
        include_str!("../src/session/import/mod.rs"),
        include_str!("../src/session/import/progress.rs"),
        include_str!("../src/session/import/stages.rs"),
        include_str!("../src/session/exports.rs"),
        include_str!("../src/ui/strip.rs"),
        include_str!("../src/ui/banner.rs"),
        include_str!("../src/ui/presets.rs"),
        include_str!("../src/share.rs"),
        include_str!("../src/storage/mod.rs"),
        include_str!("../src/storage/document.rs"),
        include_str!("../src/storage/backend.rs"),
        include_str!("../src/storage/append.rs"),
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
    let missing = common::missing_app_glyphs(&text);
    assert!(
        missing.is_empty(),
        "glyphs missing from the app's fonts: {missing:?}"
    );
}

#[test]
fn the_qr_button_opens_the_share_window_with_the_link_and_its_close_button_closes_it() {
    let mut h = harness("v=1&preset=chattering&t_end=1");
    settle(&mut h);
    let scan = "Scan to open this scenario on a phone:";
    assert!(h.query_by_label(scan).is_none());
    h.get_by_label("QR").click();
    for _ in 0..3 {
        h.step(); // the click, then the new window's sizing pass
    }
    let _ = h.get_by_label(scan);
    let link = h.state().hook().work.link.clone();
    assert!(link.ends_with("#v=1&preset=chattering&t_end=1"), "{link}");
    let _ = h.get_by_label(&link);
    assert!(h.state().hook().widgets.contains_key("qr_code"));
    h.get_by_label("Close window").click();
    h.step();
    h.step();
    assert!(h.query_by_label(scan).is_none());
    assert!(!h.state().hook().widgets.contains_key("qr_window"));
}
