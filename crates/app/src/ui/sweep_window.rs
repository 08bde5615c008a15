//! The "Gain map" window: the form (two numeric keys of the parameter table, their ranges, N
//! values each, linear or log; a metric; the horizon, which is the scenario's T so that a
//! clicked cell's run is the cell), Run and Cancel, the progress of the workers, and the map
//! (`heatmap.rs`) or the tracking-vs-chattering view (`tradeoff.rs`) of the sweep. A click on
//! either loads that cell's gains (one undo step). Widget names: `sweep_run`, `sweep_cancel`,
//! `sweep_tab:<map|tradeoff>`, `sweep_log`, `sweep_best`, `sweep_map`, `sweep_tradeoff`,
//! `sweep_colour_bar`, `sweep_note` (the line under the map).

use crate::action::{Action, Why};
use crate::format::fmt_sig;
use crate::sweeps::form::{AxisForm, SweepForm, MAX_N};
use crate::sweeps::job::{State, SweepJob};
use crate::sweeps::Sweeps;
use crate::widgets::Widgets;
use egui::{RichText, Ui};
use smclab_core::objective::Measure;
use smclab_core::params::{self, Kind};
use smclab_core::Scenario;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Tab {
    #[default]
    Map,
    Tradeoff,
}

/// The window's two pages.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Page {
    #[default]
    Map,
    Tune,
}

#[derive(Default)]
pub struct SweepWindow {
    pub page: Page,
    pub form: SweepForm,
    pub tune_form: crate::sweeps::tune_form::TuneForm,
    /// Why the last tune was refused.
    pub tune_error: Option<String>,
    pub tab: Tab,
    /// The map's colours on a log10 scale.
    pub log_colour: bool,
    /// Why the last Run was refused (the form's field named).
    pub error: Option<String>,
    /// A link's map, started once the link's scenario runs.
    pub pending: Option<smclab_core::sweep::Sweep>,
}

/// What the hook shows of the gain map (`window.__smclab.sweep`).
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct SweepHook {
    pub open: bool,
    /// `running`, `done`, `cancelled`, `failed` or `none`.
    pub state: &'static str,
    pub done: usize,
    pub total: usize,
    pub workers: usize,
    /// Whether the workers were started (the window opening starts them).
    pub started: bool,
    /// Since Run (ms of frame time): the first map of about 8 × 8 complete, every cell.
    pub coarse_ms: Option<f64>,
    pub full_ms: Option<f64>,
    pub error: Option<String>,
    /// The sweep as a link writes it.
    pub text: Option<String>,
    /// Every computed cell: [ix, iy, value (null: none), diverged (0/1)], while the window is
    /// open (the hook is written every frame, and a 64 × 64 map is ≈ 150 kB of it).
    pub cells: Vec<(usize, usize, Option<f64>, bool)>,
    /// The best cell's indices.
    pub best: Option<(usize, usize)>,
    pub tab: &'static str,
    /// `map` or `tune`.
    pub page: &'static str,
    pub tune: Option<super::tune_panel::TuneHook>,
}

impl SweepHook {
    pub fn of(w: &SweepWindow, open: bool, s: &Sweeps) -> SweepHook {
        let job = s.job.as_ref();
        let state = job.map_or("none", |j| match j.state {
            State::Running => "running",
            State::Done => "done",
            State::Cancelled => "cancelled",
            State::Failed => "failed",
        });
        let (done, total) = job.map_or((0, 0), SweepJob::progress);
        SweepHook {
            open,
            state,
            done,
            total,
            workers: s.workers(),
            started: s.started(),
            coarse_ms: job.and_then(|j| j.coarse_ms.map(|t| t - j.started_ms)),
            full_ms: job.and_then(|j| j.finished_ms.map(|t| t - j.started_ms)),
            error: w
                .error
                .clone()
                .or_else(|| job.and_then(|j| j.error.clone())),
            text: job.map(|j| smclab_core::sweep::codec::encode(j.sweep())),
            cells: job.filter(|_| open).map_or_else(Vec::new, |j| {
                j.results()
                    .map(|c| (c.ix, c.iy, c.value, c.diverged_at.is_some()))
                    .collect()
            }),
            best: job.and_then(super::heatmap::best_cell),
            tab: match w.tab {
                Tab::Map => "map",
                Tab::Tradeoff => "tradeoff",
            },
            page: match w.page {
                Page::Map => "map",
                Page::Tune => "tune",
            },
            tune: s.tune().as_deref().map(super::tune_panel::TuneHook::of),
        }
    }
}

/// The numeric keys of the parameter table.
fn numeric_keys() -> impl Iterator<Item = &'static params::ParamSpec> {
    params::PARAMS.iter().filter(|p| p.kind != Kind::Text)
}

/// The running value of a key (joint 1's where the joints differ).
fn value_of(scn: &Scenario, key: &str) -> Option<f64> {
    let text = scn.get(key)?;
    params::parse_number(text.split(',').next()?).ok()
}

impl SweepWindow {
    /// Draws the window when open. `running`: the scenario on screen (the cells are it with
    /// two keys set).
    pub fn ui(
        &mut self,
        ctx: &egui::Context,
        open: &mut bool,
        sweeps: &Sweeps,
        running: &Scenario,
        widgets: &mut Widgets,
    ) -> Vec<Action> {
        let mut actions = Vec::new();
        if !*open {
            return actions;
        }
        let screen = ctx.content_rect();
        // 760 points on a laptop; over half the screen on a larger one (a projector outside
        // Present mode), so that the map is not an island in an empty screen.
        let width = (screen.width() - 16.0).min(760f32.max(0.55 * screen.width()));
        let r = egui::Window::new("Sweep and tune")
            .open(open)
            .default_width(width)
            .default_height(screen.height() - 90.0)
            // As tall as its contents (the map's height follows the screen, `room`), at most
            // the height above, scrolling beyond it: the form alone, before a map, is a short
            // window, not a screen-high one two thirds empty. (egui's own `vscroll` keeps a
            // window at its full height.) Its width the user may change.
            .resizable([true, false])
            .default_pos([(screen.center().x - width / 2.0).max(4.0), 70.0])
            .constrain(true)
            .show(ctx, |ui| {
                egui::ScrollArea::vertical()
                    .auto_shrink([false, true])
                    .max_height(ui.available_height())
                    .show(ui, |ui| {
                        self.contents(ui, sweeps, running, widgets, &mut actions)
                    });
            });
        if let Some(r) = r {
            widgets.add_zoomed(ctx.zoom_factor(), "sweep_window", r.response.rect);
        }
        actions
    }

    fn contents(
        &mut self,
        ui: &mut Ui,
        sweeps: &Sweeps,
        running: &Scenario,
        widgets: &mut Widgets,
        actions: &mut Vec<Action>,
    ) {
        let top = ui.cursor().top();
        ui.horizontal(|ui| {
            for (p, label, key) in [
                (Page::Map, "Gain map", "map"),
                (Page::Tune, "Auto-tune", "tune"),
            ] {
                let r = ui.selectable_value(&mut self.page, p, RichText::new(label).strong());
                widgets.add(ui, &format!("sweep_page:{key}"), r.rect);
            }
        });
        ui.separator();
        if self.page == Page::Tune {
            let (form, err) = (&mut self.tune_form, &mut self.tune_error);
            let room = room(ui, top);
            super::tune_panel::ui(ui, form, err, sweeps, room, widgets, actions);
            return;
        }
        axis_row(ui, "x", &mut self.form.x);
        axis_row(ui, "y", &mut self.form.y);
        ui.horizontal_wrapped(|ui| {
            ui.label("metric");
            metric_box(ui, &mut self.form.metric);
            ui.separator();
            ui.label(format!("horizon T = {} s", fmt_sig(running.t_end)))
                .on_hover_text(
                    "The map runs the scenario's own T, so that a clicked cell's run is the \
                     cell. A shorter T maps faster:",
                );
            let mut t = running.t_end;
            let r = ui.add(
                egui::DragValue::new(&mut t)
                    .range(0.1..=120.0)
                    .speed(0.5)
                    .suffix(" s"),
            );
            if r.changed() {
                let mut scn = running.clone();
                scn.t_end = t;
                actions.push(Action::Load {
                    scenario: scn,
                    why: Why::Edit,
                });
            }
        });
        let job = sweeps.job.as_ref();
        let busy = sweeps.running();
        ui.horizontal_wrapped(|ui| {
            let cells = self.form.x.n * self.form.y.n;
            let run = ui
                .add_enabled(!busy, egui::Button::new(RichText::new("Run").strong()))
                .on_hover_text(format!(
                    "Compute the {cells} cells off the page's thread, coarse to fine"
                ));
            widgets.add(ui, "sweep_run", run.rect);
            if run.clicked() {
                match self.form.sweep() {
                    Ok(s) => {
                        self.error = None;
                        actions.push(Action::StartSweep(s));
                    }
                    Err(e) => self.error = Some(e.to_string()),
                }
            }
            let cancel = ui.add_enabled(busy, egui::Button::new("Cancel"));
            widgets.add(ui, "sweep_cancel", cancel.rect);
            if cancel.clicked() {
                actions.push(Action::CancelSweep);
            }
            if let Some(j) = job {
                progress(ui, j, sweeps.workers());
            }
        });
        if let Some(e) = self.error.as_ref().or(job.and_then(|j| j.error.as_ref())) {
            ui.colored_label(crate::colors::error(ui.visuals().dark_mode), e);
        }
        if let Some(f) = sweeps.failure() {
            ui.colored_label(crate::colors::error(ui.visuals().dark_mode), f);
        }
        let Some(job) = job else {
            let hint = ui.weak(
                "Choose two keys and their ranges, then Run: the map fills in as the cells come back.",
            );
            widgets.add(ui, "sweep_hint", hint.rect);
            return;
        };
        ui.horizontal_wrapped(|ui| {
            for (t, label, key) in [
                (Tab::Map, "Map", "map"),
                (Tab::Tradeoff, "Tracking vs chattering", "tradeoff"),
            ] {
                let r = ui.selectable_value(&mut self.tab, t, label);
                widgets.add(ui, &format!("sweep_tab:{key}"), r.rect);
            }
            if self.tab == Tab::Map {
                let r = ui.checkbox(&mut self.log_colour, "log colours");
                widgets.add(ui, "sweep_log", r.rect);
            }
            if let Some((bx, by)) = super::heatmap::best_cell(job) {
                let s = job.sweep();
                let v = job.cell(bx, by).and_then(|c| c.value).unwrap_or(f64::NAN);
                let b = ui
                    .button(format!(
                        "Load best: {} = {}, {} = {}",
                        short(s.x.key),
                        fmt_sig(s.x.value(bx)),
                        short(s.y.key),
                        fmt_sig(s.y.value(by))
                    ))
                    .on_hover_text(format!(
                        "The least {} of the cells computed: {}",
                        s.metric,
                        fmt_sig(v)
                    ));
                widgets.add(ui, "sweep_best", b.rect);
                if b.clicked() {
                    actions.push(load(job, bx, by));
                }
            }
        });
        // The map, its axes and its note fit the screen under the form as the window first
        // opens, however many rows the form wrapped into (a phone's form is about twice a
        // laptop's); the window scrolls past that. At most 560 points tall, or 0.8 of the
        // window's width where that is more: a large screen's map fills its window's height
        // instead of leaving its lower third empty.
        let most = (0.8 * ui.available_width()).max(560.0);
        // The trade-off view has a line of its own under it (its count of cells on the front).
        let below = MAP_BELOW
            + match self.tab {
                Tab::Map => 0.0,
                Tab::Tradeoff => {
                    ui.text_style_height(&egui::TextStyle::Small) + ui.spacing().item_spacing.y
                }
            };
        let height = (room(ui, top) - below).clamp(200.0, most);
        let s = job.sweep();
        let clicked = match self.tab {
            Tab::Map => {
                let current = (value_of(running, s.x.key), value_of(running, s.y.key));
                super::heatmap::ui(ui, job, self.log_colour, current, height, widgets)
            }
            Tab::Tradeoff => super::tradeoff::ui(ui, job, height, widgets),
        };
        if let Some((ix, iy)) = clicked {
            actions.push(load(job, ix, iy));
        }
        let note = ui.small(format!(
            "{} · {} over T = {} s · ring: the running gains · star: the best cell",
            job.plan.controller.label(),
            s.metric,
            fmt_sig(job.base.t_end)
        ));
        widgets.add(ui, "sweep_note", note.rect);
    }
}

/// The points left under the cursor as the window first opens: the screen less the ≈ 100
/// points above the window's contents (`top`: their start) and what is already drawn.
fn room(ui: &Ui, top: f32) -> f32 {
    ui.ctx().content_rect().height() - 100.0 - (ui.cursor().top() - top)
}

/// Points under the map: its note and the window's margin.
const MAP_BELOW: f32 = 60.0;

fn load(job: &SweepJob, ix: usize, iy: usize) -> Action {
    Action::Load {
        scenario: job.cell_scenario(ix, iy),
        why: Why::Sweep,
    }
}

/// A key without its controller's prefix, for a button's text.
fn short(key: &str) -> &str {
    key.split_once('.').map_or(key, |(_, k)| k)
}

fn progress(ui: &mut Ui, j: &SweepJob, workers: usize) {
    let (done, total) = j.progress();
    let bar = egui::ProgressBar::new(done as f32 / total.max(1) as f32)
        .desired_width(180.0)
        .text(format!("{done} / {total} cells"));
    ui.add(bar);
    let state = match j.state {
        State::Running => format!("{workers} worker{}", if workers == 1 { "" } else { "s" }),
        State::Done => j.finished_ms.map_or("done".into(), |t| {
            format!("done in {:.1} s", (t - j.started_ms) / 1e3)
        }),
        State::Cancelled => "cancelled".into(),
        State::Failed => "failed".into(),
    };
    ui.weak(state);
}

fn axis_row(ui: &mut Ui, name: &str, a: &mut AxisForm) {
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new(name).strong());
        egui::ComboBox::from_id_salt(("sweep-key", name))
            .selected_text(a.key.as_str())
            .width(150.0)
            .show_ui(ui, |ui| {
                for p in numeric_keys() {
                    let r = ui
                        .selectable_label(a.key == p.key, p.key)
                        .on_hover_text(p.doc);
                    if r.clicked() && a.key != p.key {
                        a.key = p.key.into();
                        a.lo = fmt_sig(p.slider.0.max(if p.log { 1e-3 } else { f64::MIN }));
                        a.hi = fmt_sig(p.slider.1);
                        a.log = p.log && p.slider.0 > 0.0;
                    }
                }
            });
        ui.label("from");
        ui.add(egui::TextEdit::singleline(&mut a.lo).desired_width(56.0));
        ui.label("to");
        ui.add(egui::TextEdit::singleline(&mut a.hi).desired_width(56.0));
        ui.add(
            egui::DragValue::new(&mut a.n)
                .range(1..=MAX_N)
                .suffix(" values"),
        );
        ui.checkbox(&mut a.log, "log");
    });
}

fn metric_box(ui: &mut Ui, metric: &mut String) {
    egui::ComboBox::from_id_salt("sweep-metric")
        .selected_text(metric.as_str())
        .width(90.0)
        .show_ui(ui, |ui| {
            for m in Measure::ALL {
                for j in ["", "1", "2", "3"] {
                    let name = format!("{}{j}", m.name());
                    let who = if j.is_empty() {
                        "all joints".to_string()
                    } else {
                        format!("joint {j}")
                    };
                    let r = ui
                        .selectable_label(*metric == name, format!("{name} ({who})"))
                        .on_hover_text(m.doc());
                    if r.clicked() {
                        *metric = name;
                    }
                }
            }
        });
}
