//! "Share to the room": a window with the share link (the running scenario and the view, as
//! Copy link gives it) and a large QR code of it, for students to open the projected scenario
//! on their phones; and [`qr_widget`], the QR code painter (also for other panels). Opened and
//! closed by `Action::ShowQr`.

use crate::action::Action;
use crate::format::drawable;
use crate::qr::{QrMatrix, QUIET};
use crate::widgets::Widgets;
use egui::cache::{ComputerMut, FrameCache};
use egui::{Color32, Rect, Response, Sense, Ui, Vec2};

/// Encodes links into QR matrices; egui's frame cache keeps the result while it is drawn, so a
/// link is encoded once, not every frame.
#[derive(Default)]
struct Encoder;

impl ComputerMut<&str, Result<QrMatrix, String>> for Encoder {
    fn compute(&mut self, text: &str) -> Result<QrMatrix, String> {
        QrMatrix::new(text)
    }
}

type QrCache = FrameCache<Result<QrMatrix, String>, Encoder>;

/// Paints the QR code of `text` in a `size` × `size` square (points), black modules on white
/// with the quiet zone whatever the theme (a phone reads dark on light). Modules are whole
/// physical pixels, so the code stays crisp. A text too long for a QR code shows why instead.
pub fn qr_widget(ui: &mut Ui, text: &str, size: f32) -> Response {
    let code = ui.memory_mut(|m| m.caches.cache::<QrCache>().get(text).clone());
    let m = match code {
        Ok(m) => m,
        Err(e) => return ui.colored_label(ui.visuals().error_fg_color, drawable(&e)),
    };
    let n = (m.width() + 2 * QUIET) as f32;
    let ppp = ui.ctx().pixels_per_point();
    let module = ((size * ppp / n).floor().max(1.0)) / ppp;
    let side = module * n;
    let (rect, response) = ui.allocate_exact_size(Vec2::splat(side), Sense::hover());
    if ui.is_rect_visible(rect) {
        let p = ui.painter_at(rect);
        p.rect_filled(rect, 0.0, Color32::WHITE);
        let origin = rect.min + Vec2::splat(module * QUIET as f32);
        for y in 0..m.width() {
            for (x, len) in m.runs(y) {
                let min = origin + Vec2::new(x as f32, y as f32) * module;
                p.rect_filled(
                    Rect::from_min_size(min, Vec2::new(len as f32 * module, module)),
                    0.0,
                    Color32::BLACK,
                );
            }
        }
    }
    response
}

/// The window's state.
#[derive(Default)]
pub struct QrWindow {
    pub open: bool,
}

impl QrWindow {
    /// Draws the window when open, with the QR code of `link`.
    pub fn ui(&self, ctx: &egui::Context, link: &str, widgets: &mut Widgets) -> Vec<Action> {
        let mut actions = Vec::new();
        if !self.open {
            return actions;
        }
        let mut open = true;
        let screen = ctx.content_rect().size();
        let size = (screen.min_elem() - 200.0).clamp(160.0, 640.0);
        let r = egui::Window::new("Share to the room")
            .open(&mut open)
            .collapsible(false)
            .resizable(false)
            .default_pos([(screen.x - size) / 2.0, 60.0])
            .show(ctx, |ui| {
                ui.label("Scan to open this scenario on a phone:");
                let q = qr_widget(ui, link, size);
                widgets.add(ui, "qr_code", q.rect);
                ui.add(
                    egui::Label::new(egui::RichText::new(drawable(link)).monospace())
                        .wrap()
                        .selectable(true),
                );
                ui.set_max_width(size + 16.0);
            });
        if let Some(r) = r {
            widgets.add_zoomed(ctx.zoom_factor(), "qr_window", r.response.rect);
        }
        if !open {
            actions.push(Action::ShowQr(false));
        }
        actions
    }
}
