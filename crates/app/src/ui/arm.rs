//! The arm panel: one arm per controller in its colour at the playback time, the desired pose
//! as a translucent arm, end-effector trails, and the legend. The wgpu 3D view of
//! `smclab-arm3d` when eframe has a wgpu render state, else the painter view (`arm_view.rs`).

use crate::arm_view::{ArmPose, PainterView};
use crate::colors;
use crate::controllers;
use crate::runs::Runs;
use crate::widgets::Widgets;
use egui::{Color32, RichText, Ui, Vec2};
use smclab_core::kinematics::end_effector;

/// Seconds of end-effector trail behind each arm.
pub const TRAIL_S: f64 = 4.0;

/// An end-effector trail: colour and world points (m).
type Trail = (Color32, Vec<[f64; 3]>);

#[derive(Default)]
pub struct ArmPanel {
    painter_view: PainterView,
    /// The wgpu 3D view (None when eframe runs without a wgpu render state).
    pub arm3d: Option<smclab_arm3d::Arm3dView>,
}

/// The arms at time `t`: one per controller with a run, and the desired pose.
fn scene(runs: &Runs, t: f64, dark: bool) -> (Vec<ArmPose>, Vec<Trail>) {
    let mut arms = Vec::new();
    let mut trails = Vec::new();
    for &c in &runs.scenario.controllers {
        if let Some(r) = &runs.slot(c).run {
            if r.is_empty() {
                continue;
            }
            let k = r.index_at(t);
            arms.push(ArmPose {
                q: r.q[k],
                color: controllers::color(c),
                translucent: false,
            });
            let k0 = r.index_at(t - TRAIL_S);
            let stride = ((k - k0) / 120).max(1);
            let mut pts: Vec<[f64; 3]> = (k0..=k)
                .step_by(stride)
                .map(|i| end_effector(&r.q[i]))
                .map(|p| [p.x, p.y, p.z])
                .collect();
            let last = end_effector(&r.q[k]);
            pts.push([last.x, last.y, last.z]);
            trails.push((controllers::color(c), pts));
        }
    }
    let qd = runs.scenario.traj.at(t).q;
    arms.push(ArmPose {
        q: qd,
        color: colors::desired(dark),
        translucent: true,
    });
    (arms, trails)
}

impl ArmPanel {
    /// Draws the legend and, below it, the arms, all in `size`: the legend takes its rows first,
    /// so it never covers the arm. Returns which view drew (`wgpu` or `painter`).
    pub fn ui(
        &mut self,
        ui: &mut Ui,
        runs: &Runs,
        t: f64,
        size: Vec2,
        widgets: &mut Widgets,
    ) -> &'static str {
        let dark = ui.visuals().dark_mode;
        let (arms, trails) = scene(runs, t, dark);
        let top = ui.cursor().top();
        let legend = ui.horizontal_wrapped(|ui| {
            ui.set_max_width(size.x);
            if self.arm3d.is_none() && ui.small_button("Reset view").clicked() {
                self.painter_view.reset();
            }
            for &c in &runs.scenario.controllers {
                ui.label(
                    RichText::new(format!("— {}", c.label()))
                        .color(controllers::color(c))
                        .strong(),
                );
            }
            ui.label(RichText::new("— desired").color(colors::desired(dark)));
            ui.weak("drag: orbit · wheel/pinch: zoom");
        });
        widgets.add(ui, "arm_legend", legend.response.rect);
        let used = ui.cursor().top() - top;
        let size = Vec2::new(size.x, (size.y - used).max(100.0));
        let (resp, kind) = if let Some(view) = self.arm3d.as_mut() {
            // The wgpu view (crates/arm3d): depth-tested, lit, with its own reset button.
            let scene = smclab_arm3d::Scene {
                arms: arms
                    .iter()
                    .map(|a| smclab_arm3d::ArmPose {
                        q: a.q,
                        color: smclab_arm3d::rgba(a.color),
                        ghost: a.translucent,
                    })
                    .collect(),
                trails: trails
                    .iter()
                    .map(|(c, pts)| smclab_arm3d::Trail {
                        points: pts
                            .iter()
                            .map(|p| [p[0] as f32, p[1] as f32, p[2] as f32])
                            .collect(),
                        color: smclab_arm3d::rgba(*c),
                    })
                    .collect(),
            };
            (view.ui_sized(ui, &scene, size), "wgpu")
        } else {
            (self.painter_view.ui(ui, size, &arms, &trails), "painter")
        };
        widgets.add(ui, "arm", resp.rect);
        kind
    }
}
