//! A painter-drawn view of the arm (egui shapes, perspective projection, orbit and zoom):
//! used until/unless the wgpu 3D view of `smclab-arm3d` is available for the renderer.
//! Joint placement comes from `smclab_core::kinematics` with the real link dimensions.

use egui::{Color32, Pos2, Rect, Sense, Stroke, Ui, Vec2};
use smclab_core::kinematics::{link_frames, origin};

/// One arm to draw.
pub struct ArmPose {
    pub q: [f64; 3],
    pub color: Color32,
    pub translucent: bool,
}

pub struct PainterView {
    yaw: f32,
    pitch: f32,
    zoom: f32,
}

impl Default for PainterView {
    fn default() -> Self {
        PainterView {
            yaw: -1.1,
            pitch: 0.35,
            zoom: 1.0,
        }
    }
}

impl PainterView {
    pub fn reset(&mut self) {
        *self = PainterView::default();
    }

    pub fn ui(
        &mut self,
        ui: &mut Ui,
        size: Vec2,
        arms: &[ArmPose],
        trails: &[(Color32, Vec<[f64; 3]>)],
    ) -> egui::Response {
        let (rect, resp) = ui.allocate_exact_size(size, Sense::click_and_drag());
        if resp.dragged() {
            let d = resp.drag_delta();
            self.yaw -= d.x * 0.01;
            self.pitch = (self.pitch + d.y * 0.01).clamp(-0.2, 1.5);
        }
        if resp.hovered() {
            let (scroll, pinch) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
            self.zoom = (self.zoom * (scroll * 0.002).exp() * pinch).clamp(0.3, 5.0);
        }
        let painter = ui.painter_at(rect);
        let dark = ui.visuals().dark_mode;
        painter.rect_filled(
            rect,
            4.0,
            if dark {
                Color32::from_gray(28)
            } else {
                Color32::from_gray(236)
            },
        );
        let proj = Projector::new(rect, self.yaw, self.pitch, self.zoom);
        // Floor grid (1.6 m square, 0.2 m cells).
        let grid = if dark {
            Color32::from_gray(70)
        } else {
            Color32::from_gray(190)
        };
        for i in -4..=4 {
            let a = i as f64 * 0.2;
            painter.line_segment(
                [proj.p([a, -0.8, 0.0]), proj.p([a, 0.8, 0.0])],
                Stroke::new(1.0, grid),
            );
            painter.line_segment(
                [proj.p([-0.8, a, 0.0]), proj.p([0.8, a, 0.0])],
                Stroke::new(1.0, grid),
            );
        }
        // Pedestal.
        let ped = if dark {
            Color32::from_gray(150)
        } else {
            Color32::from_gray(110)
        };
        painter.line_segment(
            [
                proj.p([0.0, 0.0, 0.0]),
                proj.p([0.0, 0.0, smclab_core::kinematics::SHOULDER_HEIGHT]),
            ],
            Stroke::new(proj.w(0.09), ped),
        );
        for (color, pts) in trails {
            let line: Vec<Pos2> = pts.iter().map(|p| proj.p(*p)).collect();
            painter.add(egui::Shape::line(
                line,
                Stroke::new(1.5, color.gamma_multiply(0.8)),
            ));
        }
        for arm in arms {
            let f = link_frames(&arm.q);
            let pts: Vec<[f64; 3]> = f.iter().map(origin).map(|p| [p.x, p.y, p.z]).collect();
            let color = if arm.translucent {
                arm.color.gamma_multiply(0.35)
            } else {
                arm.color
            };
            // shoulder → (offset) → elbow → wrist → flange
            let widths = [0.07, 0.07, 0.06, 0.05, 0.03];
            for k in 0..5 {
                painter.line_segment(
                    [proj.p(pts[k]), proj.p(pts[k + 1])],
                    Stroke::new(proj.w(widths[k]), color),
                );
            }
            for p in &pts[1..5] {
                painter.circle_filled(proj.p(*p), proj.w(0.045), color);
            }
        }
        resp
    }
}

struct Projector {
    c: Pos2,
    scale: f32,
    yaw: f32,
    pitch: f32,
}

impl Projector {
    fn new(rect: Rect, yaw: f32, pitch: f32, zoom: f32) -> Self {
        let scale = rect.height().min(rect.width()) * 0.62 * zoom;
        Projector {
            c: rect.center() + Vec2::new(0.0, rect.height() * 0.32),
            scale,
            yaw,
            pitch,
        }
    }

    fn p(&self, v: [f64; 3]) -> Pos2 {
        let (x, y, z) = (v[0] as f32 - 0.15, v[1] as f32 - 0.1, v[2] as f32);
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        let xr = cy * x - sy * y;
        let yr = sy * x + cy * y;
        let depth = yr * cp + z * sp;
        let up = z * cp - yr * sp;
        let persp = 3.0 / (3.0 + depth);
        Pos2::new(
            self.c.x + xr * self.scale * persp,
            self.c.y - up * self.scale * persp,
        )
    }

    fn w(&self, metres: f32) -> f32 {
        (metres * self.scale).max(1.5)
    }
}
