//! Native UI test (egui_kittest): on a phone, the gain panel open in the page's column leaves
//! the column as wide as the screen (a heading wider than the phone widened everything under
//! it, and the arm view's Reset button and the plots' toggles were cut at the right edge).

mod common;
use common::{settle, widget};
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use smclab_app::TunerApp;
use smclab_core::Scenario;

#[test]
fn the_open_gain_panel_keeps_the_phone_column_on_screen() {
    let mut scn = Scenario::paper();
    scn.t_end = 0.5;
    let app = TunerApp::with_scenario(scn, "test".into());
    let mut h = Harness::builder()
        .with_size(egui::vec2(390.0, 844.0))
        .build_ui_state(|ui, app: &mut TunerApp| app.frame_ui(ui), app);
    settle(&mut h);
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
        let r = widget(&h, name);
        assert!(
            r.right() <= 390.0 + 0.5,
            "{name} {r:?} inside the 390-point screen"
        );
    }
}
