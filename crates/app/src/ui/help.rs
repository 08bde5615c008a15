//! The "Keys and display" window (`?`, or the strip's `?` button): every key the tuner
//! answers, and the colour-blind-safe palette (`controllers::COLOUR_BLIND`). Widget names:
//! `help_window`, `palette_cb`.

use crate::widgets::Widgets;
use egui::{Key, RichText};

/// Every key, grouped: (group, [(keys, what they do)]).
pub const KEYS: &[(&str, &[(&str, &str)])] = &[
    (
        "Playback",
        &[
            ("Space", "play / pause"),
            ("Left / Right", "step 10 ms back / forward"),
            ("Shift+Left / Shift+Right", "step 100 ms back / forward"),
            ("Home / End", "the start / the end of the run"),
        ],
    ),
    (
        "Figures",
        &[
            (
                "1 … 7",
                "focus one figure (in the order of the figure toggles)",
            ),
            ("Esc", "all figures again"),
            (
                "double-click / double-tap",
                "the whole run again (time window)",
            ),
        ],
    ),
    (
        "Scenario",
        &[
            ("Ctrl+Z (Cmd+Z on a Mac)", "undo"),
            ("Ctrl+Shift+Z or Ctrl+Y", "redo"),
        ],
    ),
    (
        "Lessons",
        &[
            ("PageDown / Ctrl+Right", "next step"),
            ("PageUp / Ctrl+Left", "previous step"),
        ],
    ),
    ("This window", &[("?", "open / close")]),
];

/// The window and its state.
#[derive(Clone, Debug, Default)]
pub struct HelpWindow {
    pub open: bool,
}

impl HelpWindow {
    /// `?` toggles it (when no text field has the keyboard); draws it when open. Returns the
    /// palette chosen, when changed.
    pub fn ui(&mut self, ctx: &egui::Context, widgets: &mut Widgets) -> Option<bool> {
        let typing = ctx.egui_wants_keyboard_input();
        if !typing
            && ctx.input_mut(|i| {
                i.consume_key(egui::Modifiers::SHIFT, Key::Questionmark)
                    || i.consume_key(egui::Modifiers::NONE, Key::Questionmark)
            })
        {
            self.open = !self.open;
        }
        let mut palette = None;
        let mut open = self.open;
        let r = egui::Window::new("Keys and display")
            .open(&mut open)
            .collapsible(false)
            .resizable(false)
            .show(ctx, |ui| {
                for (group, keys) in KEYS {
                    ui.label(RichText::new(*group).strong());
                    egui::Grid::new(("keys", *group)).num_columns(2).spacing([16.0, 2.0]).show(ui, |ui| {
                        for (k, what) in *keys {
                            ui.label(RichText::new(*k).monospace());
                            ui.label(*what);
                            ui.end_row();
                        }
                    });
                    ui.add_space(4.0);
                }
                ui.separator();
                let mut cb = crate::controllers::colour_blind();
                let c = ui
                    .checkbox(&mut cb, "Colour-blind-safe colours (Okabe–Ito)")
                    .on_hover_text("Orange, blue and purple for the three controllers, in every figure, the arms and the tables: told apart without red against green");
                widgets.add(ui, "palette_cb", c.rect);
                if c.changed() {
                    palette = Some(cb);
                }
            });
        if let Some(r) = r {
            widgets.add_zoomed(ctx.zoom_factor(), "help_window", r.response.rect);
        }
        self.open = open;
        palette
    }
}
