//! The (Σ1, Σ2) plane of eq. 23 for one joint: the region of gains proven for the K the run
//! met — Σ1 > 2K and Σ2 > Σ1(5KΣ1 + 4K²)/(2(Σ1 − 2K)) — shaded, its boundary drawn, and the
//! current gains as a point that can be dragged (or clicked to): the drag edits
//! `ftsmc.sigma1`/`ftsmc.sigma2` like their sliders (every joint when they share a value, else
//! the joint shown), one undo step. Both axes are logarithmic, since the K of a run with friction
//! is hundreds of times the paper's K* (≈ 0.48). During a drag the view stays where the drag
//! started (it would otherwise recentre on the moving point under the pointer), so the point
//! follows the pointer and the gains set are the values under it.

use crate::widgets::Widgets;
use egui::{Color32, Ui};
use egui_plot::{Line, PlotBounds, PlotPoints, Points, Polygon};
use smclab_core::{Scenario, NJ};

/// The range the drag may set (Σ > 0 for a log axis; far beyond the sliders' 200).
const SIGMA_RANGE: (f64, f64) = (1e-2, 1e6);

/// Σ2's lower bound of eq. 23 at Σ1 for a perturbation bound K (∞ where Σ1 ≤ 2K).
pub fn sigma2_min(sigma1: f64, k: f64) -> f64 {
    if sigma1 <= 2.0 * k {
        return f64::INFINITY;
    }
    sigma1 * (5.0 * k * sigma1 + 4.0 * k * k) / (2.0 * (sigma1 - 2.0 * k))
}

/// Σ1 (or Σ2) of joint `j` set to `v`: every joint when they agree, like the gain's slider.
fn set(values: &mut [f64; NJ], j: usize, v: f64) {
    if values.iter().all(|&x| x == values[0]) {
        *values = [v; NJ];
    } else {
        values[j] = v;
    }
}

/// The plane as drawn: the edited scenario when the point was dragged or the plane clicked,
/// and the view's bounds [log10 Σ1 min, max, log10 Σ2 min, max] (the hook's `sigma_plane`,
/// over the widget `sigma_plane`).
pub struct Drawn {
    pub edited: Option<Scenario>,
    pub bounds: [f64; 4],
}

/// Draws the plane of joint `j` (0-based) for the measured `k` (None: no sliding sample).
pub fn ui(ui: &mut Ui, edit: &Scenario, j: usize, k: Option<f64>, widgets: &mut Widgets) -> Drawn {
    let (s1, s2) = (edit.ftsmc.sigma1[j], edit.ftsmc.sigma2[j]);
    ui.label(format!(
        "(Σ1, Σ2) of joint {}: the gains eq. 23 proves for the K the run met",
        j + 1
    ))
    .on_hover_text("Drag the point (or click the plane) to set Σ1 and Σ2; both axes are log10.");
    let lg = |x: f64| x.max(SIGMA_RANGE.0).log10();
    // The view: the point, and where the region starts (Σ1 = 2K, and Σ2's least bound there
    // on, about 5K·2K... found on the curve), with a decade of margin.
    let mut xs = vec![lg(s1)];
    let mut ys = vec![lg(s2)];
    let curve: Vec<[f64; 2]> = match k {
        Some(k) if k.is_finite() && k > 0.0 => {
            let x0 = lg(2.0 * k * 1.001);
            let x1 = x0.max(lg(s1)) + 2.0;
            let n = 120;
            let pts: Vec<[f64; 2]> = (0..=n)
                .map(|i| x0 + (x1 - x0) * i as f64 / n as f64)
                .map(|x| [x, lg(sigma2_min(10f64.powf(x), k))])
                .filter(|p| p[1].is_finite())
                .collect();
            if let Some(lowest) = pts.iter().map(|p| p[1]).min_by(f64::total_cmp) {
                ys.push(lowest);
            }
            xs.push(x0);
            pts
        }
        _ => Vec::new(),
    };
    let (xlo, xhi) = bounds(&xs);
    let (ylo, yhi) = bounds(&ys);
    let dark = ui.visuals().dark_mode;
    let region = if dark {
        Color32::from_rgba_unmultiplied(120, 220, 120, 40)
    } else {
        Color32::from_rgba_unmultiplied(20, 120, 30, 40)
    };
    // The view frozen at the start of a drag, until it ends.
    let view_id = egui::Id::unique(("sigma-plane-view", j));
    let frozen: Option<[f64; 4]> = ui.data(|d| d.get_temp(view_id));
    let resp = super::fixed_plot(("sigma-plane", j))
        .height(180.0)
        .x_axis_label("log10 Σ1")
        .y_axis_label("log10 Σ2")
        .include_x(xlo)
        .include_x(xhi)
        .include_y(ylo)
        .include_y(yhi)
        .sense(egui::Sense::click_and_drag())
        .show(ui, |pu| {
            if let Some([x0, x1, y0, y1]) = frozen {
                pu.set_plot_bounds(PlotBounds::from_min_max([x0, y0], [x1, y1]));
            }
            if !curve.is_empty() {
                // The admitted region: above the curve (to the top of the view).
                let mut poly = curve.clone();
                poly.push([curve[curve.len() - 1][0], yhi + 1.0]);
                poly.push([curve[0][0], yhi + 1.0]);
                pu.polygon(
                    Polygon::new("eq. 23 holds", PlotPoints::from(poly))
                        .fill_color(region)
                        .stroke(egui::Stroke::NONE),
                );
                pu.line(
                    Line::new("eq. 23's bound", PlotPoints::from(curve.clone()))
                        .color(crate::colors::ok(dark))
                        .width(2.0),
                );
            }
            pu.points(
                Points::new("Σ1, Σ2", vec![[lg(s1), lg(s2)]])
                    .radius(6.0)
                    .color(crate::controllers::color(smclab_core::ControllerId::Ftsmc)),
            );
        });
    widgets.add(ui, "sigma_plane", *resp.transform.frame());
    let b = resp.transform.bounds();
    let bounds = [b.min()[0], b.max()[0], b.min()[1], b.max()[1]];
    match k {
        Some(k) => ui.small(format!(
            "K met = {}: eq. 23 asks Σ1 > {} and Σ2 above the curve",
            crate::format::fmt_sig(k),
            crate::format::fmt_sig(2.0 * k)
        )),
        None => ui.small("No sliding sample to measure K on: the region is not drawn."),
    };
    let r = &resp.response;
    if r.dragged() && frozen.is_none() {
        ui.data_mut(|d| d.insert_temp(view_id, bounds));
    } else if !r.dragged() && frozen.is_some() {
        ui.data_mut(|d| d.remove::<[f64; 4]>(view_id));
    }
    let edited = (r.dragged() || r.clicked())
        .then(|| r.interact_pointer_pos())
        .flatten()
        .and_then(|pos| {
            let v = resp.transform.value_from_position(pos);
            let clamp = |x: f64| 10f64.powf(x).clamp(SIGMA_RANGE.0, SIGMA_RANGE.1);
            let (n1, n2) = (round(clamp(v.x)), round(clamp(v.y)));
            ((n1, n2) != (s1, s2)).then(|| {
                let mut out = edit.clone();
                set(&mut out.ftsmc.sigma1, j, n1);
                set(&mut out.ftsmc.sigma2, j, n2);
                out
            })
        });
    Drawn { edited, bounds }
}

/// Three significant digits: the values a drag sets read like typed ones.
fn round(x: f64) -> f64 {
    let p = 10f64.powi(2 - x.log10().floor() as i32);
    (x * p).round() / p
}

/// The log range shown for these log values: a decade of margin either side.
fn bounds(v: &[f64]) -> (f64, f64) {
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (lo - 1.0, hi + 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use smclab_core::theory::eq23_k_admissible;

    #[test]
    fn the_bound_is_where_the_admissible_k_equals_k() {
        // On the curve Σ2 = Σ2min(Σ1, K), eq. 23's K* of (Σ1, Σ2) is K itself: the curve is
        // the boundary of {K* > K}.
        for k in [0.05, 0.48, 3.0, 250.0] {
            for f in [2.01, 3.0, 10.0, 100.0] {
                let s1 = f * k;
                let s2 = sigma2_min(s1, k);
                let back = eq23_k_admissible(s1, s2);
                assert!((back - k).abs() <= 1e-9 * k, "K {k}, Σ1 {s1}: K* {back}");
                assert!(eq23_k_admissible(s1, s2 * 1.01) > k, "above: admitted");
                assert!(eq23_k_admissible(s1, s2 * 0.99) < k, "below: not");
            }
            assert_eq!(sigma2_min(2.0 * k, k), f64::INFINITY);
        }
    }

    #[test]
    fn a_drag_sets_every_joint_when_they_agree() {
        let mut v = [40.0; 3];
        set(&mut v, 1, 12.5);
        assert_eq!(v, [12.5; 3]);
        let mut w = [1.0, 2.0, 3.0];
        set(&mut w, 2, 9.0);
        assert_eq!(w, [1.0, 2.0, 9.0]);
        assert_eq!(round(123.456), 123.0);
        assert_eq!(round(0.012345), 0.0123);
    }
}
