//! The presets window (`ui/presets.rs`): user-facing text only, the preset texts drawn as they
//! are written (combining marks kept, for the math font), and the window closes after a choice.

mod common;
use common::{harness_for, settle};
use egui_kittest::kittest::Queryable as _;
use smclab_app::TunerApp;
use smclab_core::Scenario;

#[test]
fn the_window_speaks_to_users_and_closes_after_a_choice() {
    let mut scn = Scenario::paper();
    scn.t_end = 0.5;
    let mut h = harness_for(TunerApp::with_scenario(scn, "test".into()));
    settle(&mut h);
    h.get_by_label("Presets").click();
    h.step();
    h.step();
    assert!(h.state().hook().work.presets_open);
    for developer in ["assets/", "smclab run", "--set", "preset=", ".json"] {
        assert!(
            h.query_by_label_contains(developer).is_none(),
            "developer text {developer:?} in the window"
        );
    }
    // The description with M̂ and θ̇ is drawn as written, not as "M^w + Q^θ'".
    assert!(h
        .query_by_label_contains("τ = M\u{302}w + Q\u{302}θ\u{307}")
        .is_some());
    assert!(h.query_by_label_contains("M^w").is_none());
    h.get_by_label_contains("Chattering").click();
    h.step();
    h.step();
    assert_eq!(h.state().runs.scenario.preset, "chattering");
    assert!(
        !h.state().hook().work.presets_open,
        "the window closed after the choice"
    );
}
