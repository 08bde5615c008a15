//! The figures of the paper as linked egui_plot plots: one shared time axis, the playback time
//! as a vertical line, controllers in their colours, traces min/max-decimated to about two
//! points per pixel column.

use crate::colors;
use crate::decimate::{min_max, visible_range};
use crate::runs::Runs;
use egui::{Id, Ui};
use egui_plot::{Corner, Legend, Line, LineStyle, Plot, PlotPoint, Text, VLine};
use smclab_core::{ControllerId, Run};
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

/// The paper's Figs. 2–6.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fig {
    Theta,
    E,
    De,
    Tau,
    S,
}

impl Fig {
    pub const ALL: [Fig; 5] = [Fig::Theta, Fig::E, Fig::De, Fig::Tau, Fig::S];

    pub fn title(self) -> &'static str {
        match self {
            Fig::Theta => "θ vs θd (Fig. 2)",
            Fig::E => "e (Fig. 3)",
            Fig::De => "\u{117} (Fig. 4)",
            Fig::Tau => "τ (Fig. 5)",
            Fig::S => "s (Fig. 6)",
        }
    }

    pub fn short(self) -> &'static str {
        match self {
            Fig::Theta => "θ",
            Fig::E => "e",
            Fig::De => "\u{117}",
            Fig::Tau => "τ",
            Fig::S => "s",
        }
    }

    /// Name in the test hook (`plot:theta`, …).
    pub fn key(self) -> &'static str {
        match self {
            Fig::Theta => "theta",
            Fig::E => "e",
            Fig::De => "de",
            Fig::Tau => "tau",
            Fig::S => "s",
        }
    }

    fn unit(self) -> &'static str {
        match self {
            Fig::Theta | Fig::E => "rad",
            Fig::De => "rad/s",
            Fig::Tau => "N·m",
            Fig::S => "",
        }
    }

    fn value(self, run: &Run, k: usize, j: usize) -> f64 {
        match self {
            Fig::Theta => run.q[k][j],
            Fig::E => run.e[k][j],
            Fig::De => run.de[k][j],
            Fig::Tau => run.tau[k][j],
            Fig::S => run.s[k][j],
        }
    }
}

/// What the plots show.
#[derive(Clone, Debug)]
pub struct PlotOptions {
    pub figs: [bool; 5],
    pub joints: [bool; 3],
    /// Fig. 3 as log10 |e|.
    pub log_e: bool,
}

impl Default for PlotOptions {
    fn default() -> Self {
        PlotOptions {
            figs: [true; 5],
            joints: [true, false, false],
            log_e: false,
        }
    }
}

const JOINT_STYLES: [LineStyle; 3] = [
    LineStyle::Solid,
    LineStyle::Dashed { length: 8.0 },
    LineStyle::Dotted { spacing: 4.0 },
];

/// Decimated traces of the last frames, keyed by (figure, joint, series, log) and valid for one
/// (run, visible window, width): during playback only the cursor moves, so the traces are not
/// decimated again every frame.
/// (figure, joint, series, log).
type TraceKey = (usize, usize, usize, bool);

#[derive(Default)]
struct TraceCache {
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

/// Floor of |e| on the log plot (|e| = 0 would be −∞).
const LOG_FLOOR: f64 = 1e-16;

/// Draws the selected figures stacked, each `height` points tall. Returns a time the user
/// clicked on (to move the playback there).
pub fn show(
    ui: &mut Ui,
    runs: &Runs,
    opts: &PlotOptions,
    t_play: f64,
    height: f32,
) -> (Option<f64>, Vec<(Fig, egui::Rect)>) {
    let group = Id::unique("smclab-plots");
    let dark = ui.visuals().dark_mode;
    // (controller, run, version): the version tells a replaced run from its predecessor even
    // if the allocator hands out the same address.
    let shown: Vec<(ControllerId, Arc<Run>, u64)> = runs
        .scenario
        .controllers
        .iter()
        .filter_map(|&c| {
            runs.slot(c)
                .run
                .clone()
                .map(|r| (c, r, runs.slot(c).version))
        })
        .collect();
    let t_end = runs.scenario.t_end;
    let joints: Vec<usize> = (0..3).filter(|&j| opts.joints[j]).collect();
    let mut clicked = None;
    let mut rects = Vec::new();
    let cache: Arc<Mutex<TraceCache>> = ui.ctx().memory_mut(|m| {
        m.data
            .get_temp_mut_or_default::<Arc<Mutex<TraceCache>>>(Id::unique("smclab-trace-cache"))
            .clone()
    });
    let Ok(mut cache) = cache.lock() else {
        return (None, Vec::new());
    };
    let cache = &mut *cache;
    for (fi, fig) in Fig::ALL.into_iter().enumerate() {
        if !opts.figs[fi] {
            continue;
        }
        let log = fig == Fig::E && opts.log_e;
        let unit = fig.unit();
        let ylabel = match (log, unit.is_empty()) {
            (true, _) => "|e| [rad] (log)".to_string(),
            (false, true) => fig.short().to_string(),
            (false, false) => format!("{} [{unit}]", fig.short()),
        };
        ui.label(egui::RichText::new(fig.title()).strong());
        let mut plot = Plot::new(("fig", fi))
            .height(height)
            .link_axis(group, [true, false])
            .link_cursor(group, [true, false])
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
        let shown = &shown;
        let joints = &joints;
        let cache = &mut *cache;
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
            for &j in joints.iter() {
                let style = JOINT_STYLES[j];
                let jname = if joints.len() > 1 {
                    format!(" {}", j + 1)
                } else {
                    String::new()
                };
                if fig == Fig::Theta {
                    if let Some((_, r, v)) = shown.first() {
                        let pts = cache.get((fi, j, 0, false), ident(r, *v), |buf| {
                            let range = visible_range(r.len(), r.dt, x0, x1);
                            min_max(&r.t, |k| r.qd[k][j], range, columns, buf);
                        });
                        pu.line(
                            Line::new(format!("θd{jname}"), pts)
                                .color(colors::desired(dark))
                                .width(1.5)
                                .style(LineStyle::Dashed { length: 6.0 }),
                        );
                    }
                }
                for (c, r, v) in shown.iter() {
                    let pts = cache.get((fi, j, 1 + c.index(), log), ident(r, *v), |buf| {
                        let range = visible_range(r.len(), r.dt, x0, x1);
                        if log {
                            min_max(
                                &r.t,
                                |k| r.e[k][j].abs().max(LOG_FLOOR).log10(),
                                range,
                                columns,
                                buf,
                            );
                        } else {
                            min_max(&r.t, |k| fig.value(r, k, j), range, columns, buf);
                        }
                    });
                    pu.line(
                        Line::new(format!("{}{jname}", c.label()), pts)
                            .color(colors::controller(*c))
                            .width(1.6)
                            .style(style),
                    );
                }
            }
            for (c, r, _) in shown.iter() {
                if let Some((t, _)) = r.diverged() {
                    pu.vline(
                        VLine::new(format!("{} diverged", c.label()), t)
                            .color(colors::controller(*c))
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
        rects.push((fig, resp.response.rect));
        if resp.response.clicked() {
            if let Some(p) = resp.response.interact_pointer_pos() {
                clicked = Some(resp.transform.value_from_position(p).x.clamp(0.0, t_end));
            }
        }
    }
    if shown.is_empty() {
        ui.weak("Computing the first runs…");
    }
    (clicked, rects)
}
