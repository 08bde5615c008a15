//! The colours that are not a controller's (those are in `controllers.rs`).

use egui::Color32;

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

/// Confirmations (link copied, file saved).
pub fn ok(dark: bool) -> Color32 {
    if dark {
        Color32::from_rgb(120, 220, 120)
    } else {
        Color32::from_rgb(20, 120, 30)
    }
}

/// The banner's background and text.
pub fn banner(dark: bool) -> (Color32, Color32) {
    if dark {
        (
            Color32::from_rgb(90, 40, 20),
            Color32::from_rgb(255, 225, 200),
        )
    } else {
        (
            Color32::from_rgb(255, 236, 210),
            Color32::from_rgb(110, 40, 0),
        )
    }
}
