//! The "Auto-tune" tab of the gain map window: which gains of which controller are free and
//! their bounds, the cost's weights (each metric relative to the running gains' run), the
//! robustness (N perturbed plants: inertia and gravity scale, friction, disturbance, drawn with
//! the seed), the seed and the budget; Run, Stop and Resume; the best cost per generation; the
//! best gains, applied as one undo step (the address bar then carries them as a link), and the
//! `smclab tune` command of the same search. Widget names: `tune_run`, `tune_stop`,
//! `tune_resume`, `tune_apply`, `tune_cli` (the command line beside it), `tune_history`.

use crate::action::{Action, Why};
use crate::figures::{log_ticks, ticks};
use crate::format::fmt_sig;
use crate::sweeps::tune::{TuneAsk, TuneJob, TuneState};
use crate::sweeps::tune_form::{bound_ok, TuneForm};
use crate::sweeps::Sweeps;
use crate::widgets::Widgets;
use egui::{RichText, Ui};
use egui_plot::{Line, Plot, PlotPoints};
use smclab_core::objective::Measure;
use smclab_core::ControllerId;

/// What the hook shows of the tune (`window.__smclab.sweep.tune`).
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct TuneHook {
    /// `starting`, `running`, `stopped`, `done`, `failed`.
    pub state: &'static str,
    pub evaluations: usize,
    pub budget: usize,
    pub history: Vec<f64>,
    pub best_cost: Option<f64>,
    pub best: Vec<(String, f64)>,
    pub error: Option<String>,
}

impl TuneHook {
    pub fn of(t: &TuneJob) -> TuneHook {
        let best = t.best();
        TuneHook {
            state: state_name(t.state),
            evaluations: t.progress().0,
            budget: t.progress().1,
            history: t.history.clone(),
            best_cost: best.as_ref().map(|b| b.1),
            best: best.map_or_else(Vec::new, |b| {
                b.0.into_iter().map(|(k, v)| (k.to_string(), v)).collect()
            }),
            error: t.error.clone(),
        }
    }
}

fn state_name(s: TuneState) -> &'static str {
    match s {
        TuneState::Starting => "starting",
        TuneState::Running => "running",
        TuneState::Stopped => "stopped",
        TuneState::Done => "done",
        TuneState::Failed => "failed",
    }
}

/// Draws the tab; `error`: why the last Run was refused; `room`: the points it may fill (the
/// convergence plot grows into what the form leaves of them).
pub fn ui(
    ui: &mut Ui,
    form: &mut TuneForm,
    error: &mut Option<String>,
    sweeps: &Sweeps,
    room: f32,
    widgets: &mut Widgets,
    actions: &mut Vec<Action>,
) {
    let start = ui.cursor().top();
    let busy = sweeps.tuning();
    ui.add_enabled_ui(!busy, |ui| form_ui(ui, form));
    ui.horizontal_wrapped(|ui| {
        let run = ui
            .add_enabled(!busy, egui::Button::new(RichText::new("Run").strong()))
            .on_hover_text(
                "Search the free gains for the least cost (Nelder–Mead on log scales, seeded)",
            );
        widgets.add(ui, "tune_run", run.rect);
        if run.clicked() {
            match form.spec() {
                Ok(s) => {
                    *error = None;
                    actions.push(Action::Tune(TuneAsk::Start(s)));
                }
                Err(e) => *error = Some(e.to_string()),
            }
        }
        let tune = sweeps.tune();
        let stop = ui.add_enabled(busy, egui::Button::new("Stop"));
        widgets.add(ui, "tune_stop", stop.rect);
        if stop.clicked() {
            actions.push(Action::Tune(TuneAsk::Stop));
        }
        let stopped = tune.as_ref().is_some_and(|t| t.state == TuneState::Stopped);
        let resume = ui.add_enabled(stopped, egui::Button::new("Resume"));
        widgets.add(ui, "tune_resume", resume.rect);
        if resume.clicked() {
            actions.push(Action::Tune(TuneAsk::Resume));
        }
        if let Some(t) = tune {
            let (n, budget) = t.progress();
            ui.add(
                egui::ProgressBar::new(n as f32 / budget.max(1) as f32)
                    .desired_width(160.0)
                    .text(format!("{n} / {budget} evaluations")),
            );
            ui.weak(state_name(t.state));
        }
    });
    let dark = ui.visuals().dark_mode;
    let tune = sweeps.tune();
    if let Some(e) = error
        .as_ref()
        .or(tune.as_ref().and_then(|t| t.error.as_ref()))
    {
        ui.colored_label(crate::colors::error(dark), e);
    }
    let Some(t) = tune else {
        ui.weak(format!(
            "The same search on the command line: {}",
            form.cli()
        ));
        return;
    };
    let room = room - (ui.cursor().top() - start);
    result(ui, &t, form, room, widgets, actions);
}

/// Points under the convergence plot: the best gains, Apply beside the command line (two
/// lines where it wraps), and the ≈ 40 points that the window's title bar and margins take
/// from the `room` it is given (measured at 1280 × 720: the content runs from 113 to 692).
const TUNE_BELOW: f32 = 110.0;

fn form_ui(ui: &mut Ui, form: &mut TuneForm) {
    ui.horizontal_wrapped(|ui| {
        ui.label("controller");
        for c in ControllerId::ALL {
            if ui
                .selectable_label(form.controller == c, c.label())
                .clicked()
                && form.controller != c
            {
                *form = TuneForm {
                    free: crate::sweeps::tune_form::gains_of(c),
                    controller: c,
                    ..form.clone()
                };
            }
        }
    });
    ui.label(RichText::new("free gains and their bounds").strong());
    egui::Grid::new("tune-free").num_columns(4).show(ui, |ui| {
        for g in &mut form.free {
            ui.checkbox(&mut g.on, g.key);
            for (t, what) in [(&mut g.lo, "from"), (&mut g.hi, "to")] {
                let ok = bound_ok(t);
                let r = ui.add_enabled(
                    g.on,
                    egui::TextEdit::singleline(t)
                        .desired_width(56.0)
                        .hint_text(what),
                );
                if !ok {
                    r.on_hover_text("not a number");
                }
            }
            ui.end_row();
        }
    });
    ui.label(
        RichText::new("cost: Σ weight × metric / its value on the running gains' run").strong(),
    );
    ui.horizontal_wrapped(|ui| {
        for (m, w) in Measure::ALL.iter().zip(form.weights.iter_mut()) {
            ui.label(m.name()).on_hover_text(m.doc());
            ui.add(
                egui::DragValue::new(w)
                    .range(0.0..=100.0)
                    .speed(0.05)
                    .max_decimals(3),
            );
        }
    });
    ui.horizontal_wrapped(|ui| {
        ui.checkbox(&mut form.robust, "robust over")
            .on_hover_text("The cost over perturbed plants: inertia and gravity scale, friction and disturbance amplitude drawn from stated ranges with the seed");
        ui.add_enabled(form.robust, egui::DragValue::new(&mut form.plants).range(1..=64).suffix(" plants"));
        ui.add_enabled_ui(form.robust, |ui| {
            ui.selectable_value(&mut form.worst, false, "mean");
            ui.selectable_value(&mut form.worst, true, "worst case");
        });
        ui.separator();
        ui.label("seed");
        ui.add(egui::DragValue::new(&mut form.seed).range(0..=u32::MAX as u64));
        ui.label("budget");
        ui.add(egui::DragValue::new(&mut form.budget).range(4..=5000).suffix(" evaluations"));
    });
}

fn result(
    ui: &mut Ui,
    t: &TuneJob,
    form: &TuneForm,
    room: f32,
    widgets: &mut Widgets,
    actions: &mut Vec<Action>,
) {
    if !t.history.is_empty() {
        // 150 points, or more where the window has them (a large screen), at most 0.45 of
        // its width.
        let most = (0.45 * ui.available_width()).max(150.0);
        let height = (room - TUNE_BELOW).clamp(150.0, most);
        let pts: Vec<[f64; 2]> = t
            .history
            .iter()
            .enumerate()
            .filter(|(_, c)| **c > 0.0)
            .map(|(i, c)| [(i + 1) as f64, c.log10()])
            .collect();
        let r = Plot::new("tune-history")
            .height(height)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            // Both axes as thick as their labels from the first frame on (egui_plot grows an
            // axis a frame late).
            .custom_x_axes(vec![egui_plot::AxisHints::new_x()
                .label("generation")
                .formatter(|m, _| ticks::label(m.value, m.step_size))
                .label_spacing(ticks::X_LABELS)
                .min_thickness(ticks::x_thickness(true, 1.0))])
            .custom_y_axes(vec![egui_plot::AxisHints::new_y()
                .label("best cost (log)")
                .formatter(|m, r| log_ticks::label(m.value, r))
                .min_thickness(ticks::Y_AXIS_WIDTH)])
            .x_grid_spacer(ticks::spacer(log_ticks::LOG_X_PX.0, log_ticks::LOG_X_PX.1))
            .y_grid_spacer(log_ticks::log_spacer(log_ticks::LOG_Y_PX, 0.0))
            .show(ui, |pu| {
                pu.line(
                    Line::new("best cost", PlotPoints::from(pts))
                        .color(crate::controllers::color(form.controller))
                        .width(2.0),
                )
            });
        widgets.add(ui, "tune_history", r.response.rect);
    }
    let Some((gains, cost)) = t.best() else {
        ui.weak("Waiting for the first evaluations…");
        return;
    };
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new(format!("best cost {}", fmt_sig(cost))).strong())
            .on_hover_text("1 is the running gains' cost: below 1 is better");
        for (k, v) in &gains {
            ui.monospace(format!("{k} = {}", fmt_sig(*v)));
        }
    });
    ui.horizontal_wrapped(|ui| {
        let b = ui.button("Apply best gains").on_hover_text(
            "Load them (one undo step); the address bar and Copy link then carry them",
        );
        widgets.add(ui, "tune_apply", b.rect);
        if b.clicked() {
            if let Some(s) = t.best_scenario() {
                actions.push(Action::Load {
                    scenario: s,
                    why: Why::Sweep,
                });
            }
        }
        let cli = ui.weak(format!("CLI: {}", form.cli()));
        widgets.add(ui, "tune_cli", cli.rect);
    });
}
