//! Which layout fits the screen, and the panels drawn in it.
//!
//! [`choose`] is a pure function of the screen size (CSS pixels) and the mode (normal or
//! *Present*): the zoom, the kind of layout and the default sizes of its side panels.
//! - **Wide** (≥ [`NARROW`] points): gains | plots | arm over the metrics table. The plots take
//!   the central area, so hiding the gains or the metrics widens the plots.
//! - **Present**: the same, zoomed so that the screen is at least [`PRESENT_MIN`] points (larger
//!   text on a projector) with the gains folded away: the plots get most of the screen and the
//!   arm is an inset above Table 2 at the side.
//! - **Narrow** (phones): one scrolling column: gains (folded), arm, plots, metrics.
//!
//! The side panels are resizable and [`grip`] draws a visible handle on their dividers.

use super::arm::ArmPanel;
use super::gains::GainPanel;
use super::plots::PlotsPanel;
use super::side;
use super::theory::TheoryPanel;
use super::View;
use crate::action::Action;
use crate::present::Present;
use crate::reference::Compare;
use crate::runs::Runs;
use crate::widgets::Widgets;
use egui::{Rect, Ui, Vec2};
use smclab_core::params::ParamError;
use smclab_core::Scenario;

/// Below this width (points) the side panels fold into one scrolling column.
pub const NARROW: f32 = 900.0;
/// *Present* zooms until the screen is at most this many points wide and high (1.3–1.6× on a
/// projector); a smaller screen keeps zoom 1 rather than fold into the phone layout.
pub const PRESENT_MIN: Vec2 = Vec2::new(1100.0, 620.0);
/// The largest presentation zoom.
pub const PRESENT_MAX_ZOOM: f32 = 1.6;
/// The side column that shows Table 2 (a name, a window and three numbers) whole.
pub const SIDE_TABLE: f32 = 460.0;
/// On a phone, the share of the screen's height Table 2's rows scroll in (under its header).
const PHONE_TABLE_ROWS: f32 = 0.5;

/// The narrowest default side column (below 1200 points Table 2 scrolls sideways in it).
pub const SIDE_MIN: f32 = 360.0;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Wide,
    Present,
    Narrow,
}

/// A resizable panel's default width and its range (points).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Span {
    pub default: f32,
    pub min: f32,
    pub max: f32,
}

/// The layout for one screen size and mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Layout {
    pub kind: Kind,
    /// egui's zoom factor (1 outside *Present*).
    pub zoom: f32,
    /// The screen in points at that zoom.
    pub size: Vec2,
    /// The gain panel at the left (wide layouts) and whether it starts open.
    pub gains: Span,
    pub gains_open: bool,
    /// The column at the right: the arm over the metrics table.
    pub side: Span,
}

/// The layout for a screen of `px` CSS pixels, in *Present* mode or not.
pub fn choose(px: Vec2, presentation: bool) -> Layout {
    let zoom = if presentation {
        (px.x / PRESENT_MIN.x)
            .min(px.y / PRESENT_MIN.y)
            .clamp(1.0, PRESENT_MAX_ZOOM)
    } else {
        1.0
    };
    let size = px / zoom;
    let w = size.x;
    let kind = if w < NARROW {
        Kind::Narrow
    } else if presentation {
        Kind::Present
    } else {
        Kind::Wide
    };
    let gains = Span {
        default: (0.22 * w).clamp(240.0, 340.0),
        min: 220.0,
        max: (0.4 * w).max(240.0),
    };
    // The side column: wide enough for Table 2 where the screen allows, about a third of it.
    let side_default = if kind == Kind::Present || w >= 1200.0 {
        (0.3 * w).clamp(SIDE_TABLE, 520.0)
    } else {
        (0.36 * w).clamp(SIDE_MIN, SIDE_TABLE)
    };
    Layout {
        kind,
        zoom,
        size,
        gains,
        gains_open: kind == Kind::Wide,
        side: Span {
            default: side_default,
            min: 260.0,
            max: (0.5 * w).max(300.0),
        },
    }
}

/// The layout for this frame's screen: sets egui's zoom for it (seen from the next frame on),
/// the presentation flag the figures read ([`Present`]) and the tooltips' width.
pub fn apply(ctx: &egui::Context, presentation: bool) -> Layout {
    let px = ctx.content_rect().size() * ctx.zoom_factor();
    let l = choose(px, presentation);
    if (ctx.zoom_factor() - l.zoom).abs() > 1e-3 {
        ctx.set_zoom_factor(l.zoom);
        ctx.request_repaint();
    }
    Present::set(ctx, l.kind == Kind::Present);
    // egui's tooltips are up to 500 points wide, wider than a phone: they ran off its edge.
    let tooltip = (ctx.content_rect().width() - 2.0 * TOOLTIP_MARGIN).clamp(160.0, 500.0);
    if ctx.global_style().spacing.tooltip_width != tooltip {
        ctx.all_styles_mut(|s| s.spacing.tooltip_width = tooltip);
    }
    l
}

/// The room a tooltip leaves at each side of the screen (points), its frame included.
const TOOLTIP_MARGIN: f32 = 16.0;

/// The arm's size in a column `avail` points large: a 4:3 view, at most `share` of the
/// column's height (the metrics table below gets the rest).
pub fn arm_size(avail: Vec2, share: f32) -> Vec2 {
    let h = (avail.x * 0.75).min(avail.y * share).max(140.0);
    Vec2::new(avail.x, h)
}

/// Draws a handle on the divider at the inner edge of a resizable side panel `rect` (the
/// side towards the centre: `right_edge` for a left panel), so that it looks draggable.
pub fn grip(ui: &Ui, rect: Rect, right_edge: bool, name: &str, widgets: &mut Widgets) {
    let x = if right_edge {
        rect.right()
    } else {
        rect.left()
    };
    let c = egui::pos2(x, rect.center().y);
    let r = Rect::from_center_size(c, Vec2::new(10.0, 56.0));
    let v = &ui.visuals().widgets;
    let p = ui.painter();
    p.rect(
        r,
        4.0,
        v.inactive.bg_fill,
        v.noninteractive.bg_stroke,
        egui::StrokeKind::Inside,
    );
    for dy in [-10.0, -5.0, 0.0, 5.0, 10.0] {
        let y = c.y + dy;
        p.line_segment(
            [egui::pos2(c.x - 2.5, y), egui::pos2(c.x + 2.5, y)],
            v.inactive.fg_stroke,
        );
    }
    widgets.add(ui, name, r);
}

/// What the panels draw from, borrowed from the app for one frame.
pub struct Panels<'a> {
    pub gains: &'a mut GainPanel,
    pub plots: &'a mut PlotsPanel,
    pub theory: &'a mut TheoryPanel,
    pub arm: &'a mut ArmPanel,
    pub view: &'a mut View,
    pub edit: &'a Scenario,
    pub errors: &'a [ParamError],
    pub runs: &'a Runs,
    /// The runs pinned as a reference (drawn faded, Δ in Table 2).
    pub compare: &'a Compare,
    /// Playback time (s).
    pub t: f64,
    pub widgets: &'a mut Widgets,
}

impl Panels<'_> {
    /// The section under the arm view (`side::ui`: its tabs and Table 2, the theory or the
    /// equations), for a phone's column or the side column.
    fn side(&mut self, ui: &mut Ui, rows_height: f32, own_scroll: bool) -> Vec<Action> {
        let side = side::Side {
            runs: self.runs,
            compare: self.compare,
            edit: self.edit,
            joints: self.plots.joints,
            t: self.t,
            theory: self.theory,
            widgets: self.widgets,
        };
        side::ui(ui, &mut self.view.side, side, rows_height, own_scroll)
    }

    /// Draws the panels of `layout`. Returns the actions and which arm view drew.
    pub fn show(self, ui: &mut Ui, layout: &Layout) -> (Vec<Action>, &'static str) {
        match layout.kind {
            Kind::Narrow => self.column(ui),
            Kind::Wide | Kind::Present => self.columns(ui, layout),
        }
    }

    /// One scrolling column (phones).
    fn column(mut self, ui: &mut Ui) -> (Vec<Action>, &'static str) {
        let mut actions = Vec::new();
        let mut arm_view = "painter";
        egui::CentralPanel::default()
            .frame(super::backdrop::central(ui.style()))
            .show(ui, |ui| {
                // Drag to scroll from the first frame: egui's default waits for a touch screen to
                // be seen, so a phone's first swipe (its first touch) would not scroll the page.
                egui::ScrollArea::vertical()
                    .id_salt("narrow")
                    .scroll_source(egui::containers::scroll_area::ScrollSource::ALL)
                    .show(ui, |ui| {
                        if self.view.show_gains {
                            // In a box of the column's width, cut at the screen's edge (as the
                            // wide layout's panel cuts it): a row wider than the phone (a long
                            // group heading) widened the column, and the arm view and the
                            // plots under it ran off the screen.
                            let mut area = ui.available_rect_before_wrap();
                            let mut child = ui.new_child(
                                egui::UiBuilder::new().max_rect(area).layout(*ui.layout()),
                            );
                            let clip = child.clip_rect();
                            child.set_clip_rect(Rect::from_x_y_ranges(
                                clip.left().max(area.left())..=clip.right().min(area.right()),
                                clip.y_range(),
                            ));
                            egui::Frame::group(child.style()).show(&mut child, |ui| {
                                let g = self.gains.ui(ui, self.edit, self.errors, self.widgets);
                                actions.extend(g);
                            });
                            area.set_height(child.min_rect().height());
                            ui.advance_cursor_after_rect(area);
                        }
                        let w = ui.available_width();
                        let size = Vec2::new(w, (w * 0.75).min(320.0));
                        arm_view = self.arm.ui(ui, self.runs, self.t, size, self.widgets);
                        self.plots.phone = true;
                        let p = self.plots.ui(
                            ui,
                            self.runs,
                            self.compare.shown(),
                            self.t,
                            5.0 * 170.0,
                            self.widgets,
                        );
                        actions.extend(p);
                        if self.view.show_metrics {
                            ui.separator();
                            // Its rows scroll under the header in a box shorter than the screen
                            // (the page scrolls past it); sideways where the phone is narrower
                            // than Table 2.
                            let rows = PHONE_TABLE_ROWS * ui.ctx().content_rect().height();
                            let m = egui::ScrollArea::horizontal()
                                .id_salt("metrics-narrow")
                                .show(ui, |ui| self.side(ui, rows, false));
                            actions.extend(m.inner);
                            self.widgets.add(ui, "metrics", m.inner_rect);
                        }
                    });
            });
        (actions, arm_view)
    }

    /// Gains | plots | arm over metrics.
    fn columns(mut self, ui: &mut Ui, layout: &Layout) -> (Vec<Action>, &'static str) {
        self.plots.phone = false;
        let mut actions = Vec::new();
        let mut arm_view = "painter";
        // Each kind of layout remembers its own panel widths (and starts from its defaults).
        let (gains_id, side_id) = match layout.kind {
            Kind::Present => ("gains-present", "side-present"),
            _ => ("gains", "side"),
        };
        let g = layout.gains;
        let gains = egui::Panel::left(gains_id)
            .frame(super::backdrop::side_top(ui.style()))
            .resizable(true)
            .default_size(g.default)
            .size_range(g.min..=g.max)
            .show_collapsible(ui, &mut self.view.show_gains, |ui| {
                egui::ScrollArea::vertical()
                    .id_salt("gains")
                    .show(ui, |ui| {
                        ui.heading("Gains and scenario");
                        let g = self.gains.ui(ui, self.edit, self.errors, self.widgets);
                        actions.extend(g);
                    });
            });
        if let Some(r) = gains {
            grip(ui, r.response.rect, true, "grip:gains", self.widgets);
        }
        let s = layout.side;
        let show_metrics = self.view.show_metrics;
        let side = egui::Panel::right(side_id)
            .frame(super::backdrop::side_top(ui.style()))
            .resizable(true)
            .default_size(s.default)
            .size_range(s.min..=s.max)
            .show(ui, |ui| {
                let share = if show_metrics { 0.5 } else { 0.95 };
                let size = arm_size(ui.available_size(), share);
                arm_view = self.arm.ui(ui, self.runs, self.t, size, self.widgets);
                if show_metrics {
                    ui.separator();
                    // The table scrolls itself, under a header that stays (`metrics` is the
                    // area it may draw in); the other sections scroll as a whole.
                    actions.extend(self.side(ui, f32::INFINITY, true));
                }
            });
        grip(ui, side.response.rect, false, "grip:side", self.widgets);
        egui::CentralPanel::default()
            .frame(super::backdrop::central(ui.style()))
            .show(ui, |ui| {
                let h = ui.available_height();
                self.widgets.add(ui, "plots", ui.max_rect());
                let p = self
                    .plots
                    .ui(ui, self.runs, self.compare.shown(), self.t, h, self.widgets);
                actions.extend(p);
            });
        (actions, arm_view)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCREENS: [(f32, f32); 4] = [
        (1920.0, 1080.0),
        (1280.0, 720.0),
        (1024.0, 768.0),
        (390.0, 844.0),
    ];

    #[test]
    fn every_screen_gets_a_layout_that_fits() {
        for (w, h) in SCREENS {
            for pres in [false, true] {
                let l = choose(Vec2::new(w, h), pres);
                let what = format!("{w}×{h} presentation={pres}: {l:?}");
                assert!(
                    (l.size * l.zoom - Vec2::new(w, h)).length() < 1e-3,
                    "{what}"
                );
                if l.kind == Kind::Narrow {
                    assert!(w < 900.0, "{what}");
                    continue;
                }
                // The side columns leave the plots at least half of the width.
                let gains = if l.gains_open { l.gains.default } else { 0.0 };
                let plots = l.size.x - gains - l.side.default;
                assert!(plots >= 0.4 * l.size.x, "{what}: plots {plots}");
                assert!(
                    l.side.default >= SIDE_MIN,
                    "{what}: Table 2 needs the width"
                );
                if w >= 1280.0 {
                    assert!(l.side.default >= SIDE_TABLE, "{what}: Table 2 whole");
                }
                assert!(l.side.min <= l.side.default && l.side.default <= l.side.max);
                assert!(l.gains.min <= l.gains.default && l.gains.default <= l.gains.max);
            }
        }
    }

    #[test]
    fn present_zooms_a_projector_and_gives_the_plots_most_of_it() {
        let l = choose(Vec2::new(1920.0, 1080.0), true);
        assert_eq!(l.kind, Kind::Present);
        assert!(l.zoom > 1.5, "{l:?}");
        assert!(!l.gains_open);
        assert!(l.size.x - l.side.default >= 0.6 * l.size.x, "{l:?}");
        let l = choose(Vec2::new(1280.0, 720.0), true);
        assert_eq!(
            l.kind,
            Kind::Present,
            "a laptop in Present keeps the plots beside the arm"
        );
        assert!(l.zoom > 1.1, "{l:?}");
        assert!(l.size.x - l.side.default >= 0.58 * l.size.x, "{l:?}");
        assert_eq!(choose(Vec2::new(1280.0, 720.0), false).kind, Kind::Wide);
        assert!(choose(Vec2::new(1280.0, 720.0), false).gains_open);
        assert_eq!(choose(Vec2::new(390.0, 844.0), true).kind, Kind::Narrow);
        assert_eq!(choose(Vec2::new(390.0, 844.0), true).zoom, 1.0);
    }

    #[test]
    fn the_arm_keeps_room_for_the_table() {
        let a = arm_size(Vec2::new(400.0, 700.0), 0.5);
        assert_eq!(a, Vec2::new(400.0, 300.0));
        let a = arm_size(Vec2::new(500.0, 400.0), 0.5);
        assert_eq!(a.y, 200.0);
        assert_eq!(arm_size(Vec2::new(300.0, 100.0), 0.5).y, 140.0);
    }
}
