//! Every tooltip of the main views can be drawn, and fits on the screen. Each widget of the
//! accessibility tree (labels included) is hovered, with egui's tooltip delay set to zero, in a
//! few views: the paper's run with the gain panel and Table 2, a lesson's bar, a pinned
//! reference, Present mode, the Theory and Equations tabs, the presets, keys and QR windows,
//! the Lessons menu, the phone's layout and its View menu, the sweep window's two pages, and
//! after a bad link, edits and errors (the banner's messages, the notice of a dropped
//! reference, Undo, a refused value, the native video message) with the PNG menu open.
//!
//! Each tooltip must lie whole on the screen: egui's are up to 500 points wide, a phone is 390
//! (`ui/layout.rs` narrows them). egui_kittest panics on a character that no font of its
//! family has; in the browser that character is drawn as an empty box instead (egui's default
//! `MissingGlyphPolicy::Tofu`). So each character of a tooltip must be in Ubuntu-Light or in
//! the DejaVu subset that `fonts.rs` makes the proportional family's fallback (or the text
//! must go through `format::drawable`). One gap: kittest shows no tooltip for the lesson bar's
//! Try button, which the browser does show (a headless Chromium screenshot, 2026-12-25). So
//! that tooltip's text is not checked here.

mod common;
use common::{click_at, link_harness, settle, widget};
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use smclab_app::TunerApp;

fn harness(fragment: &str) -> Harness<'static, TunerApp> {
    harness_at(fragment, egui::vec2(1280.0, 720.0))
}

/// The app on a link at a screen of `size` points, playback paused, no tooltip delay.
fn harness_at(fragment: &str, size: egui::Vec2) -> Harness<'static, TunerApp> {
    let mut h = link_harness(fragment, size);
    settle(&mut h);
    // A still arm: the frames below only hover.
    h.state_mut().playback.playing = false;
    h.ctx.all_styles_mut(|s| s.interaction.tooltip_delay = 0.0);
    h.step();
    h
}

/// Hovers the centre of every widget on screen, one frame each plus one for its tooltip, and
/// checks that each tooltip lies on the screen. Returns how many were hovered.
fn hover_everything(h: &mut Harness<'static, TunerApp>) -> usize {
    let screen = h.ctx.content_rect();
    let mut centres: Vec<egui::Pos2> = h
        .query_all_by(|n| n.bounding_box().is_some())
        .map(|n| n.rect())
        .filter(|r| r.is_positive() && screen.contains(r.center()))
        .map(|r| r.center())
        .collect();
    centres.sort_by(|a, b| (a.y, a.x).partial_cmp(&(b.y, b.x)).expect("finite"));
    centres.dedup();
    for &p in &centres {
        h.hover_at(p);
        h.step();
        h.step();
        // Every tooltip whole on the screen (egui's are up to 500 points wide, a phone 390).
        let off: Vec<egui::Rect> = h.ctx.memory(|m| {
            m.areas()
                .visible_layer_ids()
                .into_iter()
                .filter(|l| l.order == egui::Order::Tooltip)
                .filter_map(|l| m.area_rect(l.id))
                .filter(|r| !screen.expand(0.5).contains_rect(*r))
                .collect()
        });
        assert!(
            off.is_empty(),
            "hovered at {p:?}: tooltips {off:?} run off the screen {screen:?}"
        );
    }
    centres.len()
}

fn click(h: &mut Harness<'static, TunerApp>, name: &str) {
    let p = widget(h, name).center();
    click_at(h, p);
    h.step();
}

#[test]
fn every_tooltip_of_the_paper_run_and_a_lesson_is_drawable() {
    let mut h = harness("v=1&preset=paper&t_end=2&lesson=paper-in-six-steps&step=1");
    assert!(h.state().hook().lesson.is_some(), "the lesson bar is open");
    let n = hover_everything(&mut h);
    assert!(n > 50, "only {n} widgets hovered");
}

#[test]
fn every_tooltip_with_a_pinned_reference_and_in_present_mode_is_drawable() {
    let mut h = harness("v=1&preset=paper&t_end=2");
    click(&mut h, "pin_reference");
    assert!(h.state().hook().reference_pinned, "a reference is pinned");
    let n = hover_everything(&mut h);
    assert!(n > 50, "pinned: only {n} widgets hovered");
    click(&mut h, "presentation");
    assert!(h.state().hook().presentation, "Present mode");
    let n = hover_everything(&mut h);
    assert!(n > 20, "Present mode: only {n} widgets hovered");
}

#[test]
fn every_tooltip_of_the_theory_and_equations_tabs_is_drawable() {
    let mut h = harness("v=1&preset=paper&t_end=2");
    for tab in ["theory", "equations"] {
        click(&mut h, &format!("side_tab:{tab}"));
        assert_eq!(h.state().hook().side_tab, tab);
        let n = hover_everything(&mut h);
        assert!(n > 20, "{tab}: only {n} widgets hovered");
    }
}

#[test]
fn every_tooltip_of_the_presets_keys_and_qr_windows_is_drawable() {
    for (button, window) in [
        ("presets_open", "presets_window"),
        ("help_open", "help_window"),
        ("show_qr", "qr_window"),
    ] {
        let mut h = harness("v=1&preset=paper&t_end=2");
        click(&mut h, button);
        assert!(
            h.state().hook().widgets.contains_key(window),
            "{button} opens {window}"
        );
        let n = hover_everything(&mut h);
        assert!(n > 50, "{window}: only {n} widgets hovered");
    }
}

#[test]
fn every_tooltip_of_the_view_and_lessons_menus_is_drawable() {
    // The View menu is the phone's (the wide layouts show its toggles in the top bar).
    for (menu, size) in [
        ("view_menu", egui::vec2(390.0, 844.0)),
        ("lessons_open", egui::vec2(1280.0, 720.0)),
    ] {
        let mut h = harness_at("v=1&preset=paper&t_end=2", size);
        let before = h.query_all_by(|_| true).count();
        click(&mut h, menu);
        let open = h.query_all_by(|_| true).count();
        assert!(open > before + 3, "{menu} opens: {before} → {open} widgets");
        hover_everything(&mut h);
        // Hovering, not clicking: the menu is still open at the end.
        let after = h.query_all_by(|_| true).count();
        assert!(
            after > before + 3,
            "{menu} stays open: {before} → {after} widgets"
        );
    }
}

#[test]
fn every_tooltip_of_the_sweep_window_is_drawable() {
    let mut h = harness("v=1&preset=paper&t_end=0.4");
    click(&mut h, "sweep_open");
    h.state_mut().sweep_window.form.x.n = 2;
    h.state_mut().sweep_window.form.y.n = 2;
    h.step();
    click(&mut h, "sweep_run");
    for _ in 0..4000 {
        h.step();
        if h.state().hook().sweep.state != "running" {
            break;
        }
        // A little real time for the pool's threads.
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    assert_eq!(h.state().hook().sweep.state, "done", "the 2 × 2 map");
    let n = hover_everything(&mut h);
    assert!(n > 20, "the map: only {n} widgets hovered");
    click(&mut h, "sweep_page:tune");
    assert_eq!(h.state().hook().sweep.page, "tune");
    let n = hover_everything(&mut h);
    assert!(n > 20, "the tuner: only {n} widgets hovered");
}

/// Types `text` over the entry of `key` and commits it.
fn type_into(h: &mut Harness<'static, TunerApp>, key: &str, text: &str) {
    let p = widget(h, &format!("text:{key}")).center();
    click_at(h, p);
    h.step();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.step();
    h.event(egui::Event::Text(text.into()));
    h.step();
    h.key_press(egui::Key::Enter);
    settle(h);
    for _ in 0..6 {
        h.step();
    }
}

#[test]
fn every_tooltip_after_a_bad_link_edits_and_errors_and_in_the_png_menu_is_drawable() {
    // A link with a key that does not exist and a value its key refuses: the banner names both.
    let mut h = harness("v=1&preset=paper&t_end=2&bogus=1&smc.c=abc");
    assert!(
        h.state().hook().widgets.contains_key("banner"),
        "the banner names the link's bad keys"
    );
    // A pinned reference, then a new horizon: the reference is dropped with a notice, and Undo
    // names the edit.
    click(&mut h, "pin_reference");
    type_into(&mut h, "t_end", "1");
    assert_eq!(h.state().runs.scenario.t_end, 1.0);
    assert!(
        h.state().compare.notice.is_some(),
        "the dropped reference's notice"
    );
    assert!(h.state().history.undo_what().is_some(), "an undo step");
    // A value its key refuses, shown under the entry; and a video, which only a browser records
    // (natively the banner says so).
    type_into(&mut h, "dt", "abc");
    assert!(
        h.query_by_label_contains("Invalid values below").is_some(),
        "the refused value's message"
    );
    click(&mut h, "record");
    let n = hover_everything(&mut h);
    assert!(n > 50, "after the edits: only {n} widgets hovered");
    let before = h.query_all_by(|_| true).count();
    click(&mut h, "export_png");
    let open = h.query_all_by(|_| true).count();
    assert!(
        open > before + 2,
        "the PNG menu opens: {before} → {open} widgets"
    );
    hover_everything(&mut h);
}
