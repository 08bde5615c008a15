//! The metrics table: Table 2's E_j per controller (current horizon, 10 s, 30 s), with the
//! change from a pinned reference (Δ and %, green when lower, red when higher, the reference's
//! value on hover) and the paper's printed rows where they apply (`modified::paper_rows_differ`;
//! a note says for which controllers they are not shown and why); then convergence time,
//! steady-state max |e|, torque variation and peak torque; a diverged run is flagged with its
//! time and reason.
//!
//! Long format (one row per controller and quantity, one column per joint) so it stays narrow:
//! one `egui_extras` table whose joint columns are sized for the widest number form
//! (`reference::fmt_e`, `fmt_delta`, `fmt_pct`, `format::fmt_sig`: at most 9 characters,
//! monospace, right-aligned) and whose header stays while the rows scroll under it.

use crate::colors;
use crate::controllers;
use crate::format::{drawable, fmt_sig, fmt_sig_row};
use crate::modified;
use crate::reference::{fmt_delta, fmt_e, fmt_pct, Compare, Delta, Pinned, Verdict};
use crate::runs::Runs;
use crate::widgets::Widgets;
use egui::{Align, Color32, Layout, RichText, Ui};
use egui_extras::{Column, TableBuilder};
use smclab_core::{paper, ControllerId, NJ};

/// Characters the widest number of a joint column takes (`+1.20e-10`; a value whose exponent
/// has three digits, below 1e-99, would take one more).
pub const NUMBER_CHARS: usize = 9;

/// How far an italic glyph's top leans right, per point of its height (epaint's
/// `tessellate_glyphs` shifts the top by a quarter of the glyph's height).
const ITALIC_SLANT: f32 = 0.25;

/// Below this width (points) the table's text is set [`TIGHT_TEXT`] times smaller.
const TIGHT_WIDTH: f32 = 420.0;
const TIGHT_TEXT: f32 = 0.9;

/// One row of the table.
enum Row {
    /// A controller's name.
    Heading(ControllerId),
    /// A section title.
    Section(&'static str, &'static str),
    /// Table 2 values over a window; `weak` for the paper's printed rows.
    Values {
        label: String,
        values: Option<[f64; NJ]>,
        weak: bool,
    },
    /// The change of each value from the reference's.
    Delta {
        values: [f64; NJ],
        reference: [f64; NJ],
        pct: bool,
    },
    /// A behaviour quantity (already formatted).
    Text {
        label: &'static str,
        tip: &'static str,
        values: [String; NJ],
    },
    /// Nothing computed yet.
    Computing,
}

/// The windows of Table 2 for a horizon `t_end`: `(label, seconds or None for [0, T])`.
fn windows(t_end: f64) -> Vec<(String, Option<u32>)> {
    let mut w = Vec::new();
    if (t_end - 10.0).abs() > 1e-9 && (t_end - 30.0).abs() > 1e-9 {
        w.push((format!("[0, {} s]", fmt_sig(t_end)), None));
    }
    w.push(("[0, 10 s]".into(), Some(10)));
    w.push(("[0, 30 s]".into(), Some(30)));
    w
}

/// The rows of Table 2 and of the behaviour section.
fn rows(runs: &Runs, compare: &Compare) -> Vec<Row> {
    let scn = &runs.scenario;
    let mut out = Vec::new();
    for &c in &scn.controllers {
        let s = runs.slot(c);
        out.push(Row::Heading(c));
        let pinned: Option<&Pinned> = compare.pinned.as_ref().and_then(|r| r.of(c));
        let paper_applies = modified::paper_rows_differ(scn, c).is_empty();
        for (label, w) in windows(scn.t_end) {
            let (value, reference, printed) = match w {
                None => (
                    s.summary.as_ref().map(|m| m.mean_abs_error),
                    pinned.map(|p| p.e),
                    None,
                ),
                Some(10) => (s.e10, pinned.and_then(|p| p.e10), paper::table2(c, 10)),
                Some(w) => (s.e30, pinned.and_then(|p| p.e30), paper::table2(c, w)),
            };
            out.push(Row::Values {
                label,
                values: value,
                weak: false,
            });
            if let (Some(v), Some(r)) = (value, reference) {
                // An unchanged value needs no % row (its Δ row reads 0).
                for pct in [false, true].into_iter().take(if v == r { 1 } else { 2 }) {
                    out.push(Row::Delta {
                        values: v,
                        reference: r,
                        pct,
                    });
                }
            }
            if paper_applies && printed.is_some() {
                out.push(Row::Values {
                    label: format!("paper, {} s", w.unwrap_or(0)),
                    values: printed,
                    weak: true,
                });
            }
        }
    }
    out.push(Row::Section(
        "Behaviour",
        "Over the whole run, from every integration step",
    ));
    for &c in &scn.controllers {
        out.push(Row::Heading(c));
        let Some(m) = &runs.slot(c).summary else {
            out.push(Row::Computing);
            continue;
        };
        out.push(Row::Text {
            label: "convergence (s)",
            tip: "Time after which |e_j| stays below 1e-3 rad for good",
            values: m.settling_time.map(|t| t.map_or("never".into(), fmt_sig)),
        });
        out.push(Row::Text {
            label: "steady max |e| (rad)",
            tip: "max |e_j| over the steady-state window (the last 10 s for T ≥ 20 s, else the last third)",
            values: fmt_sig_row(m.steady_max_abs_error),
        });
        out.push(Row::Text {
            label: "Σ|Δτ| (N·m)",
            tip: "Total variation of τ_j over the run: chattering shows here",
            values: fmt_sig_row(m.torque_total_variation),
        });
        out.push(Row::Text {
            label: "peak |τ| (N·m)",
            tip: "max |τ_j| over the run",
            values: fmt_sig_row(m.peak_torque),
        });
    }
    out
}

/// The notes above the table: where the paper's rows are not shown and why, what Δ means.
fn notes(ui: &mut Ui, runs: &Runs, compare: &Compare) {
    let scn = &runs.scenario;
    let (mut shown, mut hidden) = (Vec::new(), Vec::new());
    for &c in &scn.controllers {
        let keys = modified::paper_rows_differ(scn, c);
        if keys.is_empty() {
            shown.push(c.label());
        } else {
            let mut k = keys[..keys.len().min(3)].join(", ");
            if keys.len() > 3 {
                k.push_str(&format!(" and {} more", keys.len() - 3));
            }
            hidden.push(format!("{} ({k})", c.label()));
        }
    }
    // One short line each (the table needs the height); the explanation on hover.
    let mut text = Vec::new();
    if !shown.is_empty() {
        text.push(format!("Paper rows: {}.", shown.join(", ")));
    }
    if !hidden.is_empty() {
        text.push(format!(
            "Not shown for {}: differs from Table 1.",
            hidden.join("; ")
        ));
    }
    if !text.is_empty() {
        ui.weak(text.join(" ")).on_hover_text(
            "Paper rows: the values printed in the paper's Table 2; its unstated θ(0) accounts \
             for most of the 5–14 % gap. They are shown for a controller only while nothing its \
             run depends on differs from the paper's Table 1 scenario (which controllers run and \
             the horizon do not count); the keys that differ are named.",
        );
    }
    if compare.pinned.is_some() {
        ui.weak("Δ: change from the pinned reference; green lower (better), red higher.")
            .on_hover_text("Hover a change for the reference's value");
    }
}

/// Colour of a change (lower is better).
fn verdict_color(v: Verdict, dark: bool, weak: Color32) -> Color32 {
    match v {
        Verdict::Better => colors::ok(dark),
        Verdict::Worse => colors::error(dark),
        Verdict::Same => weak,
    }
}

/// Draws the section: title, notes, then the table, whose rows scroll under its header in at
/// most `rows_height` points (`f32::INFINITY`: the height left; a phone's page, which scrolls
/// as a whole, gives a box shorter than the screen, so that the header stays in sight while
/// the rows scroll). Records `metrics` (the area the table may draw in) and
/// `metrics_joint:<j>` (its header cells) for the hook.
pub fn show(ui: &mut Ui, runs: &Runs, compare: &Compare, rows_height: f32, widgets: &mut Widgets) {
    if ui.available_width() < TIGHT_WIDTH {
        // A phone: slightly smaller text and closer columns, so that the joint-3 column fits
        // the screen instead of being cut at its edge.
        let style = ui.style_mut();
        for font in style.text_styles.values_mut() {
            font.size *= TIGHT_TEXT;
        }
        style.spacing.item_spacing.x = 4.0;
    }
    let dark = ui.visuals().dark_mode;
    let weak = ui.visuals().weak_text_color();
    ui.label(RichText::new("Table 2: E_j = mean |e_j| (rad)").strong())
        .on_hover_text("E_j = (1/N) Σ √(e_j²) over the logged samples of the window (EQUATIONS.md, Table 2 metric)");
    notes(ui, runs, compare);
    for &c in &runs.scenario.controllers {
        if let Some(run) = &runs.slot(c).run {
            if let Some((t, why)) = run.diverged() {
                ui.colored_label(
                    colors::error(dark),
                    drawable(&format!(
                        "× {} diverged at t = {t:.3} s: {why}. Metrics cover [0, {t:.3} s].",
                        c.label()
                    )),
                );
            }
        }
    }
    let mono = egui::TextStyle::Monospace.resolve(ui.style());
    let digit = ui.fonts_mut(|f| f.glyph_width(&mono, '0'));
    // Every number keeps `pad` points free at the right of its cell: an italic glyph leans
    // right by a quarter of its height (epaint's slant), beyond the width it is laid out in,
    // and an exact column clips what passes its edge (the paper's rows lost their last digit).
    let pad = (ITALIC_SLANT * mono.size).ceil();
    let col_w = (digit * NUMBER_CHARS as f32).ceil() + 4.0 + pad;
    let row_h = ui.text_style_height(&egui::TextStyle::Body).max(mono.size) + 4.0;
    let right = Layout::right_to_left(Align::Center);
    let right_cell = |ui: &mut Ui, add: &mut dyn FnMut(&mut Ui)| {
        ui.with_layout(right, |ui| {
            ui.add_space(pad);
            add(ui)
        });
    };
    let rows = rows(runs, compare);
    let area = ui.available_rect_before_wrap().intersect(ui.clip_rect());
    widgets.add(ui, "metrics", area);
    let zoom = ui.ctx().zoom_factor();
    TableBuilder::new(ui)
        .id_salt("metrics-table")
        .striped(true)
        .vscroll(true)
        .auto_shrink([false, true])
        .max_scroll_height(rows_height)
        .cell_layout(Layout::left_to_right(Align::Center))
        .column(Column::auto().at_least(80.0))
        .columns(Column::exact(col_w), NJ)
        .header(row_h, |mut h| {
            h.col(|_| {});
            for j in 1..=NJ {
                let (drawn, _) = h.col(|ui| {
                    right_cell(ui, &mut |ui| {
                        ui.strong(format!("joint {j}"));
                    });
                });
                widgets.add_zoomed(zoom, &format!("metrics_joint:{j}"), drawn);
            }
        })
        .body(|mut body| {
            for r in &rows {
                body.row(row_h, |mut row| match r {
                    Row::Heading(c) => {
                        row.col(|ui| {
                            ui.label(
                                RichText::new(c.label())
                                    .color(controllers::color(*c))
                                    .strong(),
                            );
                        });
                        for _ in 0..NJ {
                            row.col(|_| {});
                        }
                    }
                    Row::Section(title, tip) => {
                        row.col(|ui| {
                            ui.label(RichText::new(*title).strong()).on_hover_text(*tip);
                        });
                        for _ in 0..NJ {
                            row.col(|_| {});
                        }
                    }
                    Row::Computing => {
                        row.col(|ui| {
                            ui.weak("computing…");
                        });
                        for _ in 0..NJ {
                            row.col(|_| {});
                        }
                    }
                    Row::Values {
                        label,
                        values,
                        weak: w,
                    } => {
                        row.col(|ui| {
                            let t = RichText::new(format!("  {label}"));
                            ui.label(if *w { t.weak().italics() } else { t });
                        });
                        for j in 0..NJ {
                            row.col(|ui| {
                                let s = values.map_or("—".into(), |v| fmt_e(v[j]));
                                let t = RichText::new(s).monospace();
                                let t = if *w { t.weak().italics() } else { t };
                                right_cell(ui, &mut |ui| {
                                    ui.label(t.clone());
                                });
                            });
                        }
                    }
                    Row::Delta {
                        values,
                        reference,
                        pct,
                    } => {
                        row.col(|ui| {
                            ui.label(if *pct {
                                "    Δ %"
                            } else {
                                "    Δ"
                            })
                            .on_hover_text(
                                "Δ: the change from the pinned reference's value (lower E is better)",
                            );
                        });
                        for j in 0..NJ {
                            let d = Delta::of(values[j], reference[j]);
                            row.col(|ui| {
                                let s = if *pct {
                                    fmt_pct(d.pct)
                                } else {
                                    fmt_delta(d.abs)
                                };
                                let color = verdict_color(d.verdict(), dark, weak);
                                right_cell(ui, &mut |ui| {
                                    ui.label(RichText::new(s.clone()).monospace().color(color))
                                        .on_hover_text(format!(
                                            "reference {}, now {}: {} ({})",
                                            fmt_e(reference[j]),
                                            fmt_e(values[j]),
                                            fmt_delta(d.abs),
                                            fmt_pct(d.pct)
                                        ));
                                });
                            });
                        }
                    }
                    Row::Text { label, tip, values } => {
                        row.col(|ui| {
                            ui.label(format!("  {label}")).on_hover_text(*tip);
                        });
                        for v in values {
                            row.col(|ui| {
                                right_cell(ui, &mut |ui| {
                                    ui.monospace(v);
                                });
                            });
                        }
                    }
                });
            }
        });
}
