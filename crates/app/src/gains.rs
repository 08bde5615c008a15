//! The gain panel: every key of `smclab_core::params::PARAMS` with its symbol, unit and
//! tooltip, a slider (with its own numeric entry) and a text entry in the syntax of share
//! links and the CLI (`0.6`, `pi/6`, `0.2,-0.3,0.1`). Invalid values are shown inline with the
//! reason from `Scenario::validate()`; the last valid scenario keeps running meanwhile.

use crate::colors;
use crate::hook::Hook;
use egui::{RichText, Slider, SliderClamping, TextEdit, Ui};
use smclab_core::params::{self, Group, Kind, ParamError, ParamSpec, PARAMS};
use smclab_core::scenario::FieldMut;
use smclab_core::{presets, ControllerId, Integrator, Scenario};
use std::collections::HashMap;

#[derive(Default)]
pub struct GainPanel {
    /// Text entry buffers by key.
    texts: HashMap<&'static str, String>,
    /// Syntax errors of text entries by key (the scenario keeps its previous value).
    pub parse_errors: HashMap<&'static str, String>,
    /// Keys edited per joint (else one value for all three joints).
    per_joint: HashMap<&'static str, bool>,
    /// Set when a preset was chosen or values were reset (a history entry, not an edit);
    /// taken by `work.rs` on the next frame.
    pub deliberate: bool,
}

const GROUPS: [(Group, &str); 7] = [
    (Group::Run, "Run"),
    (Group::Initial, "Initial state"),
    (
        Group::Trajectory,
        "Desired trajectory θd = c + A sin(ωt + φ)",
    ),
    (Group::Plant, "Plant: friction, disturbance, model error"),
    (Group::Smc, "SMC"),
    (Group::Nftsmc, "NFTSMC"),
    (Group::Ftsmc, "FTSMC (proposed)"),
];

fn group_controller(g: Group) -> Option<ControllerId> {
    match g {
        Group::Smc => Some(ControllerId::Smc),
        Group::Nftsmc => Some(ControllerId::Nftsmc),
        Group::Ftsmc => Some(ControllerId::Ftsmc),
        _ => None,
    }
}

/// The preset the scenario derives from (the base of the reset buttons).
pub fn base_of(scn: &Scenario) -> Scenario {
    presets::get(&scn.preset)
        .map(|p| p.scenario())
        .unwrap_or_else(Scenario::paper)
}

impl GainPanel {
    /// Forgets text buffers and syntax errors (after a reset or a preset load).
    pub fn resync(&mut self) {
        self.texts.clear();
        self.parse_errors.clear();
    }

    pub fn ui(&mut self, ui: &mut Ui, edit: &mut Scenario, errors: &[ParamError], hook: &mut Hook) {
        let zoom = ui.ctx().zoom_factor();
        let dark = ui.visuals().dark_mode;
        ui.horizontal_wrapped(|ui| {
            ui.label("Preset");
            let mut chosen = None;
            egui::ComboBox::from_id_salt("preset")
                .selected_text(edit.preset.clone())
                .show_ui(ui, |ui| {
                    for p in presets::all() {
                        if ui
                            .selectable_label(edit.preset == p.name, &p.title)
                            .on_hover_text(drawable(&p.description))
                            .clicked()
                        {
                            chosen = Some(p.scenario());
                        }
                    }
                });
            if let Some(s) = chosen {
                *edit = s;
                self.resync();
                self.deliberate = true;
            }
            let r = ui
                .button("Reset all")
                .on_hover_text("Every key back to the preset's value (the paper's Table 1)");
            hook.widget("reset_all", r.rect, zoom);
            if r.clicked() {
                *edit = base_of(edit);
                self.resync();
                self.deliberate = true;
            }
        });
        let errs_here: Vec<&ParamError> = errors
            .iter()
            .filter(|e| params::spec(&e.key).is_none())
            .collect();
        for e in errs_here {
            ui.colored_label(
                colors::error(dark),
                drawable(&format!("{}: {}", e.key, e.message)),
            );
        }
        if !errors.is_empty() || !self.parse_errors.is_empty() {
            ui.colored_label(
                colors::error(dark),
                "! Invalid values below: the plots show the last valid scenario.",
            );
        }
        ui.separator();

        for (group, title) in GROUPS {
            let ctrl = group_controller(group);
            let mut text = RichText::new(title).strong();
            if let Some(c) = ctrl {
                text = text.color(colors::controller(c));
            }
            let has_error = PARAMS.iter().filter(|p| p.group == group).any(|p| {
                errors.iter().any(|e| e.key == p.key) || self.parse_errors.contains_key(p.key)
            });
            if has_error {
                text = text.color(colors::error(dark));
            }
            let open_default = matches!(group, Group::Run | Group::Ftsmc);
            egui::CollapsingHeader::new(text).id_salt(("group", title)).default_open(open_default).open(has_error.then_some(true)).show(ui, |ui| {
                if let Some(c) = ctrl {
                    ui.horizontal(|ui| {
                        let on = edit.controllers.contains(&c);
                        if !on {
                            ui.weak("(not running)");
                        }
                        let r = ui.small_button(format!("Reset {}", c.label())).on_hover_text("This controller's gains back to the preset's values");
                        hook.widget(&format!("reset:{}", c.as_str()), r.rect, zoom);
                        if r.clicked() {
                            let base = base_of(edit);
                            self.deliberate = true;
                            match c {
                                ControllerId::Smc => edit.smc = base.smc,
                                ControllerId::Nftsmc => edit.nftsmc = base.nftsmc,
                                ControllerId::Ftsmc => edit.ftsmc = base.ftsmc,
                            }
                            for p in PARAMS.iter().filter(|p| p.group == group) {
                                self.texts.remove(p.key);
                                self.parse_errors.remove(p.key);
                            }
                        }
                    });
                }
                for spec in PARAMS.iter().filter(|p| p.group == group && p.key != "preset") {
                    self.param_row(ui, spec, edit, errors, hook, zoom, dark);
                }
                if group == Group::Ftsmc {
                    let phi = edit.ftsmc.phi();
                    let txt = if phi.iter().all(|x| x.is_finite()) {
                        format!("φ = (γ2/γ1)^(1/(1−α)) = {}  (derived)", fmt_j3(&phi))
                    } else {
                        "φ = (γ2/γ1)^(1/(1−α)) is not finite (derived)".to_string()
                    };
                    ui.label(RichText::new(txt).italics()).on_hover_text("The error at which the manifold's blend A(e), B(e) crosses over from the linear to the terminal part; never set directly.");
                }
            });
        }
    }

    fn param_row(
        &mut self,
        ui: &mut Ui,
        spec: &'static ParamSpec,
        edit: &mut Scenario,
        errors: &[ParamError],
        hook: &mut Hook,
        zoom: f32,
        dark: bool,
    ) {
        let key = spec.key;
        let tooltip = drawable(&format!(
            "{}\n\nkey: {}{}",
            spec.doc,
            key,
            if spec.unit.is_empty() {
                String::new()
            } else {
                format!("   unit: {}", spec.unit)
            }
        ));
        let name = if spec.symbol.is_empty() {
            key.to_string()
        } else {
            drawable(spec.symbol)
        };
        ui.push_id(key, |ui| {
            match spec.kind {
                Kind::Text => {
                    self.text_row(ui, spec, edit, &tooltip, hook, zoom);
                    for e in errors.iter().filter(|e| e.key == key) {
                        ui.colored_label(
                            colors::error(dark),
                            format!("! {}", drawable(&e.message)),
                        );
                    }
                }
                Kind::Scalar | Kind::Joint => {
                    let differ = match edit.field_mut(key) {
                        Some(FieldMut::Joint(v)) => !(v[0] == v[1] && v[1] == v[2]),
                        _ => false,
                    };
                    let per_joint = *self.per_joint.entry(key).or_insert(differ);
                    let mut per_joint_new = per_joint;
                    ui.horizontal(|ui| {
                        let label = ui
                            .label(RichText::new(&name).strong())
                            .on_hover_text(&tooltip);
                        hook.widget(&format!("label:{key}"), label.rect, zoom);
                        if !spec.unit.is_empty() {
                            ui.weak(format!("[{}]", spec.unit)).on_hover_text(&tooltip);
                        }
                        // Text entry in the key's own syntax.
                        let current = edit.get(key).unwrap_or_default();
                        let buf = self.texts.entry(key).or_insert_with(|| current.clone());
                        let r = ui
                            .add(
                                TextEdit::singleline(buf)
                                    .desired_width(110.0)
                                    .hint_text(key),
                            )
                            .on_hover_text(&tooltip);
                        hook.widget(&format!("text:{key}"), r.rect, zoom);
                        let commit = r.lost_focus();
                        if commit {
                            let text = buf.clone();
                            match edit.set(key, &text) {
                                Ok(()) => {
                                    self.parse_errors.remove(key);
                                }
                                Err(e) => {
                                    self.parse_errors.insert(key, e.message);
                                }
                            }
                        }
                        if !r.has_focus() && !self.parse_errors.contains_key(key) {
                            if let Some(b) = self.texts.get_mut(key) {
                                *b = edit.get(key).unwrap_or_default();
                            }
                        }
                        if spec.kind == Kind::Joint {
                            ui.checkbox(&mut per_joint_new, "per joint").on_hover_text(
                                "Off: one value for all three joints. On: a value per joint.",
                            );
                        }
                    });
                    if per_joint_new != per_joint {
                        self.per_joint.insert(key, per_joint_new);
                        if !per_joint_new {
                            if let Some(FieldMut::Joint(v)) = edit.field_mut(key) {
                                *v = [v[0]; 3];
                            }
                        }
                    }
                    let mut changed = false;
                    let integer = matches!(key, "nftsmc.l" | "nftsmc.q");
                    ui.spacing_mut().slider_width = (ui.available_width() - 150.0).max(60.0);
                    match edit.field_mut(key) {
                        Some(FieldMut::Number(x)) => {
                            let r = ui.add(make_slider(x, spec, "", integer));
                            hook.widget(&format!("slider:{key}"), r.rect, zoom);
                            changed |= r.changed();
                        }
                        Some(FieldMut::Joint(v)) if per_joint_new => {
                            for j in 0..3 {
                                let r = ui.add(make_slider(
                                    &mut v[j],
                                    spec,
                                    &format!("joint {}", j + 1),
                                    integer,
                                ));
                                hook.widget(&format!("slider:{key}:{}", j + 1), r.rect, zoom);
                                changed |= r.changed();
                            }
                        }
                        Some(FieldMut::Joint(v)) => {
                            let mut x = v[0];
                            let r = ui.add(make_slider(&mut x, spec, "all joints", integer));
                            hook.widget(&format!("slider:{key}"), r.rect, zoom);
                            if r.changed() {
                                *v = [x; 3];
                                changed = true;
                            }
                        }
                        _ => {}
                    }
                    if changed {
                        self.parse_errors.remove(key);
                    }
                    if let Some(msg) = self.parse_errors.get(key) {
                        ui.colored_label(colors::error(dark), format!("! {}", drawable(msg)));
                    }
                    for e in errors.iter().filter(|e| e.key == key) {
                        ui.colored_label(
                            colors::error(dark),
                            format!("! {}", drawable(&e.message)),
                        );
                    }
                }
            }
        });
    }

    fn text_row(
        &mut self,
        ui: &mut Ui,
        spec: &'static ParamSpec,
        edit: &mut Scenario,
        tooltip: &str,
        hook: &mut Hook,
        zoom: f32,
    ) {
        match spec.key {
            "controllers" => {
                ui.horizontal_wrapped(|ui| {
                    ui.label("Controllers").on_hover_text(tooltip);
                    for c in ControllerId::ALL {
                        let mut on = edit.controllers.contains(&c);
                        let r = ui.checkbox(
                            &mut on,
                            RichText::new(c.label())
                                .color(colors::controller(c))
                                .strong(),
                        );
                        hook.widget(&format!("controller:{}", c.as_str()), r.rect, zoom);
                        if r.changed() {
                            if on {
                                edit.controllers.push(c);
                                edit.controllers.sort();
                            } else {
                                edit.controllers.retain(|x| *x != c);
                            }
                        }
                    }
                });
            }
            "integrator" => {
                ui.horizontal(|ui| {
                    ui.label("Integrator").on_hover_text(tooltip);
                    egui::ComboBox::from_id_salt("integrator")
                        .selected_text(edit.integrator.as_str())
                        .show_ui(ui, |ui| {
                            for i in Integrator::ALL {
                                ui.selectable_value(&mut edit.integrator, i, i.as_str());
                            }
                        });
                });
            }
            _ => {}
        }
    }
}

/// Text from the core made drawable with egui's built-in fonts (no combining dot, no ϖ/ϕ
/// glyphs there): θ̇ → θ', θ̈ → θ'', M̂ → M^, ė → ė (precomposed), ϕ → φ, ϖ → varpi,
/// ⁻¹ → ^-1, arrows spelled.
pub fn drawable(s: &str) -> String {
    s.replace("θ\u{307}", "θ'")
        .replace("e\u{307}", "\u{117}")
        .replace('\u{307}', "'")
        .replace('\u{308}', "''")
        .replace('\u{302}', "^")
        .replace('ϕ', "φ")
        .replace('ϖ', "varpi ")
        .replace("⁻¹", "^-1")
        .replace('⁻', "^-")
        .replace('→', "->")
        .replace('←', "<-")
}

/// Three numbers, or one when they agree.
pub fn fmt_j3(v: &[f64; 3]) -> String {
    if v[0] == v[1] && v[1] == v[2] {
        fmt_sig(v[0])
    } else {
        format!("{}, {}, {}", fmt_sig(v[0]), fmt_sig(v[1]), fmt_sig(v[2]))
    }
}

/// A number with 3 significant digits (scientific form when very small or large).
pub fn fmt_sig(x: f64) -> String {
    if !x.is_finite() {
        return "—".into();
    }
    let a = x.abs();
    if a == 0.0 {
        return "0".into();
    }
    if !(1e-3..1e5).contains(&a) {
        return format!("{x:.2e}");
    }
    let decimals = (2 - a.log10().floor() as i32).max(0) as usize;
    format!("{x:.decimals$}")
}

fn make_slider<'a>(v: &'a mut f64, spec: &ParamSpec, label: &str, integer: bool) -> Slider<'a> {
    let (lo, hi) = spec.slider;
    let mut s = Slider::new(v, lo..=hi)
        .logarithmic(spec.log)
        .clamping(SliderClamping::Never)
        .custom_parser(|t| params::parse_number(t).ok())
        .text(label.to_string());
    if integer {
        s = s.step_by(1.0);
    } else if !spec.log {
        s = s.max_decimals(4);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits() {
        assert_eq!(fmt_sig(0.0077864), "0.00779");
        assert_eq!(fmt_sig(0.011943), "0.0119");
        assert_eq!(fmt_sig(183.42), "183");
        assert_eq!(fmt_sig(2.5), "2.50");
        assert_eq!(fmt_sig(3.2e-7), "3.20e-7");
        assert_eq!(fmt_sig(f64::NAN), "—");
    }

    #[test]
    fn drawable_text() {
        assert_eq!(drawable("θ\u{307}(0)"), "θ'(0)");
        assert_eq!(drawable("e\u{307}"), "\u{117}");
        assert_eq!(drawable("ϖ⁻¹"), "varpi ^-1");
    }
}
