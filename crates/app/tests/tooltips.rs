//! Every tooltip of the main views can be drawn. Each widget of the accessibility tree (labels
//! included) is hovered, with egui's tooltip delay set to zero, in a few views: the paper's
//! run with the gain panel and Table 2, a lesson's bar, a pinned reference, Present mode, the
//! Theory and Equations tabs, the presets, keys and QR windows, the Lessons menu, the phone's
//! layout and its View menu, and the sweep window's two pages.
//! egui_kittest panics on a character that no font of its family has. In the browser that
//! character is drawn as an empty box instead (egui's default `MissingGlyphPolicy::Tofu`).
//! So each character of a tooltip must be in Ubuntu-Light or in the DejaVu subset that
//! `fonts.rs` makes the proportional family's fallback (or the text must go through
//! `format::drawable`). One gap: kittest shows no tooltip for the lesson bar's Try button, which
//! the browser does show (a headless Chromium screenshot, 2026-12-25). So that tooltip's text
//! is not checked here.

mod common;
use common::{click_at, settle, widget};
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use smclab_app::session::Session;
use smclab_app::TunerApp;

fn harness(fragment: &str) -> Harness<'static, TunerApp> {
    harness_at(fragment, egui::vec2(1280.0, 720.0))
}

/// The app on a link at a screen of `size` points, playback paused, no tooltip delay.
fn harness_at(fragment: &str, size: egui::Vec2) -> Harness<'static, TunerApp> {
    let (mut session, scn) =
        Session::startup(Box::new(smclab_app::storage::Memory::default()), fragment);
    session.set_browser(true);
    let app = TunerApp::with_session(scn, session, "test".into());
    let mut h = Harness::builder()
        .with_size(size)
        .with_step_dt(0.1)
        .with_accessibility_check(false)
        .build_ui_state(|ui, app: &mut TunerApp| app.frame_ui(ui), app);
    settle(&mut h);
    // A still arm: the frames below only hover.
    h.state_mut().playback.playing = false;
    h.ctx.all_styles_mut(|s| s.interaction.tooltip_delay = 0.0);
    h.step();
    h
}

/// Hovers the centre of every widget on screen, one frame each plus one for its tooltip.
/// Returns how many were hovered.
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
