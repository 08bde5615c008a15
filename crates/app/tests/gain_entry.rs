//! Native UI test (egui_kittest) of a gain's text entry holding a long value, as a map's cell
//! on a log axis loads one: the entry shows it rounded and marked, a click gives every digit
//! to edit, and leaving the entry untouched keeps the value bit for bit.

mod common;
use common::{click_at, harness_for, settle, widget};
use egui::accesskit::Role;
use egui::Key;
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use smclab_app::TunerApp;
use smclab_core::Scenario;

const KEY: &str = "ftsmc.gamma1";
const LONG: &str = "1.2345678901234567";

/// The text the entry of [`KEY`] shows.
fn shown(h: &Harness<'static, TunerApp>) -> String {
    let label = format!("key: {KEY} ");
    h.get_by(move |n| n.role() == Role::TextInput && n.label().is_some_and(|l| l.contains(&label)))
        .value()
        .unwrap_or_default()
}

/// The scenario's value of [`KEY`], as links write it.
fn value(h: &Harness<'static, TunerApp>) -> String {
    h.state().edit.get(KEY).unwrap_or_default()
}

fn app() -> TunerApp {
    let mut scn = Scenario::paper();
    scn.t_end = 0.5;
    scn.set(KEY, LONG).expect("a number");
    TunerApp::with_scenario(scn, "test".into())
}

#[test]
fn a_long_gain_is_shown_rounded_edited_whole_and_kept_when_untouched() {
    let mut h = harness_for(app());
    settle(&mut h);
    assert_eq!(value(&h), LONG);
    assert_eq!(
        shown(&h),
        "≈1.23457",
        "the digits are not cut at the entry's edge"
    );

    // Focused: every digit, to edit. Left without a keystroke: the value is not rounded.
    let field = widget(&h, &format!("text:{KEY}")).center();
    click_at(&mut h, field);
    h.step();
    assert_eq!(shown(&h), LONG);
    h.key_press(Key::Enter);
    settle(&mut h);
    assert_eq!(value(&h), LONG);
    assert_eq!(h.state().history.lens(), (0, 0), "no edit was made");
    assert_eq!(shown(&h), "≈1.23457");

    let errors = h.query_all_by(|n| n.value().is_some_and(|v| v.starts_with("! ")));
    assert_eq!(errors.count(), 0, "no message under the entry");
    assert_eq!(widget(&h, &format!("text:{KEY}")).center(), field);

    // Focused again, the whole value is selected: what is typed replaces it.
    click_at(&mut h, field);
    h.step();
    h.event(egui::Event::Text("2.5".into()));
    h.step();
    h.key_press(Key::Enter);
    settle(&mut h);
    assert_eq!(value(&h), "2.5");
    assert_eq!(shown(&h), "2.5");
}
