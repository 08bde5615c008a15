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
    assert!(
        h.query_by_label_contains(&format!("s = {s} ")).is_some(),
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
