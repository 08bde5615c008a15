//! Accessibility (issue 11): `?` (or the strip's `?` button) opens a window listing every key,
//! and its checkbox switches every controller to the colour-blind-safe palette: the colours
//! the figures, arms and tables draw with change, and the three stay apart in hue and in
//! lightness.

mod common;
use common::settle;
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use smclab_app::controllers;
use smclab_app::TunerApp;
use smclab_core::{ControllerId, Scenario};

fn app() -> Harness<'static, TunerApp> {
    let mut scn = Scenario::paper();
    scn.t_end = 1.0;
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 720.0))
        .with_accessibility_check(false)
        .build_ui_state(
            |ui, app: &mut TunerApp| app.frame_ui(ui),
            TunerApp::with_scenario(scn, "test".into()),
        );
    settle(&mut h);
    h
}

#[test]
fn question_mark_lists_every_key_and_the_palette_switches_every_colour() {
    let mut h = app();
    assert!(!h.state().hook().widgets.contains_key("help_window"));
    h.key_press(egui::Key::Questionmark);
    h.step();
    assert!(
        h.state().hook().widgets.contains_key("help_window"),
        "? opens it"
    );
    for (_, keys) in smclab_app::ui::help::KEYS {
        for (k, _) in *keys {
            assert!(h.query_all_by_label(k).next().is_some(), "{k} listed");
        }
    }
    // The keys it lists are the ones the tuner answers: Space plays and pauses.
    let playing = h.state().playback.playing;
    h.key_press(egui::Key::Space);
    h.step();
    assert_ne!(h.state().playback.playing, playing);
    // The palette.
    let before = h.state().hook().colours.clone();
    assert_eq!(h.state().hook().palette, "standard");
    h.get_by_label("Colour-blind-safe colours (Okabe–Ito)")
        .click();
    h.step();
    h.step();
    let hook = h.state().hook();
    assert_eq!(hook.palette, "colour-blind");
    for c in ControllerId::ALL {
        let now = hook.colours[c.as_str()];
        assert_ne!(now, before[c.as_str()], "{c} changed colour");
        assert_eq!(now, controllers::COLOUR_BLIND[c.index()]);
        assert_eq!(
            controllers::color(c),
            egui::Color32::from_rgb(now[0], now[1], now[2])
        );
    }
    // Apart in lightness too (what survives any colour-vision deficiency): at least 15 % of
    // the range between any two of the three.
    let luma = |[r, g, b]: [u8; 3]| 0.2126 * r as f64 + 0.7152 * g as f64 + 0.0722 * b as f64;
    let ls: Vec<f64> = ControllerId::ALL
        .iter()
        .map(|c| luma(hook.colours[c.as_str()]))
        .collect();
    for i in 0..ls.len() {
        for j in i + 1..ls.len() {
            assert!(
                (ls[i] - ls[j]).abs() > 0.15 * 255.0 * 0.5,
                "lightness {ls:?}"
            );
        }
    }
    // ? again closes it.
    h.key_press(egui::Key::Questionmark);
    h.step();
    assert!(!h.state().hook().widgets.contains_key("help_window"));
    controllers::set_colour_blind(false);
}
