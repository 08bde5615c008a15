//! A gain's text entry, in the syntax of links and the CLI (`0.6`, `pi/6`, `0.2,-0.3,0.1`):
//! while it is not edited it shows `format::entry_text` (a long value rounded and marked "≈",
//! with fewer digits where the row is narrow, its every digit in the tooltip); a click puts
//! every digit in it, all selected, so that typing replaces the value and leaving it untouched
//! keeps it bit for bit. The entry is as wide as its text, within the row. The gain panel
//! (`gains.rs`) commits the text when the entry loses the focus.

use crate::format::{entry_text, entry_text_digits, ENTRY_DIGITS};
use egui::text::CCursorRange;
use egui::{Response, TextEdit, Ui};

/// The narrowest entry (points): a short value gets the same box as its neighbours.
const MIN_WIDTH: f32 = 110.0;
/// The entry's frame and margins on both sides (8 points each in egui's default style), and
/// room for a glyph's overhang past its advance and for the cursor (points).
const TEXT_SLACK: f32 = 18.0;
/// The width of a widget after the entry before it was first drawn (the "per joint" checkbox).
const AFTER_GUESS: f32 = 80.0;
/// The fewest significant digits [`fitted`] shows ("≈0.52,0.52,0.63" in the default 281-point
/// panel of a 1280-pixel screen; each value's slider shows four).
const MIN_DIGITS: usize = 2;

/// The entry drawn, and the text to commit (its focus lost, its text not the rounded form).
pub struct Entry {
    pub response: Response,
    pub commit: Option<String>,
}

/// Whether `buf` is `shown`, the rounded form of `current` (not a text being typed, nor one
/// whose error is shown under the entry).
fn rounded(buf: &str, current: &str, shown: &str) -> bool {
    buf != current && buf == shown
}

/// The room for an entry in its row (points): the row's rest, less a widget after it of width
/// `after` as last drawn (0 before it was first drawn), if any.
pub fn room(ui: &Ui, after: Option<f32>) -> f32 {
    let after = after.map_or(0.0, |w| {
        ui.spacing().item_spacing.x + if w > 0.0 { w } else { AFTER_GUESS }
    });
    ui.available_width() - after
}

/// What the entry shows while it is not edited: `format::entry_text(current)`, with fewer
/// significant digits (down to [`MIN_DIGITS`]) when that does not fit in `room` points (a
/// phone's row with a per-joint list of three values).
pub fn fitted(ui: &Ui, current: &str, room: f32) -> String {
    let mut text = entry_text(current);
    for digits in (MIN_DIGITS..ENTRY_DIGITS).rev() {
        if text_width(ui, &text) + TEXT_SLACK <= room {
            break;
        }
        text = entry_text_digits(current, digits);
    }
    text
}

/// The width of `text` in the entry's font (points).
fn text_width(ui: &Ui, text: &str) -> f32 {
    let font = egui::TextStyle::Body.resolve(ui.style());
    ui.fonts_mut(|f| f.layout_no_wrap(text.into(), font, egui::Color32::PLACEHOLDER))
        .size()
        .x
}

/// Draws the entry of `buf` for the value whose full text is `current` and whose text while
/// not edited is `shown` ([`fitted`]), at most `room` points wide.
pub fn show(
    ui: &mut Ui,
    buf: &mut String,
    current: &str,
    shown: &str,
    tooltip: &str,
    hint: &str,
    room: f32,
) -> Entry {
    let was_rounded = rounded(buf, current, shown);
    // Wide enough for its text (a per-joint list such as "0.523599,0.523599,0.628319" was cut
    // at a fixed width), at least `MIN_WIDTH`, at most `room`: a text longer than that (every
    // digit of three values, while edited) scrolls inside.
    let width = (text_width(ui, buf) + TEXT_SLACK).min(room).max(MIN_WIDTH);
    let r = ui
        .add(
            TextEdit::singleline(buf)
                .desired_width(width)
                .hint_text(hint),
        )
        .on_hover_text(if was_rounded {
            format!("{tooltip}\n\nvalue: {current}")
        } else {
            tooltip.to_string()
        });
    if r.gained_focus() && was_rounded {
        *buf = current.to_string();
        if let Some(mut state) = TextEdit::load_state(ui.ctx(), r.id) {
            state
                .cursor
                .set_char_range(Some(CCursorRange::select_all_str(buf)));
            state.store(ui.ctx(), r.id);
        }
    }
    // `lost_focus` holds for two frames, and by the second the panel has put the rounded form
    // back in `buf`: that is not a text to read.
    let commit = (r.lost_focus() && !rounded(buf, current, shown)).then(|| buf.clone());
    Entry {
        response: r,
        commit,
    }
}
