//! The tuner: owns a scenario being edited, the cache of runs of the last valid scenario and a
//! playback time; everything on screen is drawn from those three.

use crate::arm_view::{ArmPose, PainterView};
use crate::colors;
use crate::gains::GainPanel;
use crate::hook::{ControllerHook, Hook};
use crate::plots::{self, Fig, PlotOptions};
use crate::runs::Runs;
use egui::{Color32, Key, Modifiers, RichText, Ui, Vec2};
use smclab_core::kinematics::end_effector;
use smclab_core::params::ParamError;
use smclab_core::{ControllerId, Scenario};

/// Milliseconds of simulation per frame while runs are pending. Large enough that one
/// controller's 30 s paper run (≈ 25–30 ms in wasm on this machine kind) lands in the next
/// frame, within the 50 ms change-to-frame budget; a longer run is spread over frames with the
/// progress bar, so no frame blocks for more than about this long (the tab never freezes).
pub const SIM_BUDGET_MS: f64 = 40.0;
/// Below this width (points) the side panels fold into one scrolling column.
pub const NARROW: f32 = 900.0;
/// Zoom factor of the presentation mode.
pub const PRESENTATION_ZOOM: f32 = 1.45;
/// An end-effector trail: colour and world points (m).
type Trail = (Color32, Vec<[f64; 3]>);

/// Seconds of end-effector trail behind each arm.
pub const TRAIL_S: f64 = 4.0;

pub struct TunerApp {
    /// The scenario as edited (may be invalid).
    pub edit: Scenario,
    /// Validation errors of `edit` (empty when valid).
    pub errors: Vec<ParamError>,
    checked: Option<Scenario>,
    pub runs: Runs,
    gains: GainPanel,
    plot: PlotOptions,
    /// Playback.
    pub t: f64,
    pub playing: bool,
    pub speed: f64,
    show_gains: bool,
    show_metrics: bool,
    presentation: bool,
    dark: bool,
    backend: String,
    painter_view: PainterView,
    /// The wgpu 3D view (None when eframe runs without a wgpu render state).
    arm3d: Option<smclab_arm3d::Arm3dView>,
    hook: Hook,
    frame: u64,
    layout_init: bool,
    was_narrow: bool,
    /// Share link, presets, saved work, import/export (`work.rs`).
    pub work: crate::work::Work,
    frame_times: std::collections::VecDeque<f64>,
}

impl TunerApp {
    /// The app for the paper's scenario. `backend` names the renderer (webgpu, webgl2, …).
    pub fn new(backend: String) -> TunerApp {
        TunerApp::with_scenario(Scenario::paper(), backend)
    }

    /// The app for any valid scenario (tests use short horizons).
    pub fn with_scenario(scn: Scenario, backend: String) -> TunerApp {
        TunerApp {
            edit: scn.clone(),
            errors: Vec::new(),
            checked: Some(scn.clone()),
            runs: Runs::new(scn),
            gains: GainPanel::default(),
            plot: PlotOptions::default(),
            t: 0.0,
            playing: true,
            speed: 1.0,
            show_gains: true,
            show_metrics: true,
            presentation: false,
            dark: true,
            backend,
            painter_view: PainterView::default(),
            arm3d: None,
            hook: Hook::default(),
            frame: 0,
            layout_init: false,
            was_narrow: false,
            work: crate::work::Work::default(),
            frame_times: std::collections::VecDeque::new(),
        }
    }

    /// From eframe's creation context.
    pub fn from_cc(cc: &eframe::CreationContext<'_>) -> TunerApp {
        let backend = match cc.wgpu_render_state.as_ref() {
            Some(rs) => match rs.adapter.get_info().backend {
                egui_wgpu::wgpu::Backend::BrowserWebGpu => "webgpu".to_string(),
                egui_wgpu::wgpu::Backend::Gl if cfg!(target_arch = "wasm32") => {
                    "webgl2".to_string()
                }
                b => format!("{b:?}").to_lowercase(),
            },
            None => "none".to_string(),
        };
        log::info!("SMC Lab: renderer backend {backend}");
        let mut app = crate::work::startup_app(backend);
        app.arm3d = cc
            .wgpu_render_state
            .as_ref()
            .map(smclab_arm3d::Arm3dView::new);
        app
    }

    /// Checks the edited scenario; when valid and different, re-runs what it affects.
    fn apply_edits(&mut self) {
        if self.checked.as_ref() == Some(&self.edit) {
            return;
        }
        self.checked = Some(self.edit.clone());
        match self.edit.validate() {
            Ok(()) => {
                self.errors.clear();
                if self.edit != self.runs.scenario {
                    let restarted = self.runs.set_scenario(&self.edit);
                    log::debug!("re-running {restarted:?}");
                    self.t = self.t.min(self.edit.t_end);
                }
            }
            Err(errs) => self.errors = errs,
        }
    }

    fn keyboard(&mut self, ui: &mut Ui) {
        if ui.ctx().egui_wants_keyboard_input() {
            return;
        }
        let t_end = self.runs.scenario.t_end;
        // Shift first: a plain-key match ignores extra Shift. Counts, since several presses can
        // arrive within one frame.
        let (space, sleft, sright, left, right, home, end) = ui.input_mut(|i| {
            (
                i.count_and_consume_key(Modifiers::NONE, Key::Space),
                i.count_and_consume_key(Modifiers::SHIFT, Key::ArrowLeft),
                i.count_and_consume_key(Modifiers::SHIFT, Key::ArrowRight),
                i.count_and_consume_key(Modifiers::NONE, Key::ArrowLeft),
                i.count_and_consume_key(Modifiers::NONE, Key::ArrowRight),
                i.consume_key(Modifiers::NONE, Key::Home),
                i.consume_key(Modifiers::NONE, Key::End),
            )
        });
        if space % 2 == 1 {
            self.playing = !self.playing;
        }
        if home {
            self.t = 0.0;
        }
        if end {
            self.t = t_end;
            self.playing = false;
        }
        let step = self.step_size();
        let mut d = 0.0;
        d += step * (right as f64 - left as f64) + 10.0 * step * (sright as f64 - sleft as f64);
        if d != 0.0 {
            self.playing = false;
            self.t = (self.t + d).clamp(0.0, t_end);
        }
    }

    /// One playback step: 10 ms (ten samples at the paper's 1 ms step), at least one sample.
    fn step_size(&self) -> f64 {
        self.runs.scenario.dt.max(0.01)
    }

    fn advance_playback(&mut self, ui: &Ui) {
        if !self.playing {
            return;
        }
        let dt = ui.input(|i| i.stable_dt).min(0.1) as f64;
        let t_end = self.runs.scenario.t_end;
        self.t += dt * self.speed;
        if self.t > t_end {
            self.t = 0.0;
        }
        ui.ctx().request_repaint();
    }

    fn top_bar(&mut self, ui: &mut Ui, narrow: bool) {
        if narrow {
            ui.horizontal_wrapped(|ui| self.transport(ui));
            ui.horizontal(|ui| self.scrub(ui, true));
            ui.horizontal_wrapped(|ui| self.toggles(ui));
        } else {
            ui.horizontal_wrapped(|ui| {
                self.transport(ui);
                self.scrub(ui, false);
                ui.separator();
                self.toggles(ui);
            });
        }
    }

    fn transport(&mut self, ui: &mut Ui) {
        let zoom = ui.ctx().zoom_factor();
        {
            ui.heading(RichText::new("SMC Lab").strong());
            ui.separator();
            let play = ui
                .button(if self.playing { "Pause" } else { "Play" })
                .on_hover_text("Play / pause (space)");
            self.hook.widget("play", play.rect, zoom);
            if play.clicked() {
                self.playing = !self.playing;
            }
            let t_end = self.runs.scenario.t_end;
            let step = self.step_size();
            if ui
                .small_button("−10 ms")
                .on_hover_text("Step back (left arrow; shift: ×10; Home: start)")
                .clicked()
            {
                self.playing = false;
                self.t = (self.t - step).max(0.0);
            }
            if ui
                .small_button("+10 ms")
                .on_hover_text("Step forward (right arrow; shift: ×10; End: end)")
                .clicked()
            {
                self.playing = false;
                self.t = (self.t + step).min(t_end);
            }
            ui.spacing_mut().slider_width = 90.0;
            let sp = ui
                .add(
                    egui::Slider::new(&mut self.speed, 0.1..=10.0)
                        .logarithmic(true)
                        .max_decimals(2)
                        .suffix("×"),
                )
                .on_hover_text("Playback speed");
            self.hook.widget("speed", sp.rect, zoom);
        }
    }

    fn scrub(&mut self, ui: &mut Ui, narrow: bool) {
        let zoom = ui.ctx().zoom_factor();
        let t_end = self.runs.scenario.t_end;
        {
            ui.spacing_mut().slider_width = if narrow {
                (ui.available_width() - 90.0).max(80.0)
            } else {
                (ui.available_width() - 620.0).clamp(100.0, 320.0)
            };
            let scrub = ui
                .add(
                    egui::Slider::new(&mut self.t, 0.0..=t_end)
                        .max_decimals(2)
                        .suffix(" s")
                        .text("t"),
                )
                .on_hover_text("Playback time: drag to scrub");
            self.hook.widget("scrubber", scrub.rect, zoom);
            if scrub.dragged() {
                self.playing = false;
            }
            // Always the same size, so the layout never shifts when runs start or finish.
            let (frac, text) = match self.runs.progress() {
                Some((p, ids)) => {
                    let names: Vec<&str> = ids
                        .iter()
                        .map(|c| match c {
                            ControllerId::Smc => "SMC",
                            ControllerId::Nftsmc => "NFTSMC",
                            ControllerId::Ftsmc => "FTSMC",
                        })
                        .collect();
                    (
                        p as f32,
                        format!("simulating {} {:.0}%", names.join("+"), p * 100.0),
                    )
                }
                None => (1.0, "runs up to date".to_string()),
            };
            let bar = ui.add(egui::ProgressBar::new(frac).desired_width(140.0).text(text)).on_hover_text("Re-simulation progress: the previous runs stay on screen until the new ones are complete");
            self.hook.widget("progress", bar.rect, zoom);
        }
    }

    fn toggles(&mut self, ui: &mut Ui) {
        let zoom = ui.ctx().zoom_factor();
        {
            ui.toggle_value(&mut self.show_gains, "Gains")
                .on_hover_text("Show / hide the gain panel");
            ui.toggle_value(&mut self.show_metrics, "Metrics");
            let theme = ui
                .button(if self.dark { "Light" } else { "Dark" })
                .on_hover_text("Light / dark theme");
            self.hook.widget("theme", theme.rect, zoom);
            if theme.clicked() {
                self.dark = !self.dark;
                ui.ctx().set_theme(if self.dark {
                    egui::Theme::Dark
                } else {
                    egui::Theme::Light
                });
            }
            let pres = ui
                .toggle_value(&mut self.presentation, "Present")
                .on_hover_text("Presentation mode: larger text for projectors");
            self.hook.widget("presentation", pres.rect, zoom);
            if pres.changed() {
                ui.ctx().set_zoom_factor(if self.presentation {
                    PRESENTATION_ZOOM
                } else {
                    1.0
                });
            }
        }
    }

    fn plot_controls(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label("Plots:");
            for (i, f) in Fig::ALL.into_iter().enumerate() {
                ui.toggle_value(&mut self.plot.figs[i], f.short())
                    .on_hover_text(f.title());
            }
            ui.separator();
            ui.label("Joints:");
            for j in 0..3 {
                let mut on = self.plot.joints[j];
                if ui.toggle_value(&mut on, format!("{}", j + 1)).changed()
                    && (on || self.plot.joints.iter().filter(|x| **x).count() > 1)
                {
                    self.plot.joints[j] = on;
                }
            }
            ui.separator();
            ui.checkbox(&mut self.plot.log_e, "log |e|")
                .on_hover_text("Fig. 3 on a log scale, so that 1e-7 rad is visible");
        });
    }

    fn plots_ui(&mut self, ui: &mut Ui, total_height: f32) {
        self.plot_controls(ui);
        let n = self.plot.figs.iter().filter(|x| **x).count().max(1) as f32;
        let h = ((total_height - 34.0) / n - 24.0).max(110.0);
        egui::ScrollArea::vertical()
            .id_salt("plots")
            .show(ui, |ui| {
                let zoom = ui.ctx().zoom_factor();
                let (clicked, rects) = plots::show(ui, &self.runs, &self.plot, self.t, h);
                if let Some(t) = clicked {
                    self.t = t;
                    self.playing = false;
                }
                for (fig, r) in rects {
                    self.hook.widget(&format!("plot:{}", fig.key()), r, zoom);
                }
            });
    }

    /// The arms at the playback time: one per controller with a run, and the desired pose.
    fn scene(&self) -> (Vec<ArmPose>, Vec<Trail>) {
        let mut arms = Vec::new();
        let mut trails = Vec::new();
        for &c in &self.runs.scenario.controllers {
            if let Some(r) = &self.runs.slot(c).run {
                if r.is_empty() {
                    continue;
                }
                let k = r.index_at(self.t);
                arms.push(ArmPose {
                    q: r.q[k],
                    color: colors::controller(c),
                    translucent: false,
                });
                let k0 = r.index_at(self.t - TRAIL_S);
                let stride = ((k - k0) / 120).max(1);
                let mut pts: Vec<[f64; 3]> = (k0..=k)
                    .step_by(stride)
                    .map(|i| end_effector(&r.q[i]))
                    .map(|p| [p.x, p.y, p.z])
                    .collect();
                let last = end_effector(&r.q[k]);
                pts.push([last.x, last.y, last.z]);
                trails.push((colors::controller(c), pts));
            }
        }
        let qd = self.runs.scenario.traj.at(self.t).q;
        arms.push(ArmPose {
            q: qd,
            color: colors::desired(self.dark),
            translucent: true,
        });
        (arms, trails)
    }

    fn arm_ui(&mut self, ui: &mut Ui, size: Vec2) {
        let zoom = ui.ctx().zoom_factor();
        let (arms, trails) = self.scene();
        let resp = if let Some(view) = self.arm3d.as_mut() {
            // The wgpu view (crates/arm3d): depth-tested, lit, with its own reset button.
            let scene = smclab_arm3d::Scene {
                arms: arms
                    .iter()
                    .map(|a| smclab_arm3d::ArmPose {
                        q: a.q,
                        color: smclab_arm3d::rgba(a.color),
                        ghost: a.translucent,
                    })
                    .collect(),
                trails: trails
                    .iter()
                    .map(|(c, pts)| smclab_arm3d::Trail {
                        points: pts
                            .iter()
                            .map(|p| [p[0] as f32, p[1] as f32, p[2] as f32])
                            .collect(),
                        color: smclab_arm3d::rgba(*c),
                    })
                    .collect(),
            };
            self.hook.arm_view = "wgpu".into();
            view.ui_sized(ui, &scene, size)
        } else {
            self.hook.arm_view = "painter".into();
            self.painter_view.ui(ui, size, &arms, &trails)
        };
        self.hook.widget("arm", resp.rect, zoom);
        ui.horizontal_wrapped(|ui| {
            if self.arm3d.is_none() && ui.small_button("Reset view").clicked() {
                self.painter_view.reset();
            }
            ui.weak("drag: orbit · wheel/pinch: zoom");
            for &c in &self.runs.scenario.controllers {
                ui.label(
                    RichText::new(format!("— {}", c.label()))
                        .color(colors::controller(c))
                        .strong(),
                );
            }
            ui.label(RichText::new("— desired").color(colors::desired(self.dark)));
        });
    }

    fn fill_hook(&mut self, ui: &Ui) {
        let now = crate::clock::now_ms();
        self.frame_times.push_back(now);
        while self.frame_times.len() > 60 {
            self.frame_times.pop_front();
        }
        let h = &mut self.hook;
        h.frame = self.frame;
        if h.first_frame_ms.is_none() {
            h.first_frame_ms = Some(now);
        }
        h.fps = match (self.frame_times.front(), self.frame_times.back()) {
            (Some(a), Some(b)) if b > a => (self.frame_times.len() - 1) as f64 * 1e3 / (b - a),
            _ => 0.0,
        };
        h.backend = self.backend.clone();
        h.t = self.t;
        h.playing = self.playing;
        h.speed = self.speed;
        h.t_end = self.runs.scenario.t_end;
        h.theme = if self.dark {
            "dark".into()
        } else {
            "light".into()
        };
        h.presentation = self.presentation;
        h.busy = self.runs.busy();
        let mut all_ready = true;
        h.controllers.clear();
        for c in ControllerId::ALL {
            let s = self.runs.slot(c);
            let enabled = self.runs.scenario.controllers.contains(&c);
            let mut ch = ControllerHook {
                progress: s.progress(),
                version: s.version,
                last_run_ms: s.last_ms,
                last_run_frames: s.last_frames,
                ..Default::default()
            };
            ch.status = match (&s.run, enabled) {
                (_, false) => "off".into(),
                (None, true) => "running".into(),
                (Some(r), true) if r.diverged().is_some() => "diverged".into(),
                (Some(_), true) => "finished".into(),
            };
            if enabled && s.run.is_none() {
                all_ready = false;
            }
            if let (Some(r), Some(m)) = (&s.run, &s.summary) {
                ch.e = Some(m.mean_abs_error);
                ch.e10 = s.e10;
                ch.e30 = s.e30;
                ch.steady_max_abs_error = Some(m.steady_max_abs_error);
                ch.peak_torque = Some(m.peak_torque);
                if let Some((t, why)) = r.diverged() {
                    ch.diverged_t = Some(t);
                    ch.diverged_reason = Some(why.to_string());
                }
                if !r.is_empty() {
                    let q = r.q[r.index_at(self.t)];
                    let p = end_effector(&q);
                    ch.q = Some(q);
                    ch.ee = Some([p.x, p.y, p.z]);
                }
            }
            h.controllers.insert(c.as_str().to_string(), ch);
        }
        let qd = self.runs.scenario.traj.at(self.t).q;
        let p = end_effector(&qd);
        h.desired_q = qd;
        h.desired_ee = [p.x, p.y, p.z];
        h.ready = all_ready && self.frame > 1;
        h.errors = self
            .errors
            .iter()
            .map(|e| e.to_string())
            .chain(
                self.gains
                    .parse_errors
                    .iter()
                    .map(|(k, m)| format!("{k}: {m}")),
            )
            .collect();
        h.scenario_diff = self
            .runs
            .scenario
            .diff(&Scenario::paper())
            .into_iter()
            .map(|(k, v)| format!("{k}={v}"))
            .collect();
        let _ = ui;
        h.publish();
    }

    /// One frame of the whole UI (eframe calls this through [`eframe::App::ui`]).
    pub fn frame_ui(&mut self, ui: &mut Ui) {
        let t0 = crate::clock::now_ms();
        self.frame += 1;
        self.hook.widgets.clear();
        self.keyboard(ui);
        self.advance_playback(ui);
        let width = ui.available_width();
        let narrow = width < NARROW;
        if !self.layout_init || narrow != self.was_narrow {
            // Wide: gains beside the plots; narrow (phones, presentation zoom): folded away.
            self.show_gains = !narrow;
        }
        self.was_narrow = narrow;
        if !self.layout_init {
            self.layout_init = true;
            ui.ctx().set_theme(if self.dark {
                egui::Theme::Dark
            } else {
                egui::Theme::Light
            });
        }

        egui::Panel::top("top").show(ui, |ui| self.top_bar(ui, narrow));
        let deliberate = std::mem::take(&mut self.gains.deliberate);
        if self
            .work
            .frame(ui, &mut self.edit, &self.runs, deliberate, &mut self.hook)
        {
            self.gains.resync();
        }

        if narrow {
            egui::CentralPanel::default().show(ui, |ui| {
                egui::ScrollArea::vertical()
                    .id_salt("narrow")
                    .show(ui, |ui| {
                        if self.show_gains {
                            egui::Frame::group(ui.style()).show(ui, |ui| {
                                self.gains
                                    .ui(ui, &mut self.edit, &self.errors, &mut self.hook);
                            });
                        }
                        let w = ui.available_width();
                        self.arm_ui(ui, Vec2::new(w, (w * 0.8).min(360.0)));
                        self.plots_ui(ui, 5.0 * 170.0);
                        if self.show_metrics {
                            ui.separator();
                            crate::metrics_view::show(ui, &self.runs);
                        }
                    });
            });
        } else {
            egui::Panel::left("gains")
                .resizable(true)
                .default_size(340.0)
                .size_range(240.0..=560.0)
                .show_collapsible(ui, &mut self.show_gains, |ui| {
                    egui::ScrollArea::vertical()
                        .id_salt("gains")
                        .show(ui, |ui| {
                            ui.heading("Gains and scenario");
                            self.gains
                                .ui(ui, &mut self.edit, &self.errors, &mut self.hook);
                        });
                });
            let plots_w = (ui.available_width() * 0.56).max(360.0);
            egui::Panel::right("plots")
                .resizable(true)
                .default_size(plots_w)
                .size_range(300.0..=1400.0)
                .show(ui, |ui| {
                    let h = ui.available_height();
                    self.plots_ui(ui, h);
                });
            egui::CentralPanel::default().show(ui, |ui| {
                let avail = ui.available_size();
                let arm_h = if self.show_metrics {
                    (avail.y * 0.55).min(avail.x * 1.1).max(160.0)
                } else {
                    (avail.y - 30.0).max(160.0)
                };
                self.arm_ui(ui, Vec2::new(avail.x, arm_h));
                if self.show_metrics {
                    ui.separator();
                    egui::ScrollArea::vertical()
                        .id_salt("metrics")
                        .show(ui, |ui| {
                            crate::metrics_view::show(ui, &self.runs);
                        });
                }
            });
        }

        self.apply_edits();
        let mut sim_ms = 0.0;
        if self.runs.busy() {
            self.runs.work(SIM_BUDGET_MS);
            sim_ms = self.runs.last_frame_ms;
            ui.ctx().request_repaint();
        }
        // State changed by this frame's input (theme, zoom, playback, edits) shows in the next
        // frame: draw it, rather than waiting for the next input event.
        if ui.input(|i| !i.events.is_empty() || i.pointer.any_down()) {
            ui.ctx().request_repaint();
        }
        self.hook.sim_ms = sim_ms;
        self.hook.ui_ms = crate::clock::now_ms() - t0;
        self.fill_hook(ui);
    }
}

impl eframe::App for TunerApp {
    fn ui(&mut self, ui: &mut Ui, _frame: &mut eframe::Frame) {
        self.frame_ui(ui);
    }
}
