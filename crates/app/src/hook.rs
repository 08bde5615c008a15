//! The JS-visible test hook `window.__smclab` (wasm only; natively it is kept but not published).
//! Documented in `crates/app/README.md`. Browser tests read numbers here instead of scraping
//! pixels, and find widgets by the rectangles listed under `widgets`. The field names are what
//! `tests/e2e/` reads: keep them.
//!
//! The hook is filled in one place, [`Hook::fill`], from the app's state at the end of a frame.

use crate::history::History;
use crate::modified;
use crate::platform;
use crate::playback::Playback;
use crate::reference::{Compare, Delta};
use crate::runs::Runs;
use crate::session::Session;
use crate::ui::View;
use crate::widgets::Widgets;
use serde::Serialize;
use smclab_core::kinematics::end_effector;
use smclab_core::params::ParamError;
use smclab_core::{presets, ControllerId, Scenario};

/// Banner entries listed in the hook (its `banner_total` counts them all).
pub const HOOK_BANNER_ITEMS: usize = 200;
use std::collections::{BTreeMap, HashMap, VecDeque};

/// Per-controller state.
#[derive(Clone, Debug, Default, Serialize)]
pub struct ControllerHook {
    /// "finished", "diverged", "running" (first run not done yet) or "off".
    pub status: String,
    /// Fraction of the pending recomputation (1 when idle).
    pub progress: f64,
    /// Table 2's E_j over the whole horizon (rad), of the run on screen.
    pub e: Option<[f64; 3]>,
    /// E_j over [0, 10 s] and [0, 30 s] when the horizon reaches them.
    pub e10: Option<[f64; 3]>,
    pub e30: Option<[f64; 3]>,
    pub steady_max_abs_error: Option<[f64; 3]>,
    pub peak_torque: Option<[f64; 3]>,
    /// Divergence time and reason.
    pub diverged_t: Option<f64>,
    pub diverged_reason: Option<String>,
    /// Joint angles and end-effector position (m, world frame) at the playback time.
    pub q: Option<[f64; 3]>,
    pub ee: Option<[f64; 3]>,
    /// Computation time of the last run (ms) and the frames it was spread over.
    pub last_run_ms: Option<f64>,
    pub last_run_frames: u32,
    /// Bumped every time a new run of this controller lands.
    pub version: u64,
    /// With a pinned reference: its E_j over [0, T], [0, 10 s], [0, 30 s], and the change of
    /// the run on screen from it (now − reference; `delta_pct_e` in % of the reference).
    pub ref_e: Option<[f64; 3]>,
    pub ref_e10: Option<[f64; 3]>,
    pub ref_e30: Option<[f64; 3]>,
    pub delta_e: Option<[f64; 3]>,
    pub delta_e10: Option<[f64; 3]>,
    pub delta_e30: Option<[f64; 3]>,
    pub delta_pct_e: Option<[Option<f64>; 3]>,
    /// Whether Table 2 shows the paper's printed rows for this controller.
    pub paper_rows: bool,
}

/// The whole hook.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Hook {
    /// True once the first frame was drawn and every enabled controller has a complete run.
    pub ready: bool,
    /// True while any recomputation is pending.
    pub busy: bool,
    /// "webgpu", "webgl2" (browser) or the native wgpu backend name.
    pub backend: String,
    /// The core's build id (`job::BUILD`): a Web Worker of the pool must report the same.
    pub build: &'static str,
    /// The pool's probe (`probe.rs`): its state and what returned.
    pub pool: crate::probe::PoolHook,
    /// Frames drawn so far.
    pub frame: u64,
    /// When the first frame was drawn (ms since the page's navigation start in the browser).
    pub first_frame_ms: Option<f64>,
    /// Frames per second over the last (up to) 60 frames.
    pub fps: f64,
    /// CPU time of the last frame's UI code (ms), of which simulation.
    pub ui_ms: f64,
    pub sim_ms: f64,
    /// Playback time (s), whether playing, speed factor, horizon (s).
    pub t: f64,
    pub playing: bool,
    pub speed: f64,
    pub t_end: f64,
    pub theme: String,
    pub presentation: bool,
    /// smc / nftsmc / ftsmc.
    pub controllers: BTreeMap<String, ControllerHook>,
    /// The desired pose at the playback time: θd and its end effector.
    pub desired_q: [f64; 3],
    pub desired_ee: [f64; 3],
    /// Validation / parse errors of the edited scenario ("key: message"); the last valid
    /// scenario keeps running while there are any.
    pub errors: Vec<String>,
    /// The last error or panic message (set by the panic hook too).
    pub last_error: Option<String>,
    /// The scenario the runs on screen belong to, as `key=value` pairs that differ from the
    /// paper preset.
    pub scenario_diff: Vec<String>,
    /// Screen rectangles of named widgets in CSS pixels: [x, y, width, height].
    pub widgets: BTreeMap<String, [f32; 4]>,
    /// The plots: figures, joints, focus, zoom window, hidden controllers, each plot's bounds
    /// (`ui/plots.rs`).
    pub plots: crate::ui::plots::PlotsHook,
    /// The paper's conditions of each run on screen (`smclab_core::checks::RunChecks`, as
    /// `smclab theory --json` prints them), and the side column's tab (`table2`, `theory`,
    /// `equations`).
    pub theory: Vec<smclab_core::checks::RunChecks>,
    /// The Theory tab's (Σ1, Σ2) plane's view when last drawn, [log10 Σ1 min, max, log10 Σ2
    /// min, max], over the widget `sigma_plane`.
    pub sigma_plane: Option<[f64; 4]>,
    pub side_tab: &'static str,
    /// The lesson bar: the lesson's name and title, the step shown (from 1) and how many.
    pub lesson: Option<crate::ui::lesson_bar::LessonHook>,
    /// The palette in use (`standard`, `colour-blind`) and the controllers' colours in it.
    pub palette: &'static str,
    /// While a video is recorded: the fraction of the run recorded, and when it started (ms).
    pub recording: Option<f64>,
    pub recording_started_ms: Option<f64>,
    pub colours: BTreeMap<String, [u8; 3]>,
    /// 3D view: whether the wgpu arm view is active.
    pub arm_view: String,
    /// The view as a link carries it (`view.figures=…&view.t=…`; empty for the default view).
    pub view_link: String,
    /// Undo/redo (`history.rs`): whether each is possible and what it would undo/redo.
    pub can_undo: bool,
    pub can_redo: bool,
    pub undo_what: Option<String>,
    pub redo_what: Option<String>,
    /// The running scenario left its preset; how (`key: preset value → current value`).
    pub preset_modified: bool,
    pub preset_changes: Vec<String>,
    /// A reference is pinned (`reference.rs`), how many runs it holds, and the notice of why
    /// the last one was dropped or refused.
    pub reference_pinned: bool,
    pub reference_runs: usize,
    pub reference_notice: Option<String>,
    /// The gain map (`ui/sweep_window.rs`).
    pub sweep: crate::ui::sweep_window::SweepHook,
    /// Share link, presets, saved work, import/export (`session/`), at the top level.
    #[serde(flatten)]
    pub work: WorkHook,
    /// When the last 60 frames were drawn (ms), for `fps`.
    #[serde(skip)]
    frame_times: VecDeque<f64>,
}

/// What the hook shows of the session and the presets window (flattened into `window.__smclab`).
#[derive(Clone, Debug, Default, Serialize)]
pub struct WorkHook {
    /// The fragment in the address bar (without `#`), as the app last wrote or read it.
    pub fragment: String,
    /// A fragment write is waiting for the debounce.
    pub fragment_pending: bool,
    /// The share link of the running scenario.
    pub link: String,
    /// History entries pushed and replaced by the app since the page loaded.
    pub history_pushes: u32,
    pub history_replaces: u32,
    /// The banner's entries (`key: reason`, the first `HOOK_BANNER_ITEMS`), empty when no
    /// banner is shown, how many there are in all, and its sources (`link`, `import`,
    /// `saved work`, `saving`).
    pub banner: Vec<String>,
    pub banner_total: usize,
    pub banner_sources: Vec<String>,
    /// Saved data found at start-up could not be read nor backed up: it is held (not
    /// overwritten) until downloaded from the banner.
    pub saved_held: bool,
    /// The running scenario's preset and its title.
    pub preset: String,
    pub preset_title: String,
    /// Names of the user's saved presets.
    pub saved_presets: Vec<String>,
    /// Copy-link state: `copied`, `copying`, or `fallback: <reason>` (the link is then shown in
    /// a selectable field); null when nothing is shown.
    pub copy_link: Option<String>,
    /// The last status line (exports, imports), and the number of files exported.
    pub status: Option<String>,
    pub exports: u32,
    pub last_export: Option<String>,
    /// Whether the presets window is open.
    pub presets_open: bool,
    /// Where saved work goes (`localStorage`, a directory, or memory).
    pub storage: String,
    /// The size of the wasm memory (bytes; 0 natively): what any input may grow it to is
    /// bounded, and the browser tests check it.
    pub memory_bytes: u64,
    /// The import being worked through (spread over frames): `{name, what, done, total,
    /// queued}`; null when none runs.
    pub import: Option<ImportHook>,
    /// How long the last import's JSON parse took (ms, in the frame that took the file up).
    pub import_parse_ms: Option<f64>,
}

/// Where a running import stands.
#[derive(Clone, Debug, Default, Serialize)]
pub struct ImportHook {
    pub name: String,
    pub what: String,
    pub done: usize,
    pub total: usize,
    pub queued: usize,
}

/// What the hook is filled from.
pub struct Sources<'a> {
    /// Frames drawn so far, and now (ms, `clock::now_ms`).
    pub frame: u64,
    pub now_ms: f64,
    pub backend: &'a str,
    pub playback: &'a Playback,
    pub view: &'a View,
    /// The view's `view.*` entries (`view_link`).
    pub view_link: &'a str,
    pub runs: &'a Runs,
    /// Validation errors of the edited scenario and syntax errors of the gain panel's entries.
    pub errors: &'a [ParamError],
    pub parse_errors: &'a HashMap<&'static str, String>,
    pub widgets: &'a Widgets,
    pub plots: &'a crate::ui::plots::PlotsPanel,
    pub theory: &'a crate::ui::theory::TheoryPanel,
    pub lesson: Option<&'a (crate::lesson_link::LessonAt, smclab_core::lesson::Lesson)>,
    pub recording: &'a crate::recording::Recording,
    pub session: &'a Session,
    pub history: &'a History,
    pub compare: &'a Compare,
    pub probe: &'a crate::probe::Probe,
    /// Whether the presets window is open.
    pub presets_open: bool,
    pub sweep: crate::ui::sweep_window::SweepHook,
    /// Which arm view drew (`wgpu`, `painter`).
    pub arm_view: &'a str,
    /// CPU time of this frame's UI code and of its simulation slice (ms).
    pub ui_ms: f64,
    pub sim_ms: f64,
}

/// A controller's status in the hook.
fn status(run: Option<&smclab_core::Run>, enabled: bool) -> &'static str {
    match (run, enabled) {
        (_, false) => "off",
        (None, true) => "running",
        (Some(r), true) if r.diverged().is_some() => "diverged",
        (Some(_), true) => "finished",
    }
}

/// The session's part of the hook.
fn work_hook(session: &Session, running: &Scenario, presets_open: bool) -> WorkHook {
    let banner = &session.banner;
    let (pushes, replaces) = session.history_counts();
    WorkHook {
        fragment: session.fragment().to_string(),
        fragment_pending: session.fragment_pending(),
        link: session.link(running),
        history_pushes: pushes,
        history_replaces: replaces,
        banner: banner
            .iter()
            .flat_map(|n| n.items.iter())
            .take(HOOK_BANNER_ITEMS)
            .map(|e| e.to_string())
            .collect(),
        banner_total: banner.iter().map(|n| n.items.len()).sum(),
        banner_sources: banner
            .iter()
            .map(|n| n.source.as_str().to_string())
            .collect(),
        saved_held: session.store.held().is_some(),
        preset: running.preset.clone(),
        preset_title: presets::get(&running.preset)
            .map(|p| p.title.clone())
            .unwrap_or_default(),
        saved_presets: session.presets().iter().map(|p| p.name.clone()).collect(),
        copy_link: session.copy.as_ref().map(|c| match c.outcome() {
            None => "copying".to_string(),
            Some(Ok(())) => "copied".to_string(),
            Some(Err(e)) => format!("fallback: {e}"),
        }),
        status: session.status.as_ref().map(|s| s.text.clone()),
        exports: session.exports,
        last_export: session.last_export.clone(),
        presets_open,
        storage: session.storage(),
        memory_bytes: platform::memory_bytes(),
        import: session.import_progress().map(|p| ImportHook {
            name: p.name,
            what: p.what.to_string(),
            done: p.done,
            total: p.total,
            queued: p.queued,
        }),
        import_parse_ms: session.last_parse_ms,
    }
}

impl Hook {
    /// Fills every field from the app's state at the end of a frame.
    pub fn fill(&mut self, s: &Sources<'_>) {
        self.frame_times.push_back(s.now_ms);
        while self.frame_times.len() > 60 {
            self.frame_times.pop_front();
        }
        self.frame = s.frame;
        if self.first_frame_ms.is_none() {
            self.first_frame_ms = Some(s.now_ms);
        }
        self.fps = match (self.frame_times.front(), self.frame_times.back()) {
            (Some(a), Some(b)) if b > a => (self.frame_times.len() - 1) as f64 * 1e3 / (b - a),
            _ => 0.0,
        };
        self.ui_ms = s.ui_ms;
        self.sim_ms = s.sim_ms;
        self.backend = s.backend.to_string();
        self.build = smclab_core::job::BUILD;
        self.pool = s.probe.hook();
        let (runs, t) = (s.runs, s.playback.t);
        self.t = t;
        self.playing = s.playback.playing;
        self.speed = s.playback.speed;
        self.t_end = runs.scenario.t_end;
        self.theme = if s.view.dark { "dark" } else { "light" }.into();
        self.presentation = s.view.presentation;
        self.view_link = s.view_link.to_string();
        self.busy = runs.busy();
        let mut all_ready = true;
        self.controllers.clear();
        for c in ControllerId::ALL {
            let slot = runs.slot(c);
            let enabled = runs.scenario.controllers.contains(&c);
            let mut ch = ControllerHook {
                status: status(slot.run.as_deref(), enabled).into(),
                progress: slot.progress(),
                version: slot.version,
                last_run_ms: slot.last_ms,
                last_run_frames: slot.last_frames,
                ..Default::default()
            };
            if enabled && slot.run.is_none() {
                all_ready = false;
            }
            ch.paper_rows = enabled && modified::paper_rows_differ(&runs.scenario, c).is_empty();
            if let (Some(p), Some(m)) = (
                s.compare.pinned.as_ref().and_then(|r| r.of(c)),
                slot.summary.as_ref().filter(|_| enabled),
            ) {
                let sub = |a: Option<[f64; 3]>, b: Option<[f64; 3]>| {
                    a.zip(b).map(|(a, b)| std::array::from_fn(|j| a[j] - b[j]))
                };
                ch.ref_e = Some(p.e);
                ch.ref_e10 = p.e10;
                ch.ref_e30 = p.e30;
                ch.delta_e = sub(Some(m.mean_abs_error), Some(p.e));
                ch.delta_e10 = sub(slot.e10, p.e10);
                ch.delta_e30 = sub(slot.e30, p.e30);
                ch.delta_pct_e = Some(std::array::from_fn(|j| {
                    Delta::of(m.mean_abs_error[j], p.e[j]).pct
                }));
            }
            if let (Some(r), Some(m)) = (&slot.run, &slot.summary) {
                ch.e = Some(m.mean_abs_error);
                ch.e10 = slot.e10;
                ch.e30 = slot.e30;
                ch.steady_max_abs_error = Some(m.steady_max_abs_error);
                ch.peak_torque = Some(m.peak_torque);
                if let Some((t, why)) = r.diverged() {
                    ch.diverged_t = Some(t);
                    ch.diverged_reason = Some(why.to_string());
                }
                if !r.is_empty() {
                    let q = r.q[r.index_at(t)];
                    let p = end_effector(&q);
                    ch.q = Some(q);
                    ch.ee = Some([p.x, p.y, p.z]);
                }
            }
            self.controllers.insert(c.as_str().to_string(), ch);
        }
        let qd = runs.scenario.traj.at(t).q;
        let p = end_effector(&qd);
        self.desired_q = qd;
        self.desired_ee = [p.x, p.y, p.z];
        self.ready = all_ready && s.frame > 1;
        self.errors = s
            .errors
            .iter()
            .map(|e| e.to_string())
            .chain(s.parse_errors.iter().map(|(k, m)| format!("{k}: {m}")))
            .collect();
        self.scenario_diff = runs
            .scenario
            .diff(&Scenario::paper())
            .into_iter()
            .map(|(k, v)| format!("{k}={v}"))
            .collect();
        self.widgets = s.widgets.0.clone();
        self.plots = s.plots.hook();
        self.theory = s.theory.checks();
        self.sigma_plane = s.theory.plane;
        self.recording = s.recording.progress();
        self.recording_started_ms = s.recording.started_ms();
        self.palette = if crate::controllers::colour_blind() {
            "colour-blind"
        } else {
            "standard"
        };
        self.colours = ControllerId::ALL
            .iter()
            .map(|&c| (c.as_str().to_string(), crate::controllers::rgb(c)))
            .collect();
        self.lesson = s.lesson.map(|(at, l)| crate::ui::lesson_bar::hook(at, l));
        self.side_tab = match s.view.side {
            crate::ui::SideTab::Table2 => "table2",
            crate::ui::SideTab::Theory => "theory",
            crate::ui::SideTab::Equations => "equations",
        };
        self.arm_view = s.arm_view.to_string();
        self.can_undo = s.history.undo_what().is_some();
        self.can_redo = s.history.redo_what().is_some();
        self.undo_what = s.history.undo_what().map(str::to_string);
        self.redo_what = s.history.redo_what().map(str::to_string);
        let changes = modified::from_preset(&runs.scenario);
        self.preset_modified = !changes.is_empty();
        self.preset_changes = modified::lines(&changes);
        self.reference_pinned = s.compare.pinned.is_some();
        self.reference_runs = s.compare.shown().len();
        self.reference_notice = s.compare.notice.clone();
        self.work = work_hook(s.session, &runs.scenario, s.presets_open);
        self.sweep = s.sweep.clone();
    }

    /// Publishes the hook as `window.__smclab` (wasm) and mirrors a short status into the
    /// page title; natively tests read the app's state instead.
    pub fn publish(&self) {
        if !platform::IS_WEB {
            return;
        }
        if let Ok(text) = serde_json::to_string(self) {
            platform::publish_hook(&text, self.ready);
        }
    }
}
