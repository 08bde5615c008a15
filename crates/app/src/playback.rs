//! Playback: the time on screen, whether it moves and how fast; the keys (space, arrows,
//! Home/End), the transport buttons and the scrubber. Only this state changes here: the
//! scenario and the runs are never touched.

use crate::widgets::Widgets;
use egui::{Key, Modifiers, Ui};

pub struct Playback {
    /// Playback time (s).
    pub t: f64,
    pub playing: bool,
    /// Speed factor (0.1×–10×).
    pub speed: f64,
}

impl Default for Playback {
    fn default() -> Self {
        Playback {
            t: 0.0,
            playing: true,
            speed: 1.0,
        }
    }
}

/// One playback step: 10 ms (ten samples at the paper's 1 ms step), at least one sample.
pub fn step_size(dt: f64) -> f64 {
    dt.max(0.01)
}

impl Playback {
    /// Moves to `t` and pauses (a click in a plot, a step).
    pub fn seek(&mut self, t: f64, t_end: f64) {
        self.playing = false;
        self.t = t.clamp(0.0, t_end);
    }

    /// Space, arrows (shift: ×10), Home, End; not while a text field has the keyboard.
    pub fn keys(&mut self, ui: &mut Ui, t_end: f64, step: f64) {
        if ui.ctx().egui_wants_keyboard_input() {
            return;
        }
        // Shift first: a plain-key match ignores extra Shift. Counts, since several presses can
        // arrive within one frame.
        let (space, sleft, sright, left, right, home, end) = ui.input_mut(|i| {
            (
                i.count_and_consume_key(Modifiers::NONE, Key::Space),
                i.count_and_consume_key(Modifiers::SHIFT, Key::ArrowLeft),
                i.count_and_consume_key(Modifiers::SHIFT, Key::ArrowRight),
                i.count_and_consume_key(Modifiers::NONE, Key::ArrowLeft),
                i.count_and_consume_key(Modifiers::NONE, Key::ArrowRight),
                i.consume_key(Modifiers::NONE, Key::Home),
                i.consume_key(Modifiers::NONE, Key::End),
            )
        });
        if space % 2 == 1 {
            self.playing = !self.playing;
        }
        if home {
            self.t = 0.0;
        }
        if end {
            self.t = t_end;
            self.playing = false;
        }
        let d = step * (right as f64 - left as f64) + 10.0 * step * (sright as f64 - sleft as f64);
        if d != 0.0 {
            self.seek(self.t + d, t_end);
        }
    }

    /// Moves the time by the frame's duration × speed while playing (wrapping at the end).
    pub fn advance(&mut self, ui: &Ui, t_end: f64) {
        if !self.playing {
            return;
        }
        let dt = ui.input(|i| i.stable_dt).min(0.1) as f64;
        self.t += dt * self.speed;
        if self.t > t_end {
            self.t = 0.0;
        }
        ui.ctx().request_repaint();
    }

    /// Play/pause, step back/forward, and the speed when `with_speed`.
    pub fn transport_ui(
        &mut self,
        ui: &mut Ui,
        t_end: f64,
        step: f64,
        with_speed: bool,
        widgets: &mut Widgets,
    ) {
        let play = ui
            .button(if self.playing { "Pause" } else { "Play" })
            .on_hover_text("Play / pause (space)");
        widgets.add(ui, "play", play.rect);
        if play.clicked() {
            self.playing = !self.playing;
        }
        let back = ui
            .small_button("−10 ms")
            .on_hover_text("Step back (left arrow; shift: ×10; Home: start)");
        widgets.add(ui, "step_back", back.rect);
        if back.clicked() {
            self.seek(self.t - step, t_end);
        }
        let fwd = ui
            .small_button("+10 ms")
            .on_hover_text("Step forward (right arrow; shift: ×10; End: end)");
        widgets.add(ui, "step_forward", fwd.rect);
        if fwd.clicked() {
            self.seek(self.t + step, t_end);
        }
        if with_speed {
            self.speed_ui(ui, widgets);
        }
    }

    /// The playback speed.
    pub fn speed_ui(&mut self, ui: &mut Ui, widgets: &mut Widgets) {
        ui.spacing_mut().slider_width = 90.0;
        let sp = ui
            .add(
                egui::Slider::new(&mut self.speed, 0.1..=10.0)
                    .logarithmic(true)
                    .max_decimals(2)
                    .suffix("×"),
            )
            .on_hover_text("Playback speed");
        widgets.add(ui, "speed", sp.rect);
    }

    /// The time scrubber (dragging pauses) in `room` points of its row: the slider takes what
    /// its value box and its "t" (about 100 points) leave, at least 50 and at most `max`.
    pub fn scrubber_ui(
        &mut self,
        ui: &mut Ui,
        t_end: f64,
        room: f32,
        max: f32,
        widgets: &mut Widgets,
    ) {
        ui.spacing_mut().slider_width = (room - 104.0).clamp(50.0, max.max(50.0));
        let scrub = ui
            .add(
                egui::Slider::new(&mut self.t, 0.0..=t_end)
                    .max_decimals(2)
                    .suffix(" s")
                    .text("t"),
            )
            .on_hover_text("Playback time: drag to scrub");
        widgets.add(ui, "scrubber", scrub.rect);
        if scrub.dragged() {
            self.playing = false;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeking_pauses_and_stays_in_the_horizon() {
        let mut p = Playback::default();
        p.seek(5.0, 2.0);
        assert_eq!((p.t, p.playing), (2.0, false));
        p.seek(-1.0, 2.0);
        assert_eq!(p.t, 0.0);
        assert_eq!(step_size(0.001), 0.01);
        assert_eq!(step_size(0.05), 0.05);
    }
}
