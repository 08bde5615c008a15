//! Screen rectangles of named widgets, recorded by the panels while they draw and published in
//! the test hook (`widgets`), where the browser tests find what to click.

use egui::{Rect, Ui};
use std::collections::BTreeMap;

/// Name → `[x, y, width, height]` in CSS pixels.
#[derive(Clone, Debug, Default)]
pub struct Widgets(pub BTreeMap<String, [f32; 4]>);

impl Widgets {
    /// Records a widget's rectangle (egui points × zoom = CSS pixels).
    pub fn add(&mut self, ui: &Ui, name: &str, rect: Rect) {
        self.add_zoomed(ui.ctx().zoom_factor(), name, rect);
    }

    /// Records a rectangle in points at this zoom factor.
    pub fn add_zoomed(&mut self, zoom: f32, name: &str, rect: Rect) {
        self.0.insert(
            name.to_string(),
            [
                rect.min.x * zoom,
                rect.min.y * zoom,
                rect.width() * zoom,
                rect.height() * zoom,
            ],
        );
    }

    /// Records a widget only when its centre is visible (a scrolling window: a test must not
    /// click a widget scrolled out of view), and not in a new window's invisible sizing pass
    /// (its rectangles are not final).
    pub fn add_visible(&mut self, ui: &Ui, name: &str, rect: Rect) {
        if !ui.is_sizing_pass() && ui.clip_rect().contains(rect.center()) {
            self.add(ui, name, rect);
        }
    }

    pub fn clear(&mut self) {
        self.0.clear();
    }
}
