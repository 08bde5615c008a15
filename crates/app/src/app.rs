//! The tuner. One frame is one loop:
//!
//! 1. input: playback keys and time; the session's input (the address bar changed under the
//!    app, files that arrived, a screenshot) as actions;
//! 2. panels draw from the state and return [`Action`]s (they never change the scenario);
//! 3. `TunerApp::apply` applies the actions in one place (scenario, saved work, banner,
//!    exports, playback, theme);
//! 4. the runs recompute for the edited scenario when it is valid, and the address bar and the
//!    saved work follow the running scenario in the same frame ([`Session::follow`], with the
//!    [`Why`] of the change);
//! 5. the test hook is filled from the state ([`Hook::fill`]).
//!
//! Times are the frame time egui is given (`InputState::time`), so tests drive them.

mod classroom;
mod sweep;
mod view;

use crate::action::{Action, Why};
use crate::history::History;
use crate::hook::{Hook, Sources};
use crate::lesson_link::LessonAt;
use crate::platform::{self, now_ms};
use crate::playback::{self, Playback};
use crate::reference::Compare;
use crate::runs::Runs;
use crate::session::Session;
use crate::ui::arm::ArmPanel;
use crate::ui::gains::GainPanel;
use crate::ui::plots::PlotsPanel;
use crate::ui::presets::PresetsWindow;
use crate::ui::qr_window::QrWindow;
use crate::ui::{self, layout, View};
use crate::widgets::Widgets;
use egui::Ui;
use smclab_core::params::ParamError;
use smclab_core::Scenario;

/// Milliseconds of simulation per frame while runs are pending. Large enough that one
/// controller's 30 s paper run (≈ 25–30 ms in wasm on this machine kind) lands in the next
/// frame, within the 50 ms change-to-frame budget; a longer run is spread over frames with the
/// progress bar, so no frame blocks for more than about this long (the tab never freezes).
pub const SIM_BUDGET_MS: f64 = 40.0;

pub struct TunerApp {
    /// The scenario as edited (may be invalid).
    pub edit: Scenario,
    /// Validation errors of `edit` (empty when valid).
    pub errors: Vec<ParamError>,
    checked: Option<Scenario>,
    pub runs: Runs,
    pub playback: Playback,
    gains: GainPanel,
    /// What the plots show (figures, joints, focus, zoom window, hidden controllers).
    pub plots: PlotsPanel,
    /// The paper's conditions of the runs on screen (the "Theory" tab).
    pub theory: crate::ui::theory::TheoryPanel,
    /// The lesson open in the lesson bar, at its step.
    pub lesson: Option<(LessonAt, smclab_core::lesson::Lesson)>,
    arm: ArmPanel,
    presets: PresetsWindow,
    qr: QrWindow,
    help: crate::ui::help::HelpWindow,
    /// The video being recorded, if any (`recording.rs`).
    pub recording: crate::recording::Recording,
    view: View,
    backend: String,
    widgets: Widgets,
    hook: Hook,
    probe: crate::probe::Probe,
    frame: u64,
    layout_init: bool,
    /// The layout of the last frame (its kind decides whether the gains start open).
    layout: Option<layout::Kind>,
    /// Share link, saved work, banner, import/export (`session/`).
    pub session: Session,
    /// Undo/redo of the edited scenario (`history.rs`).
    pub history: History,
    /// The runs pinned as a reference (`reference.rs`).
    pub compare: Compare,
    /// The gain map: its window, and the pool of workers computing it (`sweeps/`).
    pub sweep_window: crate::ui::sweep_window::SweepWindow,
    pub sweeps: crate::sweeps::Sweeps,
}

impl TunerApp {
    /// The app for the paper's scenario. `backend` names the renderer (webgpu, webgl2, …).
    pub fn new(backend: String) -> TunerApp {
        TunerApp::with_scenario(Scenario::paper(), backend)
    }

    /// The app for any valid scenario (tests use short horizons), without saved work.
    pub fn with_scenario(scn: Scenario, backend: String) -> TunerApp {
        TunerApp::with_session(scn, Session::default(), backend)
    }

    /// The app for a scenario and a session (`Session::startup` picks both).
    pub fn with_session(scn: Scenario, session: Session, backend: String) -> TunerApp {
        TunerApp {
            edit: scn.clone(),
            errors: Vec::new(),
            checked: Some(scn.clone()),
            runs: Runs::new(scn),
            playback: Playback::default(),
            gains: GainPanel::default(),
            plots: PlotsPanel::default(),
            theory: Default::default(),
            lesson: None,
            arm: ArmPanel::default(),
            presets: PresetsWindow::default(),
            qr: QrWindow::default(),
            help: Default::default(),
            recording: Default::default(),
            view: View::default(),
            backend,
            widgets: Widgets::default(),
            hook: Hook::default(),
            probe: Default::default(),
            frame: 0,
            layout_init: false,
            layout: None,
            session,
            history: History::default(),
            compare: Compare::default(),
            sweep_window: Default::default(),
            sweeps: Default::default(),
        }
    }

    /// From eframe's creation context.
    pub fn from_cc(cc: &eframe::CreationContext<'_>) -> TunerApp {
        let backend = match cc.wgpu_render_state.as_ref() {
            Some(rs) => match rs.adapter.get_info().backend {
                egui_wgpu::wgpu::Backend::BrowserWebGpu => "webgpu".to_string(),
                egui_wgpu::wgpu::Backend::Gl if platform::IS_WEB => "webgl2".to_string(),
                b => format!("{b:?}").to_lowercase(),
            },
            None => "none".to_string(),
        };
        log::info!("SMC Lab: renderer backend {backend}");
        let (session, scn) = Session::for_platform();
        let mut app = TunerApp::with_session(scn, session, backend);
        app.arm.arm3d = cc
            .wgpu_render_state
            .as_ref()
            .map(smclab_arm3d::Arm3dView::new);
        app
    }

    /// The test hook as filled at the end of the last frame.
    pub fn hook(&self) -> &Hook {
        &self.hook
    }

    /// Applies the frame's actions, in order (`now`: the frame time, ms). Returns why the
    /// edited scenario changed: the last reason other than an edit, if any.
    fn apply(&mut self, actions: Vec<Action>, ctx: &egui::Context, now: f64) -> Why {
        let mut why = Why::Edit;
        let mut load = |app: &mut TunerApp, scenario: Scenario, w: Why| {
            app.load(scenario, w, now);
            if w != Why::Edit {
                why = w;
            }
        };
        for a in actions {
            match a {
                Action::Load { scenario, why } => load(self, scenario, why),
                Action::Seek(t) => self.playback.seek(t, self.runs.scenario.t_end),
                Action::SetDark(dark) => {
                    self.view.dark = dark;
                    set_theme(ctx, dark);
                }
                Action::ApplyView(v) => {
                    self.apply_view(v);
                    // The panels of this pass drew the old view: draw the frame again, so
                    // that what is shown and the hook's rectangles are the new view's.
                    ctx.request_discard("a view applied");
                }
                // The layout picks the zoom for the mode in the next frame.
                Action::SetPresentation(on) => self.view.presentation = on,
                Action::ShowQr(on) => self.qr.open = on,
                Action::Undo => {
                    if let Some(s) = self.history.undo(&self.edit) {
                        load(self, s, Why::Undo);
                    }
                }
                Action::Redo => {
                    if let Some(s) = self.history.redo(&self.edit) {
                        load(self, s, Why::Undo);
                    }
                }
                Action::PinReference => {
                    if let Err(e) = self.compare.pin(&self.runs) {
                        self.compare.notice = Some(format!("Not pinned: {e}"));
                    }
                }
                Action::UnpinReference => self.compare.unpin(),
                a @ (Action::StartSweep(_) | Action::CancelSweep | Action::Tune(_)) => {
                    self.sweep_action(a, ctx, now)
                }
                a @ (Action::LessonStep { .. }
                | Action::CloseLesson
                | Action::ToggleHelp
                | Action::Export(crate::action::ExportFormat::Png(_))
                | Action::Record(_)
                | Action::SetColourBlind(_)) => {
                    if let Some(s) = self.classroom(a, ctx, now) {
                        load(self, s, Why::Lesson);
                    }
                }
                other => {
                    let out = self.session.apply(other, &self.runs, ctx, now);
                    if let Some((scenario, why)) = out.load {
                        load(self, scenario, why);
                    }
                    if out.open_presets {
                        self.presets.open = true;
                    }
                    if out.saved {
                        self.presets.saved();
                    }
                }
            }
        }
        why
    }

    /// Replaces the edited scenario (recording the change for undo, `now` in ms); the gain
    /// panel forgets the text it showed for what was replaced wholesale.
    fn load(&mut self, scenario: Scenario, why: Why, now: f64) {
        // A scenario file still being read would overwrite this: it is cancelled.
        self.session.scenario_replaced(why);
        self.history.record(&self.edit, &scenario, why, now);
        self.edit = scenario;
        match why {
            Why::Edit => {}
            Why::Reset(Some(c)) => self.gains.resync_controller(c),
            _ => self.gains.resync(),
        }
    }

    /// Checks the edited scenario; when valid and different, re-runs what it affects. Returns
    /// the milliseconds simulated when runs were pending.
    fn recompute(&mut self) -> Option<f64> {
        if self.checked.as_ref() != Some(&self.edit) {
            self.checked = Some(self.edit.clone());
            match self.edit.validate() {
                Ok(()) => {
                    self.errors.clear();
                    if self.edit != self.runs.scenario {
                        let restarted = self.runs.set_scenario(&self.edit);
                        log::debug!("re-running {restarted:?}");
                        self.playback.t = self.playback.t.min(self.edit.t_end);
                    }
                }
                Err(errs) => self.errors = errs,
            }
        }
        self.runs.busy().then(|| {
            self.runs.work(SIM_BUDGET_MS);
            self.runs.last_frame_ms
        })
    }

    /// One frame of the whole UI (eframe calls this through [`eframe::App::ui`]).
    pub fn frame_ui(&mut self, ui: &mut Ui) {
        let t0 = now_ms();
        let now = ui.input(|i| i.time) * 1e3;
        self.frame += 1;
        self.widgets.clear();

        // (1) Input.
        let (t_end, dt) = (self.runs.scenario.t_end, self.runs.scenario.dt);
        self.playback.keys(ui, t_end, playback::step_size(dt));
        self.playback.advance(ui, t_end);
        self.recording
            .follow(self.playback.t, self.playback.playing, ui.ctx());
        if let Some(r) = self.recording.take_done() {
            let (text, error) = match r {
                Ok(m) => (m, false),
                Err(e) => (format!("not recorded: {e}"), true),
            };
            self.session.set_status(text, error, now);
        }
        let lay = layout::apply(ui.ctx(), self.view.presentation);
        if self.layout != Some(lay.kind) {
            // Wide: gains beside the plots; Present and phones: folded away.
            self.view.show_gains = lay.gains_open;
        }
        self.layout = Some(lay.kind);
        let narrow = lay.kind == layout::Kind::Narrow;
        if !self.layout_init {
            self.layout_init = true;
            set_theme(ui.ctx(), self.view.dark);
            crate::fonts::install(ui.ctx());
        }
        let input = self.session.input(ui.ctx(), now);
        let (down, pressed) = ui.input(|i| (i.pointer.any_down(), i.pointer.any_pressed()));
        self.history.frame(now, down, pressed);

        // (2) Panels.
        let mut actions = Vec::new();
        egui::Panel::top("top")
            .frame(ui::backdrop::side_top(ui.style()))
            .show(ui, |ui| {
                actions.extend(ui::top::ui(
                    ui,
                    &mut self.view,
                    &mut self.playback,
                    &self.runs,
                    narrow,
                    &mut self.widgets,
                ));
            });
        egui::Panel::top("work")
            .frame(ui::backdrop::side_top(ui.style()))
            .show(ui, |ui| {
                actions.extend(ui::strip::ui(
                    ui,
                    &self.session,
                    &self.runs,
                    &self.history,
                    &self.compare,
                    &mut self.presets.open,
                    &mut self.view.show_sweep,
                    self.recording.progress(),
                    now,
                    &mut self.widgets,
                ));
            });
        if let Some((at, lesson)) = &self.lesson {
            egui::Panel::bottom("lesson")
                .frame(ui::backdrop::side_top(ui.style()))
                .show(ui, |ui| {
                    actions.extend(ui::lesson_bar::ui(
                        ui,
                        at,
                        lesson,
                        &self.edit,
                        &mut self.widgets,
                    ));
                });
        }
        actions.extend(
            self.presets
                .ui(ui.ctx(), &self.session, &self.runs, &mut self.widgets),
        );
        // The same link as the address bar and Copy link: the scenario and the view.
        let link = self.session.link(&self.runs.scenario);
        actions.extend(self.qr.ui(ui.ctx(), &link, &mut self.widgets));
        let (sw, open) = (&mut self.sweep_window, &mut self.view.show_sweep);
        let running = &self.runs.scenario;
        actions.extend(sw.ui(ui.ctx(), open, &self.sweeps, running, &mut self.widgets));
        if let Some(cb) = self.help.ui(ui.ctx(), &mut self.widgets) {
            actions.push(Action::SetColourBlind(cb));
        }
        let (panel_actions, arm_view) = layout::Panels {
            gains: &mut self.gains,
            plots: &mut self.plots,
            theory: &mut self.theory,
            arm: &mut self.arm,
            view: &mut self.view,
            edit: &self.edit,
            errors: &self.errors,
            runs: &self.runs,
            compare: &self.compare,
            t: self.playback.t,
            widgets: &mut self.widgets,
        }
        .show(ui, &lay);
        actions.extend(panel_actions);
        // Input last: a link or a file wins over an edit drawn from the old scenario.
        actions.extend(input);

        // (3) Actions, (4) runs, and the address bar and saved work follow them.
        let why = self.apply(actions, ui.ctx(), now);
        let sim_ms = self.recompute();
        self.sweep_frame(ui.ctx(), now);
        self.compare.pin_if_asked(&self.runs);
        self.compare.follow(&self.runs.scenario);
        let view_link = self.view_state().encode();
        let running = &self.runs.scenario;
        self.session.follow(ui.ctx(), running, &view_link, why, now);
        if sim_ms.is_some() {
            ui.ctx().request_repaint();
        }
        // State changed by this frame's input (theme, zoom, playback, edits) shows in the next
        // frame: draw it, rather than waiting for the next input event.
        if ui.input(|i| !i.events.is_empty() || i.pointer.any_down()) {
            ui.ctx().request_repaint();
        }

        // (5) The test hook (the theory checks of runs that landed this frame first).
        self.theory.update(&self.runs);
        self.probe.frame(ui.ctx());
        self.hook.fill(&Sources {
            frame: self.frame,
            now_ms: now_ms(),
            backend: &self.backend,
            playback: &self.playback,
            view: &self.view,
            view_link: &view_link,
            runs: &self.runs,
            errors: &self.errors,
            parse_errors: &self.gains.parse_errors,
            widgets: &self.widgets,
            plots: &self.plots,
            theory: &self.theory,
            lesson: self.lesson.as_ref(),
            recording: &self.recording,
            session: &self.session,
            history: &self.history,
            compare: &self.compare,
            probe: &self.probe,
            presets_open: self.presets.open,
            sweep: crate::ui::sweep_window::SweepHook::of(
                &self.sweep_window,
                self.view.show_sweep,
                &self.sweeps,
            ),
            arm_view,
            ui_ms: now_ms() - t0,
            sim_ms: sim_ms.unwrap_or(0.0),
        });
        self.hook.publish();
    }
}

fn set_theme(ctx: &egui::Context, dark: bool) {
    ctx.set_theme(if dark {
        egui::Theme::Dark
    } else {
        egui::Theme::Light
    });
}

impl eframe::App for TunerApp {
    fn ui(&mut self, ui: &mut Ui, _frame: &mut eframe::Frame) {
        self.frame_ui(ui);
    }

    /// The panels' colour (`ui/backdrop.rs`: the panels have no fill of their own).
    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        ui::backdrop::clear_color(visuals)
    }
}
