//! The view in saved work: the figures, joints and options shown with the last scenario come
//! back on the next visit without a link (a link's own view wins), and a saved view that cannot
//! be read is named in the banner while the rest of the saved work loads.

mod common;
use common::{settle, Shared};
use egui_kittest::Harness;
use smclab_app::figures::FigureId;
use smclab_app::session::Session;
use smclab_app::storage::{Backend, Memory, KEY};
use smclab_app::TunerApp;

/// A page load on `store` with `fragment` in the address bar, settled.
fn page(store: &Shared, fragment: &str) -> Harness<'static, TunerApp> {
    let (mut session, scn) = Session::startup(Box::new(store.clone()), fragment);
    session.set_browser(true);
    let mut scn = scn;
    scn.t_end = scn.t_end.min(1.0);
    let app = TunerApp::with_session(scn, session, "test".into());
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 720.0))
        .with_step_dt(0.1)
        .with_accessibility_check(false)
        .build_ui_state(|ui, app: &mut TunerApp| app.frame_ui(ui), app);
    settle(&mut h);
    h
}

const VIEW: &str = "view.figures=theta,e&view.joints=1,3&view.log_e=1";

#[test]
fn the_view_shown_comes_back_on_the_next_visit() {
    let store = Shared::new(Memory::default());
    let mut h = page(&store, "");
    {
        let app = h.state_mut();
        app.plots.figures = vec![FigureId::Theta, FigureId::E];
        app.plots.joints = [true, false, true];
        app.plots.log_e = true;
    }
    // Past the debounce (0.1 s a frame).
    for _ in 0..15 {
        h.step();
    }
    assert_eq!(h.state().hook().view_link, VIEW);
    let doc = store.stored().expect("saved");
    let v: serde_json::Value = serde_json::from_str(&doc).expect("JSON");
    assert_eq!(v["view"], VIEW, "the view in the document: {doc}");
    // The next visit, without a link: the same view.
    let h2 = page(&store, "");
    assert!(
        h2.state().session.banner.is_empty(),
        "{:?}",
        h2.state().session.banner
    );
    assert_eq!(h2.state().hook().view_link, VIEW);
    assert_eq!(h2.state().plots.joints, [true, false, true]);
    // A link's view wins (here the default one).
    let h3 = page(&store, "v=1&preset=paper&t_end=1");
    assert_eq!(h3.state().hook().view_link, "");
    assert_eq!(h3.state().plots.joints, [true, false, false]);
}

#[test]
fn a_saved_view_that_cannot_be_read_is_named_and_the_rest_loads() {
    for (view, named) in [
        (
            serde_json::json!("view.joints=9&view.log_e=1&view.colour=red"),
            vec!["saved view: view.joints", "saved view: view.colour"],
        ),
        (serde_json::json!(42), vec!["not a short text"]),
        (
            serde_json::json!("x".repeat(100_000)),
            vec!["not a short text"],
        ),
    ] {
        let store = Shared::new(Memory::default());
        let doc = serde_json::json!({
            "schema": 1, "app": "smclab",
            "last": {"preset": "paper", "t_end": 1.0, "smc": {"c": 3.0}},
            "view": view,
            "presets": [{"name": "mine", "scenario": {"smc": {"c": 2.5}}}],
        });
        store.clone().set(KEY, &doc.to_string()).expect("set");
        let h = page(&store, "");
        let app = h.state();
        let said: Vec<String> = app
            .session
            .banner
            .iter()
            .flat_map(|n| n.items.iter())
            .map(|e| format!("{}: {}", e.key, e.message))
            .collect();
        for n in &named {
            assert!(said.iter().any(|s| s.contains(n)), "{n} in {said:?}");
        }
        assert_eq!(
            app.runs.scenario.smc.c, [3.0; 3],
            "the last scenario loaded"
        );
        assert_eq!(
            app.session.store.saved().presets.len(),
            1,
            "the presets kept"
        );
        if view.is_string() && !named[0].contains("short") {
            // The keys that could be read applied.
            assert!(app.plots.log_e, "view.log_e applied");
            assert_eq!(app.plots.joints, [true, false, false], "joint 9 refused");
        }
    }
}
