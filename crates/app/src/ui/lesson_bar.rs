//! The lesson bar, at the bottom of the window while a lesson is open: previous / next (also
//! PageUp / PageDown, as presentation clickers send, and Ctrl+← / Ctrl+→), "step k of n", the
//! step's title and text, what to try (with a *Try it* button that applies it) and what to look
//! for, and a close button. In presentation mode its text is larger, to be read from the back
//! of a room. Choosing a step loads its scenario and view (`Action::LessonStep`); the link then
//! carries `lesson=…&step=…` (`lesson_link.rs`). Widget names: `lesson_bar`, `lesson_prev`,
//! `lesson_next`, `lesson_close`, `lesson_text`, `lesson_try`.

use crate::action::{Action, Why};
use crate::fonts;
use crate::lesson_link::LessonAt;
use crate::present::Present;
use crate::widgets::Widgets;
use egui::{Key, Modifiers, RichText, Ui};
use smclab_core::lesson::Lesson;
use smclab_core::Scenario;

/// The lesson keys of this frame: −1 (previous), +1 (next) or 0.
fn keys(ui: &Ui) -> i32 {
    ui.input_mut(|i| {
        let next = i.consume_key(Modifiers::NONE, Key::PageDown)
            || i.consume_key(Modifiers::COMMAND, Key::ArrowRight);
        let prev = i.consume_key(Modifiers::NONE, Key::PageUp)
            || i.consume_key(Modifiers::COMMAND, Key::ArrowLeft);
        i32::from(next) - i32::from(prev)
    })
}

/// Draws the bar of `lesson` at `at` (`edit`: the edited scenario, for the Try's button);
/// returns the step chosen, the Try applied or the close.
pub fn ui(
    ui: &mut Ui,
    at: &LessonAt,
    lesson: &Lesson,
    edit: &Scenario,
    widgets: &mut Widgets,
) -> Vec<Action> {
    let mut actions = Vec::new();
    let n = lesson.steps.len();
    let Some(step) = lesson.steps.get(at.step) else {
        return vec![Action::CloseLesson];
    };
    let go = |k: usize| Action::LessonStep {
        name: at.name.clone(),
        step: k,
    };
    let scale = Present::of(ui.ctx()).text;
    let body = ui.text_style_height(&egui::TextStyle::Body);
    let size = |f: f32| body * f * scale;
    let bar = ui.vertical(|ui| {
        ui.horizontal_wrapped(|ui| {
            let p = ui
                .add_enabled(
                    at.step > 0,
                    egui::Button::new(RichText::new("Previous").size(size(1.0))),
                )
                .on_hover_text("The previous step (PageUp, Ctrl+←)");
            widgets.add(ui, "lesson_prev", p.rect);
            if p.clicked() {
                actions.push(go(at.step - 1));
            }
            let nx = ui
                .add_enabled(
                    at.step + 1 < n,
                    egui::Button::new(RichText::new("Next").size(size(1.0))),
                )
                .on_hover_text("The next step (PageDown, Ctrl+→)");
            widgets.add(ui, "lesson_next", nx.rect);
            if nx.clicked() {
                actions.push(go(at.step + 1));
            }
            ui.label(
                RichText::new(format!("Step {} of {n}", at.step + 1))
                    .size(size(1.0))
                    .strong(),
            );
            ui.label(
                RichText::new(format!("{} — {}", lesson.title, step.title))
                    .family(fonts::math())
                    .size(size(1.1))
                    .strong(),
            );
            let c = ui
                .button(RichText::new("×").size(size(1.0)))
                .on_hover_text("Close the lesson (the scenario stays)");
            widgets.add(ui, "lesson_close", c.rect);
            if c.clicked() {
                actions.push(Action::CloseLesson);
            }
        });
        let t = ui.label(
            RichText::new(&step.text)
                .family(fonts::math())
                .size(size(1.05)),
        );
        widgets.add(ui, "lesson_text", t.rect);
        if let Some(tr) = &step.try_this {
            ui.horizontal_wrapped(|ui| {
                // The step's scenario with the Try's keys set, as the lesson checked it (what
                // the text says to look for holds there): one undo step back to the edits.
                let tried = edit == &tr.scenario;
                let b = ui
                    .add_enabled(
                        !tried,
                        egui::Button::new(
                            RichText::new(if tried { "Tried" } else { "Try it" }).size(size(1.0)),
                        ),
                    )
                    // Built only while hovered, not every frame.
                    .on_hover_ui(|ui| {
                        let keys: Vec<&str> = tr.set.iter().map(|(k, _)| k.as_str()).collect();
                        ui.label(format!(
                            "Loads this step's scenario with {} set (Undo goes back)",
                            keys.join(", ")
                        ));
                    });
                widgets.add(ui, "lesson_try", b.rect);
                if b.clicked() {
                    actions.push(Action::Load {
                        scenario: tr.scenario.clone(),
                        why: Why::LessonTry,
                    });
                }
                ui.label(
                    RichText::new(format!("Try: {}", tr.text))
                        .family(fonts::math())
                        .size(size(1.0))
                        .italics(),
                );
            });
        }
    });
    widgets.add(ui, "lesson_bar", bar.response.rect);
    match keys(ui) {
        1 if at.step + 1 < n => actions.push(go(at.step + 1)),
        -1 if at.step > 0 => actions.push(go(at.step - 1)),
        _ => {}
    }
    actions
}

/// The strip's "Lessons" menu: every shipped lesson, with its summary; a choice opens it at its
/// first step.
pub fn menu(ui: &mut Ui, widgets: &mut Widgets) -> Option<Action> {
    let mut out = None;
    let r = ui.menu_button("Lessons", |ui| {
        for l in smclab_core::lesson::all()
            .into_iter()
            .filter_map(Result::ok)
        {
            let b = ui
                .button(RichText::new(&l.title).family(fonts::math()))
                .on_hover_text(RichText::new(&l.summary).family(fonts::math()));
            widgets.add(ui, &format!("lesson:{}", l.name), b.rect);
            if b.clicked() {
                out = Some(Action::LessonStep {
                    name: l.name.clone(),
                    step: 0,
                });
                ui.close();
            }
        }
    });
    widgets.add(ui, "lessons_open", r.response.rect);
    out
}

/// The lesson bar in the test hook (`lesson`).
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct LessonHook {
    pub name: String,
    pub title: String,
    /// The step shown, from 1, and how many there are.
    pub step: usize,
    pub steps: usize,
    pub step_title: String,
}

/// What the hook shows of the bar.
pub fn hook(at: &LessonAt, l: &Lesson) -> LessonHook {
    LessonHook {
        name: at.name.clone(),
        title: l.title.clone(),
        step: at.step + 1,
        steps: l.steps.len(),
        step_title: l
            .steps
            .get(at.step)
            .map(|st| st.title.clone())
            .unwrap_or_default(),
    }
}
