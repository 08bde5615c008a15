//! The metrics table: Table 2's E_j per controller (current horizon, 10 s, 30 s) beside the
//! paper's printed values when the paper preset is loaded, then convergence time, steady-state
//! max |e|, torque variation and peak torque; a diverged run is flagged with its time and reason.

use crate::colors;
use crate::gains::fmt_sig;
use crate::runs::Runs;
use egui::{RichText, Ui};
use smclab_core::{paper, ControllerId, NJ};

fn j3(v: &[f64; NJ]) -> String {
    format!("{} / {} / {}", fmt_sig(v[0]), fmt_sig(v[1]), fmt_sig(v[2]))
}

pub fn show(ui: &mut Ui, runs: &Runs) {
    let dark = ui.visuals().dark_mode;
    let scn = &runs.scenario;
    let is_paper = scn.preset == "paper";
    let t_end = scn.t_end;
    ui.label(RichText::new("Table 2: E_j = mean |e_j| (rad), joints 1 / 2 / 3").strong())
        .on_hover_text("E_j = (1/N) Σ √(e_j²) over the logged samples of [0, T] (EQUATIONS.md, Table 2 metric)");
    egui::ScrollArea::horizontal().id_salt("table2").show(ui, |ui| {
        egui::Grid::new("table2-grid").striped(true).num_columns(4).spacing([14.0, 4.0]).show(ui, |ui| {
            ui.strong("");
            ui.strong(format!("[0, {} s]", fmt_sig(t_end)));
            ui.strong("[0, 10 s]");
            ui.strong("[0, 30 s]");
            ui.end_row();
            for &c in &scn.controllers {
                let s = runs.slot(c);
                ui.label(RichText::new(c.label()).color(colors::controller(c)).strong());
                ui.monospace(s.summary.as_ref().map_or("…".into(), |m| j3(&m.mean_abs_error)));
                ui.monospace(s.e10.map_or("—".into(), |v| j3(&v)));
                ui.monospace(s.e30.map_or("—".into(), |v| j3(&v)));
                ui.end_row();
                if is_paper {
                    ui.label(RichText::new(format!("  paper {}", short(c))).weak().italics());
                    ui.weak("");
                    ui.label(RichText::new(paper::table2(c, 10).map_or("—".into(), |v| j3(&v))).weak().monospace());
                    ui.label(RichText::new(paper::table2(c, 30).map_or("—".into(), |v| j3(&v))).weak().monospace());
                    ui.end_row();
                }
            }
        });
    });
    if is_paper {
        ui.weak("Paper rows: the values printed in Table 2 (its unstated θ(0) accounts for most of the 5–14 % gap).");
    }
    ui.add_space(6.0);
    ui.label(RichText::new("Behaviour (joints 1 / 2 / 3)").strong());
    egui::ScrollArea::horizontal().id_salt("behaviour").show(ui, |ui| {
        egui::Grid::new("behaviour-grid").striped(true).num_columns(5).spacing([14.0, 4.0]).show(ui, |ui| {
            ui.strong("");
            ui.strong("convergence (s)").on_hover_text("Time after which |e_j| stays below 1e-3 rad");
            ui.strong("steady max |e| (rad)").on_hover_text("max |e_j| over the steady-state window (the last 10 s for T ≥ 20 s, else the last third)");
            ui.strong("Σ|Δτ| (N·m)").on_hover_text("Total variation of τ_j over [0, T]: chattering shows here");
            ui.strong("peak |τ| (N·m)");
            ui.end_row();
            for &c in &scn.controllers {
                let s = runs.slot(c);
                ui.label(RichText::new(c.label()).color(colors::controller(c)).strong());
                match &s.summary {
                    Some(m) => {
                        let st: Vec<String> = m.settling_time.iter().map(|t| t.map_or("never".into(), fmt_sig)).collect();
                        ui.monospace(st.join(" / "));
                        ui.monospace(j3(&m.steady_max_abs_error));
                        ui.monospace(j3(&m.torque_total_variation));
                        ui.monospace(j3(&m.peak_torque));
                    }
                    None => {
                        for _ in 0..4 {
                            ui.monospace("…");
                        }
                    }
                }
                ui.end_row();
            }
        });
    });
    for &c in &scn.controllers {
        let s = runs.slot(c);
        if let Some(run) = &s.run {
            if let Some((t, why)) = run.diverged() {
                ui.colored_label(colors::error(dark), crate::gains::drawable(&format!("× {} diverged at t = {t:.3} s: {why}. Metrics cover [0, {t:.3} s].", c.label())));
            }
        }
    }
}

fn short(c: ControllerId) -> &'static str {
    match c {
        ControllerId::Smc => "SMC",
        ControllerId::Nftsmc => "NFTSMC",
        ControllerId::Ftsmc => "FTSMC",
    }
}
