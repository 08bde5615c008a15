//! Axis ticks a person can read: steps of 1, 2 or 5 × 10ⁿ chosen from the plot's size in
//! pixels, so that every axis carries at least three labelled ticks at any zoom (egui_plot's
//! default spacer uses powers of ten only, which leaves a single "0" label on a ±2429 N·m axis
//! of 110 px), and labels with as many decimals as the step needs.

use egui::{FontId, RichText};
use egui_plot::{AxisHints, GridInput, GridMark};

/// egui_plot's default `grid_spacing.min` (px): `GridInput::base_step_size` is this many
/// pixels in plot units.
pub(super) const GRID_MIN_PX: f64 = 8.0;

/// Tick marks over `bounds` (plot units) spread over `length_px` pixels: the smallest
/// 1-2-5 step at least `min_px` apart, or a smaller one if that leaves fewer than three ticks
/// (never closer than `floor_px`).
pub fn marks(bounds: (f64, f64), length_px: f64, min_px: f64, floor_px: f64) -> Vec<GridMark> {
    let (b0, b1) = bounds;
    let range = b1 - b0;
    if !(range.is_finite() && range > 0.0 && length_px.is_finite() && length_px > 0.0) {
        return Vec::new();
    }
    let px_per_unit = length_px / range;
    let mut step = nice_at_least(min_px / px_per_unit);
    while count(bounds, step) < 3 {
        let smaller = nice_below(step);
        if smaller * px_per_unit < floor_px {
            break;
        }
        step = smaller;
    }
    let first = (b0 / step).ceil() as i64;
    let last = (b1 / step).floor() as i64;
    if last - first > 1000 {
        return Vec::new();
    }
    (first..=last)
        .map(|k| GridMark {
            value: k as f64 * step,
            step_size: step,
        })
        .collect()
}

/// How many multiples of `step` lie in `bounds`.
fn count((b0, b1): (f64, f64), step: f64) -> i64 {
    (b1 / step).floor() as i64 - (b0 / step).ceil() as i64 + 1
}

/// The smallest 1-2-5 × 10ⁿ at least `x`.
pub(super) fn nice_at_least(x: f64) -> f64 {
    let p = 10f64.powf(x.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * p)
        .find(|s| *s >= x * (1.0 - 1e-12))
        .unwrap_or(10.0 * p)
}

/// The next 1-2-5 × 10ⁿ below `step` (itself a 1-2-5 step).
fn nice_below(step: f64) -> f64 {
    let p = 10f64.powf(step.log10().floor());
    let m = (step / p).round();
    if m >= 5.0 {
        2.0 * p
    } else if m >= 2.0 {
        p
    } else {
        0.5 * p
    }
}

/// A tick label with the decimals its step needs ("0.25" is not a 1-2-5 step, "0.2" is).
pub fn label(value: f64, step: f64) -> String {
    if value == 0.0
        || !value.is_finite()
        || step.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater)
    {
        return if value.is_finite() {
            "0".into()
        } else {
            String::new()
        };
    }
    let mag_step = step.log10().floor();
    if step < 1e-3 || value.abs() >= 1e6 {
        let digits = (value.abs().log10().floor() - mag_step).max(0.0) as usize;
        return format!("{value:.digits$e}");
    }
    let decimals = (-mag_step).max(0.0) as usize;
    let s = format!("{value:.decimals$}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0".into()
    } else {
        s
    }
}

/// The spacer for an axis whose labels need `min_px` pixels (`floor_px` at the least).
pub fn spacer(min_px: f64, floor_px: f64) -> impl Fn(GridInput) -> Vec<GridMark> {
    move |input: GridInput| {
        let (b0, b1) = input.bounds;
        let px = (b1 - b0) * GRID_MIN_PX / input.base_step_size;
        marks(input.bounds, px, min_px, floor_px)
    }
}

/// The axis text: the tick labels' font (egui's body text times `scale`, the presentation
/// mode's text factor, `present.rs`) and the factor itself, which also widens the spacing the
/// labels need and the axes' thickness.
#[derive(Clone, Debug, PartialEq)]
pub struct AxisText {
    pub font: FontId,
    pub scale: f32,
}

impl AxisText {
    /// Body text times `scale`.
    pub fn new(ui: &egui::Ui, scale: f32) -> AxisText {
        let mut font = egui::TextStyle::Body.resolve(ui.style());
        font.size *= scale;
        AxisText { font, scale }
    }

    /// An axis name in this size.
    fn name(&self, text: impl Into<String>) -> RichText {
        RichText::new(text).size(self.font.size)
    }
}

/// Thickness of the time axis (room for its tick labels, and for its name when `named`), from
/// the first frame on (egui_plot grows an axis a frame late).
pub fn x_thickness(named: bool, scale: f32) -> f32 {
    scale * if named { 36.0 } else { 18.0 }
}

/// The x axis (time) with its label, or without it (`label` empty) on the upper rows of a
/// figure whose rows share it.
pub fn x_axis(label_text: &str, text: &AxisText) -> AxisHints<'static> {
    let s = text.scale;
    AxisHints::new_x()
        .label(text.name(label_text))
        .tick_label_font(text.font.clone())
        .formatter(|m, _| label(m.value, m.step_size))
        .label_spacing(X_LABELS.start() * s..=X_LABELS.end() * s)
        .min_thickness(x_thickness(!label_text.is_empty(), s))
}

/// The x labels' spacing (points, at a scale of 1): they fade in from its start and are drawn
/// at full strength from its end. Narrower than egui_plot's 60–80, so that a phone-wide axis
/// carries several labels; the figures' x axes, the log axes' (`log_ticks`) and the gain map's.
pub const X_LABELS: std::ops::RangeInclusive<f32> = 40.0..=50.0;

/// The y axis with its label; `log`: the values are log10 |y|, labelled as powers of ten.
pub fn y_axis(label_text: String, log: bool, text: &AxisText) -> AxisHints<'static> {
    let s = text.scale;
    let hints = AxisHints::new_y()
        .label(text.name(label_text))
        .tick_label_font(text.font.clone())
        .label_spacing(14.0 * s..=18.0 * s)
        .min_thickness(Y_AXIS_WIDTH * s);
    if log {
        hints.formatter(|m, _| {
            if m.step_size >= 1.0 && (m.value - m.value.round()).abs() < 1e-9 {
                format!("1e{}", m.value.round())
            } else {
                format!("1e{:.1}", m.value)
            }
        })
    } else {
        hints.formatter(|m, _| label(m.value, m.step_size))
    }
}

/// The grid spacer of an axis whose labels aim at `px` (`X_PX` or `Y_PX`), scaled with the text.
pub fn scaled_spacer(px: (f64, f64), text: &AxisText) -> impl Fn(GridInput) -> Vec<GridMark> {
    let s = text.scale as f64;
    spacer(px.0 * s, px.1 * s)
}

/// Width of every y axis (labels and their title) at text scale 1, so that stacked rows line up.
pub const Y_AXIS_WIDTH: f32 = 64.0;

/// Pixels between y labels the spacer aims at, and the least it accepts.
pub const Y_PX: (f64, f64) = (30.0, 16.0);
/// The same for the time axis (its labels are wider).
pub const X_PX: (f64, f64) = (90.0, 48.0);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_2429_nm_peak_on_a_small_plot_gets_three_labelled_ticks() {
        let m = marks((-2600.0, 2600.0), 110.0, Y_PX.0, Y_PX.1);
        assert!(m.len() >= 3, "{m:?}");
        let px = m[0].step_size * 110.0 / 5200.0;
        assert!(px >= Y_PX.1, "labels {px} px apart");
        let labels: Vec<String> = m.iter().map(|g| label(g.value, g.step_size)).collect();
        assert!(labels.iter().any(|l| l.len() >= 4), "{labels:?}");
    }

    #[test]
    fn ticks_at_every_zoom() {
        for &(b, px) in &[
            ((0.0, 30.0), 600.0),
            ((12.3, 12.31), 600.0),
            ((-1e-7, 3e-7), 120.0),
            ((0.0, 1e4), 100.0),
            ((-0.4, 0.05), 90.0),
        ] {
            let m = marks(b, px, X_PX.0.min(px / 3.0), 16.0);
            assert!(m.len() >= 3, "{b:?} at {px} px: {m:?}");
            assert!(m.iter().all(|g| g.value >= b.0 && g.value <= b.1));
        }
        assert!(marks((1.0, 1.0), 100.0, 30.0, 16.0).is_empty());
        assert!(marks((0.0, f64::NAN), 100.0, 30.0, 16.0).is_empty());
    }

    #[test]
    fn labels_carry_the_decimals_of_their_step() {
        assert_eq!(label(2000.0, 1000.0), "2000");
        assert_eq!(label(0.5, 0.5), "0.5");
        assert_eq!(label(12.305, 0.005), "12.305");
        assert_eq!(label(-0.0, 0.1), "0");
        assert_eq!(label(2e-7, 1e-7), "2e-7");
        assert_eq!(label(1.5e-6, 5e-7), "1.5e-6");
    }
}
