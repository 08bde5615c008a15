//! The one legend of the plots, in a row above them (never inside a plot): each controller in
//! its colour with a checkbox that shows or hides it in every figure at once, the desired
//! trace's dashes, the faded reference runs when there are any, and what the plane figures'
//! shades and dashes mean when one is on screen.

use crate::colors;
use crate::controllers;
use crate::widgets::Widgets;
use egui::{Color32, Rect, Sense, Stroke, Ui, Vec2};
use smclab_core::ControllerId;

/// What the legend lists.
pub struct Entries<'a> {
    /// The controllers of the scenario.
    pub controllers: &'a [ControllerId],
    /// θd is drawn (Fig. 2 on screen).
    pub desired: bool,
    /// Reference runs are drawn faded.
    pub reference: bool,
    /// A plane figure is drawn (pale: reaching, full: sliding); `true, true`: with the
    /// manifold s = 0 dashed (the phase portrait).
    pub planes: (bool, bool),
    /// Fig. 3 in log mode draws its reference line of exponential convergence: its text.
    pub slope: Option<String>,
    /// A plot is active for touch gestures.
    pub touch_active: bool,
}

/// Draws the legend; toggles `hidden`. Widget names: `legend` (the row),
/// `legend:<controller>` (its chip).
pub fn ui(ui: &mut Ui, e: &Entries<'_>, hidden: &mut Vec<ControllerId>, widgets: &mut Widgets) {
    let dark = ui.visuals().dark_mode;
    let row = ui.horizontal_wrapped(|ui| {
        ui.label("Show:");
        for &c in e.controllers {
            let mut on = !hidden.contains(&c);
            let chip = chip(ui, &mut on, controllers::color(c), c.label())
                .on_hover_text(format!("Show or hide {} in every figure", c.label()));
            if on {
                hidden.retain(|x| *x != c);
            } else if !hidden.contains(&c) {
                hidden.push(c);
            }
            widgets.add(ui, &format!("legend:{}", c.as_str()), chip.rect);
        }
        let ink = ui.visuals().text_color();
        if e.desired {
            ui.separator();
            keyed(ui, Mark::Dashed, colors::desired(dark), "θd desired");
        }
        if e.planes.0 {
            ui.separator();
            keyed(ui, Mark::Solid, ink.gamma_multiply(0.45), "reaching");
            let tol = smclab_core::theory::DEFAULT_SLIDING_TOL;
            keyed(ui, Mark::Solid, ink, &format!("sliding |s| ≤ {tol}")).on_hover_text(
                "Phase planes: a sample slides when its |s| ≤ 0.02 (theory::phase), \
                 else it is still reaching",
            );
            if e.planes.1 {
                keyed(ui, Mark::Dashed, ink, "s = 0");
            }
        }
        if let Some(text) = &e.slope {
            ui.separator();
            keyed(ui, Mark::Dotted, ink.gamma_multiply(0.8), text).on_hover_text(
                "Fig. 3 (log |e|), dotted: e(t0)·exp(−c(t − t0)), the decay on SMC's manifold \
                 ė = −c e from where the sliding phase starts (t0). A straight line in log \
                 scale: exponential convergence runs parallel to it, finite-time convergence \
                 bends down away from it.",
            );
        }
        if e.reference {
            ui.separator();
            keyed(
                ui,
                Mark::Solid,
                ink.gamma_multiply(0.35),
                "faded: reference",
            );
        }
        if e.touch_active {
            ui.separator();
            ui.weak("Plot active: drag pans, pinch zooms, tap outside to release");
        }
    });
    widgets.add(ui, "legend", row.response.rect);
}

/// How a legend entry's line is drawn.
#[derive(Clone, Copy, PartialEq)]
enum Mark {
    Solid,
    Dashed,
    Dotted,
}

/// A legend entry: a short line and its text, one widget (so that they wrap together).
fn keyed(ui: &mut Ui, mark: Mark, color: Color32, text: &str) -> egui::Response {
    let galley = egui::WidgetText::from(text).into_galley(
        ui,
        Some(egui::TextWrapMode::Extend),
        f32::INFINITY,
        egui::TextStyle::Body,
    );
    let gap = ui.spacing().item_spacing.x;
    let size = Vec2::new(22.0 + gap + galley.size().x, galley.size().y.max(14.0));
    let (rect, resp) = ui.allocate_exact_size(size, Sense::hover());
    resp.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, text));
    let line = Rect::from_min_size(
        egui::pos2(rect.left(), rect.center().y - 7.0),
        Vec2::new(22.0, 14.0),
    );
    swatch(ui, line, color, mark);
    let at = egui::pos2(line.right() + gap, rect.center().y - galley.size().y / 2.0);
    ui.painter().galley(at, galley, ui.visuals().text_color());
    resp
}

/// A short line in a trace's colour in `rect` (dashed for θd and s = 0, dotted for Fig. 3's
/// exponential reference).
fn swatch(ui: &Ui, rect: Rect, color: Color32, mark: Mark) {
    let y = rect.center().y;
    let stroke = Stroke::new(3.0, color);
    let seg = |a: f32, b: f32| [egui::pos2(a, y), egui::pos2(b, y)];
    let (l, r) = (rect.left(), rect.right());
    match mark {
        Mark::Solid => {
            ui.painter().line_segment(seg(l, r), stroke);
        }
        Mark::Dashed => {
            ui.painter().line_segment(seg(l, l + 8.0), stroke);
            ui.painter().line_segment(seg(l + 13.0, r), stroke);
        }
        Mark::Dotted => {
            for k in 0..4 {
                let c = egui::pos2(l + 2.0 + 6.0 * k as f32, y);
                ui.painter().circle_filled(c, 1.6, color);
            }
        }
    }
}

/// A checkbox chip: box, a line in the trace's colour and the name, one widget (so that a row
/// of them wraps as a whole on a phone). Clicking anywhere on it toggles `on`.
fn chip(ui: &mut Ui, on: &mut bool, color: Color32, label: &str) -> egui::Response {
    let text = egui::WidgetText::from(egui::RichText::new(label).strong()).into_galley(
        ui,
        Some(egui::TextWrapMode::Extend),
        f32::INFINITY,
        egui::TextStyle::Button,
    );
    let pad = 4.0;
    let icon = ui.spacing().icon_width;
    let size = Vec2::new(
        pad + icon + pad + 22.0 + pad + text.size().x + pad,
        text.size().y.max(icon) + 2.0 * pad,
    );
    let (rect, mut resp) = ui.allocate_exact_size(size, Sense::click());
    if resp.clicked() {
        *on = !*on;
        resp.mark_changed();
    }
    let checked = *on;
    resp.widget_info(|| egui::WidgetInfo::selected(egui::Role::CheckBox, true, checked, label));
    let v = ui.style().interact(&resp);
    let p = ui.painter();
    p.rect(
        rect,
        4.0,
        v.weak_bg_fill,
        v.bg_stroke,
        egui::StrokeKind::Inside,
    );
    let bx = Rect::from_min_size(
        egui::pos2(rect.left() + pad, rect.center().y - icon / 2.0),
        Vec2::splat(icon),
    );
    p.rect(
        bx,
        2.0,
        ui.visuals().extreme_bg_color,
        v.fg_stroke,
        egui::StrokeKind::Inside,
    );
    if checked {
        let s = Stroke::new(2.0, v.fg_stroke.color);
        let a = egui::pos2(bx.left() + 0.2 * icon, bx.center().y);
        let b = egui::pos2(bx.left() + 0.42 * icon, bx.bottom() - 0.22 * icon);
        let c = egui::pos2(bx.right() - 0.15 * icon, bx.top() + 0.2 * icon);
        p.line_segment([a, b], s);
        p.line_segment([b, c], s);
    }
    let sw = Rect::from_min_size(
        egui::pos2(bx.right() + pad, rect.center().y - 7.0),
        Vec2::new(22.0, 14.0),
    );
    let line = if checked {
        color
    } else {
        color.gamma_multiply(0.3)
    };
    p.line_segment(
        [sw.left_center(), sw.right_center()],
        Stroke::new(3.0, line),
    );
    let text_color = if checked {
        color
    } else {
        ui.visuals().weak_text_color()
    };
    p.galley(
        egui::pos2(sw.right() + pad, rect.center().y - text.size().y / 2.0),
        text,
        text_color,
    );
    resp
}
