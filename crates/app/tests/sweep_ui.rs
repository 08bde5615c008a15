//! The gain map in the app (issue 9): the strip's Map button opens the window, Run computes the
//! map on the pool (threads natively, Web Workers in the browser), every cell is the core's own
//! cell, a click on a tile loads that cell's gains (one undo step) and the loaded run's E_j is
//! the cell's; Cancel stops it with the computed cells kept; a link carries the map and opening
//! it computes the map; a bad form names its field.

mod common;
use common::{click_at as click, settle, widget as rect};
use egui_kittest::Harness;
use smclab_app::session::Session;
use smclab_app::TunerApp;
use smclab_core::sweep::{codec, Plan};
use smclab_core::{ControllerId, Scenario};

fn short() -> Scenario {
    let mut s = Scenario::paper();
    s.t_end = 0.4;
    s
}

fn harness(app: TunerApp) -> Harness<'static, TunerApp> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 900.0))
        .with_accessibility_check(false)
        .build_ui_state(|ui, app: &mut TunerApp| app.frame_ui(ui), app);
    settle(&mut h);
    h.state_mut().playback.playing = false;
    h.step();
    h
}

/// The app on [`short`] at a screen of `w` × `hh` points, playback paused, the window opened.
fn opened(w: f32, hh: f32) -> Harness<'static, TunerApp> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(w, hh))
        .with_accessibility_check(false)
        .build_ui_state(
            |ui, app: &mut TunerApp| app.frame_ui(ui),
            TunerApp::with_scenario(short(), "test".into()),
        );
    settle(&mut h);
    h.state_mut().playback.playing = false;
    let r = rect(&h, "sweep_open");
    click(&mut h, r.center());
    h
}

/// Clicks the Auto-tune tab's Run and steps (with a little real time for the threads) until
/// the tune is no longer starting or running.
fn run_tune(h: &mut Harness<'static, TunerApp>) {
    let r = rect(h, "tune_run");
    click(h, r.center());
    for _ in 0..4000 {
        h.step();
        let t = h.state().hook().sweep.tune.clone().expect("a tune");
        if !matches!(t.state, "starting" | "running") {
            return;
        }
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
}

/// Steps (with a little real time for the threads) until the map is no longer running.
fn finish(h: &mut Harness<'static, TunerApp>) {
    for _ in 0..4000 {
        h.step();
        if h.state().hook().sweep.state != "running" {
            h.step();
            return;
        }
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    panic!("the map never finished");
}

fn open_and_run(h: &mut Harness<'static, TunerApp>, n: usize) {
    assert!(
        !h.state().hook().sweep.started,
        "no worker before the window"
    );
    let r = rect(h, "sweep_open");
    click(h, r.center());
    assert!(h.state().hook().sweep.open);
    // The open window starts the workers before its Run (their start is not the map's).
    assert!(
        h.state().hook().sweep.started,
        "the open window starts the workers"
    );
    h.state_mut().sweep_window.form.x.n = n;
    h.state_mut().sweep_window.form.y.n = n;
    h.step();
    let r = rect(h, "sweep_run");
    click(h, r.center());
    assert_eq!(h.state().hook().sweep.state, "running");
}

#[test]
fn a_map_fills_in_and_a_click_loads_its_cell_whose_run_is_the_cell() {
    let mut h = harness(TunerApp::with_scenario(short(), "test".into()));
    open_and_run(&mut h, 4);
    finish(&mut h);
    let hook = h.state().hook().sweep.clone();
    assert_eq!((hook.state, hook.done, hook.total), ("done", 16, 16));
    assert!(hook.workers >= 1);
    assert!(hook.coarse_ms.is_some() && hook.full_ms.is_some());
    // Every cell is the core's cell of the same sweep on the same scenario (the CLI's).
    let sweep = h.state().sweeps.job.as_ref().unwrap().sweep().clone();
    let plan = Plan::new(&sweep, &short()).unwrap();
    for &(ix, iy, value, _) in &hook.cells {
        let cell = plan
            .evaluate(smclab_core::sweep::GridCell { ix, iy })
            .unwrap();
        assert_eq!(value, cell.value, "cell ({ix}, {iy})");
    }
    assert_eq!(hook.cells.len(), 16);
    // The hook leaves the cells out while the window is closed (it is written every frame);
    // the map itself stays and is there again when the window opens.
    let tune = rect(&h, "sweep_open");
    click(&mut h, tune.center());
    assert!(!h.state().hook().sweep.open);
    assert!(h.state().hook().sweep.cells.is_empty());
    assert_eq!(h.state().hook().sweep.done, 16);
    click(&mut h, tune.center());
    h.step();
    assert!(h.state().hook().sweep.open);
    assert_eq!(h.state().hook().sweep.cells, hook.cells);
    // The address bar's view carries the map.
    assert!(h.state().hook().view_link.contains(&codec::encode(&sweep)));

    // A click on tile (2, 1): its gains load, one undo step.
    let map = rect(&h, "sweep_map");
    // The tiles fill the plot's frame minus its axes; find the tile's centre through the
    // hook's bounds is not exposed, so aim by the loaded result instead: click, then check.
    let p = egui::pos2(
        map.left() + map.width() * 0.62,
        map.top() + map.height() * 0.6,
    );
    click(&mut h, p);
    settle(&mut h);
    let edit = h.state().edit.clone();
    assert_ne!(
        edit.ftsmc.sigma1,
        short().ftsmc.sigma1,
        "a cell's gains loaded"
    );
    let (ix, iy) = (0..4)
        .flat_map(|ix| (0..4).map(move |iy| (ix, iy)))
        .find(|&(ix, iy)| {
            edit.ftsmc.sigma1[0] == sweep.x.value(ix) && edit.ftsmc.sigma2[0] == sweep.y.value(iy)
        })
        .expect("the loaded gains are a cell's");
    assert_eq!(
        h.state().hook().undo_what.as_deref(),
        Some("a gain map's cell")
    );
    let slot = h.state().runs.slot(ControllerId::Ftsmc);
    let e = slot.summary.as_ref().expect("FTSMC ran").mean_abs_error;
    let cell = plan
        .evaluate(smclab_core::sweep::GridCell { ix, iy })
        .unwrap();
    assert_eq!(
        Some(e),
        cell.mean_abs_error,
        "the loaded run is the cell ({ix}, {iy})"
    );
    // The other controllers still run.
    assert_eq!(h.state().runs.scenario.controllers, short().controllers);
}

#[test]
fn cancel_stops_the_map_and_keeps_its_cells() {
    let mut s = short();
    s.t_end = 3.0;
    let mut h = harness(TunerApp::with_scenario(s, "test".into()));
    open_and_run(&mut h, 32);
    h.step();
    let r = rect(&h, "sweep_cancel");
    click(&mut h, r.center());
    let hook = h.state().hook().sweep.clone();
    assert_eq!(hook.state, "cancelled");
    assert!(hook.done < hook.total);
    let kept = hook.done;
    for _ in 0..20 {
        h.step();
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    assert_eq!(
        h.state().hook().sweep.done,
        kept,
        "nothing arrives after a cancel"
    );
}

#[test]
fn a_link_with_a_map_opens_the_window_and_computes_it() {
    let frag = "v=1&preset=paper&t_end=0.3&sweep.x=ftsmc.sigma1:20:80:3:lin\
                &sweep.y=ftsmc.alpha:0.6:0.9:2:lin&sweep.metric=tv";
    let (session, scn) = Session::startup(Box::new(smclab_app::storage::Memory::default()), frag);
    assert_eq!(scn.t_end, 0.3);
    let mut h = harness(TunerApp::with_session(scn, session, "test".into()));
    finish(&mut h);
    let hook = h.state().hook().sweep.clone();
    assert!(hook.open);
    assert_eq!((hook.state, hook.total), ("done", 6));
    assert_eq!(
        hook.text.as_deref(),
        Some("sweep.x=ftsmc.sigma1:20:80:3:lin&sweep.y=ftsmc.alpha:0.6:0.9:2:lin&sweep.metric=tv")
    );
    assert!(h.state().hook().errors.is_empty());
}

#[test]
fn a_bad_form_names_its_field_and_runs_nothing() {
    let mut h = harness(TunerApp::with_scenario(short(), "test".into()));
    let r = rect(&h, "sweep_open");
    click(&mut h, r.center());
    h.state_mut().sweep_window.form.y.lo = "-1".into();
    h.step();
    let r = rect(&h, "sweep_run");
    click(&mut h, r.center());
    let hook = h.state().hook().sweep.clone();
    assert_eq!(hook.state, "none");
    let e = hook.error.expect("an error");
    assert!(e.starts_with("y"), "{e}");
}

#[test]
fn the_auto_tune_finds_the_clis_gains_for_its_seed_and_applies_them() {
    use smclab_core::tune::nelder_mead::minimize;
    use smclab_core::tune::Problem;
    let mut h = harness(TunerApp::with_scenario(short(), "test".into()));
    let r = rect(&h, "sweep_open");
    click(&mut h, r.center());
    h.step();
    let r = rect(&h, "sweep_page:tune");
    click(&mut h, r.center());
    h.step();
    assert_eq!(h.state().hook().sweep.page, "tune");
    h.state_mut().sweep_window.tune_form.budget = 16;
    h.state_mut().sweep_window.tune_form.robust = true;
    h.state_mut().sweep_window.tune_form.plants = 2;
    h.step();
    let spec = h.state().sweep_window.tune_form.spec().unwrap();
    run_tune(&mut h);
    let t = h.state().hook().sweep.tune.clone().unwrap();
    assert_eq!(t.state, "done", "{:?}", t.error);
    assert_eq!(t.evaluations, 16);
    assert!(!t.history.is_empty());
    // `smclab tune`'s loop on the same scenario and spec.
    let p = Problem::new(&spec, &short()).unwrap();
    let nm = minimize(|u| p.evaluate(u).cost, &p.start(), p.options());
    let (u, cost) = nm.best().unwrap();
    assert_eq!(t.best_cost, Some(cost));
    let want: Vec<(String, f64)> = p.gains(u).into_iter().map(|(k, v)| (k.into(), v)).collect();
    assert_eq!(t.best, want);
    // Apply: the gains load, one undo step.
    h.step();
    let r = rect(&h, "tune_apply");
    click(&mut h, r.center());
    settle(&mut h);
    let edit = &h.state().edit;
    for (k, v) in &want {
        let got = edit.get(k).unwrap();
        assert_eq!(got, smclab_core::params::fmt_num(*v), "{k}");
    }
    assert_eq!(
        h.state().hook().undo_what.as_deref(),
        Some("a gain map's cell")
    );
}

#[test]
fn a_link_map_due_while_the_scenario_is_invalid_says_why_it_waits_and_starts_once_fixed() {
    // A link's map is due, but the edited scenario is invalid (an edit in progress: the link
    // itself is repaired on arrival, `Session::startup`).
    let frag = "v=1&preset=paper&t_end=0.2&sweep.x=ftsmc.sigma1:20:80:2:lin\
                &sweep.y=ftsmc.alpha:0.6:0.9:2:lin&sweep.metric=e";
    let (session, scn) = Session::startup(Box::new(smclab_app::storage::Memory::default()), frag);
    let mut app = TunerApp::with_session(scn, session, "test".into());
    app.edit.t_end = 3600.0;
    app.edit.dt = 1e-5;
    assert!(
        app.edit.validate().is_err(),
        "the test needs an invalid scenario"
    );
    let mut h = harness(app);
    for _ in 0..5 {
        h.step();
    }
    let hook = h.state().hook().sweep.clone();
    assert!(hook.open);
    assert_eq!(hook.state, "none");
    let e = hook.error.expect("the window says why the map waits");
    assert!(
        e.contains("once the scenario is valid") && e.contains("t_end"),
        "{e}"
    );
    // The user fixes the horizon: the map starts by itself.
    h.state_mut().edit.t_end = 0.2;
    finish(&mut h);
    let hook = h.state().hook().sweep.clone();
    assert_eq!((hook.state, hook.total, hook.error), ("done", 4, None));
}

#[test]
fn the_map_and_its_axes_fit_the_screen_as_the_window_opens_on_a_phone_a_laptop_and_a_projector_whose_screen_it_uses(
) {
    let frag = "v=1&preset=paper&t_end=0.2&sweep.x=ftsmc.sigma1:20:80:3:lin\
                &sweep.y=ftsmc.alpha:0.6:0.9:2:lin&sweep.metric=e";
    for (w, hh) in [(390.0, 844.0), (1280.0, 720.0), (1920.0, 1080.0)] {
        let (session, scn) =
            Session::startup(Box::new(smclab_app::storage::Memory::default()), frag);
        let mut h = Harness::builder()
            .with_size(egui::vec2(w, hh))
            .with_accessibility_check(false)
            .build_ui_state(
                |ui, app: &mut TunerApp| app.frame_ui(ui),
                TunerApp::with_session(scn, session, "test".into()),
            );
        settle(&mut h);
        finish(&mut h);
        assert_eq!(h.state().hook().sweep.state, "done", "{w}×{hh}");
        let tiles = rect(&h, "sweep_map_tiles");
        // The x axis under the tiles (its ticks and its name, ≈ 34 points) is on screen.
        assert!(
            tiles.bottom() + 36.0 <= hh,
            "{w}×{hh}: the tiles end at {}",
            tiles.bottom()
        );
        assert!(tiles.height() >= 150.0, "{w}×{hh}: tiles {tiles:?}");
        assert!(tiles.right() <= w, "{w}×{hh}: {tiles:?}");
        // Nothing under the map or the trade-off view is cut: the window needs no scrolling.
        for tab in ["tradeoff", "map"] {
            let c = rect(&h, &format!("sweep_tab:{tab}")).center();
            click(&mut h, c);
            settle(&mut h);
            let (note, window) = (rect(&h, "sweep_note"), rect(&h, "sweep_window"));
            assert!(
                note.bottom() <= window.bottom() - 4.0,
                "{w}×{hh} {tab}: the note ends at {}, the window at {}",
                note.bottom(),
                window.bottom()
            );
        }
        if w >= 1900.0 {
            // A projector's map uses its screen: not a 560-point island in a 760-point window.
            assert!(
                tiles.height() >= 0.6 * hh && tiles.width() >= 0.4 * w,
                "{w}×{hh}: tiles {tiles:?}"
            );
        }
    }
}

#[test]
fn the_tunes_plot_grows_into_a_large_screen_and_everything_under_it_stays_in_the_window() {
    // (A phone's form is longer than its screen: the window scrolls there.)
    for (w, hh) in [(1280.0, 720.0), (1920.0, 1080.0)] {
        let mut h = opened(w, hh);
        h.step();
        let r = rect(&h, "sweep_page:tune");
        click(&mut h, r.center());
        h.state_mut().sweep_window.tune_form.budget = 6;
        h.step();
        run_tune(&mut h);
        settle(&mut h);
        assert_eq!(h.state().hook().sweep.tune.clone().unwrap().state, "done");
        let (plot, cli) = (rect(&h, "tune_history"), rect(&h, "tune_cli"));
        // (The rect is the plot's frame: 150 points less the x axis' 36.)
        assert!(plot.height() >= 110.0, "{w}×{hh}: {plot:?}");
        if w >= 1900.0 {
            // Not a 150-point strip above an empty half window.
            assert!(plot.height() >= 0.3 * hh, "{w}×{hh}: {plot:?}");
        }
        let window = rect(&h, "sweep_window");
        // The last line under the plot (the command line beside Apply) is whole in the window.
        assert!(
            cli.bottom() <= window.bottom() - 4.0,
            "{w}×{hh}: the command line ends at {}, the window at {}",
            cli.bottom(),
            window.bottom()
        );
    }
}

#[test]
fn before_a_map_the_window_is_as_tall_as_its_form_and_it_grows_to_hold_the_map() {
    for (w, hh) in [(390.0, 844.0), (1280.0, 720.0), (1920.0, 1080.0)] {
        let mut h = opened(w, hh);
        settle(&mut h);
        let (hint, window) = (rect(&h, "sweep_hint"), rect(&h, "sweep_window"));
        // The hint is the form's last line: the window ends just under it (its margin).
        assert!(
            window.bottom() - hint.bottom() <= 24.0 && window.height() < 0.6 * hh,
            "{w}×{hh}: the hint ends at {}, the window at {} ({window:?})",
            hint.bottom(),
            window.bottom()
        );
        h.state_mut().sweep_window.form.x.n = 2;
        h.state_mut().sweep_window.form.y.n = 2;
        h.step();
        let r = rect(&h, "sweep_run");
        click(&mut h, r.center());
        finish(&mut h);
        settle(&mut h);
        let (tiles, grown) = (rect(&h, "sweep_map_tiles"), rect(&h, "sweep_window"));
        assert!(
            grown.contains_rect(tiles) && grown.height() > window.height() + 150.0,
            "{w}×{hh}: the window {grown:?} around the tiles {tiles:?}"
        );
    }
}
