//! The lesson bar (issue 11): a lesson opened from the Lessons menu shows its first step's
//! scenario and view; PageDown / PageUp (and Ctrl+→ / Ctrl+←) move between steps, each loading
//! that step's scenario and view; the address bar carries `lesson=…&step=…`; a link with them
//! opens the bar at that step with the link's own scenario; bad lesson keys are named.

mod common;
use common::{click_at, link_harness, missing_math_glyphs, settle, widget as rect};
use egui_kittest::Harness;
use smclab_app::TunerApp;
use smclab_core::lesson;

fn harness(fragment: &str) -> Harness<'static, TunerApp> {
    let mut h = link_harness(fragment, egui::vec2(1280.0, 720.0));
    settle(&mut h);
    h
}

fn click(h: &mut Harness<'static, TunerApp>, name: &str) {
    let p = rect(h, name).center();
    click_at(h, p);
}

/// A few frames past the debounce, runs done.
fn frames(h: &mut Harness<'static, TunerApp>) {
    for _ in 0..12 {
        h.step();
    }
    settle(h);
}

#[test]
fn the_lessons_menu_opens_a_lesson_and_the_keys_move_between_its_steps() {
    let l = lesson::get("paper-in-six-steps").unwrap().unwrap();
    let mut h = harness("v=1&preset=paper&t_end=2");
    click(&mut h, "lessons_open");
    click(&mut h, "lesson:paper-in-six-steps");
    frames(&mut h);
    let hook = h.state().hook();
    let lh = hook.lesson.as_ref().expect("the lesson bar");
    assert_eq!((lh.step, lh.steps), (1, 6));
    assert_eq!(
        h.state().runs.scenario,
        l.steps[0].scenario,
        "step 1's scenario"
    );
    assert!(
        h.state()
            .session
            .fragment()
            .ends_with("lesson=paper-in-six-steps&step=1"),
        "{}",
        h.state().session.fragment()
    );
    rect(&h, "lesson_bar");
    rect(&h, "lesson_text");
    // PageDown: step 2, its scenario and its view (Fig. 3 on a log axis).
    h.key_press(egui::Key::PageDown);
    frames(&mut h);
    assert_eq!(h.state().hook().lesson.as_ref().map(|l| l.step), Some(2));
    assert_eq!(h.state().runs.scenario, l.steps[1].scenario);
    assert!(h.state().plots.log_e, "step 2's view: log |e|");
    let frag = h.state().session.fragment().to_string();
    assert!(
        frag.contains("view.log_e=1") && frag.ends_with("&lesson=paper-in-six-steps&step=2"),
        "{frag}"
    );
    // The link of step 2 is the step's own link plus the bar's keys.
    let (scn, rejected, view) = smclab_app::view_link::decode_link(&frag);
    assert!(rejected.is_empty(), "{rejected:?}");
    assert_eq!(scn, l.steps[1].scenario);
    assert_eq!(view.lesson.map(|a| a.step), Some(1));
    // Ctrl+→ to step 3, PageUp back to 2, and the first step has no previous.
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::ArrowRight);
    frames(&mut h);
    assert_eq!(h.state().hook().lesson.as_ref().map(|l| l.step), Some(3));
    assert_eq!(h.state().runs.scenario, l.steps[2].scenario);
    h.key_press(egui::Key::PageUp);
    frames(&mut h);
    assert_eq!(h.state().hook().lesson.as_ref().map(|l| l.step), Some(2));
    h.key_press(egui::Key::PageUp);
    frames(&mut h);
    h.key_press(egui::Key::PageUp);
    frames(&mut h);
    assert_eq!(h.state().hook().lesson.as_ref().map(|l| l.step), Some(1));
    // Close: the scenario stays, the keys leave the link.
    let before = h.state().runs.scenario.clone();
    click(&mut h, "lesson_close");
    frames(&mut h);
    assert!(h.state().hook().lesson.is_none());
    assert_eq!(h.state().runs.scenario, before);
    assert!(!h.state().session.fragment().contains("lesson="));
}

#[test]
fn a_link_with_lesson_keys_opens_the_bar_at_that_step_with_the_links_scenario() {
    let mut h = harness("v=1&preset=paper&t_end=1&smc.c=3&lesson=alpha&step=2");
    frames(&mut h);
    let lh = h.state().hook().lesson.clone().expect("the bar");
    assert_eq!((lh.name.as_str(), lh.step), ("alpha", 2));
    assert_eq!(
        h.state().runs.scenario.smc.c,
        [3.0; 3],
        "the link's scenario, not the step's"
    );
    assert!(
        h.state().session.banner.is_empty(),
        "{:?}",
        h.state().session.banner
    );
    // Bad keys are named; the rest applies.
    let h2 = harness("v=1&preset=paper&t_end=1&lesson=nope&step=2");
    let said: Vec<String> = h2
        .state()
        .session
        .banner
        .iter()
        .flat_map(|n| n.items.iter())
        .map(|e| format!("{}: {}", e.key, e.message))
        .collect();
    assert!(
        said.iter()
            .any(|s| s.starts_with("lesson: unknown lesson 'nope'")),
        "{said:?}"
    );
    assert!(h2.state().hook().lesson.is_none());
    assert_eq!(h2.state().runs.scenario.t_end, 1.0);
}

#[test]
fn every_lesson_text_is_drawable_in_the_math_font() {
    for l in lesson::all() {
        let l = l.expect("a shipped lesson loads");
        let mut texts = vec![l.title.clone(), l.summary.clone()];
        for st in &l.steps {
            texts.push(st.title.clone());
            texts.push(st.text.clone());
            texts.extend(st.try_this.as_ref().map(|t| t.text.clone()));
        }
        for t in texts {
            let missing = missing_math_glyphs(&t);
            assert!(missing.is_empty(), "{}: '{t}' lacks {missing:?}", l.name);
        }
    }
}
