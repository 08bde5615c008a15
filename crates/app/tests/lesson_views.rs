//! Every shipped lesson step opens in the tuner as it says: its link (`Step::fragment`, what a
//! lesson bar puts in the address bar) decodes in the app to the step's scenario with no
//! rejection, and its `view.*` keys to a view the app accepts without a message. The core's
//! lesson loader only checks the shape of the view keys; the app's `view_link` owns their
//! grammar, so this is where the two must agree.

use smclab_app::view_link;
use smclab_core::lesson;

#[test]
fn every_lesson_step_opens_without_a_rejection() {
    let lessons = lesson::all();
    assert!(lessons.len() >= 3, "the shipped lessons");
    for l in lessons {
        let l = l.unwrap_or_else(|e| panic!("a shipped lesson does not load: {e:?}"));
        for (i, step) in l.steps.iter().enumerate() {
            let frag = step.fragment();
            let (scenario, rejected, _view) = view_link::decode_link(&frag);
            assert!(
                rejected.is_empty(),
                "{} step {}: the link `{frag}` is refused: {rejected:?}",
                l.name,
                i + 1
            );
            assert_eq!(
                scenario,
                step.scenario,
                "{} step {}: the link gives another scenario",
                l.name,
                i + 1
            );
        }
    }
}

#[test]
fn a_lesson_step_may_show_the_phase_portrait_and_the_sv_plane() {
    let text = r#"{ "title": "Phase planes", "summary": "The manifold and the spiral.",
        "steps": [ { "title": "Reaching, then sliding", "text": "Watch the trajectories.",
                     "scenario": { "preset": "paper", "t_end": 2 },
                     "view": { "view.figures": "phase,sv", "view.focus": "sv",
                               "view.zoom": "0:1" } } ] }"#;
    let l = lesson::Lesson::from_json("phase", text).expect("the core accepts the view keys");
    let (_, rejected, view) = view_link::decode_link(&l.steps[0].fragment());
    assert!(rejected.is_empty(), "{rejected:?}");
    use smclab_app::figures::FigureId;
    assert_eq!(view.figures, [FigureId::Phase, FigureId::Sv]);
    assert_eq!(view.focus, Some(FigureId::Sv));
    assert_eq!(view.zoom, Some([0.0, 1.0]));
}
