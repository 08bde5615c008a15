//! The plots panel: which figures and joints are shown, the shared legend (`legend.rs`), then
//! the figures stacked, or one of them filling the panel (`focus`: click its title or press
//! 1–7, Esc returns). The paper's five figures are on at start ([`FigureId::PAPER`]); the
//! toggles list every figure ([`FigureId::ALL`]: the phase portrait, FTSMC's (s, v) plane). Every figure shows the same time window (`zoom`, None = the whole run):
//! panning or zooming one moves them all, a double-click (double-tap) resets it. Returns a time
//! the user clicked on.

mod input;

use crate::action::Action;
use crate::figures::{self, FigureCx, FigureId, PlaneCache, Shown, TraceCache};
use crate::present::Present;
use crate::runs::Runs;
use crate::ui::{legend, stack};
use crate::widgets::Widgets;
use egui::{Id, Ui};
use serde::Serialize;
use smclab_core::ControllerId;
use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};

/// What the plots show.
#[derive(Clone, Debug)]
pub struct PlotsPanel {
    /// The figures shown, in [`FigureId::ALL`] order.
    pub figures: Vec<FigureId>,
    pub joints: [bool; 3],
    /// Fig. 3 as log10 |e|.
    pub log_e: bool,
    /// The one figure filling the panel, if any.
    pub focus: Option<FigureId>,
    /// The visible time window [t0, t1] (s) of every figure; None = the whole run. Read back
    /// from the plots each frame after the user panned or zoomed; set it to move them.
    pub zoom: Option<[f64; 2]>,
    /// Controllers hidden in every figure (the legend's checkboxes).
    pub hidden: Vec<ControllerId>,
    /// The plots as drawn in the last frame, by `<figure>:<joint>` (1-based joint).
    pub drawn: BTreeMap<String, DrawnPlot>,
    /// The pointer input comes from a touch screen (until the mouse moves a second after the
    /// last touch; at start too, so that a phone's first swipe scrolls).
    touch: bool,
    /// Input time of the last touch event (s).
    last_touch: f64,
    /// The phone layout draws the plots: touch rules whatever the last input was, so that the
    /// plots never claim a one-finger drag the page should scroll by (set by the layout each
    /// frame, before `ui`).
    pub phone: bool,
    /// The plot activated for one-finger touch gestures, and its rectangle.
    active: Option<(&'static str, usize, egui::Rect)>,
}

impl Default for PlotsPanel {
    fn default() -> Self {
        PlotsPanel {
            figures: FigureId::PAPER.to_vec(),
            joints: [true, false, false],
            log_e: false,
            focus: None,
            zoom: None,
            hidden: Vec::new(),
            drawn: BTreeMap::new(),
            touch: true,
            last_touch: f64::NEG_INFINITY,
            phone: false,
            active: None,
        }
    }
}

/// One plot as drawn (in the hook).
#[derive(Clone, Debug, Default, Serialize)]
pub struct DrawnPlot {
    /// [t0, t1, y0, y1] in plot units.
    pub bounds: [f64; 4],
    /// What it drew, bottom to top: controller ids, `reference:<id>` for faded runs.
    pub traces: Vec<String>,
    /// Values beyond the y range, marked at its edge (a clipped spike).
    pub clipped: Vec<f64>,
    /// A few points of each other curve drawn (a plane figure's `manifold:<controller>` and
    /// `dot:<controller>`; see `figures::RowOut::curves`).
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub curves: BTreeMap<String, Vec<[f64; 2]>>,
}

/// What the test hook shows of the plots (`window.__smclab.plots`).
#[derive(Clone, Debug, Default, Serialize)]
pub struct PlotsHook {
    pub figures: Vec<String>,
    /// Selected joints, 1-based.
    pub joints: Vec<usize>,
    pub focus: Option<String>,
    pub zoom: Option<[f64; 2]>,
    pub hidden: Vec<String>,
    pub touch: bool,
    /// The plot active for touch gestures (`<figure>:<joint>`).
    pub active: Option<String>,
    /// Each plot as drawn, by `<figure>:<joint>`.
    pub drawn: BTreeMap<String, DrawnPlot>,
}

/// The time window of `zoom` inside [0, t_end] (its width kept when it can be); the whole run
/// when there is none or it covers the run.
pub fn window(zoom: Option<[f64; 2]>, t_end: f64) -> [f64; 2] {
    let whole = [0.0, t_end];
    let Some([a, b]) = zoom else { return whole };
    if !(a.is_finite() && b.is_finite() && b > a) || b - a >= t_end {
        return whole;
    }
    let w = b - a;
    let a = a.clamp(0.0, t_end - w);
    [a, a + w]
}

impl PlotsPanel {
    fn controls(&mut self, ui: &mut Ui, widgets: &mut Widgets) {
        ui.horizontal_wrapped(|ui| {
            ui.label("Plots:");
            for id in FigureId::ALL {
                let f = id.figure();
                let mut on = self.figures.contains(&id);
                let tip = match f.about() {
                    Some(a) => format!("{}\n{a}", f.title()),
                    None => f.title().to_string(),
                };
                let r = ui.toggle_value(&mut on, f.short()).on_hover_text(tip);
                widgets.add(ui, &format!("figure:{}", f.key()), r.rect);
                if r.changed() {
                    self.figures.retain(|x| *x != id);
                    if on {
                        self.figures.push(id);
                        self.figures.sort();
                    } else if self.focus == Some(id) {
                        self.focus = None;
                    }
                }
            }
            ui.separator();
            ui.label("Joints:");
            for j in 0..3 {
                let mut on = self.joints[j];
                let r = ui.toggle_value(&mut on, format!("{}", j + 1));
                widgets.add(ui, &format!("joint:{}", j + 1), r.rect);
                if r.changed() && (on || self.joints.iter().filter(|x| **x).count() > 1) {
                    self.joints[j] = on;
                }
            }
            ui.separator();
            ui.checkbox(&mut self.log_e, "log |e|")
                .on_hover_text("Fig. 3 on a log scale, so that 1e-7 rad is visible");
        });
    }

    /// The hook's view of the plots.
    pub fn hook(&self) -> PlotsHook {
        PlotsHook {
            figures: self
                .figures
                .iter()
                .map(|f| f.figure().key().into())
                .collect(),
            joints: (0..3).filter(|&j| self.joints[j]).map(|j| j + 1).collect(),
            focus: self.focus.map(|f| f.figure().key().into()),
            zoom: self.zoom,
            hidden: self.hidden.iter().map(|c| c.as_str().into()).collect(),
            touch: self.touch,
            active: self.active.map(|(k, j, _)| format!("{k}:{}", j + 1)),
            drawn: self.drawn.clone(),
        }
    }

    /// Controls, legend and figures in `total_height` points; `reference`: pinned runs drawn
    /// faded.
    pub fn ui(
        &mut self,
        ui: &mut Ui,
        runs: &Runs,
        reference: &[Shown],
        t_play: f64,
        total_height: f32,
        widgets: &mut Widgets,
    ) -> Vec<Action> {
        self.keys(ui);
        self.touch_input(ui);
        let top = ui.cursor().top();
        self.controls(ui, widgets);
        let visible = |s: &Shown| !self.hidden.contains(&s.0);
        let shown: Vec<Shown> = figures::shown(runs).into_iter().filter(visible).collect();
        let reference: Vec<Shown> = reference.iter().filter(|s| visible(s)).cloned().collect();
        let drawn: Vec<FigureId> = match self.focus {
            Some(f) => vec![f],
            None => self.figures.clone(),
        };
        legend::ui(
            ui,
            &legend::Entries {
                controllers: &runs.scenario.controllers,
                desired: drawn.contains(&FigureId::Theta),
                reference: !reference.is_empty(),
                planes: (
                    drawn.iter().any(|f| !f.figure().time_x()),
                    drawn.contains(&FigureId::Phase),
                ),
                slope: (self.log_e && drawn.contains(&FigureId::E))
                    .then(|| figures::slope::legend(&runs.scenario.smc.c, &self.joints)),
                touch_active: self.active.is_some(),
            },
            &mut self.hidden,
            widgets,
        );
        let joints: Vec<usize> = (0..3).filter(|&j| self.joints[j]).collect();
        // Presentation mode: the figures fill the height left under the controls and legend,
        // sharing one time axis at the bottom of each column, with the joints side by side or
        // in two columns where one column would leave the plots too flat to read (`stack.rs`).
        let shared_time_axis = Present::of(ui.ctx()).on;
        let (columns, height, joints_across) = if shared_time_axis {
            let left = total_height - (ui.cursor().top() - top);
            let a = stack::arrange(ui, left, &drawn, joints.len());
            (a.columns, a.height, a.joints_across)
        } else {
            let rows = (drawn.len().max(1) * joints.len()) as f32;
            let row_label = if joints.len() > 1 { 18.0 } else { 0.0 };
            let titles = drawn.len().max(1) as f32 * 26.0;
            let min = if joints.len() > 1 { 100.0 } else { 120.0 };
            (
                1,
                ((total_height - 64.0 - titles) / rows - row_label).max(min),
                false,
            )
        };
        let t_end = runs.scenario.t_end;
        let common = stack::Common {
            runs,
            shown: &shown,
            reference: &reference,
            joints: &joints,
            t_play,
            height,
            shared_time_axis,
            joints_across,
            window: window(self.zoom, t_end),
            touch: self.touch,
            active: self.active.map(|(k, j, _)| (k, j)),
            log_e: self.log_e,
            dark: ui.visuals().dark_mode,
        };
        let mut actions = Vec::new();
        self.drawn.clear();
        let phone = self.phone;
        let mut body = |ui: &mut Ui| {
            let cache: Arc<Mutex<TraceCache>> = ui.ctx().memory_mut(|m| {
                m.data
                    .get_temp_mut_or_default::<Arc<Mutex<TraceCache>>>(Id::unique(
                        "smclab-trace-cache",
                    ))
                    .clone()
            });
            let planes: Arc<Mutex<PlaneCache>> = ui.ctx().memory_mut(|m| {
                m.data
                    .get_temp_mut_or_default::<Arc<Mutex<PlaneCache>>>(Id::unique(
                        "smclab-plane-cache",
                    ))
                    .clone()
            });
            let (Ok(mut cache), Ok(mut planes)) = (cache.lock(), planes.lock()) else {
                return;
            };
            if joints_across {
                // One header for the joints' columns, which every figure's row keeps.
                ui.columns(joints.len(), |cols| {
                    for (ui, &j) in cols.iter_mut().zip(&joints) {
                        ui.label(egui::RichText::new(format!("joint {}", j + 1)).strong());
                    }
                });
            }
            // The figures top to bottom, the first column first.
            let split = drawn.len().div_ceil(columns);
            let parts: Vec<&[FigureId]> = drawn.chunks(split.max(1)).collect();
            let mut column = |ui: &mut Ui, part: &[FigureId]| {
                // The column's time axis goes under its last time series (a phase portrait
                // below it draws its own x axis).
                let axis_at = part.iter().rposition(|f| f.figure().time_x());
                for (k, id) in part.iter().enumerate() {
                    let last = k + 1 == part.len();
                    let time_axis = !shared_time_axis || axis_at == Some(k);
                    let mut cx = common.cx(time_axis, &mut cache, &mut planes);
                    self.figure(ui, *id, &mut cx, widgets, &mut actions);
                    if !last {
                        ui.add_space(4.0);
                    }
                }
            };
            if parts.len() > 1 {
                ui.columns(parts.len(), |cols| {
                    for (ui, part) in cols.iter_mut().zip(&parts) {
                        column(ui, part);
                    }
                });
            } else {
                column(ui, &drawn);
            }
            if shown.is_empty() {
                ui.weak(if runs.scenario.controllers.is_empty() {
                    "No controller to show."
                } else if figures::shown(runs).is_empty() {
                    "Computing the first runs…"
                } else {
                    "Every controller is hidden: tick one in the legend above."
                });
            }
        };
        // On a phone the page scrolls, not the figures inside it: a scroll area of their own
        // would take (and rubber-band) the swipes that start on a figure.
        if phone {
            body(ui);
        } else {
            egui::ScrollArea::vertical().id_salt("plots").show(ui, body);
        }
        actions
    }

    /// One figure: its title (click to focus) and its rows; records their rectangles and
    /// takes what the user did in them (seek, pan/zoom, reset, touch activation).
    fn figure(
        &mut self,
        ui: &mut Ui,
        id: FigureId,
        cx: &mut FigureCx<'_>,
        widgets: &mut Widgets,
        actions: &mut Vec<Action>,
    ) {
        let f = id.figure();
        let t_end = cx.runs.scenario.t_end;
        // A pan or zoom in a figure above moves this one in the same frame.
        cx.window = window(self.zoom, t_end);
        let key_no = FigureId::ALL.iter().position(|x| *x == id).unwrap_or(0) + 1;
        let box_top = ui.cursor().top();
        ui.horizontal(|ui| {
            let title = egui::RichText::new(f.title()).strong();
            if self.focus.is_some() {
                let back = ui
                    .button("All figures")
                    .on_hover_text("Show every figure again (Esc)");
                widgets.add(ui, "focus_back", back.rect);
                ui.label(title);
                if back.clicked() {
                    self.focus = None;
                }
            } else {
                let about = f.about().map(|a| format!("{a}\n")).unwrap_or_default();
                let t = ui.add(egui::Button::new(title).frame(false)).on_hover_text(format!(
                    "{about}Fill the plot area with this figure (key {key_no} with the pointer over the plots; Esc returns)"
                ));
                widgets.add(ui, &format!("title:{}", f.key()), t.rect);
                if t.clicked() {
                    self.focus = Some(id);
                }
            }
        });
        let out = f.show(ui, cx);
        widgets.add(ui, &format!("plot:{}", f.key()), out.rect);
        // The whole figure: title, rows and their axes.
        let whole =
            egui::Rect::from_x_y_ranges(ui.max_rect().x_range(), box_top..=ui.min_rect().bottom());
        widgets.add(ui, &format!("plot_box:{}", f.key()), whole);
        for r in &out.rows {
            widgets.add(ui, &format!("plot:{}:{}", f.key(), r.joint + 1), r.rect);
            self.drawn.insert(
                format!("{}:{}", f.key(), r.joint + 1),
                DrawnPlot {
                    bounds: r.bounds,
                    traces: r.traces.clone(),
                    clipped: r.clipped.clone(),
                    curves: r.curves.clone(),
                },
            );
        }
        if let Some(t) = out.seek {
            actions.push(Action::Seek(t));
        }
        if let Some(w) = out.window {
            let w = window(Some(w), t_end);
            self.zoom = (w != [0.0, t_end]).then_some(w);
        }
        if out.reset {
            self.zoom = None;
        }
        let tapped = out
            .activate
            .and_then(|j| out.rows.iter().find(|r| r.joint == j));
        if let Some(r) = tapped {
            self.active = Some((f.key(), r.joint, r.rect));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::window;

    #[test]
    fn the_window_stays_inside_the_run() {
        assert_eq!(window(None, 30.0), [0.0, 30.0]);
        assert_eq!(window(Some([2.0, 4.0]), 30.0), [2.0, 4.0]);
        assert_eq!(window(Some([-1.0, 1.0]), 30.0), [0.0, 2.0]);
        assert_eq!(window(Some([29.0, 32.0]), 30.0), [27.0, 30.0]);
        assert_eq!(window(Some([-5.0, 40.0]), 30.0), [0.0, 30.0]);
        assert_eq!(window(Some([f64::NAN, 1.0]), 30.0), [0.0, 30.0]);
        assert_eq!(window(Some([3.0, 3.0]), 30.0), [0.0, 30.0]);
    }
}
