//! Vertical marks on the time-series figures: where a run diverged, and on Fig. 3 the paper's
//! times per run and joint — when it reaches its manifold s = 0 (the measured reaching time),
//! when its error has converged (|e| below the settling tolerance to the end), and eq. 15's
//! bound T_s where it applies (FTSMC, |e(0)| > ϕ; counted from t = 0 with e(0) the initial
//! error, as `checks::run_checks` computes it). All three come from `run_checks`, the same
//! numbers the Theory tab shows; where eq. 15 does not apply nothing is drawn for it (the
//! Theory tab gives the reason). The marks are thin dashed lines in the controller's colour
//! with short labels along the plot's top edge, stacked in lanes where they would overlap.

use super::limits::YLimits;
use super::Shown;
use crate::colors;
use crate::controllers;
use egui_plot::{LineStyle, MarkerShape, PlotPoint, PlotUi, Points, Text, VLine};
use smclab_core::checks::{run_checks, RunChecks};
use smclab_core::theory::DEFAULT_SLIDING_TOL;
use smclab_core::ControllerId;
use std::collections::{BTreeMap, HashMap};
use std::sync::Arc;

/// What a mark shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// The measured reaching time: the first sample with |s| ≤ tol.
    Reach,
    /// The measured convergence time: |e| < the settling tolerance from here to the end.
    Converged,
    /// Eq. 15's bound T_s (FTSMC, where it applies).
    Eq15,
}

impl Kind {
    /// Its key in the hook's curves (`mark:<key>:<controller>`).
    pub fn key(self) -> &'static str {
        match self {
            Kind::Reach => "reach",
            Kind::Converged => "converged",
            Kind::Eq15 => "eq15",
        }
    }

    /// Its label at the plot's top edge.
    fn label(self) -> &'static str {
        match self {
            Kind::Reach => "s = 0",
            Kind::Converged => "conv.",
            Kind::Eq15 => "T_s",
        }
    }

    /// What it means, on hover.
    fn about(self) -> &'static str {
        match self {
            Kind::Reach => "reaches s = 0",
            Kind::Converged => "converged (|e| stays below the settling tolerance)",
            Kind::Eq15 => "eq. 15's bound T_s",
        }
    }
}

/// One mark: a controller's time of one kind.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mark {
    pub controller: ControllerId,
    pub kind: Kind,
    pub t: f64,
}

/// The marks of joint `j` of a run's checks: reaching time, convergence time and eq. 15's
/// bound, each only when there is one.
pub fn of_checks(rc: &RunChecks, j: usize) -> Vec<Mark> {
    let jc = &rc.joints[j];
    [
        (Kind::Reach, jc.reaching_time),
        (Kind::Converged, jc.converged_at),
        (Kind::Eq15, jc.eq15.as_ref().and_then(|e| e.total())),
    ]
    .into_iter()
    .filter_map(|(kind, t)| {
        t.filter(|t| t.is_finite()).map(|t| Mark {
            controller: rc.controller,
            kind,
            t,
        })
    })
    .collect()
}

/// The checks of the runs drawn, computed once per run version.
#[derive(Default)]
pub struct ChecksCache {
    map: HashMap<ControllerId, (usize, u64, Arc<RunChecks>)>,
}

impl ChecksCache {
    /// The checks of a run on screen with the law of the running scenario (`runs.scenario`,
    /// the scenario the run came from), as the Theory tab computes them.
    pub fn get(&mut self, runs: &crate::runs::Runs, (c, run, v): &Shown) -> Arc<RunChecks> {
        let ptr = Arc::as_ptr(run) as usize;
        if let Some((p, vv, rc)) = self.map.get(c) {
            if *p == ptr && vv == v {
                return rc.clone();
            }
        }
        let law = runs.scenario.controller(*c);
        let rc = Arc::new(run_checks(&law, run, DEFAULT_SLIDING_TOL));
        self.map.insert(*c, (ptr, *v, rc.clone()));
        rc
    }
}

/// How a frame's plot is sized, for placing labels: the time window, the y range and the
/// plot's size in points.
pub struct Frame {
    pub x: [f64; 2],
    pub y: [f64; 2],
    pub size: egui::Vec2,
    /// Label text size (points) and the line width factor of presentation mode.
    pub text: f32,
    pub line: f32,
}

/// Most label lanes below the top edge; further labels share the last lane.
const LANES: usize = 3;

/// Draws `marks` (those inside the window) and lists them in `curves` as
/// `mark:<kind>:<controller>` → [[t, y of the label]].
pub fn draw(
    pu: &mut PlotUi<'_>,
    marks: &[Mark],
    f: &Frame,
    curves: &mut BTreeMap<String, Vec<[f64; 2]>>,
) {
    let mut marks: Vec<Mark> = marks
        .iter()
        .filter(|m| m.t >= f.x[0] && m.t <= f.x[1])
        .copied()
        .collect();
    marks.sort_by(|a, b| a.t.total_cmp(&b.t));
    let px_per_s = f.size.x as f64 / (f.x[1] - f.x[0]).max(1e-12);
    let y_per_px = (f.y[1] - f.y[0]) / (f.size.y as f64).max(1.0);
    let lane_h = (f.text + 2.0) as f64;
    // Where each lane's last label ends (points from the plot's left).
    let mut ends = [f64::NEG_INFINITY; LANES];
    for m in &marks {
        let color = controllers::color(m.controller);
        let name = format!(
            "{} {} at {} s",
            m.controller.label(),
            m.kind.about(),
            crate::format::fmt_sig(m.t)
        );
        pu.vline(
            VLine::new(name.clone(), m.t)
                .color(color.gamma_multiply(0.8))
                .style(LineStyle::Dashed { length: 5.0 })
                .width(1.0 * f.line),
        );
        let x = (m.t - f.x[0]) * px_per_s;
        let width = m.kind.label().chars().count() as f64 * 0.6 * f.text as f64 + 6.0;
        let lane = (0..LANES).find(|&l| ends[l] < x).unwrap_or(LANES - 1);
        ends[lane] = x + width;
        let y = f.y[1] - (2.0 + lane as f64 * lane_h) * y_per_px;
        pu.text(
            Text::new(
                name,
                PlotPoint::new(m.t, y),
                egui::RichText::new(format!(" {}", m.kind.label())).size(f.text),
            )
            .color(color)
            .anchor(egui::Align2::LEFT_TOP),
        );
        curves.insert(
            format!("mark:{}:{}", m.kind.key(), m.controller.as_str()),
            vec![[m.t, y]],
        );
    }
}

/// Marks where each run on screen diverged: a dashed line in its colour and a label.
pub fn diverged(pu: &mut PlotUi<'_>, shown: &[Shown], top: f64, dark: bool) {
    for (c, r, _) in shown {
        if let Some((t, _)) = r.diverged() {
            pu.vline(
                VLine::new(format!("{} diverged", c.label()), t)
                    .color(controllers::color(*c))
                    .style(LineStyle::Dashed { length: 4.0 })
                    .width(2.0),
            );
            pu.text(
                Text::new(
                    format!("{} diverged", c.label()),
                    PlotPoint::new(t, top),
                    format!("× {} diverged at {t:.3} s", c.label()),
                )
                .color(colors::error(dark))
                .anchor(egui::Align2::RIGHT_TOP),
            );
        }
    }
}

/// Marks a value clipped by the robust limits: a triangle at the edge, at the time of the
/// extreme, with the value beside it, in the colour of the run it belongs to.
pub fn clipped<'a>(
    pu: &mut PlotUi<'_>,
    runs: impl Iterator<Item = (ControllerId, &'a [[f64; 2]])> + Clone,
    lim: &YLimits,
    dark: bool,
    (unit, log): (&str, bool),
    text_size: f32,
) {
    for (value, edge, up) in [(lim.above, lim.hi, true), (lim.below, lim.lo, false)] {
        let Some(v) = value else { continue };
        // The run and time of the extreme.
        let mut best: Option<(ControllerId, [f64; 2])> = None;
        for (c, pts) in runs.clone() {
            for p in pts {
                if p[1] == v {
                    best = Some((c, *p));
                }
            }
        }
        let (color, t) = match best {
            Some((c, p)) => (controllers::color(c), p[0]),
            None => (colors::error(dark), f64::NAN),
        };
        if !t.is_finite() {
            continue;
        }
        let span = lim.hi - lim.lo;
        let y = if up {
            edge - 0.03 * span
        } else {
            edge + 0.03 * span
        };
        pu.points(
            Points::new("clipped", vec![[t, y]])
                .shape(if up {
                    MarkerShape::Up
                } else {
                    MarkerShape::Down
                })
                .filled(true)
                .radius(5.0)
                .color(color),
        );
        let shown = if log { 10f64.powf(v) } else { v };
        let text = format!("{} {unit}", crate::format::fmt_sig(shown));
        pu.text(
            Text::new(
                "clipped value",
                PlotPoint::new(t, y),
                egui::RichText::new(text).size(text_size),
            )
            .color(color)
            .anchor(if up {
                egui::Align2::LEFT_TOP
            } else {
                egui::Align2::LEFT_BOTTOM
            }),
        );
    }
}

/// Says which torque trace is which (Fig. 5 when the actuator limited a run): at the plot's
/// top right, in `color`.
pub fn commanded_note(pu: &mut PlotUi<'_>, f: &Frame, color: egui::Color32) {
    let y_per_px = (f.y[1] - f.y[0]) / (f.size.y as f64).max(1.0);
    pu.text(
        Text::new(
            "commanded",
            PlotPoint::new(f.x[1], f.y[1] - 2.0 * y_per_px),
            egui::RichText::new("solid: applied τ · dashed: commanded τ ").size(f.text),
        )
        .color(color)
        .anchor(egui::Align2::RIGHT_TOP),
    );
}
