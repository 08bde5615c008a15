//! The plane figures driven headless (egui_kittest): the phase portrait draws every controller
//! and each one's manifold s = 0 from the running gains (checked against the law's own s, and
//! SMC's against the closed form ė = −c e), redrawn when a gain changes; the playback dot sits
//! on the run; FTSMC's (s, v) plane is explained, not drawn empty, when FTSMC is off; the new
//! figures are off by default, focusable by key and whole on screen in *Present*.

mod common;
use common::settle;
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use smclab_app::figures::FigureId;
use smclab_app::TunerApp;
use smclab_core::theory::surface;
use smclab_core::{ControllerId, Scenario};

fn harness(scn: Scenario, figures: &[FigureId]) -> Harness<'static, TunerApp> {
    let mut h = common::harness_for(TunerApp::with_scenario(scn, "test".into()));
    h.state_mut().plots.figures = figures.to_vec();
    settle(&mut h);
    h.state_mut().playback.playing = false;
    steps(&mut h, 2);
    h
}

fn paper(t_end: f64) -> Scenario {
    let mut scn = Scenario::paper();
    scn.t_end = t_end;
    scn
}

fn steps(h: &mut Harness<'static, TunerApp>, n: usize) {
    for _ in 0..n {
        h.step();
    }
}

fn manifold(h: &Harness<'static, TunerApp>, plot: &str, c: ControllerId) -> Vec<[f64; 2]> {
    let p = &h.state().plots.drawn[plot];
    p.curves
        .get(&format!("manifold:{}", c.as_str()))
        .unwrap_or_else(|| panic!("{plot}: no manifold of {c:?}: {:?}", p.curves.keys()))
        .clone()
}

#[test]
fn the_new_figures_are_off_by_default() {
    let h = common::harness_for(TunerApp::with_scenario(paper(0.5), "test".into()));
    assert_eq!(h.state().plots.figures, FigureId::PAPER);
    assert_eq!(h.state().view_state().encode(), "");
}

#[test]
fn the_phase_portrait_draws_every_controller_and_its_manifold_from_the_law() {
    let scn = paper(2.0);
    let mut h = harness(scn.clone(), &[FigureId::Phase]);
    h.state_mut().plots.joints = [true, true, true];
    steps(&mut h, 3);
    for j in 1..=3 {
        let plot = format!("phase:{j}");
        let p = h.state().plots.drawn[&plot].clone();
        assert_eq!(p.traces, ["smc", "nftsmc", "ftsmc"], "{plot}");
        // e(0) = θ(0) − θd(0) is on screen: the reaching phase is not clipped away.
        let e0 = scn.q0[j - 1] - scn.traj.at(0.0).q[j - 1];
        assert!(
            p.bounds[0] <= e0.min(0.0) && e0.max(0.0) <= p.bounds[1],
            "{plot}: e(0) = {e0} in {:?}",
            p.bounds
        );
        for c in ControllerId::ALL {
            let law = scn.gains(c).law();
            let pts = manifold(&h, &plot, c);
            assert!(pts.len() >= 8, "{plot} {c:?}: {} points", pts.len());
            // Over the plot's e range.
            let (first, last) = (pts[0][0], pts[pts.len() - 1][0]);
            assert!((first - p.bounds[0]).abs() < 1e-9 && (last - p.bounds[1]).abs() < 1e-9);
            for &[e, de] in &pts {
                let s = surface(&law, j - 1, e, de);
                assert!(
                    s.abs() < 1e-9 * (1.0 + de.abs()),
                    "{plot} {c:?}: s({e}, {de}) = {s}"
                );
            }
        }
        // SMC's manifold is the line ė = −c e (the paper's eq. for s = ė + c e), by hand.
        let c = scn.smc.c[j - 1];
        for [e, de] in manifold(&h, &plot, ControllerId::Smc) {
            assert!((de + c * e).abs() < 1e-12 * (1.0 + e.abs()), "{e} {de}");
        }
    }
}

#[test]
fn the_manifold_is_redrawn_when_a_gain_changes() {
    let mut h = harness(paper(1.0), &[FigureId::Phase]);
    let before = manifold(&h, "phase:1", ControllerId::Smc);
    let ft_before = manifold(&h, "phase:1", ControllerId::Ftsmc);
    h.state_mut().edit.smc.c = [5.0; 3];
    settle(&mut h);
    steps(&mut h, 2);
    let after = manifold(&h, "phase:1", ControllerId::Smc);
    assert_ne!(before, after);
    for [e, de] in &after {
        assert!((de + 5.0 * e).abs() < 1e-12 * (1.0 + e.abs()), "{e} {de}");
    }
    // Another controller's gains, another curve: FTSMC's moves with γ1, SMC's does not.
    h.state_mut().edit.ftsmc.gamma1 = [3.0; 3];
    settle(&mut h);
    steps(&mut h, 2);
    let law = h.state().runs.scenario.gains(ControllerId::Ftsmc).law();
    let ft_after = manifold(&h, "phase:1", ControllerId::Ftsmc);
    assert_ne!(ft_before, ft_after);
    for &[e, de] in &ft_after {
        assert!(surface(&law, 0, e, de).abs() < 1e-9 * (1.0 + de.abs()));
    }
}

#[test]
fn the_playback_dot_is_the_run_at_the_playback_time() {
    let mut h = harness(paper(2.0), &[FigureId::Phase, FigureId::Sv]);
    for t in [0.0, 0.35, 1.5] {
        h.state_mut().playback.t = t;
        steps(&mut h, 2);
        for c in ControllerId::ALL {
            let run = h.state().runs.slot(c).run.clone().expect("a run");
            let k = run.index_at(t);
            let p = &h.state().plots.drawn["phase:1"];
            let dot = p.curves[&format!("dot:{}", c.as_str())][0];
            assert_eq!(dot, [run.e[k][0], run.de[k][0]], "{c:?} at {t}");
        }
        let run = h
            .state()
            .runs
            .slot(ControllerId::Ftsmc)
            .run
            .clone()
            .unwrap();
        let k = run.index_at(t);
        let sv = &h.state().plots.drawn["sv:1"];
        assert_eq!(sv.traces, ["ftsmc"]);
        assert_eq!(sv.curves["dot:ftsmc"][0], [run.s[k][0], run.z[k][0]]);
    }
}

#[test]
fn the_sv_plane_is_explained_when_ftsmc_is_off() {
    let mut scn = paper(1.0);
    scn.controllers = vec![ControllerId::Smc, ControllerId::Nftsmc];
    let mut h = harness(scn, &[FigureId::Sv, FigureId::Phase]);
    let drawn = &h.state().plots.drawn;
    assert!(!drawn.contains_key("sv:1"), "{:?}", drawn.keys());
    assert_eq!(drawn["phase:1"].traces, ["smc", "nftsmc"]);
    assert!(
        h.query_by_label_contains("FTSMC (proposed), which is off")
            .is_some(),
        "a message in place of the plot"
    );
    // Hidden by the legend: the same.
    h.state_mut().edit.controllers = ControllerId::ALL.to_vec();
    settle(&mut h);
    steps(&mut h, 2);
    assert_eq!(h.state().plots.drawn["sv:1"].traces, ["ftsmc"]);
    assert!(h
        .query_by_label_contains("FTSMC (proposed), which is off")
        .is_none());
    h.state_mut().plots.hidden = vec![ControllerId::Ftsmc];
    steps(&mut h, 2);
    assert!(!h.state().plots.drawn.contains_key("sv:1"));
    assert!(h
        .query_by_label_contains("FTSMC (proposed), which is hidden")
        .is_some());
}

#[test]
fn the_sv_plane_says_so_while_ftsmcs_first_run_is_computed() {
    let mut h = common::harness_for(TunerApp::with_scenario(paper(30.0), "test".into()));
    h.state_mut().plots.figures = vec![FigureId::Sv];
    h.step();
    if h.state().runs.slot(ControllerId::Ftsmc).run.is_none() {
        assert!(h.query_by_label_contains("Computing FTSMC").is_some());
    }
    settle(&mut h);
    assert!(h.query_by_label_contains("Computing FTSMC").is_none());
    assert_eq!(h.state().plots.drawn["sv:1"].traces, ["ftsmc"]);
}

#[test]
fn keys_6_and_7_focus_the_new_figures() {
    let mut h = harness(paper(0.5), &FigureId::PAPER);
    let plots = h.state().hook().widgets["plot:e"];
    let centre = egui::pos2(plots[0] + plots[2] / 2.0, plots[1] + plots[3] / 2.0);
    h.input_mut().events.push(egui::Event::PointerMoved(centre));
    steps(&mut h, 1);
    h.key_press(egui::Key::Num6);
    steps(&mut h, 2);
    assert_eq!(h.state().plots.focus, Some(FigureId::Phase));
    assert!(h.state().plots.drawn.contains_key("phase:1"));
    h.key_press(egui::Key::Num7);
    steps(&mut h, 2);
    assert_eq!(h.state().plots.focus, Some(FigureId::Sv));
}

#[test]
fn present_fits_every_figure_with_the_planes_on_screen() {
    for (w, hgt) in [(1920.0, 1080.0), (1280.0, 720.0)] {
        let mut h = Harness::builder()
            .with_size(egui::vec2(w, hgt))
            .build_ui_state(
                |ui, app: &mut TunerApp| app.frame_ui(ui),
                TunerApp::with_scenario(paper(2.0), "test".into()),
            );
        h.state_mut().plots.figures = FigureId::ALL.to_vec();
        settle(&mut h);
        h.get_by_label("Present").click();
        steps(&mut h, 8);
        let widgets = h.state().hook().widgets.clone();
        let plots = widgets["plots"];
        for f in FigureId::ALL {
            let key = f.figure().key();
            let b = widgets[&format!("plot_box:{key}")];
            let what = format!("{w}×{hgt}: plot_box:{key} {b:?} in {plots:?}");
            assert!(
                b[1] >= plots[1] - 1.0 && b[1] + b[3] <= plots[1] + plots[3] + 1.0,
                "{what}"
            );
            assert!(b[1] + b[3] <= hgt + 1.0, "{what}");
            let p = widgets[&format!("plot:{key}")];
            assert!(p[3] >= 50.0, "{what}: the plot is {} px high", p[3]);
        }
    }
}
