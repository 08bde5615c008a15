//! The equations of each running controller (the side column's "Equations" tab), numbered as
//! in the paper (`Controller::equations`, from the law's own file), each with the gains it uses
//! as number fields that edit the same keys as their sliders (every joint when they share a
//! value; one undo step per drag), and the live values at the playback time for the joints
//! selected in the plots: s, the reaching term (`Controller::reaching`), the super-twisting
//! state v, and the torque (applied, and commanded where the actuator limit clipped it).

use crate::action::{Action, Why};
use crate::controllers;
use crate::fonts;
use crate::format::fmt_sig;
use crate::runs::Runs;
use crate::widgets::Widgets;
use egui::{RichText, Ui};
use smclab_core::controller::Controller;
use smclab_core::params::PARAMS;
use smclab_core::{ControllerId, Scenario, NJ};

/// Draws the tab: per controller of the edited scenario, its equations and gains, then the
/// values at `t` of its run (if computed).
pub fn ui(
    ui: &mut Ui,
    runs: &Runs,
    edit: &Scenario,
    joints: &[bool; NJ],
    t: f64,
    widgets: &mut Widgets,
) -> Vec<Action> {
    let mut actions = Vec::new();
    for &c in &edit.controllers {
        let head = ui.label(
            RichText::new(c.label())
                .strong()
                .color(controllers::color(c)),
        );
        widgets.add(ui, &format!("equations:{}", c.as_str()), head.rect);
        let law = edit.controller(c);
        for (n, eq) in law.equations().iter().enumerate() {
            ui.horizontal_wrapped(|ui| {
                ui.label(RichText::new(eq.text).family(fonts::math()));
                ui.weak(format!("({})", eq.source));
            });
            // The gains it uses, each once per controller (at its first equation).
            let earlier: Vec<&str> = law.equations()[..n]
                .iter()
                .flat_map(|e| e.keys.iter().copied())
                .collect();
            let keys: Vec<&str> = eq
                .keys
                .iter()
                .copied()
                .filter(|k| !earlier.contains(k))
                .collect();
            if !keys.is_empty() {
                ui.horizontal_wrapped(|ui| {
                    ui.add_space(12.0);
                    for key in keys {
                        if let Some(s) = gain_field(ui, edit, c, key, widgets) {
                            actions.push(Action::Load {
                                scenario: s,
                                why: Why::Edit,
                            });
                        }
                    }
                });
            }
        }
        live(ui, runs, c, joints, t);
        ui.add_space(6.0);
    }
    actions
}

/// One gain as a number field editing its key (all joints when they agree, else joint 1's
/// value shown and the others in the gain panel). Returns the edited scenario.
fn gain_field(
    ui: &mut Ui,
    edit: &Scenario,
    c: ControllerId,
    key: &'static str,
    widgets: &mut Widgets,
) -> Option<Scenario> {
    let spec = PARAMS.iter().find(|p| p.key == key)?;
    let mut scn = edit.clone();
    let values = scn.gains_mut(c).field_mut(key)?;
    let shared = values.iter().all(|&x| x == values[0]);
    let mut v = values[0];
    ui.label(RichText::new(format!("{} =", spec.symbol)).family(fonts::math()));
    let speed = (spec.slider.1 - spec.slider.0) / 300.0;
    let r = ui
        .add(
            egui::DragValue::new(&mut v)
                .speed(speed)
                .range(spec.slider.0..=f64::MAX)
                .max_decimals(4),
        )
        .on_hover_text(format!(
            "{key}: {}{}",
            spec.doc,
            if shared {
                String::new()
            } else {
                " (joints differ: this sets joint 1; the gain panel has all three)".into()
            }
        ));
    widgets.add(ui, &format!("eqgain:{key}"), r.rect);
    if !shared {
        ui.weak("(j1)");
    }
    if r.changed() && v != values[0] {
        if shared {
            *values = [v; NJ];
        } else {
            values[0] = v;
        }
        return Some(scn);
    }
    None
}

/// The values at `t` of `c`'s run for the selected joints.
fn live(ui: &mut Ui, runs: &Runs, c: ControllerId, joints: &[bool; NJ], t: f64) {
    let Some(run) = runs.slot(c).run.as_deref() else {
        ui.weak("(computing)");
        return;
    };
    if run.t.is_empty() {
        return;
    }
    let k = run.index_at(t);
    let law = runs.scenario.controller(c);
    let super_twisting = c == ControllerId::Ftsmc;
    ui.label(RichText::new(format!("at t = {:.3} s:", run.t[k])).small());
    for j in (0..NJ).filter(|&j| joints[j]) {
        let (s, z) = (run.s[k][j], run.z[k][j]);
        let mut values = vec![
            format!("s = {}", fmt_sig(s)),
            format!("reaching = {}", fmt_sig(law.reaching(j, s, z))),
        ];
        if super_twisting {
            values.push(format!("v = {}", fmt_sig(z)));
        }
        let mut tau = format!("τ = {} N·m", fmt_sig(run.tau[k][j]));
        if run.tau_cmd[k][j] != run.tau[k][j] {
            tau.push_str(&format!(" (commanded {})", fmt_sig(run.tau_cmd[k][j])));
        }
        values.push(tau);
        // One value per label in a wrapping row, not one line in a grid: a line wider than the
        // column would widen the side panel (and egui keeps a panel's width once grown).
        ui.horizontal_wrapped(|ui| {
            ui.spacing_mut().item_spacing.x = 14.0;
            ui.label(RichText::new(format!("joint {}", j + 1)).small().strong());
            for v in values {
                // Whole: a value that does not fit goes to the next line, never split at its
                // " = ".
                ui.add(egui::Label::new(RichText::new(v).small().monospace()).extend());
            }
        });
    }
}
