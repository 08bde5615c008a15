//! Native UI tests with egui_kittest (no GPU: the arm is drawn by the painter fallback).

mod common;
use common::settle;
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use smclab_app::TunerApp;
use smclab_core::{ControllerId, Scenario};

fn harness(t_end: f64) -> Harness<'static, TunerApp> {
    let mut scn = Scenario::paper();
    scn.t_end = t_end;
    let app = TunerApp::with_scenario(scn, "test".into());
    common::harness_for(app)
}

#[test]
fn runs_complete_and_space_pauses() {
    let mut h = harness(2.0);
    settle(&mut h);
    for c in ControllerId::ALL {
        let r = h.state().runs.slot(c).run.clone().expect("a run");
        assert_eq!(r.len(), 2001);
    }
    assert!(h.state().playback.playing);
    h.key_press(egui::Key::Space);
    h.step();
    assert!(!h.state().playback.playing);
    let t = h.state().playback.t;
    h.key_press(egui::Key::ArrowRight);
    h.step();
    assert!((h.state().playback.t - (t + 0.01)).abs() < 1e-9);
    // The play button toggles too.
    h.get_by_label("Play").click();
    h.step();
    assert!(h.state().playback.playing);
}

#[test]
fn an_invalid_value_is_reported_and_reset_all_restores_the_paper() {
    let mut h = harness(1.0);
    settle(&mut h);
    let v = h.state().runs.slot(ControllerId::Ftsmc).version;
    h.state_mut().edit.ftsmc.alpha = [1.5; 3];
    h.step();
    h.step();
    assert!(
        h.state().errors.iter().any(|e| e.key == "ftsmc.alpha"),
        "{:?}",
        h.state().errors
    );
    assert_eq!(
        h.state().runs.slot(ControllerId::Ftsmc).version,
        v,
        "the last valid run stays"
    );
    assert!(!h.state().runs.busy());
    h.get_by_label("Reset all").click();
    h.step();
    h.step();
    assert!(h.state().errors.is_empty());
    assert_eq!(h.state().edit.ftsmc.alpha, [0.6; 3]);
}

/// The paper's scenario over 0.5 s on a 390 × 844 phone, its runs done.
fn phone() -> Harness<'static, TunerApp> {
    let mut scn = Scenario::paper();
    scn.t_end = 0.5;
    let app = TunerApp::with_scenario(scn, "test".into());
    let mut h = Harness::builder()
        .with_size(egui::vec2(390.0, 844.0))
        .build_ui_state(|ui, app: &mut TunerApp| app.frame_ui(ui), app);
    settle(&mut h);
    h
}

/// The gain panel opened in a phone's column leaves the column as wide as the screen: a
/// group heading wider than the phone widened everything under it, and the arm view's Reset
/// button and the plots' toggles were cut at the right edge.
#[test]
fn the_open_gain_panel_keeps_the_phone_column_on_screen() {
    let mut h = phone();
    h.get_by_label("View").click();
    h.step();
    h.step();
    h.get_by_label("Gains").click();
    settle(&mut h);
    h.step();
    for name in [
        "text:ftsmc.gamma1",
        "arm",
        "arm_legend",
        "legend",
        "joint:3",
    ] {
        let r = common::widget(&h, name);
        assert!(
            r.right() <= 390.5,
            "{name} {r:?} inside the 390-point screen"
        );
    }
}

#[test]
fn phone_width_renders_one_column() {
    let mut h = phone();
    // Gains fold away on a phone (the panel's own buttons are not drawn); the toggle is there.
    assert!(
        h.query_by_label("Reset all").is_none(),
        "the gain panel is folded away"
    );
    // One column: the plots under the arm, with the same right edge (the plot's left edge is
    // inset by its axis labels), within the width.
    let w = h.state().hook().widgets.clone();
    let (arm, plot) = (w["arm"], w["plot:theta"]);
    assert!(
        plot[1] >= arm[1] + arm[3],
        "plots under the arm: {arm:?} {plot:?}"
    );
    let right = |r: [f32; 4]| r[0] + r[2];
    assert!((right(plot) - right(arm)).abs() < 20.0, "{arm:?} {plot:?}");
    assert!(right(arm) <= 390.0 && right(plot) <= 390.0);
    // The toggle (in the top bar's View menu on a phone) unfolds the panel into the column.
    h.get_by_label("View").click();
    h.step();
    h.step();
    h.get_by_label("Gains").click();
    h.step();
    h.step();
    let _ = h.get_by_label("Reset all");
}

#[test]
fn no_controller_is_an_inline_error_and_the_runs_stay() {
    let mut h = harness(0.5);
    settle(&mut h);
    h.state_mut().edit.controllers.clear();
    h.step();
    h.step();
    assert!(h.state().errors.iter().any(|e| e.key == "controllers"));
    assert_eq!(
        h.state().runs.scenario.controllers.len(),
        3,
        "the last valid scenario keeps running"
    );
    let _ = h.get_by_label("! choose at least one of smc, nftsmc, ftsmc");
}
