//! Native demo of the 3D view: two arms, a ghost at the "desired" pose and end-effector trails.
//!
//!     cargo run -p smclab-arm3d --example demo
//!
//! Environment: `DEMO_Q="q1,q2,q3"` fixes the desired pose (rad) instead of animating it;
//! `DEMO_SECONDS=n` closes the window after n seconds (for screenshots under Xvfb);
//! `DEMO_LIGHT=1` uses the light theme; `DEMO_SPREAD=0` puts both arms exactly at the desired
//! pose; `DEMO_SIDE=1` looks along +y from the side (for checking proportions).

use smclab_arm3d::{Arm3dView, ArmPose, Scene, Trail};
use smclab_core::kinematics::end_effector;

struct Demo {
    view: Arm3dView,
    fixed: Option<[f64; 3]>,
    t0: std::time::Instant,
    quit_after: Option<f64>,
    spread: f64,
    trails: [Vec<[f32; 3]>; 2],
    scene: Scene,
}

fn desired(t: f64) -> [f64; 3] {
    [
        0.6 * (0.5 * t).sin(),
        -0.35 + 0.3 * (0.7 * t).sin(),
        0.4 * (0.9 * t).cos(),
    ]
}

impl eframe::App for Demo {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let t = self.t0.elapsed().as_secs_f64();
        if self.quit_after.is_some_and(|s| t > s) {
            ui.ctx().send_viewport_cmd(egui::ViewportCommand::Close);
        }
        let qd = self.fixed.unwrap_or_else(|| desired(t));
        // Two "controllers": one lagging, one offset.
        let k = self.spread;
        let q_a = self.fixed.map_or_else(
            || desired(t - 0.25 * k),
            |q| [q[0] + 0.25 * k, q[1] + 0.15 * k, q[2] - 0.2 * k],
        );
        let q_b = self.fixed.map_or_else(
            || desired(t - 0.6 * k).map(|x| (1.0 - 0.1 * k) * x),
            |q| [q[0] - 0.35 * k, q[1] - 0.1 * k, q[2] + 0.3 * k],
        );
        let colors = [[0.95, 0.45, 0.15, 1.0], [0.2, 0.6, 0.95, 1.0]];
        if self.fixed.is_some() && self.trails[0].is_empty() {
            // A still pose: show the path each arm came along (joint 1 swept, joint 2 bobbing).
            for (trail, q) in self.trails.iter_mut().zip([q_a, q_b]) {
                for k in 0..=600 {
                    let s = k as f64 / 600.0 - 1.0;
                    let qq = [q[0] + 0.9 * s, q[1] + 0.15 * (6.0 * s).sin(), q[2]];
                    let p = end_effector(&qq);
                    trail.push([p.x as f32, p.y as f32, p.z as f32]);
                }
            }
        } else if self.fixed.is_none() {
            for (trail, q) in self.trails.iter_mut().zip([q_a, q_b]) {
                let p = end_effector(&q);
                trail.push([p.x as f32, p.y as f32, p.z as f32]);
                if trail.len() > 20_000 {
                    trail.drain(..10_000);
                }
            }
        }
        self.scene.arms.clear();
        self.scene.arms.push(ArmPose {
            q: q_a,
            color: colors[0],
            ghost: false,
        });
        self.scene.arms.push(ArmPose {
            q: q_b,
            color: colors[1],
            ghost: false,
        });
        self.scene.arms.push(ArmPose {
            q: [f64::NAN, 0.0, 0.0],
            color: [1.0, 0.0, 1.0, 1.0],
            ghost: false,
        });
        self.scene.arms.push(ArmPose {
            q: qd,
            color: [0.9, 0.95, 1.0, 1.0],
            ghost: true,
        });
        self.scene.trails.resize_with(2, Trail::default);
        for (k, tr) in self.scene.trails.iter_mut().enumerate() {
            tr.points.clear();
            tr.points.extend_from_slice(&self.trails[k]);
            tr.color = colors[k];
        }

        egui::Panel::top("top").show(ui, |ui| {
            ui.horizontal(|ui| {
                ui.heading("smclab-arm3d demo");
                ui.label(format!(
                    "qd = [{:.2}, {:.2}, {:.2}] rad",
                    qd[0], qd[1], qd[2]
                ));
                if ui.button("Reset view").clicked() {
                    self.view.camera.reset();
                }
            });
        });
        egui::CentralPanel::default().show(ui, |ui| {
            self.view.ui(ui, &self.scene);
        });
        ui.ctx().request_repaint();
    }
}

fn main() -> eframe::Result {
    let fixed = std::env::var("DEMO_Q").ok().and_then(|s| {
        let v: Vec<f64> = s.split(',').filter_map(|x| x.trim().parse().ok()).collect();
        (v.len() == 3).then(|| [v[0], v[1], v[2]])
    });
    let quit_after = std::env::var("DEMO_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok());
    let light = std::env::var("DEMO_LIGHT").is_ok_and(|s| s == "1");
    let side = std::env::var("DEMO_SIDE").is_ok_and(|s| s == "1");
    let spread = std::env::var("DEMO_SPREAD")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1.0);
    let options = eframe::NativeOptions {
        renderer: eframe::Renderer::Wgpu,
        depth_buffer: smclab_arm3d::DEPTH_BUFFER_BITS,
        viewport: egui::ViewportBuilder::default().with_inner_size([1000.0, 700.0]),
        ..Default::default()
    };
    eframe::run_native(
        "smclab-arm3d demo",
        options,
        Box::new(move |cc| {
            cc.egui_ctx.set_theme(if light {
                egui::Theme::Light
            } else {
                egui::Theme::Dark
            });
            let rs = cc
                .wgpu_render_state
                .as_ref()
                .ok_or("the demo needs the wgpu renderer")?;
            let info = rs.adapter.get_info();
            eprintln!(
                "adapter: {} ({:?}, {:?}), target {:?}",
                info.name, info.backend, info.device_type, rs.target_format
            );
            let mut view = Arm3dView::new(rs);
            if side {
                view.camera.yaw = -std::f32::consts::FRAC_PI_2;
                view.camera.pitch = 0.0;
            }
            Ok(Box::new(Demo {
                view,
                spread,
                fixed,
                t0: std::time::Instant::now(),
                quit_after,
                trails: [Vec::new(), Vec::new()],
                scene: Scene::default(),
            }))
        }),
    )
}
