//! The gain panel: every key of `smclab_core::params::PARAMS` with its symbol, unit and
//! tooltip, a slider (with its own numeric entry) and a text entry in the syntax of share
//! links and the CLI (`0.6`, `pi/6`, `0.2,-0.3,0.1`). Invalid values are shown inline with the
//! reason from `Scenario::validate()`; the last valid scenario keeps running meanwhile.
//!
//! The panel edits a copy of the scenario and returns what it wants as actions: the copy as
//! an edit, a preset or a reset.

use super::gain_entry;
use crate::action::{Action, Why};
use crate::colors;
use crate::controllers;
use crate::format::{drawable, fmt_j3};
use crate::widgets::Widgets;
use egui::{RichText, Slider, SliderClamping, Ui};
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
    /// The width of the "per joint" checkbox as last drawn (points; 0 before the first), which
    /// a widened entry leaves room for in its row.
    per_joint_width: f32,
}

/// The label of the checkbox after a per-joint key's entry.
const PER_JOINT: &str = "per joint";

/// The groups that are not a controller's, in panel order; each controller's group follows
/// (its heading from `controllers.rs`).
const SCENARIO_GROUPS: [(Group, &str); 5] = [
    (Group::Run, "Run"),
    (Group::Initial, "Initial state"),
    (
        Group::Trajectory,
        "Desired trajectory θd = c + A sin(ωt + φ)",
    ),
    (Group::Plant, "Plant: friction, disturbance, model error"),
    (
        Group::Hardware,
        // One line in the default panel of a 1280-pixel screen (its rows name each).
        "Beyond the paper: limits, sampling, noise",
    ),
];

fn groups() -> impl Iterator<Item = (Group, &'static str)> {
    SCENARIO_GROUPS
        .into_iter()
        .chain(ControllerId::ALL.into_iter().map(|c| {
            let s = controllers::style(c);
            (s.group, s.heading)
        }))
}

/// The preset the scenario derives from (the base of the reset buttons; the paper's for an
/// unknown preset).
pub fn base_of(scn: &Scenario) -> Scenario {
    presets::base(&scn.preset).unwrap_or_else(Scenario::paper)
}

impl GainPanel {
    /// Forgets text buffers and syntax errors (after a reset or a preset load).
    pub fn resync(&mut self) {
        self.texts.clear();
        self.parse_errors.clear();
    }

    /// Forgets the text buffers and syntax errors of one controller's gains (its reset).
    pub fn resync_controller(&mut self, c: ControllerId) {
        let group = controllers::style(c).group;
        for p in PARAMS.iter().filter(|p| p.group == group) {
            self.texts.remove(p.key);
            self.parse_errors.remove(p.key);
        }
    }

    /// Draws the panel for `current`; returns the changes asked for.
    pub fn ui(
        &mut self,
        ui: &mut Ui,
        current: &Scenario,
        errors: &[ParamError],
        widgets: &mut Widgets,
    ) -> Vec<Action> {
        let mut actions = Vec::new();
        let mut draft = current.clone();
        let edit = &mut draft;
        self.draw(ui, edit, errors, widgets, &mut actions);
        if actions.is_empty() && draft != *current {
            actions.push(Action::Load {
                scenario: draft,
                why: Why::Edit,
            });
        }
        actions
    }

    fn draw(
        &mut self,
        ui: &mut Ui,
        edit: &mut Scenario,
        errors: &[ParamError],
        widgets: &mut Widgets,
        actions: &mut Vec<Action>,
    ) {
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
                actions.push(Action::Load {
                    scenario: s,
                    why: Why::Preset,
                });
            }
            let r = ui
                .button("Reset all")
                .on_hover_text("Every key back to the preset's value (the paper's Table 1)");
            widgets.add(ui, "reset_all", r.rect);
            if r.clicked() {
                actions.push(Action::Load {
                    scenario: base_of(edit),
                    why: Why::Reset(None),
                });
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

        for (group, title) in groups() {
            let ctrl = controllers::of_group(group);
            let mut text = RichText::new(title).strong();
            if let Some(c) = ctrl {
                text = text.color(controllers::color(c));
            }
            let has_error = PARAMS.iter().filter(|p| p.group == group).any(|p| {
                errors.iter().any(|e| e.key == p.key) || self.parse_errors.contains_key(p.key)
            });
            if has_error {
                text = text.color(colors::error(dark));
            }
            let open_default = matches!(group, Group::Run | Group::Gains(ControllerId::Ftsmc));
            // egui 0.37's CollapsingHeader lays its text out on one line (`TextWrapMode::Extend`),
            // so a long heading ran past a phone's edge and was cut there. A galley laid out here
            // at the width the header gives its text wraps instead (the header keeps its click,
            // its icon and its accessible name).
            let wrap_width = ui.available_width() - ui.spacing().indent;
            let text = egui::WidgetText::from(text).into_galley(
                ui,
                Some(egui::TextWrapMode::Wrap),
                wrap_width,
                egui::TextStyle::Button,
            );
            egui::CollapsingHeader::new(text).id_salt(("group", title)).default_open(open_default).open(has_error.then_some(true)).show(ui, |ui| {
                if let Some(c) = ctrl {
                    ui.horizontal(|ui| {
                        let on = edit.controllers.contains(&c);
                        if !on {
                            ui.weak("(not running)");
                        }
                        let r = ui.small_button(format!("Reset {}", c.label())).on_hover_text("This controller's gains back to the preset's values");
                        widgets.add(ui, &format!("reset:{}", c.as_str()), r.rect);
                        if r.clicked() {
                            actions.push(Action::Load {
                                scenario: controllers::with_gains_of(edit.clone(), &base_of(edit), c),
                                why: Why::Reset(Some(c)),
                            });
                        }
                    });
                }
                for spec in PARAMS.iter().filter(|p| p.group == group && p.key != "preset") {
                    self.param_row(ui, spec, edit, errors, widgets, dark);
                }
                if group == Group::Gains(ControllerId::Ftsmc) {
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
        widgets: &mut Widgets,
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
                    self.text_row(ui, spec, edit, &tooltip, widgets);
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
                        widgets.add(ui, &format!("label:{key}"), label.rect);
                        if !spec.unit.is_empty() {
                            ui.weak(format!("[{}]", spec.unit)).on_hover_text(&tooltip);
                        }
                        // Text entry in the key's own syntax.
                        let current = edit.get(key).unwrap_or_default();
                        // The entry's room: the row's rest, less the "per joint" checkbox.
                        let after = (spec.kind == Kind::Joint).then_some(self.per_joint_width);
                        let room = gain_entry::room(ui, after);
                        let shown = gain_entry::fitted(ui, &current, room);
                        let buf = self.texts.entry(key).or_insert_with(|| shown.clone());
                        let entry =
                            gain_entry::show(ui, buf, &current, &shown, &tooltip, key, room);
                        let r = entry.response;
                        widgets.add(ui, &format!("text:{key}"), r.rect);
                        let committed = entry.commit.is_some();
                        if let Some(text) = entry.commit {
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
                                *b = if committed {
                                    // The value may have changed.
                                    gain_entry::fitted(ui, &edit.get(key).unwrap_or_default(), room)
                                } else {
                                    shown
                                };
                            }
                        }
                        if spec.kind == Kind::Joint {
                            let c = ui.checkbox(&mut per_joint_new, PER_JOINT).on_hover_text(
                                "Off: one value for all three joints. On: a value per joint.",
                            );
                            self.per_joint_width = c.rect.width();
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
                            widgets.add(ui, &format!("slider:{key}"), r.rect);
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
                                widgets.add(ui, &format!("slider:{key}:{}", j + 1), r.rect);
                                changed |= r.changed();
                            }
                        }
                        Some(FieldMut::Joint(v)) => {
                            let mut x = v[0];
                            let r = ui.add(make_slider(&mut x, spec, "all joints", integer));
                            widgets.add(ui, &format!("slider:{key}"), r.rect);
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
        widgets: &mut Widgets,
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
                                .color(controllers::color(c))
                                .strong(),
                        );
                        widgets.add(ui, &format!("controller:{}", c.as_str()), r.rect);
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
