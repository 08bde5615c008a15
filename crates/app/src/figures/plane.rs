//! The one implementation of the figures that plot two of a run's quantities against each other
//! (the phase portrait (e, ė), FTSMC's (s, v) plane): one plot per selected joint, the samples
//! of the panel's time window (`FigureCx::window`: zoom the time series to the first second
//! and these show its reaching phase), each run's trajectory in its controller's colour — the
//! reaching phase pale, the sliding phase full, by `theory::phase(s, DEFAULT_SLIDING_TOL)` of
//! the sample's own s (sliding iff |s_j| ≤ 0.02) —, reference runs faded beneath, an optional
//! curve per controller from the running scenario's gains (the manifold s = 0), the playback
//! time as a dot per controller, robust limits on both axes (`limits.rs`), readable ticks
//! (`ticks.rs`). Trajectories are decimated in screen units (`polyline.rs`, 1 px) and cached
//! per (run version, joint, time window, bounds, plot size), so playback only moves the dots.
//! Nothing here pans or zooms (the time window comes from the time series), so on a phone a
//! finger over these plots scrolls the page.

use super::limits::{self, YLimits};
use super::{ticks, Figure, FigureCx, FigureOut, RowOut, Shown};
use crate::controllers;
use crate::decimate::visible_range;
use crate::polyline;
use egui::{Color32, Sense, Ui};
use egui_plot::{Line, LineStyle, Plot, Points};
use smclab_core::registry::AnyController;
use smclab_core::theory::{phase, Phase, DEFAULT_SLIDING_TOL};
use smclab_core::{ControllerId, Run};
use std::collections::{BTreeMap, HashMap};
use std::sync::Arc;

/// Two quantities of a run at sample `k`, joint `j`: (x, y).
pub type Pair = fn(&Run, usize, usize) -> [f64; 2];

/// A curve of a controller's law at joint `j` over x ∈ [lo, hi] (the manifold s = 0 as ė(e)).
pub type Curve = fn(&AnyController, usize, f64, f64) -> Vec<[f64; 2]>;

/// One plane figure.
pub struct Plane {
    pub key: &'static str,
    pub title: &'static str,
    pub short: &'static str,
    /// What it shows and the phase criterion (the title's and the toggle's tooltip).
    pub about: &'static str,
    pub x_label: &'static str,
    pub y_label: &'static str,
    pub value: Pair,
    /// Only this controller's runs (FTSMC's (s, v)), and what the plot is of it; in place of
    /// the plot, when its run is not on screen, a message says why (`absent`).
    pub only: Option<(ControllerId, &'static str)>,
    /// A curve per controller on screen from the running scenario's gains, with its name in
    /// the hook (`<name>:<controller>`), drawn dashed.
    pub curve: Option<(&'static str, Curve)>,
}

/// Pixels a decimated trajectory may stray from the logged one.
const TOLERANCE_PX: f64 = 1.0;

/// Points a curve's hook entry keeps (every n-th, and the last).
const HOOK_EVERY: usize = 32;

/// Which run of a row: current or reference.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
enum Trace {
    Run(ControllerId),
    Reference(ControllerId),
}

/// What a decimation depends on besides its run.
#[derive(Clone, Copy, PartialEq)]
struct Ident {
    run: usize,
    version: u64,
    window: [u64; 2],
    bounds: [u64; 4],
    size: [u32; 2],
}

/// The runs and window the limits of a row came from.
#[derive(Clone, PartialEq)]
struct LimitsIdent {
    runs: Vec<(usize, u64)>,
    window: [u64; 2],
}

/// A row's limits: [x0, x1, y0, y1] and the values clipped.
#[derive(Clone)]
struct RowLimits {
    bounds: [f64; 4],
    clipped: Vec<f64>,
}

/// A decimated trajectory: the samples kept, valid for its [`Ident`].
type Kept = (Ident, Arc<Vec<usize>>);

/// Decimated trajectories (kept sample indices) and row limits of earlier frames.
#[derive(Default)]
pub struct PlaneCache {
    traces: HashMap<(&'static str, usize, Trace), Kept>,
    limits: HashMap<(&'static str, usize), (LimitsIdent, RowLimits)>,
    /// Decimations computed (not served from the cache) so far: tests check that playback
    /// does not recompute them.
    pub computed: u64,
}

fn bits<const N: usize>(v: [f64; N]) -> [u64; N] {
    v.map(f64::to_bits)
}

impl Figure for Plane {
    fn key(&self) -> &'static str {
        self.key
    }
    fn title(&self) -> &'static str {
        self.title
    }
    fn short(&self) -> &'static str {
        self.short
    }
    fn about(&self) -> Option<&'static str> {
        Some(self.about)
    }
    fn time_x(&self) -> bool {
        false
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
        let keep = |s: &&Shown| self.only.is_none_or(|(c, _)| s.0 == c);
        let shown: Vec<Shown> = cx.shown.iter().filter(keep).cloned().collect();
        let reference: Vec<Shown> = cx.reference.iter().filter(keep).cloned().collect();
        if let (Some((c, what)), true) = (self.only, shown.is_empty()) {
            // A message in place of the plot, not an empty plot.
            let size = egui::vec2(ui.available_width(), cx.height.min(90.0));
            let text = absent(c, what, cx.runs);
            let r = ui.add_sized(
                size,
                egui::Label::new(egui::RichText::new(text).italics()).wrap(),
            );
            out.rect = r.rect;
            return out;
        }
        let joints = cx.joints.to_vec();
        if cx.joints_across && joints.len() > 1 {
            // Side by side under the panel's "joint k" header (presentation mode).
            super::across(ui, &joints, |ui, j| {
                self.row(ui, cx, (&shown, &reference), j, &mut out)
            });
            return out;
        }
        for &j in &joints {
            if joints.len() > 1 {
                ui.label(
                    egui::RichText::new(format!("joint {}", j + 1))
                        .small()
                        .strong(),
                );
            }
            self.row(ui, cx, (&shown, &reference), j, &mut out);
        }
        out
    }
}

impl Plane {
    /// The row's limits: robust on x and on y over the window's samples of every run drawn.
    fn limits(&self, runs: &[&Shown], window: [f64; 2], j: usize) -> RowLimits {
        let (mut xs, mut ys) = (Vec::new(), Vec::new());
        for (_, r, _) in runs {
            for k in visible_range(r.len(), r.dt, window[0], window[1]) {
                let [x, y] = (self.value)(r, k, j);
                xs.push(x);
                ys.push(y);
            }
        }
        let unit = YLimits {
            lo: -1.0,
            hi: 1.0,
            above: None,
            below: None,
        };
        let lx = limits::robust(&mut xs).unwrap_or(unit);
        let ly = limits::robust(&mut ys).unwrap_or(unit);
        RowLimits {
            bounds: [lx.lo, lx.hi, ly.lo, ly.hi],
            clipped: [lx.above, lx.below, ly.above, ly.below]
                .into_iter()
                .flatten()
                .collect(),
        }
    }

    fn row(
        &self,
        ui: &mut Ui,
        cx: &mut FigureCx<'_>,
        (shown, reference): (&[Shown], &[Shown]),
        j: usize,
        out: &mut FigureOut,
    ) {
        let present = crate::present::Present::of(ui.ctx());
        let text = ticks::AxisText::new(ui, present.text);
        // Every row has its own x axis (it is not time): in presentation mode the rows of the
        // time series give theirs to the shared time axis, so this one is taller by it.
        let height = if cx.shared_time_axis {
            cx.height + ticks::x_thickness(true, text.scale)
        } else {
            cx.height
        };
        let window = cx.window;
        let all: Vec<&Shown> = reference.iter().chain(shown.iter()).collect();
        let lim_ident = LimitsIdent {
            runs: all
                .iter()
                .map(|(_, r, v)| (Arc::as_ptr(r) as usize, *v))
                .collect(),
            window: bits(window),
        };
        let planes = &mut *cx.planes;
        let lim = match planes.limits.get(&(self.key, j)) {
            Some((id, lim)) if *id == lim_ident => lim.clone(),
            _ => {
                let lim = self.limits(&all, window, j);
                planes
                    .limits
                    .insert((self.key, j), (lim_ident, lim.clone()));
                lim
            }
        };
        let [x0, x1, y0, y1] = lim.bounds;
        let laws: Vec<(ControllerId, AnyController)> = match self.curve {
            Some(_) => shown
                .iter()
                .map(|s| (s.0, cx.runs.scenario.gains(s.0).law()))
                .collect(),
            None => Vec::new(),
        };
        let plot = Plot::new(("plane", self.key, j))
            .height(height)
            .show_axes([true, true])
            .custom_x_axes(vec![ticks::x_axis(self.x_label, &text)])
            .custom_y_axes(vec![ticks::y_axis(self.y_label.into(), false, &text)])
            .x_grid_spacer(ticks::scaled_spacer(ticks::X_PX, &text))
            .y_grid_spacer(ticks::scaled_spacer(ticks::Y_PX, &text))
            .sense(Sense::hover())
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .allow_axis_zoom_drag(false)
            .allow_double_click_reset(false)
            .allow_boxed_zoom(false);
        let (value, key, t_play, lw) = (self.value, self.key, cx.t_play, present.line);
        let dark = cx.dark;
        let bg = if dark {
            Color32::from_gray(27)
        } else {
            Color32::WHITE
        };
        let resp = plot.show(ui, |pu| {
            pu.set_plot_bounds_x(x0..=x1);
            pu.set_plot_bounds_y(y0..=y1);
            let rect = pu.response().rect;
            let scale = [
                rect.width() as f64 / (x1 - x0),
                rect.height() as f64 / (y1 - y0),
            ];
            let max_points = (4.0 * (rect.width() + rect.height())).max(200.0) as usize;
            let ident = |(_, r, v): &Shown| Ident {
                run: Arc::as_ptr(r) as usize,
                version: *v,
                window: bits(window),
                bounds: bits(lim.bounds),
                size: [rect.width().round() as u32, rect.height().round() as u32],
            };
            let mut kept = |trace: Trace, s: &Shown| -> Arc<Vec<usize>> {
                let id = ident(s);
                if let Some((i, idx)) = planes.traces.get(&(key, j, trace)) {
                    if *i == id {
                        return idx.clone();
                    }
                }
                let r = &s.1;
                let range = visible_range(r.len(), r.dt, window[0], window[1]);
                let mut idx = Vec::new();
                polyline::simplify(
                    |k| value(r, range.start + k, j),
                    range.len(),
                    scale,
                    TOLERANCE_PX,
                    max_points,
                    &mut idx,
                );
                idx.iter_mut().for_each(|k| *k += range.start);
                planes.computed += 1;
                let idx = Arc::new(idx);
                planes.traces.insert((key, j, trace), (id, idx.clone()));
                idx
            };
            let mut names = Vec::new();
            let mut curves: BTreeMap<String, Vec<[f64; 2]>> = BTreeMap::new();
            for s in reference {
                let idx = kept(Trace::Reference(s.0), s);
                let pts: Vec<[f64; 2]> = idx.iter().map(|&k| value(&s.1, k, j)).collect();
                pu.line(
                    Line::new(format!("{} (reference)", s.0.label()), pts)
                        .color(controllers::color(s.0).gamma_multiply(0.35))
                        .width(1.0 * lw),
                );
                names.push(format!("reference:{}", s.0.as_str()));
            }
            if let Some((name, curve)) = self.curve {
                for (c, law) in &laws {
                    let pts: Vec<[f64; 2]> = curve(law, j, x0, x1)
                        .into_iter()
                        .filter(|p| p[0].is_finite() && p[1].is_finite())
                        .collect();
                    let mut hook: Vec<[f64; 2]> = pts.iter().step_by(HOOK_EVERY).copied().collect();
                    hook.extend(pts.last().filter(|_| pts.len() % HOOK_EVERY != 1));
                    curves.insert(format!("{name}:{}", c.as_str()), hook);
                    pu.line(
                        Line::new(format!("{} {name}", c.label()), pts)
                            .color(controllers::color(*c))
                            .width(1.2 * lw)
                            .style(LineStyle::Dashed { length: 7.0 }),
                    );
                }
            }
            for s in shown {
                let (c, r) = (s.0, &s.1);
                let idx = kept(Trace::Run(c), s);
                for (ph, pts) in by_phase(&idx, |k| value(r, k, j), |k| r.s[k][j]) {
                    let (color, width) = match ph {
                        Phase::Sliding => (controllers::color(c), 2.0),
                        Phase::Reaching => (controllers::color(c).gamma_multiply(0.45), 1.4),
                    };
                    pu.line(Line::new(c.label(), pts).color(color).width(width * lw));
                }
                names.push(c.as_str().to_string());
            }
            // The playback time: a dot per controller (on a ring of the background colour, so
            // it stands out on its own trajectory), while it lies in the window.
            if (window[0]..=window[1]).contains(&t_play) {
                for (c, r, _) in shown {
                    if r.is_empty() || t_play > r.t_last() {
                        continue;
                    }
                    let p = value(r, r.index_at(t_play), j);
                    if !(p[0].is_finite() && p[1].is_finite()) {
                        continue;
                    }
                    curves.insert(format!("dot:{}", c.as_str()), vec![p]);
                    pu.points(
                        Points::new("", vec![p])
                            .radius(6.0 * lw.sqrt())
                            .filled(true)
                            .color(bg),
                    );
                    pu.points(
                        Points::new(format!("{} at t", c.label()), vec![p])
                            .radius(4.5 * lw.sqrt())
                            .filled(true)
                            .color(controllers::color(*c)),
                    );
                }
            }
            (names, curves)
        });
        let (traces, curves) = resp.inner;
        let r = resp.response.rect;
        let b = resp.transform.bounds();
        out.rect = out.rect.union(r);
        out.rows.push(RowOut {
            joint: j,
            rect: r,
            bounds: [b.min()[0], b.max()[0], b.min()[1], b.max()[1]],
            traces,
            clipped: lim.clipped,
            curves,
        });
    }
}

/// Why controller `c`'s plot (`what`) is not drawn: off in the scenario, its first run still
/// being computed, or hidden in the legend.
fn absent(c: ControllerId, what: &str, runs: &crate::runs::Runs) -> String {
    let name = c.label();
    if !runs.scenario.controllers.contains(&c) {
        format!("{what} belongs to {name}, which is off: enable it in the gain panel to see it.")
    } else if runs.slot(c).run.is_none() {
        format!("Computing {name}'s run for {what}…")
    } else {
        format!("{what} belongs to {name}, which is hidden: tick it in the legend above to see it.")
    }
}

/// The kept samples `idx` as polylines of one phase each, in order: a segment takes the phase
/// of the sample it ends at, and consecutive polylines share their boundary point (so the
/// trajectory stays connected). Non-finite points were never kept.
fn by_phase(
    idx: &[usize],
    point: impl Fn(usize) -> [f64; 2],
    s: impl Fn(usize) -> f64,
) -> Vec<(Phase, Vec<[f64; 2]>)> {
    let mut out: Vec<(Phase, Vec<[f64; 2]>)> = Vec::new();
    for w in idx.windows(2) {
        let ph = phase(s(w[1]), DEFAULT_SLIDING_TOL);
        match out.last_mut() {
            Some((p, pts)) if *p == ph => pts.push(point(w[1])),
            _ => out.push((ph, vec![point(w[0]), point(w[1])])),
        }
    }
    if let ([k], true) = (idx, out.is_empty()) {
        out.push((phase(s(*k), DEFAULT_SLIDING_TOL), vec![point(*k)]));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phases_split_a_trajectory_into_connected_pieces() {
        // s: reaching (1.0) for samples 0–2, sliding (0.001) for 3–5, reaching again at 6.
        let s = [1.0, 0.5, 0.3, 0.01, 0.001, -0.02, 0.5];
        let idx = [0, 2, 3, 5, 6];
        let parts = by_phase(&idx, |k| [k as f64, 0.0], |k| s[k]);
        let shape: Vec<(Phase, Vec<f64>)> = parts
            .iter()
            .map(|(p, pts)| (*p, pts.iter().map(|q| q[0]).collect()))
            .collect();
        assert_eq!(
            shape,
            vec![
                (Phase::Reaching, vec![0.0, 2.0]),
                (Phase::Sliding, vec![2.0, 3.0, 5.0]),
                (Phase::Reaching, vec![5.0, 6.0]),
            ]
        );
        assert_eq!(by_phase(&[4], |_| [0.0; 2], |k| s[k])[0].0, Phase::Sliding);
        assert!(by_phase(&[], |_| [0.0; 2], |k| s[k]).is_empty());
    }
}
