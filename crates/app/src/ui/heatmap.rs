//! The gain map: one tile per cell of the sweep (egui_plot's `Heatmap`, one mesh), coloured by
//! the metric on a perceptually uniform scale (viridis, readable by colour-blind eyes; linear or
//! log10), diverged cells in their own red, undefined ones (a joint never settles) grey, cells
//! not computed yet shown with the coarser cell they belong to. A colour bar beside it, the
//! running gains as a ring, the best cell as a star; hover shows a cell's numbers, a click
//! loads its gains. Tile (ix, iy) covers [ix, ix + 1] × [iy, iy + 1] in plot units; the axes
//! are labelled with the swept values at the tiles' centres.

use crate::figures::ticks::X_LABELS;
use crate::figures::tile_ticks::tile_spacer;
use crate::format::{fmt_sig, fmt_tick_as, plain_axis};
use crate::sweeps::job::SweepJob;
use crate::widgets::Widgets;
use egui::{Color32, Ui};
use egui_plot::{AxisHints, Heatmap, PlotPoint, Points};
use smclab_core::sweep::{Axis, CellResult, CellStatus, Scale};

/// Viridis at nine stops, low to high.
const VIRIDIS: [Color32; 9] = [
    Color32::from_rgb(68, 1, 84),
    Color32::from_rgb(71, 45, 123),
    Color32::from_rgb(59, 82, 139),
    Color32::from_rgb(44, 114, 142),
    Color32::from_rgb(33, 145, 140),
    Color32::from_rgb(40, 174, 128),
    Color32::from_rgb(94, 201, 98),
    Color32::from_rgb(173, 220, 48),
    Color32::from_rgb(253, 231, 37),
];
pub const DIVERGED: Color32 = Color32::from_rgb(214, 39, 40);
pub const UNDEFINED: Color32 = Color32::from_rgb(150, 150, 150);

/// The value a tile carries to the colour mapping: the metric, or a marker for the others.
const TILE_DIVERGED: f64 = f64::INFINITY;
const TILE_UNDEFINED: f64 = f64::NEG_INFINITY;

/// The colour of a fraction 0..=1 of the scale.
pub fn viridis(f: f64) -> Color32 {
    let f = if f.is_finite() {
        f.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = f * (VIRIDIS.len() - 1) as f64;
    let i = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let t = (x - i as f64) as f32;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    let mix = |p: u8, q: u8| (p as f32 + (q as f32 - p as f32) * t).round() as u8;
    Color32::from_rgb(mix(a.r(), b.r()), mix(a.g(), b.g()), mix(a.b(), b.b()))
}

/// The colour scale of a map: the range of its finite values, linear or log10.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColourScale {
    pub lo: f64,
    pub hi: f64,
    pub log: bool,
}

impl ColourScale {
    /// Over the computed cells' values (positive ones only on a log scale); `None` when none.
    pub fn of(values: impl Iterator<Item = f64>, log: bool) -> Option<ColourScale> {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for v in values.filter(|v| v.is_finite() && (!log || *v > 0.0)) {
            (lo, hi) = (lo.min(v), hi.max(v));
        }
        (lo <= hi).then_some(ColourScale { lo, hi, log })
    }

    /// Where a value falls on the scale, 0..=1.
    pub fn fraction(&self, v: f64) -> f64 {
        let f = |x: f64| if self.log { x.max(self.lo).log10() } else { x };
        let (a, b) = (f(self.lo), f(self.hi));
        if b > a {
            ((f(v) - a) / (b - a)).clamp(0.0, 1.0)
        } else {
            0.5
        }
    }

    /// The value at a fraction of the scale (for the colour bar's labels).
    pub fn value_at(&self, f: f64) -> f64 {
        if self.log {
            10f64.powf(self.lo.log10() + (self.hi.log10() - self.lo.log10()) * f)
        } else {
            self.lo + (self.hi - self.lo) * f
        }
    }
}

/// A tile's value for the mapping (`NaN`: nothing to show yet).
fn tile(c: Option<&CellResult>) -> f64 {
    match c {
        None => f64::NAN,
        Some(c) => match (c.status, c.value) {
            (CellStatus::Diverged, _) => TILE_DIVERGED,
            (CellStatus::Ok, Some(v)) => v,
            _ => TILE_UNDEFINED,
        },
    }
}

/// Where a value of an axis sits in tile units (the centre of tile i is i + 0.5).
pub fn position(a: &Axis, v: f64) -> Option<f64> {
    if a.n == 1 {
        return (v == a.lo).then_some(0.5);
    }
    let t = match a.scale {
        Scale::Linear => (v - a.lo) / (a.hi - a.lo),
        Scale::Log if v > 0.0 => (v.ln() - a.lo.ln()) / (a.hi.ln() - a.lo.ln()),
        Scale::Log => return None,
    };
    (t.is_finite() && (-0.5 / (a.n - 1) as f64..=1.0 + 0.5 / (a.n - 1) as f64).contains(&t))
        .then(|| t * (a.n - 1) as f64 + 0.5)
}

/// The label of tile u's value, in one notation for the whole axis (`format::plain_axis`:
/// a log axis from 10 to 1e5 read "10.0, 215, 4642, 1.00e5").
fn label(a: &Axis, u: f64) -> String {
    let i = (u - 0.5).round();
    if i < 0.0 || i as usize >= a.n {
        return String::new();
    }
    let plain = plain_axis(a.lo, a.hi, a.scale == Scale::Log);
    fmt_tick_as(a.value(i as usize), plain)
}

/// The least distance between two labelled y ticks (points): where egui_plot draws their
/// labels at full strength.
const Y_TICK_GAP: f32 = 30.0;

/// What a click on the map asks for: the cell's indices.
pub type Clicked = Option<(usize, usize)>;

/// Draws the map and its colour bar, `height` points high. `current`: the running values of
/// the two keys (the ring).
pub fn ui(
    ui: &mut Ui,
    job: &SweepJob,
    log: bool,
    current: (Option<f64>, Option<f64>),
    height: f32,
    widgets: &mut Widgets,
) -> Clicked {
    let s = job.sweep();
    let (nx, ny) = (s.x.n, s.y.n);
    let scale = ColourScale::of(job.results().filter_map(|c| c.value), log);
    let values: Vec<f64> = (0..ny)
        .flat_map(|iy| (0..nx).map(move |ix| (ix, iy)))
        .map(|(ix, iy)| tile(job.shown(ix, iy).map(|(c, _)| c)))
        .collect();
    let map = move |v: f64| -> Color32 {
        if v.is_nan() {
            Color32::TRANSPARENT
        } else if v == TILE_DIVERGED {
            DIVERGED
        } else if v == TILE_UNDEFINED {
            UNDEFINED
        } else {
            scale.map_or(VIRIDIS[4], |sc| viridis(sc.fraction(v)))
        }
    };
    // Once every tile has a colour they hide the plot's background: not painting it saves a
    // layer of the map's pixels, which software rendering pays for (`backdrop.rs`).
    let covered = values.iter().all(|v| !v.is_nan());
    let best = best_cell(job);
    let mut clicked = None;
    ui.horizontal(|ui| {
        let bar_w = 92.0;
        let plot_w = (ui.available_width() - bar_w - 8.0).max(120.0);
        let (xa, ya) = (s.x.clone(), s.y.clone());
        let resp = super::fixed_plot("gain-map")
            .width(plot_w)
            .height(height)
            // Labels at full strength 50 points apart on x (egui_plot's default, 60–80, left a
            // phone's map two); the y axis keeps egui_plot's 20–30.
            .custom_x_axes(vec![AxisHints::new_x()
                .label(s.x.key)
                .formatter(move |m, _| label(&xa, m.value))
                .label_spacing(X_LABELS)])
            .y_axis_label(s.y.key)
            .y_axis_formatter(move |m, _| label(&ya, m.value))
            // the tiles' extent: the plot less its y axis (≈ 60 points) or x axis (≈ 40)
            .x_grid_spacer(tile_spacer(nx, plot_w - 60.0, *X_LABELS.end()))
            .y_grid_spacer(tile_spacer(ny, height - 40.0, Y_TICK_GAP))
            .include_x(0.0)
            .include_x(nx as f64)
            .include_y(0.0)
            .include_y(ny as f64)
            .set_margin_fraction(egui::vec2(0.0, 0.0))
            .show_background(!covered)
            .sense(egui::Sense::click())
            .show(ui, |pu| {
                pu.heatmap(
                    Heatmap::new(values, nx)
                        .show_labels(false)
                        .at(PlotPoint::new(0.0, 0.0))
                        .tile_size(1.0, 1.0)
                        .custom_mapping(Box::new(map)),
                );
                if let Some((bx, by)) = best {
                    pu.points(
                        Points::new("best", vec![[bx as f64 + 0.5, by as f64 + 0.5]])
                            .shape(egui_plot::MarkerShape::Asterisk)
                            .radius(7.0)
                            .color(Color32::WHITE),
                    );
                }
                if let (Some(px), Some(py)) = (
                    current.0.and_then(|v| position(&s.x, v)),
                    current.1.and_then(|v| position(&s.y, v)),
                ) {
                    for (r, c) in [(8.0, Color32::BLACK), (6.0, Color32::WHITE)] {
                        pu.points(
                            Points::new("running gains", vec![[px, py]])
                                .radius(r)
                                .filled(false)
                                .color(c),
                        );
                    }
                }
            });
        widgets.add(ui, "sweep_map", resp.response.rect);
        // The tiles' area: tile (ix, iy) is the (ix, iy)-th of nx × ny, y up.
        widgets.add(ui, "sweep_map_tiles", *resp.transform.frame());
        let cell_at = |pos: egui::Pos2| {
            let v = resp.transform.value_from_position(pos);
            let (ix, iy) = (v.x.floor(), v.y.floor());
            (ix >= 0.0 && iy >= 0.0 && (ix as usize) < nx && (iy as usize) < ny)
                .then_some((ix as usize, iy as usize))
        };
        if let Some((ix, iy)) = resp.response.hover_pos().and_then(cell_at) {
            resp.response
                .clone()
                .on_hover_ui_at_pointer(|ui| hover(ui, job, ix, iy));
        }
        if resp.response.clicked() {
            clicked = resp.response.interact_pointer_pos().and_then(cell_at);
        }
        colour_bar(ui, scale, height, widgets);
    });
    clicked
}

/// The cell with the least metric, if any is computed.
pub fn best_cell(job: &SweepJob) -> Option<(usize, usize)> {
    job.results()
        .filter_map(|c| c.value.filter(|v| v.is_finite()).map(|v| (v, c.ix, c.iy)))
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, ix, iy)| (ix, iy))
}

fn hover(ui: &mut Ui, job: &SweepJob, ix: usize, iy: usize) {
    let s = job.sweep();
    ui.label(format!(
        "{} = {}\n{} = {}",
        s.x.key,
        fmt_sig(s.x.value(ix)),
        s.y.key,
        fmt_sig(s.y.value(iy))
    ));
    match job.cell(ix, iy) {
        None => ui.weak("not computed yet (the colour is the coarser cell's)"),
        Some(c) => {
            let text = match (c.status, c.value) {
                (CellStatus::Diverged, _) => format!(
                    "diverged at t = {} s",
                    c.diverged_at.map_or("?".into(), fmt_sig)
                ),
                (CellStatus::Ok, Some(v)) => format!("{} = {}", s.metric, fmt_sig(v)),
                _ => format!("{}: undefined (a joint never settles)", s.metric),
            };
            ui.strong(text);
            if let (Some(e), Some(tv)) = (c.mean_abs_error, c.torque_total_variation) {
                ui.label(format!(
                    "E = {} · {} · {} rad\nΣ|Δτ| = {} N·m",
                    fmt_sig(e[0]),
                    fmt_sig(e[1]),
                    fmt_sig(e[2]),
                    fmt_sig(tv.iter().sum())
                ));
            }
            ui.weak("click: load these gains")
        }
    };
}

/// The colour bar: the scale top (high) to bottom (low) with five labels, then the swatches of
/// the other tiles.
fn colour_bar(ui: &mut Ui, scale: Option<ColourScale>, height: f32, widgets: &mut Widgets) {
    ui.vertical(|ui| {
        let (rect, _) =
            ui.allocate_exact_size(egui::vec2(88.0, height - 66.0), egui::Sense::hover());
        widgets.add(ui, "sweep_colour_bar", rect);
        let p = ui.painter_at(rect.expand(2.0));
        // The values in the axes' size (they are how the map is read; the small style was
        // half the tick labels' height), inset by half a label's height so the ends are whole.
        let inset = ui.text_style_height(&egui::TextStyle::Body) * 0.6;
        let bar = egui::Rect::from_min_max(
            rect.min + egui::vec2(0.0, inset),
            egui::pos2(rect.left() + 16.0, rect.bottom() - inset),
        );
        let steps = 48;
        for k in 0..steps {
            let f0 = k as f32 / steps as f32;
            let y1 = bar.bottom() - f0 * bar.height();
            let y0 = bar.bottom() - (k + 1) as f32 / steps as f32 * bar.height();
            let r = egui::Rect::from_x_y_ranges(bar.x_range(), y0..=y1);
            p.rect_filled(r, 0.0, viridis(f0 as f64 + 0.5 / steps as f64));
        }
        let font = egui::TextStyle::Body.resolve(ui.style());
        let text = ui.visuals().text_color();
        if let Some(sc) = scale {
            // One notation for the bar's five values, as for the axes.
            let plain = plain_axis(sc.lo, sc.hi, sc.log);
            for k in 0..5 {
                let f = k as f64 / 4.0;
                let y = bar.bottom() - f as f32 * bar.height();
                p.text(
                    egui::pos2(bar.right() + 4.0, y),
                    egui::Align2::LEFT_CENTER,
                    fmt_tick_as(sc.value_at(f), plain),
                    font.clone(),
                    text,
                );
            }
        }
        for (c, name) in [(DIVERGED, "diverged"), (UNDEFINED, "undefined")] {
            ui.horizontal(|ui| {
                let (r, _) = ui.allocate_exact_size(egui::vec2(12.0, 12.0), egui::Sense::hover());
                ui.painter().rect_filled(r, 2.0, c);
                ui.small(name);
            });
        }
        if scale.is_some_and(|s| s.log) {
            ui.small("log scale");
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scale_maps_its_ends_and_a_decade_on_log() {
        let s = ColourScale::of([1.0, 10.0, 100.0, f64::NAN].into_iter(), true).unwrap();
        assert_eq!(
            (s.fraction(1.0), s.fraction(10.0), s.fraction(100.0)),
            (0.0, 0.5, 1.0)
        );
        assert!((s.value_at(0.5) - 10.0).abs() < 1e-9);
        let l = ColourScale::of([2.0, 4.0].into_iter(), false).unwrap();
        assert_eq!(l.fraction(3.0), 0.5);
        assert_eq!(ColourScale::of([-1.0, 0.0].into_iter(), true), None);
        assert_eq!(viridis(0.0), VIRIDIS[0]);
        assert_eq!(viridis(1.0), VIRIDIS[8]);
        assert_eq!(viridis(f64::NAN), VIRIDIS[0]);
    }

    #[test]
    fn a_value_sits_at_its_tiles_centre() {
        let a = Axis::new("x", "ftsmc.sigma1", 10.0, 1000.0, 3, Scale::Log).unwrap();
        assert!((position(&a, 100.0).unwrap() - 1.5).abs() < 1e-12);
        assert_eq!(position(&a, 10.0), Some(0.5));
        assert_eq!(position(&a, 1e5), None);
        assert_eq!(label(&a, 2.5), "1000");
        let l = Axis::new("x", "smc.c", 0.0, 10.0, 11, Scale::Linear).unwrap();
        assert!((position(&l, 5.0).unwrap() - 5.5).abs() < 1e-12);
    }

    #[test]
    fn an_axis_labels_its_tiles_in_one_notation() {
        let labels =
            |a: &Axis| -> Vec<String> { (0..a.n).map(|i| label(a, i as f64 + 0.5)).collect() };
        // The diverged-cells test's axis: "10.0, 215, 4642, 1.00e5" before.
        let a = Axis::new("x", "ftsmc.sigma1", 10.0, 1e5, 4, Scale::Log).unwrap();
        assert_eq!(labels(&a), ["10.0", "215", "4642", "100000"]);
        let big = Axis::new("x", "ftsmc.sigma1", 10.0, 1e7, 4, Scale::Log).unwrap();
        assert_eq!(labels(&big), ["1e1", "1e3", "1e5", "1e7"]);
        // A linear axis through 0: its largest magnitude decides.
        let l = Axis::new("y", "traj.offset", -0.5, 0.5, 3, Scale::Linear).unwrap();
        assert_eq!(labels(&l), ["-0.500", "0", "0.500"]);
    }
}
