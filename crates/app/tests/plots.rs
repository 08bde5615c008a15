//! The plots panel driven headless (egui_kittest): focus, per-joint rows, the shared legend,
//! the shared time window, robust y limits on a spike, touch gestures on a phone.

mod common;
use common::settle;
use egui::{Event, Key, Modifiers, PointerButton, Pos2, Rect, TouchDeviceId, TouchId, TouchPhase};
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use smclab_app::figures::FigureId;
use smclab_app::TunerApp;
use smclab_core::{ControllerId, Scenario};

fn harness(t_end: f64) -> Harness<'static, TunerApp> {
    let mut scn = Scenario::paper();
    scn.t_end = t_end;
    let mut h = common::harness_for(TunerApp::with_scenario(scn, "test".into()));
    settle(&mut h);
    h.state_mut().playback.playing = false;
    h.step();
    h
}

fn phone(t_end: f64) -> Harness<'static, TunerApp> {
    let mut scn = Scenario::paper();
    scn.t_end = t_end;
    let app = TunerApp::with_scenario(scn, "test".into());
    let mut h = Harness::builder()
        .with_size(egui::vec2(390.0, 844.0))
        .build_ui_state(|ui, app: &mut TunerApp| app.frame_ui(ui), app);
    settle(&mut h);
    h.state_mut().playback.playing = false;
    h.step();
    h
}

fn rect(h: &Harness<'static, TunerApp>, name: &str) -> Rect {
    let r = h.state().hook().widgets.get(name).copied();
    let r = r.unwrap_or_else(|| panic!("{name} not drawn"));
    Rect::from_min_size(Pos2::new(r[0], r[1]), egui::vec2(r[2], r[3]))
}

fn plots_drawn(h: &Harness<'static, TunerApp>) -> Vec<String> {
    let w = &h.state().hook().widgets;
    FigureId::ALL
        .iter()
        .map(|f| f.figure().key())
        .filter(|k| w.contains_key(&format!("plot:{k}")))
        .map(String::from)
        .collect()
}

fn steps(h: &mut Harness<'static, TunerApp>, n: usize) {
    for _ in 0..n {
        h.step();
    }
}

fn mouse(h: &mut Harness<'static, TunerApp>, p: Pos2, pressed: Option<bool>) {
    h.input_mut().events.push(Event::PointerMoved(p));
    if let Some(pressed) = pressed {
        h.input_mut().events.push(Event::PointerButton {
            pos: p,
            button: PointerButton::Primary,
            pressed,
            modifiers: Modifiers::NONE,
        });
    }
    h.step();
}

fn click_at(h: &mut Harness<'static, TunerApp>, p: Pos2) {
    mouse(h, p, None);
    mouse(h, p, Some(true));
    mouse(h, p, Some(false));
    h.step();
}

/// A one-finger touch as eframe's web backend reports it: touch events with the pointer
/// events they emulate.
fn touch(h: &mut Harness<'static, TunerApp>, p: Pos2, phase: TouchPhase) {
    let ev = &mut h.input_mut().events;
    ev.push(Event::Touch {
        device_id: TouchDeviceId(1),
        id: TouchId(1),
        phase,
        pos: p,
        force: None,
    });
    ev.push(Event::PointerMoved(p));
    match phase {
        TouchPhase::Start => ev.push(Event::PointerButton {
            pos: p,
            button: PointerButton::Primary,
            pressed: true,
            modifiers: Modifiers::NONE,
        }),
        TouchPhase::End | TouchPhase::Cancel => {
            ev.push(Event::PointerButton {
                pos: p,
                button: PointerButton::Primary,
                pressed: false,
                modifiers: Modifiers::NONE,
            });
            ev.push(Event::PointerGone);
        }
        TouchPhase::Move => {}
    }
    h.step();
}

fn swipe(h: &mut Harness<'static, TunerApp>, from: Pos2, to: Pos2) {
    touch(h, from, TouchPhase::Start);
    for k in 1..=10 {
        touch(h, from + (to - from) * (k as f32 / 10.0), TouchPhase::Move);
    }
    touch(h, to, TouchPhase::End);
    steps(h, 2);
}

fn bounds(h: &Harness<'static, TunerApp>, plot: &str) -> [f64; 4] {
    h.state().plots.drawn[plot].bounds
}

#[test]
fn a_title_click_or_a_key_focuses_one_figure_and_escape_returns() {
    let mut h = harness(1.0);
    assert_eq!(plots_drawn(&h).len(), 5);
    let small = rect(&h, "plot:tau").height();
    h.get_by_label("τ (Fig. 5)").click();
    steps(&mut h, 3);
    assert_eq!(h.state().plots.focus, Some(FigureId::Tau));
    assert_eq!(plots_drawn(&h), ["tau"]);
    let big = rect(&h, "plot:tau").height();
    assert!(
        big > 3.0 * small,
        "the focused figure fills the area: {small} -> {big}"
    );
    let tau = rect(&h, "plot:tau");
    mouse(&mut h, tau.center(), None);
    h.key_press(Key::Escape);
    steps(&mut h, 2);
    assert_eq!(h.state().plots.focus, None);
    assert_eq!(plots_drawn(&h).len(), 5);
    // Digits act with the pointer over the plots only (not after typing in a gain field).
    let gains = rect(&h, "text:ftsmc.alpha");
    mouse(&mut h, gains.center() + egui::vec2(0.0, 200.0), None);
    h.key_press(Key::Num2);
    steps(&mut h, 2);
    assert_eq!(
        plots_drawn(&h).len(),
        5,
        "a digit outside the plots does nothing"
    );
    let tau = rect(&h, "plot:tau");
    mouse(&mut h, tau.center(), None);
    h.key_press(Key::Num2);
    steps(&mut h, 2);
    assert_eq!(plots_drawn(&h), ["e"]);
    // The back button too.
    h.get_by_label("All figures").click();
    steps(&mut h, 2);
    assert_eq!(plots_drawn(&h).len(), 5);
}

#[test]
fn several_joints_get_one_row_each_on_one_time_axis() {
    let mut h = harness(1.0);
    h.state_mut().plots.joints = [true, true, true];
    steps(&mut h, 3);
    for key in plots_drawn(&h) {
        let rows: Vec<Rect> = (1..=3)
            .map(|j| rect(&h, &format!("plot:{key}:{j}")))
            .collect();
        for w in rows.windows(2) {
            assert!(w[1].top() >= w[0].bottom(), "{key}: rows stacked {rows:?}");
            assert!(
                (w[1].left() - w[0].left()).abs() < 1.0
                    && (w[1].width() - w[0].width()).abs() < 1.0
            );
        }
        let b: Vec<[f64; 4]> = (1..=3).map(|j| bounds(&h, &format!("{key}:{j}"))).collect();
        assert!(
            b.iter().all(|x| x[0] == b[0][0] && x[1] == b[0][1]),
            "{key}: {b:?}"
        );
    }
    for j in 1..=3 {
        assert!(
            h.query_all_by_label(&format!("joint {j}")).count() >= 1,
            "a joint {j} label"
        );
    }
}

#[test]
fn the_legend_lies_outside_the_plots_and_its_chips_hide_a_controller_everywhere() {
    let mut h = harness(1.0);
    let legend = rect(&h, "legend");
    for key in plots_drawn(&h) {
        let p = rect(&h, &format!("plot:{key}"));
        assert!(
            !p.intersects(legend),
            "legend {legend:?} over plot {key} {p:?}"
        );
    }
    let chip = rect(&h, "legend:smc");
    click_at(&mut h, chip.center());
    assert_eq!(h.state().plots.hidden, vec![ControllerId::Smc]);
    let drawn = h.state().plots.drawn.clone();
    assert_eq!(drawn.len(), 5);
    for (k, p) in &drawn {
        assert!(!p.traces.iter().any(|t| t == "smc"), "{k}: {:?}", p.traces);
        assert!(
            p.traces.iter().any(|t| t == "nftsmc"),
            "{k}: {:?}",
            p.traces
        );
    }
    click_at(&mut h, chip.center());
    assert!(h.state().plots.hidden.is_empty());
    for (k, p) in &h.state().plots.drawn {
        assert_eq!(p.traces.len(), 3, "{k}: {:?}", p.traces);
    }
}

#[test]
fn the_time_window_is_shared_read_back_and_settable() {
    let mut h = harness(4.0);
    for (k, p) in &h.state().plots.drawn {
        assert_eq!((p.bounds[0], p.bounds[1]), (0.0, 4.0), "{k}: the whole run");
    }
    h.state_mut().plots.zoom = Some([1.0, 2.0]);
    steps(&mut h, 2);
    for (k, p) in &h.state().plots.drawn {
        assert_eq!(
            (p.bounds[0], p.bounds[1]),
            (1.0, 2.0),
            "{k}: the window set"
        );
    }
    // Dragging one plot left moves every plot's window later in time.
    let r = rect(&h, "plot:e");
    mouse(&mut h, r.center(), None);
    mouse(&mut h, r.center(), Some(true));
    for k in 1..=8 {
        mouse(&mut h, r.center() - egui::vec2(12.0 * k as f32, 0.0), None);
    }
    mouse(&mut h, r.center() - egui::vec2(96.0, 0.0), Some(false));
    steps(&mut h, 2);
    let z = h.state().plots.zoom.expect("a window");
    assert!(z[0] > 1.05 && (z[1] - z[0] - 1.0).abs() < 1e-9, "{z:?}");
    for (k, p) in &h.state().plots.drawn {
        assert!(
            (p.bounds[0] - z[0]).abs() < 1e-9 && (p.bounds[1] - z[1]).abs() < 1e-9,
            "{k}: {:?} vs {z:?}",
            p.bounds
        );
    }
    // A zoom gesture (ctrl + wheel, pinch) narrows it.
    h.input_mut().events.push(Event::PointerMoved(r.center()));
    h.input_mut().events.push(Event::Zoom(2.0));
    steps(&mut h, 3);
    let z2 = h.state().plots.zoom.expect("a window");
    assert!(z2[1] - z2[0] < 0.75, "{z2:?}");
    // A double-click shows the whole run again.
    h.input_mut().events.push(Event::PointerMoved(r.center()));
    steps(&mut h, 1);
    for _ in 0..2 {
        for pressed in [true, false] {
            h.input_mut().events.push(Event::PointerButton {
                pos: r.center(),
                button: PointerButton::Primary,
                pressed,
                modifiers: Modifiers::NONE,
            });
        }
        h.step();
    }
    steps(&mut h, 2);
    assert_eq!(h.state().plots.zoom, None);
    assert_eq!(bounds(&h, "tau:1")[..2], [0.0, 4.0]);
}

#[test]
fn a_spike_is_clipped_and_marked_with_its_value() {
    // Σ1 = 140: FTSMC's torque on joint 1 starts at 642 N·m, then stays within ±40 N·m.
    let mut scn = Scenario::paper();
    scn.t_end = 3.0;
    scn.ftsmc.sigma1 = [140.0; 3];
    scn.controllers = vec![ControllerId::Ftsmc];
    let mut h = common::harness_for(TunerApp::with_scenario(scn, "test".into()));
    settle(&mut h);
    steps(&mut h, 2);
    let tau = h.state().plots.drawn["tau:1"].clone();
    assert!(
        tau.clipped.iter().any(|v| (v - 642.4).abs() < 1.0),
        "{tau:?}"
    );
    assert!(
        tau.bounds[3] < 300.0,
        "the spike does not set the range: {tau:?}"
    );
    assert!(tau.bounds[2] < -20.0, "the rest is shown: {tau:?}");
}

#[test]
fn on_a_phone_a_swipe_over_a_plot_scrolls_and_only_a_tapped_plot_pans() {
    let mut h = phone(2.0);
    // The page's first touch is the swipe (egui's scroll areas wait for a touch screen to be
    // seen before they take a drag; the phone column does not).
    let r = rect(&h, "plot:e");
    let b0 = bounds(&h, "e:1");
    // A one-finger swipe up over the plot: the page scrolls, the axes stay.
    swipe(&mut h, r.center(), r.center() - egui::vec2(30.0, 200.0));
    let r1 = rect(&h, "plot:e");
    assert!(
        r1.top() < r.top() - 100.0,
        "the page scrolled: {r:?} -> {r1:?}"
    );
    assert_eq!(bounds(&h, "e:1"), b0, "the plot's axes are unchanged");
    assert!(h.state().plots.zoom.is_none());
    // The same over its y axis.
    let left = Pos2::new(r1.left() - 20.0, r1.center().y);
    swipe(&mut h, left, left + egui::vec2(0.0, 150.0));
    let r2 = rect(&h, "plot:e");
    assert!(
        r2.top() > r1.top() + 80.0,
        "scrolled back down: {r1:?} -> {r2:?}"
    );
    assert_eq!(bounds(&h, "e:1"), b0, "the y axis did not rescale");
    // A tap activates the plot; then one finger pans its time axis (and all the others).
    touch(&mut h, r2.center(), TouchPhase::Start);
    touch(&mut h, r2.center(), TouchPhase::End);
    steps(&mut h, 2);
    let hook = h.state().plots.hook();
    assert_eq!(hook.active.as_deref(), Some("e:1"), "{hook:?}");
    h.state_mut().plots.zoom = Some([0.5, 1.0]);
    steps(&mut h, 2);
    let r3 = rect(&h, "plot:e");
    swipe(&mut h, r3.center(), r3.center() - egui::vec2(120.0, 0.0));
    let z = h.state().plots.zoom.expect("panned");
    assert!(z[0] > 0.55, "{z:?}");
    assert!(
        (rect(&h, "plot:e").top() - r3.top()).abs() < 1.0,
        "no page scroll while active"
    );
    // A mouse moving over the phone layout (a narrow window, a laptop with a touch screen)
    // leaves the touch rules on: the plots still leave one-finger drags to the page.
    mouse(&mut h, Pos2::new(20.0, 300.0), None);
    for _ in 0..90 {
        mouse(&mut h, Pos2::new(21.0, 301.0), None);
    }
    assert!(
        h.state().plots.hook().touch,
        "touch rules kept after a mouse move"
    );
}

#[test]
fn on_a_phone_table_2_keeps_its_header_in_sight_while_its_rows_scroll() {
    let mut h = phone(30.0);
    // Scroll the page to its end with swipes over the plots (above the table).
    for _ in 0..6 {
        let on_screen =
            |k: &&&str| (250.0..800.0).contains(&rect(&h, &format!("plot:{k}")).center().y);
        let Some(k) = ["theta", "e", "de", "tau", "s"].iter().find(on_screen) else {
            break;
        };
        let from = rect(&h, &format!("plot:{k}")).center();
        swipe(&mut h, from, from - egui::vec2(0.0, 200.0));
        steps(&mut h, 30);
    }
    let screen = 844.0;
    let head = rect(&h, "metrics_joint:1");
    let table = rect(&h, "metrics_table");
    assert!(
        head.top() >= 0.0 && head.bottom() <= screen,
        "the header on screen at the page's end: {head:?}"
    );
    assert!(
        table.bottom() <= screen + 1.0 && table.height() < 0.75 * screen,
        "the table fits the screen with its header: {table:?}"
    );
    // A swipe over its rows scrolls them under the header, which stays.
    let from = Pos2::new(200.0, (head.bottom() + 80.0).min(table.bottom() - 10.0));
    swipe(&mut h, from, from - egui::vec2(0.0, 150.0));
    steps(&mut h, 30);
    assert_eq!(rect(&h, "metrics_joint:1"), head, "the header stayed");
}

#[test]
fn the_log_e_reference_line_is_smcs_exponential_and_ftsmc_falls_below_it() {
    let mut h = harness(3.0);
    h.state_mut().plots.log_e = true;
    steps(&mut h, 2);
    let e = h.state().plots.drawn["e:1"].clone();
    let line = e.curves.get("slope").cloned().expect("a reference line");
    let [[t0, y0], [t1, y1]] = [line[0], line[1]];
    // The slope of e(t0) exp(−c (t − t0)) in decades per second: −c / ln 10, c = 2 (Table 1).
    let c = Scenario::paper().smc.c[0];
    assert!(((y1 - y0) / (t1 - t0) + c / std::f64::consts::LN_10).abs() < 1e-12);
    assert!((t1 - 3.0).abs() < 1e-9, "to the window's end: {line:?}");
    // It describes SMC's sliding phase: SMC's log10 |e| follows it for the next half second
    // (on s = ė + c e ≈ 0, e decays as exp(−c t)), while FTSMC's falls below it by orders
    // of magnitude (finite time).
    let run = |c: ControllerId| h.state().runs.slot(c).run.clone().expect("a run");
    let (smc, ftsmc) = (run(ControllerId::Smc), run(ControllerId::Ftsmc));
    assert!(
        (0.0..0.2).contains(&t0),
        "the sliding phase starts early: {t0}"
    );
    for dt in [0.1, 0.3, 0.5] {
        let t = t0 + dt;
        let on_line = y0 + (y1 - y0) / (t1 - t0) * dt;
        let k = smc.index_at(t);
        let y = smc.e[k][0].abs().log10();
        assert!((y - on_line).abs() < 0.1, "SMC at {t}: {y} vs {on_line}");
    }
    let t = 2.0;
    let on_line = y0 + (y1 - y0) / (t1 - t0) * (t - t0);
    let y = ftsmc.e[ftsmc.index_at(t)][0].abs().log10();
    assert!(y < on_line - 2.0, "FTSMC at {t}: {y} vs {on_line}");
    // Not drawn without the log mode; named in the legend row with it.
    assert!(h
        .query_by_label_contains("exponential at SMC's c = 2")
        .is_some());
    h.state_mut().plots.log_e = false;
    steps(&mut h, 2);
    assert!(!h.state().plots.drawn["e:1"].curves.contains_key("slope"));
    assert!(h
        .query_by_label_contains("exponential at SMC's c = 2")
        .is_none());
}
