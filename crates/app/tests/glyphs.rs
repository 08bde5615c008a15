//! Every non-ASCII character the UI shows must be in egui's built-in fonts (natively a missing
//! glyph is drawn as a box; kittest panics on it).

mod common;
const SOURCES: &[&str] = &[
    include_str!("../src/app.rs"),
    include_str!("../src/playback.rs"),
    include_str!("../src/controllers.rs"),
    include_str!("../src/ui/top.rs"),
    include_str!("../src/ui/gains.rs"),
    include_str!("../src/format.rs"),
    include_str!("../src/ui/plots.rs"),
    include_str!("../src/ui/legend.rs"),
    include_str!("../src/ui/metrics.rs"),
    include_str!("../src/ui/arm.rs"),
    include_str!("../src/figures/time_series.rs"),
    include_str!("../src/figures/ticks.rs"),
    include_str!("../src/figures/theta.rs"),
    include_str!("../src/figures/error.rs"),
    include_str!("../src/figures/error_rate.rs"),
    include_str!("../src/figures/torque.rs"),
    include_str!("../src/figures/surface.rs"),
    include_str!("../src/arm_view.rs"),
];

use smclab_app::format::drawable;

#[test]
fn ui_text_uses_available_glyphs() {
    let mut text: String = String::new();
    for src in SOURCES {
        // Only string literals matter; comments may use anything.
        for line in src.lines().filter(|l| {
            !l.trim_start().starts_with("//") && !l.contains(".replace(") && !l.contains("assert")
        }) {
            text.push_str(line);
        }
    }
    for p in smclab_core::params::PARAMS {
        // The gain panel shows core text through `drawable`.
        text.push_str(&drawable(p.symbol));
        text.push_str(&drawable(p.unit));
        text.push_str(&drawable(p.doc));
    }
    for c in smclab_core::ControllerId::ALL {
        text.push_str(c.label());
    }
    for p in smclab_core::presets::all() {
        text.push_str(&drawable(&p.description));
    }
    let missing = common::missing_glyphs(&text);
    assert!(
        missing.is_empty(),
        "glyphs missing from egui's fonts: {:?}",
        missing
            .iter()
            .map(|c| format!("{c} U+{:04X}", *c as u32))
            .collect::<Vec<_>>()
    );
}
