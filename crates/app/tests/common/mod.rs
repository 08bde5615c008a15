//! Helpers shared by the native UI tests.
#![allow(dead_code)]

use egui_kittest::Harness;
use smclab_app::TunerApp;

/// A 1280×720 harness around an app.
pub fn harness_for(app: TunerApp) -> Harness<'static, TunerApp> {
    Harness::builder()
        .with_size(egui::vec2(1280.0, 720.0))
        .build_ui_state(|ui, app: &mut TunerApp| app.frame_ui(ui), app)
}

/// Steps until no run is pending.
pub fn settle(h: &mut Harness<'static, TunerApp>) {
    for _ in 0..5000 {
        h.step();
        if !h.state().runs.busy() {
            h.step();
            return;
        }
    }
    panic!("runs never finished");
}

/// The non-ASCII characters of `text` that egui's default fonts cannot draw (sorted, unique).
pub fn missing_glyphs(text: &str) -> Vec<char> {
    let ctx = egui::Context::default();
    let mut out = ctx.run_ui(egui::RawInput::default(), |_| {});
    out.textures_delta.clear();
    let mut missing: Vec<char> = ctx.fonts_mut(|f| {
        text.chars()
            .filter(|c| !c.is_ascii())
            .filter(|&c| !f.has_glyph(&egui::FontId::proportional(14.0), c))
            .collect()
    });
    missing.sort_unstable();
    missing.dedup();
    missing
}
