//! `TunerApp::apply`'s part for the classroom tools: the lesson bar's steps, the keys window
//! and its palette, the PNG export of a part, the video recording.

use super::TunerApp;
use crate::action::{Action, ExportFormat};
use crate::lesson_link::LessonAt;
use smclab_core::Scenario;

impl TunerApp {
    /// Applies one of the classroom actions; returns a lesson step's scenario for the caller
    /// to load (as `Why::Lesson`).
    pub(super) fn classroom(
        &mut self,
        a: Action,
        ctx: &egui::Context,
        now: f64,
    ) -> Option<Scenario> {
        match a {
            Action::LessonStep { name, step } => {
                let lesson = smclab_core::lesson::get(&name).and_then(Result::ok)?;
                let st = lesson.steps.get(step).cloned()?;
                // The step's scenario now; its view (and where the bar stands) from the next
                // frame, after the scenario, as a link's.
                let (mut view, _) = crate::view_link::decode(&st.view, st.scenario.t_end);
                let at = LessonAt { name, step };
                view.lesson = Some(at.clone());
                self.lesson = Some((at, lesson));
                self.session.show_view(view);
                return Some(st.scenario);
            }
            Action::CloseLesson => self.lesson = None,
            Action::ToggleHelp => self.help.open = !self.help.open,
            Action::SetColourBlind(on) => crate::controllers::set_colour_blind(on),
            Action::Export(ExportFormat::Png(part)) => {
                // This frame's rectangle of the part (the panels were drawn).
                let rect = part.widget().and_then(|n| self.widgets.0.get(n).copied());
                self.session.export_png(part, rect, ctx, now);
            }
            Action::Record(true) => {
                let scn = &self.runs.scenario;
                match self.recording.start(&scn.preset, scn.t_end) {
                    Ok(()) => {
                        self.playback.t = 0.0;
                        self.playback.playing = true;
                    }
                    Err(e) => self
                        .session
                        .set_status(format!("not recorded: {e}"), true, now),
                }
            }
            Action::Record(false) => self.recording.stop(ctx),
            _ => {}
        }
        None
    }
}
