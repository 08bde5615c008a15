//! The view's input: orbit, pan, zoom and reset from egui's pointer, touch and wheel, and the
//! in-view "Reset view" button.

use crate::camera::Camera;

/// Orbit / pan / zoom / reset from this frame's input over the view's `response`.
pub(crate) fn camera_input(
    cam: &mut Camera,
    ui: &egui::Ui,
    response: &egui::Response,
    height: f32,
    aspect: f32,
) {
    let d = response.drag_delta();
    // Two fingers: pinch zooms (below, through zoom_delta) and the pair's motion pans.
    let touch = ui.input(|i| i.multi_touch());
    if let Some(t) = touch.filter(|_| response.contains_pointer() || response.dragged()) {
        cam.pan(t.translation_delta.x, t.translation_delta.y, height, aspect);
    } else if response.dragged_by(egui::PointerButton::Primary) && !ui.input(|i| i.modifiers.shift)
    {
        cam.orbit(d.x, d.y);
    } else if response.dragged_by(egui::PointerButton::Secondary)
        || response.dragged_by(egui::PointerButton::Middle)
        || response.dragged_by(egui::PointerButton::Primary)
    {
        cam.pan(d.x, d.y, height, aspect);
    }
    if response.double_clicked() {
        cam.reset();
    }
    let mut changed = response.dragged();
    if response.contains_pointer() || response.dragged() {
        let (zoom, scroll) = ui.input(|i| (i.zoom_delta(), i.smooth_scroll_delta.y));
        if zoom != 1.0 {
            cam.zoom_by(zoom);
            changed = true;
        }
        if scroll != 0.0 && response.contains_pointer() {
            cam.zoom_by((scroll * 0.0025).exp());
            // The view used the wheel: do not also scroll an enclosing ScrollArea.
            ui.ctx().input_mut(|i| i.smooth_scroll_delta.y = 0.0);
            changed = true;
        }
    }
    if changed {
        ui.ctx().request_repaint();
    }
}

/// The "Reset view" button in the top-right corner of `rect`, in a child `Ui` that allocates
/// nothing in `ui` (`Ui::put` would move a top-down layout's cursor back up into the view).
pub(crate) fn reset_button(ui: &mut egui::Ui, rect: egui::Rect) -> bool {
    if rect.width() <= 90.0 || rect.height() <= 40.0 {
        return false;
    }
    let r = egui::Rect::from_min_max(
        rect.right_top() + egui::vec2(-96.0, 6.0),
        rect.right_top() + egui::vec2(-6.0, 30.0),
    );
    let mut child = ui.new_child(
        egui::UiBuilder::new()
            .max_rect(r)
            .layout(egui::Layout::right_to_left(egui::Align::Min)),
    );
    child
        .add(egui::Button::new("Reset view").small())
        .on_hover_text("Reset the camera (or double-click the view)")
        .clicked()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reset_button_leaves_the_layout_below_the_view() {
        let ctx = egui::Context::default();
        let mut below = None;
        let mut view_rect = None;
        let mut out = ctx.run_ui(Default::default(), |ui| {
            let (rect, _) =
                ui.allocate_exact_size(egui::vec2(300.0, 200.0), egui::Sense::click_and_drag());
            reset_button(ui, rect);
            below = Some(ui.label("next").rect);
            view_rect = Some(rect);
        });
        out.textures_delta.clear();
        let (below, view_rect) = (
            below.unwrap_or(egui::Rect::NOTHING),
            view_rect.unwrap_or(egui::Rect::NOTHING),
        );
        assert!(
            below.top() >= view_rect.bottom(),
            "next widget at {below:?}, view {view_rect:?}"
        );
    }

    /// Runs frames of a 300×200 view at the origin, feeding `events` one frame each.
    fn drive(cam: &mut Camera, frames: Vec<Vec<egui::Event>>) {
        let ctx = egui::Context::default();
        for events in frames {
            let input = egui::RawInput {
                screen_rect: Some(egui::Rect::from_min_size(
                    egui::Pos2::ZERO,
                    egui::vec2(400.0, 300.0),
                )),
                events,
                ..Default::default()
            };
            let mut out = ctx.run_ui(input, |ui| {
                let (rect, response) =
                    ui.allocate_exact_size(egui::vec2(300.0, 200.0), egui::Sense::click_and_drag());
                camera_input(cam, ui, &response, rect.height(), 1.5);
            });
            out.textures_delta.clear();
        }
    }

    #[test]
    fn drag_orbits_and_wheel_zooms() {
        let at = |x: f32, y: f32| egui::Event::PointerMoved(egui::pos2(x, y));
        let button = |x: f32, y: f32, pressed: bool| egui::Event::PointerButton {
            pos: egui::pos2(x, y),
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: Default::default(),
        };
        let mut cam = Camera::default();
        drive(
            &mut cam,
            vec![
                vec![at(100.0, 100.0)],
                vec![button(100.0, 100.0, true)],
                vec![at(120.0, 110.0)],
                vec![at(160.0, 120.0)],
                vec![button(160.0, 120.0, false)],
            ],
        );
        assert!(
            cam.yaw != Camera::default().yaw && cam.pitch > Camera::default().pitch,
            "{cam:?}"
        );
        assert_eq!(cam.zoom, 1.0);

        let mut cam = Camera::default();
        let wheel = egui::Event::MouseWheel {
            unit: egui::MouseWheelUnit::Point,
            delta: egui::vec2(0.0, 120.0),
            phase: egui::TouchPhase::Move,
            source: egui::MouseWheelSource::Wheel,
            modifiers: Default::default(),
        };
        drive(
            &mut cam,
            vec![
                vec![at(100.0, 100.0)],
                vec![wheel.clone()],
                vec![],
                vec![],
                vec![],
                vec![],
            ],
        );
        assert!(cam.zoom < 1.0, "wheel up zooms in: {cam:?}");
        // Outside the view the wheel does nothing.
        let mut cam = Camera::default();
        drive(
            &mut cam,
            vec![vec![at(350.0, 250.0)], vec![wheel], vec![], vec![]],
        );
        assert_eq!(cam.zoom, 1.0);
    }
}
