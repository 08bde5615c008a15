//! The second view of a map: every finished cell as a point of tracking error (Table 2's E,
//! mean over the joints) against chattering (Σ|Δτ| over the joints), both log10, the Pareto
//! front (`sweeps::pareto`) drawn as a line through its points in the FTSMC colour, the rest
//! pale; hover names a point's gains, a click loads the nearest point's.

use crate::figures::log_ticks::{label as log_label, log_spacer, LOG_X_PX, LOG_Y_PX, X_EDGE_PX};
use crate::figures::ticks;
use crate::format::fmt_sig;
use crate::sweeps::job::SweepJob;
use crate::sweeps::pareto;
use crate::widgets::Widgets;
use egui::Ui;
use egui_plot::{AxisHints, Line, PlotPoints, Points};

/// Pick radius of a click or hover (points).
const PICK_PX: f32 = 14.0;

/// The points (log10 E, log10 Σ|Δτ|) and their cells, of the cells that finished.
pub fn points(job: &SweepJob) -> (Vec<[f64; 2]>, Vec<(usize, usize)>) {
    let mut pts = Vec::new();
    let mut cells = Vec::new();
    for c in job.results() {
        if let (Some(e), Some(tv)) = (c.mean_abs_error, c.torque_total_variation) {
            let e = e.iter().sum::<f64>() / e.len() as f64;
            let tv: f64 = tv.iter().sum();
            if e > 0.0 && tv > 0.0 && e.is_finite() && tv.is_finite() {
                pts.push([e.log10(), tv.log10()]);
                cells.push((c.ix, c.iy));
            }
        }
    }
    (pts, cells)
}

/// Draws the view; returns the cell clicked.
pub fn ui(
    ui: &mut Ui,
    job: &SweepJob,
    height: f32,
    widgets: &mut Widgets,
) -> Option<(usize, usize)> {
    let (pts, cells) = points(job);
    if pts.is_empty() {
        ui.weak("No finished cell yet: the points appear as the map fills in.");
        return None;
    }
    let front = pareto::front(&pts);
    let colour = crate::controllers::color(job.plan.controller);
    let pale = ui.visuals().weak_text_color().gamma_multiply(0.7);
    let front_pts: Vec<[f64; 2]> = front.iter().map(|&i| pts[i]).collect();
    let resp = super::fixed_plot("tradeoff")
        .height(height)
        // Both axes as thick as their labels from the first frame on (egui_plot grows an axis a
        // frame late: the first frame of the view cut the labels and overlaid the names).
        .custom_x_axes(vec![AxisHints::new_x()
            .label("tracking error E (rad, mean of the joints), log")
            .formatter(|m, r| log_label(m.value, r))
            .label_spacing(ticks::X_LABELS)
            .min_thickness(ticks::x_thickness(true, 1.0))])
        .custom_y_axes(vec![AxisHints::new_y()
            .label("chattering Σ|Δτ| (N·m), log")
            .formatter(|m, r| log_label(m.value, r))
            .min_thickness(ticks::Y_AXIS_WIDTH)])
        .x_grid_spacer(log_spacer(LOG_X_PX, X_EDGE_PX))
        .y_grid_spacer(log_spacer(LOG_Y_PX, 0.0))
        .sense(egui::Sense::click())
        .show(ui, |pu| {
            pu.points(Points::new("cells", pts.clone()).radius(2.5).color(pale));
            pu.line(
                Line::new("Pareto front", PlotPoints::from(front_pts.clone()))
                    .color(colour)
                    .width(1.5),
            );
            pu.points(
                Points::new("Pareto front", front_pts)
                    .radius(4.0)
                    .color(colour),
            );
        });
    widgets.add(ui, "sweep_tradeoff", resp.response.rect);
    let nearest = |pos: egui::Pos2| {
        pts.iter()
            .enumerate()
            .map(|(i, p)| {
                let s = resp
                    .transform
                    .position_from_point(&egui_plot::PlotPoint::new(p[0], p[1]));
                (i, s.distance(pos))
            })
            .filter(|(_, d)| *d <= PICK_PX)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(i, _)| i)
    };
    let s = job.sweep();
    if let Some(i) = resp.response.hover_pos().and_then(nearest) {
        let (ix, iy) = cells[i];
        let on = if front.contains(&i) {
            " (on the Pareto front)"
        } else {
            ""
        };
        resp.response.clone().on_hover_ui_at_pointer(|ui| {
            ui.label(format!(
                "{} = {}, {} = {}{on}\nE = {} rad, Σ|Δτ| = {} N·m\nclick: load these gains",
                s.x.key,
                fmt_sig(s.x.value(ix)),
                s.y.key,
                fmt_sig(s.y.value(iy)),
                fmt_sig(10f64.powf(pts[i][0])),
                fmt_sig(10f64.powf(pts[i][1]))
            ));
        });
    }
    ui.small(format!(
        "{} cells, {} on the front (no other cell has both less error and less chattering)",
        pts.len(),
        front.len()
    ));
    if resp.response.clicked() {
        return resp
            .response
            .interact_pointer_pos()
            .and_then(nearest)
            .map(|i| cells[i]);
    }
    None
}
