//! The paper's conditions, live (the side column's "Theory" tab): per controller and joint, when
//! the run reaches its manifold and how much of the rest it stays on it (`theory::phase`: sliding
//! iff |s| ≤ tol), when the error settles, eq. 15's finite-time bound beside them (FTSMC), and
//! eq. 23's verdict: the largest K the super-twisting gains admit, the K the run met
//! (|D|/|s|^½ over its sliding samples, D from the true and nominal plant) and a badge —
//! satisfied, violated or not applicable, with the reason on hover. Under it, the (Σ1, Σ2)
//! plane of the measured K (`sigma_plane.rs`). The proposed law (the one with super-twisting
//! gains) comes first. All of it is `smclab_core::checks::run_checks`,
//! the same as `smclab theory` prints, computed once per run (cached by run version).

use crate::action::Action;
use crate::colors;
use crate::controllers;
use crate::figures::{self, Shown};
use crate::format::fmt_sig;
use crate::runs::Runs;
use crate::ui::sigma_plane;
use crate::widgets::Widgets;
use egui::{Color32, RichText, Ui};
use smclab_core::checks::{run_checks, RunChecks};
use smclab_core::perturbation::Verdict;
use smclab_core::theory::{Eq15, DEFAULT_SLIDING_TOL};
use smclab_core::{ControllerId, Scenario, NJ};

/// The checks of the runs on screen, by controller and run version.
#[derive(Clone, Debug, Default)]
pub struct TheoryPanel {
    cache: Vec<(ControllerId, u64, RunChecks)>,
    /// The (Σ1, Σ2) plane's view when last drawn (`sigma_plane::Drawn::bounds`; the hook).
    pub plane: Option<[f64; 4]>,
}

impl TheoryPanel {
    /// The checks of the runs on screen (computed for runs not seen before, others kept).
    pub fn update(&mut self, runs: &Runs) -> &[(ControllerId, u64, RunChecks)] {
        let shown: Vec<Shown> = figures::shown(runs);
        self.cache
            .retain(|(c, v, _)| shown.iter().any(|(sc, _, sv)| sc == c && sv == v));
        for (c, run, v) in &shown {
            if !self.cache.iter().any(|(cc, vv, _)| cc == c && vv == v) {
                let law = runs.scenario.controller(*c);
                self.cache
                    .push((*c, *v, run_checks(&law, run, DEFAULT_SLIDING_TOL)));
            }
        }
        // The laws the paper's conditions are about (super-twisting gains: eqs. 15, 23) first,
        // then the others, each group in the scenario's order.
        let order = |c: &ControllerId| runs.scenario.controllers.iter().position(|x| x == c);
        self.cache
            .sort_by_key(|(c, _, rc)| (rc.joints[0].eq23.k_admissible.is_none(), order(c)));
        &self.cache
    }

    /// The checks last computed (the test hook).
    pub fn checks(&self) -> Vec<RunChecks> {
        self.cache.iter().map(|(_, _, r)| r.clone()).collect()
    }

    /// Draws the tab; `edit` is the edited scenario the plane's drag starts from, `joints` the
    /// joints selected in the plots (the plane shows the first).
    pub fn ui(
        &mut self,
        ui: &mut Ui,
        runs: &Runs,
        edit: &Scenario,
        joints: &[bool; NJ],
        widgets: &mut Widgets,
    ) -> Vec<Action> {
        let mut actions = Vec::new();
        let dark = ui.visuals().dark_mode;
        let checks = self.update(runs).to_vec();
        if checks.is_empty() {
            ui.weak("Computing the runs…");
            return actions;
        }
        ui.label(
            RichText::new(format!(
                "Sliding: |s| ≤ {DEFAULT_SLIDING_TOL}; converged: |e| < {} rad to the end.",
                fmt_sig(checks[0].2.settle_tol)
            ))
            .small(),
        );
        for (c, _, rc) in &checks {
            let head = ui.label(
                RichText::new(c.label())
                    .strong()
                    .color(controllers::color(*c)),
            );
            widgets.add(ui, &format!("theory:{}", c.as_str()), head.rect);
            egui::Grid::new(("theory-grid", c.as_str()))
                .num_columns(NJ + 1)
                .striped(true)
                .spacing([10.0, 2.0])
                .show(ui, |ui| {
                    ui.label("");
                    for j in 1..=NJ {
                        ui.strong(format!("joint {j}"));
                    }
                    ui.end_row();
                    row(ui, "reaches s = 0 at", |j| {
                        time(rc.joints[j].reaching_time).into()
                    });
                    row(ui, "sliding afterwards", |j| {
                        match rc.joints[j].sliding_fraction {
                            Some(f) => format!("{:.0} %", 100.0 * f),
                            None => "—".into(),
                        }
                        .into()
                    });
                    row(ui, "converged from", |j| {
                        time(rc.joints[j].converged_at).into()
                    });
                    if rc.joints.iter().any(|j| j.eq15.is_some()) {
                        eq15_row(ui, rc, dark);
                    }
                    if rc.joints.iter().any(|j| j.eq23.k_admissible.is_some()) {
                        row(ui, "eq. 23: K* of Σ1, Σ2", |j| {
                            rc.joints[j]
                                .eq23
                                .k_admissible
                                .map_or("—".into(), fmt_sig)
                                .into()
                        });
                        row(ui, "K the run met", |j| {
                            match &rc.joints[j].eq23.measured {
                                Some(m) => fmt_sig(m.k),
                                None => "—".into(),
                            }
                            .into()
                        });
                    }
                    ui.label("eq. 23").on_hover_text(
                        "Σ1 > 2K and Σ2 > Σ1(5KΣ1 + 4K²)/(2(Σ1 − 2K)): the super-twisting \
                         gains are proven for a perturbation |D| ≤ K|s|^½ (eq. 19) when the \
                         K the run met is below K*.",
                    );
                    for j in 0..NJ {
                        let v = &rc.joints[j].eq23.verdict;
                        let r = badge(ui, v, dark);
                        widgets.add(ui, &format!("eq23:{}:{}", c.as_str(), j + 1), r.rect);
                    }
                    ui.end_row();
                });
            if *c == ControllerId::Ftsmc {
                // Its eq. 23 plane, for the first joint shown.
                let j = (0..NJ).find(|&j| joints[j]).unwrap_or(0);
                let k = rc.joints[j].eq23.measured.map(|m| m.k);
                let drawn = sigma_plane::ui(ui, edit, j, k, widgets);
                self.plane = Some(drawn.bounds);
                if let Some(s) = drawn.edited {
                    actions.push(Action::Load {
                        scenario: s,
                        why: crate::action::Why::Edit,
                    });
                }
            }
            ui.add_space(6.0);
        }
        actions
    }
}

/// One row of the grid: its label, then one cell per joint.
fn row(ui: &mut Ui, label: &str, cell: impl Fn(usize) -> RichText) {
    ui.label(label);
    for j in 0..NJ {
        ui.label(cell(j).monospace());
    }
    ui.end_row();
}

fn time(t: Option<f64>) -> String {
    match t {
        Some(t) => format!("{} s", fmt_sig(t)),
        None => "never".into(),
    }
}

/// Eq. 15's bound T_s per joint, or "n/a" with the reason on hover.
fn eq15_row(ui: &mut Ui, rc: &RunChecks, dark: bool) {
    ui.label("eq. 15: T_s below")
        .on_hover_text("The finite-time bound of the sliding phase for |e(0)| > ϕ");
    for j in 0..NJ {
        match &rc.joints[j].eq15 {
            Some(Eq15::Bound { t1, t2, total }) => {
                ui.label(RichText::new(format!("{} s", fmt_sig(*total))).monospace())
                    .on_hover_text(format!(
                        "t1 = {} s (|e(0)| → ϕ) + t2 = {} s (ϕ → 0)",
                        fmt_sig(*t1),
                        fmt_sig(*t2)
                    ));
            }
            Some(na @ Eq15::NotApplicable { .. }) => {
                ui.label(RichText::new("n/a").color(ui.visuals().weak_text_color()))
                    .on_hover_text(na.reason().unwrap_or_default());
            }
            None => {
                ui.label(RichText::new("—").color(colors::desired(dark)));
            }
        }
    }
    ui.end_row();
}

/// The verdict as a coloured badge; the reason (or the numbers) on hover.
fn badge(ui: &mut Ui, v: &Verdict, dark: bool) -> egui::Response {
    let (fill, text) = match v {
        Verdict::Satisfied => (colors::ok(dark), "satisfied"),
        Verdict::Violated => (colors::error(dark), "violated"),
        Verdict::NotApplicable(_) => (ui.visuals().weak_text_color(), "n/a"),
    };
    let tip = match v {
        Verdict::Satisfied => "The K the run met is below K*: eq. 23 holds.".to_string(),
        Verdict::Violated => "The K the run met is at least K*: eq. 23 does not hold for \
                              this run (on the paper's arm the Coulomb friction and the \
                              disturbance do not vanish with s, so no K bounds |D|/|s|^½)."
            .to_string(),
        Verdict::NotApplicable(why) => why.clone(),
    };
    // Black on the dark theme's light fills, white on the light theme's dark ones; "n/a" is
    // only outlined.
    let on_fill = if dark { Color32::BLACK } else { Color32::WHITE };
    let na = matches!(v, Verdict::NotApplicable(_));
    egui::Frame::new()
        .fill(if na { Color32::TRANSPARENT } else { fill })
        .stroke(egui::Stroke::new(1.0, fill))
        .corner_radius(4.0)
        .inner_margin(egui::Margin::symmetric(5, 1))
        .show(ui, |ui| {
            let t = RichText::new(text).strong();
            ui.label(if na { t.color(fill) } else { t.color(on_fill) });
        })
        .response
        .on_hover_text(tip)
}
