//! The one implementation of the time-series figures (the paper's Figs. 2–6): one row per
//! selected joint ("joint k"), every row on the panel's time window (`FigureCx::window`, so
//! all figures pan and zoom together), the playback time as a vertical line, controllers in
//! their colours, reference runs faded beneath them, traces min/max-decimated to about two
//! points per pixel column (cached while only the cursor moves), a y range that follows the
//! visible data with robust limits (a spike is clipped and marked with its value, see
//! `limits.rs`), readable ticks (`ticks.rs`), a diverged run marked where it stopped, and a
//! click that moves the playback there; Fig. 3's log mode with a reference line of exponential
//! convergence (`slope.rs`) and its marks of the paper's times (`marks.rs`); Fig. 5's commanded
//! torque dashed where the actuator limited it. No egui_plot legend: the plots panel draws one
//! shared legend outside the plots.

use super::limits::{self, YLimits};
use super::marks;
use super::ticks;
use super::{Figure, FigureCx, FigureOut, RowOut, Shown};
use crate::colors;
use crate::controllers;
use crate::decimate::{min_max, visible_range};
use egui::{Sense, Ui};
use egui_plot::{Line, LineStyle, Plot, VLine};
use smclab_core::{ControllerId, Run};
use std::collections::HashMap;
use std::sync::Arc;

/// A quantity of a run: joint `j` at sample `k`.
pub type Series = fn(&Run, usize, usize) -> f64;

/// One quantity of a run against time, per joint.
pub struct TimeSeries {
    pub key: &'static str,
    pub title: &'static str,
    pub short: &'static str,
    pub unit: &'static str,
    /// The quantity of joint `j` at sample `k`.
    pub value: Series,
    /// A reference trace common to all controllers (θd on Fig. 2): legend name and value,
    /// drawn from the first run on screen.
    pub reference: Option<(&'static str, Series)>,
    /// Whether the plot controls' log-|e| option draws log10 |value| here.
    pub log_abs: bool,
    /// In log mode, the reference line of exponential convergence at SMC's rate c
    /// (`slope::exponential`; Fig. 3).
    pub log_slope: bool,
    /// The marks of each run's reaching and convergence times and eq. 15's bound (Fig. 3).
    pub theory_marks: bool,
    /// A second quantity of each run drawn thinner and dashed where it differs from `value`
    /// anywhere in the window (Fig. 5: the commanded torque beside the applied one).
    pub commanded: Option<Series>,
}

/// Floor of |y| on a log plot (|y| = 0 would be −∞).
const LOG_FLOOR: f64 = 1e-16;

/// Which trace of a figure's row: the desired trace, a current run or a reference run.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
enum Trace {
    Desired,
    Run(ControllerId),
    Reference(ControllerId),
    Commanded(ControllerId),
}

/// (figure key, joint, trace, log).
type TraceKey = (&'static str, usize, Trace, bool);

/// A decimated trace, shared between the cache and the frame drawing it.
type Points2 = Arc<Vec<[f64; 2]>>;

/// Decimated traces of the last frames, each valid for one (run, visible window, width):
/// during playback only the cursor moves, so the traces are not decimated again every frame.
#[derive(Default)]
pub struct TraceCache {
    map: HashMap<TraceKey, (TraceIdent, Points2)>,
    /// Decimations computed (not served from the cache) so far: tests check that playback
    /// does not recompute them.
    pub computed: u64,
    /// The theory checks behind the marks, per run version.
    checks: marks::ChecksCache,
}

#[derive(Clone, Copy, PartialEq)]
struct TraceIdent {
    run: usize,
    version: u64,
    x0: u64,
    x1: u64,
    columns: usize,
}

impl TraceCache {
    fn get(
        &mut self,
        key: TraceKey,
        ident: TraceIdent,
        compute: impl FnOnce(&mut Vec<[f64; 2]>),
    ) -> Points2 {
        if let Some((id, pts)) = self.map.get(&key) {
            if *id == ident {
                return pts.clone();
            }
        }
        let mut buf = Vec::new();
        compute(&mut buf);
        self.computed += 1;
        let pts = Arc::new(buf);
        self.map.insert(key, (ident, pts.clone()));
        pts
    }
}

/// A trace ready to draw.
struct Drawn {
    trace: Trace,
    pts: Points2,
}

/// Sum of |Δy| of a trace: the rougher a trace (chattering), the lower it is drawn, so that a
/// smooth trace on top of it does not hide it.
fn roughness(pts: &[[f64; 2]]) -> f64 {
    pts.windows(2).map(|w| (w[1][1] - w[0][1]).abs()).sum()
}

impl Figure for TimeSeries {
    fn key(&self) -> &'static str {
        self.key
    }
    fn title(&self) -> &'static str {
        self.title
    }
    fn short(&self) -> &'static str {
        self.short
    }

    fn show(&self, ui: &mut Ui, cx: &mut FigureCx<'_>) -> FigureOut {
        let mut out = FigureOut {
            rect: egui::Rect::NOTHING,
            rows: Vec::new(),
            seek: None,
            window: None,
            reset: false,
            activate: None,
        };
        let joints = cx.joints.to_vec();
        if cx.joints_across && joints.len() > 1 {
            super::across(ui, &joints, |ui, j| self.row(ui, cx, j, true, &mut out));
            return out;
        }
        for (i, &j) in joints.iter().enumerate() {
            if joints.len() > 1 {
                ui.label(
                    egui::RichText::new(format!("joint {}", j + 1))
                        .small()
                        .strong(),
                );
            }
            self.row(ui, cx, j, i + 1 == joints.len(), &mut out);
        }
        out
    }
}

impl TimeSeries {
    /// The y-axis label: quantity and unit.
    fn y_label(&self, log: bool) -> String {
        match (log, self.unit.is_empty()) {
            (true, _) => format!("log10 |{}| ({})", self.short, self.unit),
            (false, true) => self.short.to_string(),
            (false, false) => format!("{} ({})", self.short, self.unit),
        }
    }

    /// One joint's plot.
    fn row(&self, ui: &mut Ui, cx: &mut FigureCx<'_>, j: usize, last: bool, out: &mut FigureOut) {
        let log = self.log_abs && cx.log_e;
        let t_end = cx.runs.scenario.t_end;
        let [x0, x1] = cx.window;
        let active = !cx.touch || cx.active == Some((self.key, j));
        // Larger axis text in presentation mode (the layout sets the factor).
        let present = crate::present::Present::of(ui.ctx());
        let text = ticks::AxisText::new(ui, present.text);
        // The time axis under the last row; with `shared_time_axis` only the bottom figure
        // has one (the rows above draw no x labels, their plots get the height instead).
        let time_axis = last && cx.time_axis;
        let x_labels = time_axis || !cx.shared_time_axis;
        let height = if cx.shared_time_axis && time_axis {
            cx.height + ticks::x_thickness(true, text.scale)
        } else {
            cx.height
        };
        let plot = Plot::new(("fig", self.key, j))
            .height(height)
            .link_cursor(cx.link, [true, false])
            .show_axes([x_labels, true])
            .custom_x_axes(vec![ticks::x_axis(
                if time_axis { "t (s)" } else { "" },
                &text,
            )])
            .custom_y_axes(vec![ticks::y_axis(self.y_label(log), log, &text)])
            .x_grid_spacer(ticks::scaled_spacer(ticks::X_PX, &text))
            .y_grid_spacer(ticks::scaled_spacer(ticks::Y_PX, &text))
            // Pan and zoom act on time only; y follows the data. With touch, one finger pans
            // only a plot tapped to activate it (else the page scrolls), two fingers zoom.
            .sense(if active {
                Sense::click_and_drag()
            } else {
                Sense::click()
            })
            .allow_drag([active, false])
            .allow_zoom([true, false])
            .allow_scroll([!cx.touch, false])
            .allow_axis_zoom_drag([!cx.touch, false])
            .allow_double_click_reset(false)
            .allow_boxed_zoom(false);
        let dark = cx.dark;
        let t_play = cx.t_play;
        let (shown, reference) = (cx.shown, cx.reference);
        let theory_marks: Vec<marks::Mark> = match self.theory_marks {
            true => (cx.shown.iter())
                .flat_map(|s| marks::of_checks(&cx.cache.checks.get(cx.runs, s), j))
                .collect(),
            false => Vec::new(),
        };
        let commanded = self.commanded;
        let cache = &mut *cx.cache;
        let value = self.value;
        let desired = self.reference;
        let key = self.key;
        // Thicker traces in presentation mode, and larger clipped-value labels.
        let lw = present.line;
        let slope_line = (log && self.log_slope)
            .then(|| {
                let c = cx.runs.scenario.smc.c[j];
                super::slope::exponential(cx.shown, j, c, x1, LOG_FLOOR.log10())
            })
            .flatten();
        let slope_color = ui.visuals().text_color().gamma_multiply(0.8);
        let mark_size = egui::TextStyle::Small.resolve(ui.style()).size * present.text;
        let resp = plot.show(ui, |pu| {
            let columns = pu.response().rect.width().max(50.0) as usize;
            let mut get = |trace: Trace, (_, r, v): &Shown| {
                let ident = TraceIdent {
                    run: Arc::as_ptr(r) as usize,
                    version: *v,
                    x0: x0.to_bits(),
                    x1: x1.to_bits(),
                    columns,
                };
                let pts = cache.get((key, j, trace, log), ident, |buf| {
                    let range = visible_range(r.len(), r.dt, x0, x1);
                    let f: Series = match (trace, desired, commanded) {
                        (Trace::Desired, Some((_, d)), _) => d,
                        (Trace::Commanded(_), _, Some(c)) => {
                            // Nothing unless the limit acted somewhere in the window.
                            if !range.clone().any(|k| c(r, k, j) != value(r, k, j)) {
                                return;
                            }
                            c
                        }
                        _ => value,
                    };
                    if log && trace != Trace::Desired {
                        let y = |k| f(r, k, j).abs().max(LOG_FLOOR).log10();
                        min_max(&r.t, y, range, columns, buf);
                    } else {
                        min_max(&r.t, |k| f(r, k, j), range, columns, buf);
                    }
                });
                Drawn { trace, pts }
            };
            let faded: Vec<Drawn> = reference
                .iter()
                .map(|s| get(Trace::Reference(s.0), s))
                .collect();
            let desired_trace = match (desired, shown.first()) {
                (Some(_), Some(s)) if !log => Some(get(Trace::Desired, s)),
                _ => None,
            };
            let mut runs: Vec<Drawn> = shown.iter().map(|s| get(Trace::Run(s.0), s)).collect();
            let cmd: Vec<Drawn> = match commanded {
                Some(_) => (shown.iter().map(|s| get(Trace::Commanded(s.0), s)))
                    .filter(|d| !d.pts.is_empty())
                    .collect(),
                None => Vec::new(),
            };
            // Roughest first (beneath), and wider the lower it lies: a trace under another
            // still shows on both sides of it.
            runs.sort_by(|a, b| roughness(&b.pts).total_cmp(&roughness(&a.pts)));

            let mut ys: Vec<f64> = faded
                .iter()
                .chain(desired_trace.iter())
                .chain(runs.iter())
                .flat_map(|d| d.pts.iter().map(|p| p[1]))
                .collect();
            let lim = limits::robust(&mut ys).unwrap_or(YLimits {
                lo: -1.0,
                hi: 1.0,
                above: None,
                below: None,
            });
            pu.set_plot_bounds_x(x0..=x1);
            pu.set_plot_bounds_y(lim.lo..=lim.hi);

            for d in &faded {
                if let Trace::Reference(c) = d.trace {
                    pu.line(
                        Line::new(format!("{} (reference)", c.label()), d.pts.to_vec())
                            .color(controllers::color(c).gamma_multiply(0.35))
                            .width(1.0 * lw),
                    );
                }
            }
            if let (Some(d), Some((name, _))) = (&desired_trace, desired) {
                pu.line(
                    Line::new(name, d.pts.to_vec())
                        .color(colors::desired(dark))
                        .width(1.5 * lw)
                        .style(LineStyle::Dashed { length: 6.0 }),
                );
            }
            // The commanded torque beneath the applied one and fainter (a chattering command
            // would hide the applied trace), outside the y-limits: the scale is the applied
            // torque's, a command beyond it leaves the plot.
            for d in &cmd {
                if let Trace::Commanded(c) = d.trace {
                    pu.line(
                        Line::new(format!("{} commanded", c.label()), d.pts.to_vec())
                            .color(controllers::color(c).gamma_multiply(0.6))
                            .width(1.0 * lw)
                            .style(LineStyle::Dashed { length: 5.0 }),
                    );
                }
            }
            let n = runs.len();
            for (layer, d) in runs.iter().enumerate() {
                if let Trace::Run(c) = d.trace {
                    pu.line(
                        Line::new(c.label(), d.pts.to_vec())
                            .color(controllers::color(c))
                            .width((1.4 + 1.0 * (n - 1 - layer) as f32) * lw),
                    );
                }
            }
            let traces = runs.iter().filter_map(|d| match d.trace {
                Trace::Run(c) => Some((c, &d.pts[..])),
                _ => None,
            });
            marks::clipped(pu, traces, &lim, dark, (self.unit, log), mark_size);
            marks::diverged(pu, shown, lim.hi, dark);
            let mut curves = std::collections::BTreeMap::new();
            if let Some(line) = slope_line {
                super::slope::draw(pu, line, slope_color, 1.6 * lw, &mut curves);
            }
            let frame = marks::Frame {
                x: [x0, x1],
                y: [lim.lo, lim.hi],
                size: pu.response().rect.size(),
                text: mark_size,
                line: lw,
            };
            marks::draw(pu, &theory_marks, &frame, &mut curves);
            if !cmd.is_empty() {
                marks::commanded_note(pu, &frame, slope_color);
            }
            pu.vline(
                VLine::new("", t_play)
                    .color(colors::error(dark))
                    .width(1.5 * lw),
            );
            let names = faded
                .iter()
                .chain(cmd.iter())
                .chain(runs.iter())
                .filter_map(|d| match d.trace {
                    Trace::Run(c) => Some(c.as_str().to_string()),
                    Trace::Reference(c) => Some(format!("reference:{}", c.as_str())),
                    Trace::Commanded(c) => Some(format!("commanded:{}", c.as_str())),
                    Trace::Desired => None,
                })
                .collect::<Vec<_>>();
            (
                names,
                [lim.above, lim.below].into_iter().flatten().collect(),
                curves,
            )
        });
        let (traces, clipped, curves) = resp.inner;
        let r = resp.response.rect;
        let b = resp.transform.bounds();
        let (bx0, bx1) = (b.min()[0], b.max()[0]);
        let tol = 1e-9 * (x1 - x0).abs().max(1e-12);
        if (bx0 - x0).abs() > tol || (bx1 - x1).abs() > tol {
            out.window = Some([bx0, bx1]);
        }
        if resp.response.double_clicked() {
            out.reset = true;
        } else if resp.response.clicked() {
            if active {
                out.seek = resp
                    .response
                    .interact_pointer_pos()
                    .map(|p| resp.transform.value_from_position(p).x.clamp(0.0, t_end));
            } else {
                out.activate = Some(j);
            }
        }
        if cx.touch && active {
            ui.painter().rect_stroke(
                r,
                2.0,
                egui::Stroke::new(2.0, ui.visuals().selection.stroke.color),
                egui::StrokeKind::Outside,
            );
        }
        out.rect = out.rect.union(r);
        out.rows.push(RowOut {
            joint: j,
            rect: r,
            bounds: [bx0, bx1, b.min()[1], b.max()[1]],
            traces,
            clipped,
            curves,
        });
    }
}
