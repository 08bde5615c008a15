//! The panels' background is the frame's clear colour, painted once, not a fill per panel.
//!
//! egui's panels each fill their rectangle with `visuals.panel_fill`, over eframe's clear
//! colour: every pixel of the screen is painted twice before any content. On a GPU that costs
//! nothing; in software rendering (Chromium's SwiftShader, what a browser without a usable GPU
//! falls back to, and what the browser tests run on) a frame's time grows with the pixels it
//! paints, and the panels' fill was about a quarter of a frame at 1280 × 720
//! (docs/benchmarks.md). So the app clears to the panel colour and its panels have no fill of
//! their own: the screen looks the same, one layer cheaper. The panels keep egui's margins.

use egui::{Color32, Frame, Style, Visuals};

/// What eframe clears each frame to: the panels' colour of the theme (opaque).
pub fn clear_color(visuals: &Visuals) -> [f32; 4] {
    visuals.panel_fill.to_normalized_gamma_f32()
}

/// A side, top or bottom panel's frame: egui's, without the fill.
pub fn side_top(style: &Style) -> Frame {
    Frame::side_top_panel(style).fill(Color32::TRANSPARENT)
}

/// The central panel's frame: egui's, without the fill.
pub fn central(style: &Style) -> Frame {
    Frame::central_panel(style).fill(Color32::TRANSPARENT)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_clear_colour_is_the_panels_opaque_colour_in_both_themes() {
        for v in [Visuals::dark(), Visuals::light()] {
            let c = clear_color(&v);
            let p = v.panel_fill;
            let want = [p.r(), p.g(), p.b(), 255].map(|x| x as f32 / 255.0);
            assert_eq!(c, want);
            let style = Style {
                visuals: v,
                ..Style::default()
            };
            assert_eq!(side_top(&style).fill, Color32::TRANSPARENT);
            assert_eq!(central(&style).fill, Color32::TRANSPARENT);
            assert_eq!(
                central(&style).inner_margin,
                Frame::central_panel(&style).inner_margin
            );
        }
    }
}
