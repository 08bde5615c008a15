//! The one implementation of the time-series figures (the paper's Figs. 2–6): a shared time
//! axis linked across figures, the playback time as a vertical line, controllers in their
//! colours, joints by line style, traces min/max-decimated to about two points per pixel
//! column (cached while only the cursor moves), a diverged run marked where it stopped, and a
//! click that moves the playback there.

use super::{Figure, FigureCx, FigureOut};
use crate::colors;
use crate::controllers;
use crate::decimate::{min_max, visible_range};
use egui::Ui;
use egui_plot::{Corner, Legend, Line, LineStyle, Plot, PlotPoint, Text, VLine};
use smclab_core::Run;
use std::collections::HashMap;
use std::sync::Arc;

/// A quantity of a run: joint `j` at sample `k`.
pub type Series = fn(&Run, usize, usize) -> f64;

/// One quantity of a run against time, per joint.
pub struct TimeSeries {
    pub key: &'static str,
    pub title: &'static str,
    pub short: &'static str,
    pub unit: &'static str,
    /// The quantity of joint `j` at sample `k`.
    pub value: Series,
    /// A reference trace common to all controllers (θd on Fig. 2): legend name and value,
    /// drawn from the first run on screen.
    pub reference: Option<(&'static str, Series)>,
    /// Whether the plot controls' log-|e| option draws log10 |value| here.
    pub log_abs: bool,
}

const JOINT_STYLES: [LineStyle; 3] = [
    LineStyle::Solid,
    LineStyle::Dashed { length: 8.0 },
    LineStyle::Dotted { spacing: 4.0 },
];

/// Floor of |y| on a log plot (|y| = 0 would be −∞).
const LOG_FLOOR: f64 = 1e-16;

/// (figure key, joint, series: 0 the reference, 1 + controller index, log).
type TraceKey = (&'static str, usize, usize, bool);

/// Decimated traces of the last frames, each valid for one (run, visible window, width):
/// during playback only the cursor moves, so the traces are not decimated again every frame.
#[derive(Default)]
pub struct TraceCache {
    map: HashMap<TraceKey, (TraceIdent, Vec<[f64; 2]>)>,
}

#[derive(Clone, Copy, PartialEq)]
struct TraceIdent {
    run: usize,
    version: u64,
    x0: u64,
    x1: u64,
    columns: usize,
}

impl TraceCache {
    fn get(
        &mut self,
        key: TraceKey,
        ident: TraceIdent,
        compute: impl FnOnce(&mut Vec<[f64; 2]>),
    ) -> Vec<[f64; 2]> {
        let entry = self.map.entry(key).or_insert_with(|| {
            (
                TraceIdent {
                    run: 0,
                    version: 0,
                    x0: 0,
                    x1: 0,
                    columns: 0,
                },
                Vec::new(),
            )
        });
        if entry.0 != ident || ident.run == 0 {
            compute(&mut entry.1);
            entry.0 = ident;
        }
        entry.1.clone()
    }
}

impl Figure for TimeSeries {
    fn key(&self) -> &'static str {
        self.key
    }
    fn title(&self) -> &'static str {
        self.title
    }
    fn short(&self) -> &'static str {
        self.short
    }

    fn show(&self, ui: &mut Ui, cx: &mut FigureCx<'_>) -> FigureOut {
        let log = self.log_abs && cx.log_e;
        let t_end = cx.runs.scenario.t_end;
        let ylabel = match (log, self.unit.is_empty()) {
            (true, _) => format!("|{}| [{}] (log)", self.short, self.unit),
            (false, true) => self.short.to_string(),
            (false, false) => format!("{} [{}]", self.short, self.unit),
        };
        ui.label(egui::RichText::new(self.title).strong());
        let mut plot = Plot::new(("fig", self.key))
            .height(cx.height)
            .link_axis(cx.link, [true, false])
            .link_cursor(cx.link, [true, false])
            .legend(
                Legend::default()
                    .position(Corner::RightTop)
                    .background_alpha(0.6),
            )
            .y_axis_label(ylabel)
            .y_axis_min_width(46.0)
            .include_x(0.0)
            .include_x(t_end)
            .allow_scroll([true, false])
            .allow_zoom([true, false])
            .allow_drag([true, false])
            .allow_boxed_zoom(false);
        if log {
            plot = plot.y_axis_formatter(|m, _| {
                let k = m.value.round();
                if (m.value - k).abs() < 1e-6 {
                    format!("1e{k}")
                } else {
                    String::new()
                }
            });
        }
        let dark = cx.dark;
        let t_play = cx.t_play;
        let (shown, joints) = (cx.shown, cx.joints);
        let cache = &mut *cx.cache;
        let resp = plot.show(ui, |pu| {
            let bounds = pu.plot_bounds();
            let auto = pu.auto_bounds().x;
            let (x0, x1) =
                if auto || bounds.width().partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                    (0.0, t_end)
                } else {
                    (bounds.min()[0], bounds.max()[0])
                };
            let columns = pu.response().rect.width().max(50.0) as usize;
            let ident = |r: &Arc<Run>, version: u64| TraceIdent {
                run: Arc::as_ptr(r) as usize,
                version,
                x0: x0.to_bits(),
                x1: x1.to_bits(),
                columns,
            };
            let value = self.value;
            for &j in joints {
                let jname = if joints.len() > 1 {
                    format!(" {}", j + 1)
                } else {
                    String::new()
                };
                if let (Some((name, reference)), Some((_, r, v))) = (self.reference, shown.first())
                {
                    let pts = cache.get((self.key, j, 0, false), ident(r, *v), |buf| {
                        let range = visible_range(r.len(), r.dt, x0, x1);
                        min_max(&r.t, |k| reference(r, k, j), range, columns, buf);
                    });
                    pu.line(
                        Line::new(format!("{name}{jname}"), pts)
                            .color(colors::desired(dark))
                            .width(1.5)
                            .style(LineStyle::Dashed { length: 6.0 }),
                    );
                }
                for (c, r, v) in shown {
                    let pts = cache.get((self.key, j, 1 + c.index(), log), ident(r, *v), |buf| {
                        let range = visible_range(r.len(), r.dt, x0, x1);
                        if log {
                            let y = |k| value(r, k, j).abs().max(LOG_FLOOR).log10();
                            min_max(&r.t, y, range, columns, buf);
                        } else {
                            min_max(&r.t, |k| value(r, k, j), range, columns, buf);
                        }
                    });
                    pu.line(
                        Line::new(format!("{}{jname}", c.label()), pts)
                            .color(controllers::color(*c))
                            .width(1.6)
                            .style(JOINT_STYLES[j]),
                    );
                }
            }
            for (c, r, _) in shown {
                if let Some((t, _)) = r.diverged() {
                    pu.vline(
                        VLine::new(format!("{} diverged", c.label()), t)
                            .color(controllers::color(*c))
                            .style(LineStyle::Dashed { length: 4.0 })
                            .width(2.0),
                    );
                    let b = pu.plot_bounds();
                    pu.text(
                        Text::new(
                            format!("{} diverged", c.label()),
                            PlotPoint::new(t, b.max()[1]),
                            format!("× {} diverged at {t:.3} s", c.label()),
                        )
                        .color(colors::error(dark))
                        .anchor(egui::Align2::RIGHT_TOP),
                    );
                }
            }
            pu.vline(VLine::new("", t_play).color(colors::error(dark)).width(1.5));
        });
        let seek = if resp.response.clicked() {
            resp.response
                .interact_pointer_pos()
                .map(|p| resp.transform.value_from_position(p).x.clamp(0.0, t_end))
        } else {
            None
        };
        FigureOut {
            rect: resp.response.rect,
            seek,
        }
    }
}
