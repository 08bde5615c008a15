//! Native tests of the view in a share link (`view_link.rs`): a link's `view.*` keys open the
//! tuner with that view (through `Action::ApplyView`), a change of the view alone replaces the
//! history entry after the debounce, and bad view keys are named in the banner while the rest
//! applies. The address bar is simulated natively (`FragmentSync`); time is egui's frame time.

mod common;
use common::settle;
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use smclab_app::TunerApp;

fn harness(fragment: &str) -> Harness<'static, TunerApp> {
    common::link_harness(fragment, egui::vec2(1280.0, 720.0))
}

const VIEW: &str = "view.figures=theta,tau&view.joints=2,3&view.log_e=1&view.focus=tau\
&view.zoom=0.2:0.8&view.t=0.5&view.ref=1";

#[test]
fn a_link_with_view_keys_opens_with_that_view() {
    // The view keys first and out of order: the address bar becomes the canonical form.
    let mut h = harness(
        "v=1&view.t=0.5&view.ref=1&view.zoom=0.2:0.8&view.focus=tau&view.log_e=1\
         &view.joints=3,2&view.figures=tau,theta&preset=paper&t_end=1&smc.c=3",
    );
    settle(&mut h);
    let app = h.state();
    assert_eq!(app.runs.scenario.t_end, 1.0);
    assert_eq!(app.runs.scenario.smc.c, [3.0; 3]);
    assert!(app.session.banner.is_empty(), "a clean link");
    assert_eq!(
        app.hook().view_link,
        VIEW,
        "the panels show the link's view"
    );
    assert_eq!(app.playback.t, 0.5);
    assert!(!app.playback.playing, "paused at the link's time");
    assert!(
        app.compare.pinned.is_some(),
        "the link's runs pinned as the reference"
    );
    assert_eq!(
        app.session.fragment(),
        format!("v=1&preset=paper&t_end=1&smc.c=3&{VIEW}")
    );
    assert_eq!(app.session.history_counts(), (0, 1), "one replaceState");
    assert!(app.hook().work.link.ends_with(&format!("&smc.c=3&{VIEW}")));
    // The figures are the link's (θ and τ), and τ is focused: only Fig. 5 is drawn.
    assert_eq!(
        app.plots.figures,
        vec![
            smclab_app::figures::FigureId::Theta,
            smclab_app::figures::FigureId::Tau
        ]
    );
    assert!(h.query_by_label_contains("(Fig. 5)").is_some());
    assert!(
        h.query_by_label_contains("(Fig. 2)").is_none(),
        "τ is focused"
    );
    assert!(h.query_by_label_contains("(Fig. 3)").is_none());
}

#[test]
fn a_link_without_view_keys_keeps_the_default_view_and_address() {
    let mut h = harness("v=1&preset=paper&t_end=1");
    settle(&mut h);
    assert_eq!(h.state().hook().view_link, "");
    assert!(h.state().playback.playing);
    assert_eq!(h.state().session.fragment(), "v=1&preset=paper&t_end=1");
}

#[test]
fn a_change_of_the_view_alone_replaces_the_entry_after_the_debounce() {
    let mut h = harness("v=1&preset=paper&t_end=1&view.t=0.5");
    settle(&mut h);
    assert_eq!(
        h.state().session.fragment(),
        "v=1&preset=paper&t_end=1&view.t=0.5"
    );
    let counts = h.state().session.history_counts();
    // Play: the time leaves the view; the address bar follows once the debounce has passed.
    h.key_press(egui::Key::Space);
    h.step();
    assert!(h.state().playback.playing);
    assert!(h.state().session.fragment_pending(), "debounced");
    for _ in 0..10 {
        h.step();
    }
    assert!(!h.state().session.fragment_pending());
    assert_eq!(h.state().session.fragment(), "v=1&preset=paper&t_end=1");
    let (pushes, replaces) = h.state().session.history_counts();
    assert_eq!(pushes, counts.0, "no new history entry for a view change");
    assert_eq!(replaces, counts.1 + 1, "one replaceState");
}

#[test]
fn bad_view_keys_are_named_in_the_banner_and_the_rest_applies() {
    let mut h = harness(
        "v=1&preset=paper&t_end=1&view.figures=theta,bode&view.joints=7&view.zoom=5:1\
         &view.t=9&view.colour=red&view.log_e=1&smc.c=3",
    );
    settle(&mut h);
    let app = h.state();
    assert_eq!(app.runs.scenario.smc.c, [3.0; 3], "the scenario applies");
    let lines: Vec<String> = app
        .session
        .banner
        .iter()
        .flat_map(|n| n.items.iter().map(|e| e.to_string()))
        .collect();
    for needle in [
        "view.figures: unknown figure 'bode'",
        "view.joints: joint '7' is not 1, 2 or 3",
        "view.zoom: the window 5:1 is empty",
        "view.t: t = 9 s is outside the run [0, 1] s: clamped to 1 s",
        "view.colour: unknown view key",
    ] {
        assert!(
            lines.iter().any(|l| l.starts_with(needle)),
            "{needle}: {lines:?}"
        );
    }
    assert_eq!(lines.len(), 5, "{lines:?}");
    // What was good applies: log |e| on, the time clamped; the rest is the default view.
    assert_eq!(app.hook().view_link, "view.log_e=1&view.t=1");
    assert_eq!(app.playback.t, 1.0);
}

#[test]
fn the_hook_shows_a_view_in_the_frame_that_applies_it() {
    let mut h = harness("v=1&preset=paper&t_end=1");
    settle(&mut h);
    // A view arriving while the tuner runs (a link opened in the same tab, a lesson step).
    let (_, _, view) =
        smclab_app::view_link::decode_link("v=1&preset=paper&t_end=1&view.joints=1,2,3");
    h.state_mut().session.show_view(view);
    h.step();
    let hook = h.state().hook();
    assert_eq!(hook.plots.joints, [1, 2, 3], "the view applied");
    for name in ["plot:theta:3", "plot:s:2"] {
        assert!(
            hook.widgets.contains_key(name),
            "the frame applying the view drew it: no {name} in {:?}",
            hook.widgets.keys().collect::<Vec<_>>()
        );
    }
}
