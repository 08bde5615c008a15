//! A gain's text entry, in the syntax of links and the CLI (`0.6`, `pi/6`, `0.2,-0.3,0.1`):
//! while it is not edited it shows `format::entry_text` (a long value rounded and marked "≈",
//! its every digit in the tooltip); a click puts every digit in it, all selected, so that
//! typing replaces the value and leaving it untouched keeps it bit for bit. The gain panel
//! (`gains.rs`) commits the text when the entry loses the focus.

use egui::text::CCursorRange;
use egui::{Response, TextEdit, Ui};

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

/// Draws the entry of `buf` for the value whose full text is `current` and whose text while
/// not edited is `shown` (`format::entry_text(current)`).
pub fn show(
    ui: &mut Ui,
    buf: &mut String,
    current: &str,
    shown: &str,
    tooltip: &str,
    hint: &str,
) -> Entry {
    let was_rounded = rounded(buf, current, shown);
    let r = ui
        .add(
            TextEdit::singleline(buf)
                .desired_width(110.0)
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
