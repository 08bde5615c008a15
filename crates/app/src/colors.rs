//! One colour per controller, used by the plots, the arms, the legends and the tables.

use egui::Color32;
use smclab_core::ControllerId;

/// SMC orange, NFTSMC blue, FTSMC green (distinct hues, readable on light and dark themes and
/// for the common forms of colour blindness when combined with the legend labels).
pub fn controller(id: ControllerId) -> Color32 {
    let [r, g, b] = controller_rgb(id);
    Color32::from_rgb(r, g, b)
}

/// The same colours as bytes (the browser tests look for them in the screenshot).
pub const fn controller_rgb(id: ControllerId) -> [u8; 3] {
    match id {
        ControllerId::Smc => [240, 120, 20],
        ControllerId::Nftsmc => [40, 120, 230],
        ControllerId::Ftsmc => [30, 175, 70],
    }
}

/// The colour as linear-ish floats for the 3D view (rgba, 0..1).
pub fn controller_rgba(id: ControllerId) -> [f32; 4] {
    let [r, g, b] = controller_rgb(id);
    [r as f32 / 255.0, g as f32 / 255.0, b as f32 / 255.0, 1.0]
}

/// The desired trajectory (θd, the translucent arm).
pub fn desired(dark: bool) -> Color32 {
    if dark {
        Color32::from_gray(200)
    } else {
        Color32::from_gray(70)
    }
}

/// Inline errors.
pub fn error(dark: bool) -> Color32 {
    if dark {
        Color32::from_rgb(255, 110, 110)
    } else {
        Color32::from_rgb(190, 20, 20)
    }
}
