//! The app's fonts: egui's built-in ones, plus a font for mathematical text with combining
//! marks (M̂, θ̇, θ̈), which egui's Ubuntu-Light lacks: a subset of DejaVu Sans
//! (`assets/fonts/`, from Debian's `fonts-dejavu-core`, its licence beside it). Text drawn in
//! the [`math`] family keeps its accents; other text goes through `format::drawable`. The
//! subset is also the proportional family's last fallback: a character Ubuntu-Light lacks and
//! the subset has (→, ϕ, ϖ) is drawn from it instead of as an empty box.
//! A leaf module: it uses nothing of the crate.

use egui::epaint::text::{FontData, FontDefinitions, FontFamily};
use std::sync::Arc;

const MATH_FONT: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans-subset.ttf");
const MATH: &str = "math";

/// The family for text with combining marks: DejaVu Sans, then egui's proportional fonts for
/// anything else.
pub fn math() -> FontFamily {
    FontFamily::Name(MATH.into())
}

/// egui's default fonts and the [`math`] family.
pub fn definitions() -> FontDefinitions {
    let mut defs = FontDefinitions::default();
    defs.font_data.insert(
        "DejaVuSans-subset".to_owned(),
        Arc::new(FontData::from_static(MATH_FONT)),
    );
    let mut family = vec!["DejaVuSans-subset".to_owned()];
    family.extend(
        defs.families
            .get(&FontFamily::Proportional)
            .cloned()
            .unwrap_or_default(),
    );
    defs.families.insert(math(), family);
    // And the last resort of the proportional family: a character Ubuntu-Light lacks (→, ϕ, ϖ
    // in a tooltip) is drawn from DejaVu instead of as an empty box.
    if let Some(proportional) = defs.families.get_mut(&FontFamily::Proportional) {
        proportional.push("DejaVuSans-subset".to_owned());
    }
    defs
}

/// Installs [`definitions`] (from the next frame on).
pub fn install(ctx: &egui::Context) {
    ctx.set_fonts(definitions());
}
