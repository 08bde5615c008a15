//! The plots panel's own input: the figure keys (1–7, Esc) and where the pointer input comes
//! from (touch or mouse), which decides whether one finger pans a plot or scrolls the page.

use super::PlotsPanel;
use crate::figures::FigureId;
use egui::{Key, Modifiers, Ui};

impl PlotsPanel {
    /// Keys 1–7 focus a figure (in [`FigureId::ALL`] order), Esc shows them all again: while the pointer is over the plots
    /// panel (so digits typed after a text field lost its focus elsewhere do nothing), and not
    /// while typing in a field.
    pub(super) fn keys(&mut self, ui: &Ui) {
        let over = ui.rect_contains_pointer(ui.max_rect());
        if !over || ui.ctx().egui_wants_keyboard_input() {
            return;
        }
        for (n, id) in FigureId::ALL.into_iter().enumerate() {
            let Some(k) = Key::from_name(&(n + 1).to_string()) else {
                continue;
            };
            if ui.input_mut(|i| i.consume_key(Modifiers::NONE, k)) {
                self.focus = Some(id);
                if !self.figures.contains(&id) {
                    self.figures.push(id);
                    self.figures.sort();
                }
            }
        }
        if self.focus.is_some() && ui.input_mut(|i| i.consume_key(Modifiers::NONE, Key::Escape)) {
            self.focus = None;
        }
    }

    /// Follows where the pointer input comes from; a touch outside the active plot releases it.
    pub(super) fn touch_input(&mut self, ui: &Ui) {
        let (touched, moved, pressed, now) = ui.input(|i| {
            let touched = i
                .events
                .iter()
                .any(|e| matches!(e, egui::Event::Touch { .. }));
            let moved = i
                .events
                .iter()
                .any(|e| matches!(e, egui::Event::PointerMoved(_)));
            let pressed = i
                .pointer
                .any_pressed()
                .then(|| i.pointer.press_origin())
                .flatten();
            (touched, moved, pressed, i.time)
        });
        // Browsers follow a tap with emulated mouse events: only a mouse moving a while after
        // the last touch is a mouse.
        if touched {
            self.touch = true;
            self.last_touch = now;
        } else if moved && now - self.last_touch > 1.0 && !self.phone {
            self.touch = false;
        }
        // egui decides who gets a drag from the widgets of the frame before: a plot drawn for a
        // mouse senses drags, and would take a phone's first swipe from the page.
        if self.phone {
            self.touch = true;
        }
        if let (Some(p), Some((_, _, rect))) = (pressed, self.active) {
            if !rect.contains(p) {
                self.active = None;
            }
        }
        if !self.touch {
            self.active = None;
        }
    }
}
