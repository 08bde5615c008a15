//! The metrics table: Table 2's E_j per controller (current horizon, 10 s, 30 s) beside the
//! paper's printed values when the paper preset is loaded, then convergence time, steady-state
//! max |e|, torque variation and peak torque; a diverged run is flagged with its time and reason.
//! Long format (one row per controller and quantity, one column per joint) so it stays narrow.

use crate::colors;
use crate::controllers;
use crate::format::{drawable, fmt_sig};
use crate::runs::Runs;
use egui::{RichText, Ui};
use smclab_core::{paper, NJ};

fn cells(ui: &mut Ui, v: Option<[f64; NJ]>, weak: bool) {
    for j in 0..NJ {
        let s = v.map_or("—".to_string(), |v| fmt_sig(v[j]));
        let t = RichText::new(s).monospace();
        ui.label(if weak { t.weak().italics() } else { t });
    }
}

pub fn show(ui: &mut Ui, runs: &Runs) {
    let dark = ui.visuals().dark_mode;
    let scn = &runs.scenario;
    let is_paper = scn.preset == "paper";
    let t_end = scn.t_end;
    ui.label(RichText::new("Table 2: E_j = mean |e_j| (rad)").strong())
        .on_hover_text("E_j = (1/N) Σ √(e_j²) over the logged samples of the window (EQUATIONS.md, Table 2 metric)");
    egui::Grid::new("table2-grid")
        .striped(true)
        .num_columns(5)
        .spacing([12.0, 3.0])
        .show(ui, |ui| {
            ui.strong("");
            ui.strong("window");
            for j in 1..=NJ {
                ui.strong(format!("E{j}"));
            }
            ui.end_row();
            for &c in &scn.controllers {
                let s = runs.slot(c);
                let name = RichText::new(c.label())
                    .color(controllers::color(c))
                    .strong();
                let mut first = true;
                let mut label = |ui: &mut Ui| {
                    if std::mem::take(&mut first) {
                        ui.label(name.clone());
                    } else {
                        ui.label("");
                    }
                };
                if (t_end - 10.0).abs() > 1e-9 && (t_end - 30.0).abs() > 1e-9 {
                    label(ui);
                    ui.label(format!("[0, {} s]", fmt_sig(t_end)));
                    cells(ui, s.summary.as_ref().map(|m| m.mean_abs_error), false);
                    ui.end_row();
                }
                for (w, v, p) in [
                    (10, s.e10, paper::table2(c, 10)),
                    (30, s.e30, paper::table2(c, 30)),
                ] {
                    label(ui);
                    ui.label(format!("[0, {w} s]"));
                    cells(ui, v, false);
                    ui.end_row();
                    if is_paper {
                        label(ui);
                        ui.label(RichText::new(format!("paper, {w} s")).weak().italics());
                        cells(ui, p, true);
                        ui.end_row();
                    }
                }
            }
        });
    if is_paper {
        ui.weak("Paper rows: the values printed in Table 2; its unstated θ(0) accounts for most of the 5–14 % gap.");
    }
    ui.add_space(6.0);
    ui.label(RichText::new("Behaviour").strong());
    egui::Grid::new("behaviour-grid").striped(true).num_columns(5).spacing([12.0, 3.0]).show(ui, |ui| {
        ui.strong("");
        ui.strong("");
        for j in 1..=NJ {
            ui.strong(format!("joint {j}"));
        }
        ui.end_row();
        for &c in &scn.controllers {
            let s = runs.slot(c);
            let Some(m) = &s.summary else {
                ui.label(RichText::new(c.label()).color(controllers::color(c)).strong());
                ui.label("computing…");
                ui.end_row();
                continue;
            };
            let rows: [(&str, &str, [String; NJ]); 4] = [
                ("convergence (s)", "Time after which |e_j| stays below 1e-3 rad for good", m.settling_time.map(|t| t.map_or("never".into(), fmt_sig))),
                ("steady max |e| (rad)", "max |e_j| over the steady-state window (the last 10 s for T ≥ 20 s, else the last third)", m.steady_max_abs_error.map(fmt_sig)),
                ("Σ|Δτ| (N·m)", "Total variation of τ_j over the run: chattering shows here", m.torque_total_variation.map(fmt_sig)),
                ("peak |τ| (N·m)", "max |τ_j| over the run", m.peak_torque.map(fmt_sig)),
            ];
            for (i, (what, tip, vals)) in rows.into_iter().enumerate() {
                if i == 0 {
                    ui.label(RichText::new(c.label()).color(controllers::color(c)).strong());
                } else {
                    ui.label("");
                }
                ui.label(what).on_hover_text(tip);
                for v in vals {
                    ui.monospace(v);
                }
                ui.end_row();
            }
        }
    });
    for &c in &scn.controllers {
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
}
