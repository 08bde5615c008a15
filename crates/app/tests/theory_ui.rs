//! The paper's conditions in the app (issue 8): the Theory tab shows, per run on screen, the
//! checks `smclab theory` prints (the core's `run_checks` of that run), its eq. 23 badge flips
//! when Σ2 is dragged below eq. 23's bound, a click on the (Σ1, Σ2) plane sets both gains (one
//! undo step), and the Equations tab shows each law's numbered equations with live values.

mod common;
use common::{click_at as click, missing_math_glyphs, settle, widget as rect};
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use smclab_app::TunerApp;
use smclab_core::checks::run_checks;
use smclab_core::perturbation::Verdict;
use smclab_core::theory::DEFAULT_SLIDING_TOL;
use smclab_core::{ControllerId, Scenario};

fn app(scn: Scenario) -> Harness<'static, TunerApp> {
    let mut h = Harness::builder()
        // Tall enough for the side column to show the (Σ1, Σ2) plane without scrolling.
        .with_size(egui::vec2(1280.0, 1600.0))
        .with_accessibility_check(false)
        .build_ui_state(
            |ui, app: &mut TunerApp| app.frame_ui(ui),
            TunerApp::with_scenario(scn, "test".into()),
        );
    settle(&mut h);
    h.state_mut().playback.playing = false;
    h.step();
    h
}

fn open_tab(h: &mut Harness<'static, TunerApp>, tab: &str) {
    let r = rect(h, &format!("side_tab:{tab}"));
    click(h, r.center());
    h.step();
    assert_eq!(h.state().hook().side_tab, tab);
}

/// The paper's arm without friction or disturbance and with an exact model: D = 0, so the K a
/// run meets is 0 and eq. 23 holds exactly when Σ1, Σ2 > 0.
fn ideal_plant() -> Scenario {
    let mut s = Scenario::paper();
    s.t_end = 2.0;
    s.set("friction.coulomb", "0").expect("friction.coulomb");
    s.set("friction.viscous", "0").expect("friction.viscous");
    s.set("disturbance.amplitude", "0")
        .expect("disturbance.amplitude");
    s
}

fn verdicts(h: &Harness<'static, TunerApp>, c: ControllerId) -> Vec<Verdict> {
    let hook = h.state().hook();
    let rc = hook
        .theory
        .iter()
        .find(|r| r.controller == c)
        .expect("checks");
    rc.joints.iter().map(|j| j.eq23.verdict.clone()).collect()
}

#[test]
fn the_theory_tab_shows_the_checks_of_the_runs_on_screen() {
    let mut scn = Scenario::paper();
    scn.t_end = 3.0;
    let mut h = app(scn.clone());
    open_tab(&mut h, "theory");
    let hook = h.state().hook();
    assert_eq!(hook.theory.len(), 3, "one per run on screen");
    for rc in &hook.theory {
        let run = h.state().runs.slot(rc.controller).run.clone().expect("run");
        let want = run_checks(&scn.controller(rc.controller), &run, DEFAULT_SLIDING_TOL);
        assert_eq!(
            rc, &want,
            "{}: the core's checks of that run",
            rc.controller
        );
        for j in 1..=3 {
            rect(&h, &format!("eq23:{}:{j}", rc.controller.as_str()));
        }
    }
    // On the paper's arm, friction and the disturbance do not vanish with s: eq. 23 is
    // violated, and the badges say so; SMC and NFTSMC have no super-twisting gains.
    assert!(verdicts(&h, ControllerId::Ftsmc)
        .iter()
        .all(|v| *v == Verdict::Violated));
    assert!(matches!(
        verdicts(&h, ControllerId::Smc)[0],
        Verdict::NotApplicable(_)
    ));
    assert!(h.query_all_by_label("violated").next().is_some());
    assert!(h.query_by_label_contains("eq. 15: T_s below").is_some());
    rect(&h, "sigma_plane");
}

#[test]
fn the_eq23_badge_flips_when_sigma2_goes_below_the_bound() {
    let mut h = app(ideal_plant());
    open_tab(&mut h, "theory");
    let hook = h.state().hook();
    let ft = hook
        .theory
        .iter()
        .find(|r| r.controller == ControllerId::Ftsmc)
        .unwrap();
    assert_eq!(
        ft.joints[0].eq23.measured.map(|m| m.k),
        Some(0.0),
        "D = 0 on the ideal plant"
    );
    assert!(verdicts(&h, ControllerId::Ftsmc)
        .iter()
        .all(|v| *v == Verdict::Satisfied));
    assert!(h.query_all_by_label("satisfied").next().is_some());
    // Σ2 to 0: eq. 23's (ii) asks Σ2 > 0 even for K = 0.
    let mut edit = h.state().edit.clone();
    edit.ftsmc.sigma2 = [0.0; 3];
    h.state_mut().edit = edit;
    settle(&mut h);
    h.step();
    assert!(verdicts(&h, ControllerId::Ftsmc)
        .iter()
        .all(|v| *v == Verdict::Violated));
    assert!(h.query_all_by_label("violated").next().is_some());
}

#[test]
fn a_click_on_the_sigma_plane_sets_both_gains_in_one_undo_step() {
    let mut scn = Scenario::paper();
    scn.t_end = 2.0;
    let mut h = app(scn);
    open_tab(&mut h, "theory");
    let before = h.state().runs.scenario.clone();
    let plane = rect(&h, "sigma_plane");
    // Up and to the right of the point (the point is at the view's lower left part).
    click(&mut h, plane.right_top() + egui::vec2(-40.0, 40.0));
    settle(&mut h);
    let after = h.state().runs.scenario.clone();
    let (s1, s2) = (after.ftsmc.sigma1, after.ftsmc.sigma2);
    assert!(
        s1[0] > before.ftsmc.sigma1[0] && s2[0] > before.ftsmc.sigma2[0],
        "{s1:?} {s2:?}"
    );
    assert!(
        s1.iter().all(|&x| x == s1[0]),
        "every joint, as the slider: {s1:?}"
    );
    // Undo gives the paper's gains back.
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    settle(&mut h);
    assert_eq!(h.state().runs.scenario, before);
}

#[test]
fn the_equations_tab_numbers_each_law_and_shows_live_values() {
    let mut scn = Scenario::paper();
    scn.t_end = 2.0;
    let mut h = app(scn);
    h.state_mut().playback.t = 1.0;
    open_tab(&mut h, "equations");
    for c in ControllerId::ALL {
        rect(&h, &format!("equations:{}", c.as_str()));
    }
    for text in [
        "(eq. 8)",
        "(eq. 20)",
        "(eqs. 21–22)",
        "(eq. 23)",
        "(eq. 15)",
        "(ref. [14])",
    ] {
        assert!(h.query_all_by_label(text).next().is_some(), "{text} shown");
    }
    // The live value of FTSMC's s at t = 1 s is the run's logged one.
    let run = h
        .state()
        .runs
        .slot(ControllerId::Ftsmc)
        .run
        .clone()
        .unwrap();
    let k = run.index_at(1.0);
    let s = smclab_app::format::fmt_sig(run.s[k][0]);
    // (each value its own label: the row wraps between values)
    assert!(
        h.query_all_by_label(&format!("s = {s}")).next().is_some(),
        "s = {s} at t = {}",
        run.t[k]
    );
    // A gain field edits its key.
    rect(&h, "eqgain:ftsmc.sigma1");
}

#[test]
fn every_equation_is_drawable_in_the_math_font() {
    use smclab_core::controller::Controller;
    let scn = Scenario::paper();
    for c in ControllerId::ALL {
        for eq in scn.controller(c).equations() {
            let missing = missing_math_glyphs(eq.text);
            assert!(missing.is_empty(), "{c}: '{}' lacks {missing:?}", eq.text);
        }
    }
}

/// One mouse event per frame: move to `p`, with the button `pressed` or released.
fn mouse(h: &mut Harness<'static, TunerApp>, p: egui::Pos2, pressed: Option<bool>) {
    h.input_mut().events.push(egui::Event::PointerMoved(p));
    if let Some(pressed) = pressed {
        h.input_mut().events.push(egui::Event::PointerButton {
            pos: p,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
    }
    h.step();
}

#[test]
fn a_drag_on_the_sigma_plane_keeps_its_view_and_sets_the_values_under_the_pointer() {
    let mut scn = Scenario::paper();
    scn.t_end = 2.0;
    let mut h = app(scn);
    open_tab(&mut h, "theory");
    let before = h.state().runs.scenario.clone();
    let plane = rect(&h, "sigma_plane");
    let [x0, x1, y0, y1] = h.state().hook().sigma_plane.expect("the plane's view");
    let (lx, ly) = (
        before.ftsmc.sigma1[0].log10(),
        before.ftsmc.sigma2[0].log10(),
    );
    let at = |lx: f64, ly: f64| {
        egui::pos2(
            plane.left() + ((lx - x0) / (x1 - x0)) as f32 * plane.width(),
            plane.top() + ((y1 - ly) / (y1 - y0)) as f32 * plane.height(),
        )
    };
    let start = at(lx, ly);
    // Half a decade up and right of the point (the view has a decade of margin around it).
    let end = at(lx + 0.5, ly + 0.5);
    assert!(plane.contains(end), "{end:?} in {plane:?}");
    mouse(&mut h, start, None);
    mouse(&mut h, start, Some(true));
    for i in 1..=8 {
        mouse(&mut h, start + (end - start) * (i as f32 / 8.0), None);
        // The view does not follow the point while the drag lasts.
        assert_eq!(
            h.state().hook().sigma_plane,
            Some([x0, x1, y0, y1]),
            "step {i}"
        );
    }
    mouse(&mut h, end, Some(false));
    settle(&mut h);
    let after = h.state().runs.scenario.clone();
    // The values under the release point in the view the drag started in (to a pixel).
    let want_x = x0 + ((end.x - plane.left()) / plane.width()) as f64 * (x1 - x0);
    let want_y = y1 - ((end.y - plane.top()) / plane.height()) as f64 * (y1 - y0);
    let px = (
        (x1 - x0) / plane.width() as f64,
        (y1 - y0) / plane.height() as f64,
    );
    for j in 0..3 {
        let (s1, s2) = (after.ftsmc.sigma1[j], after.ftsmc.sigma2[j]);
        assert!(
            (s1.log10() - want_x).abs() < px.0 + 0.003,
            "Σ1 {s1} vs 10^{want_x}"
        );
        assert!(
            (s2.log10() - want_y).abs() < px.1 + 0.003,
            "Σ2 {s2} vs 10^{want_y}"
        );
    }
    // One undo step for the whole drag.
    assert_eq!(
        h.state().hook().undo_what.as_deref(),
        Some("edit of ftsmc.sigma1, ftsmc.sigma2")
    );
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    settle(&mut h);
    assert_eq!(h.state().runs.scenario, before);
}
