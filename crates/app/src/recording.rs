//! Recording the playback as a video, for slides: *Record video* rewinds to t = 0, plays at
//! the playback speed and records the canvas (`platform::Recorder`: the browser's
//! MediaRecorder, WebM) until the run's end or *Stop*; then the file is offered as a download
//! (`smclab-<preset>.webm`). No UI here: the strip draws the button and the progress.

use crate::platform::{self, Recorder, SaveResult};

/// Frames per second asked of the canvas capture (the canvas gives what it draws).
pub const FPS: f64 = 30.0;

/// A recording in progress, or the outcome of the last one.
#[derive(Default)]
pub struct Recording {
    active: Option<Active>,
    /// The last recording's download (its message for the status line, or why it failed).
    pub done: SaveResult,
}

struct Active {
    rec: Recorder,
    name: String,
    /// Playback time reached so far (s) and the run's end.
    t: f64,
    t_end: f64,
    /// When it started (ms, `platform::now_ms`), for the hook.
    started_ms: f64,
}

impl Recording {
    /// Starts recording a playback of `t_end` seconds named after `preset`; Err says why not.
    pub fn start(&mut self, preset: &str, t_end: f64) -> Result<(), String> {
        if self.active.is_some() {
            return Ok(());
        }
        let rec = Recorder::start(FPS)?;
        let safe: String = preset
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || c == '-' {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        self.active = Some(Active {
            rec,
            name: format!("smclab-{safe}.webm"),
            t: 0.0,
            t_end,
            started_ms: platform::now_ms(),
        });
        Ok(())
    }

    /// Follows the playback: at its end (`t` at `t_end`, or wrapped back to the start) or when
    /// it stopped playing, the recording stops and its file is offered.
    pub fn follow(&mut self, t: f64, playing: bool, ctx: &egui::Context) {
        let Some(a) = &mut self.active else { return };
        let wrapped = t < a.t;
        a.t = t;
        if t >= a.t_end || wrapped || !playing {
            self.stop(ctx);
        } else {
            ctx.request_repaint();
        }
    }

    /// Stops now (the Stop button); the file follows when the browser has it.
    pub fn stop(&mut self, ctx: &egui::Context) {
        if let Some(a) = self.active.take() {
            a.rec.stop(a.name, self.done.clone(), ctx.clone());
        }
    }

    /// The fraction of the run recorded so far, while recording.
    pub fn progress(&self) -> Option<f64> {
        self.active
            .as_ref()
            .map(|a| (a.t / a.t_end.max(1e-9)).clamp(0.0, 1.0))
    }

    /// When the recording in progress started (ms).
    pub fn started_ms(&self) -> Option<f64> {
        self.active.as_ref().map(|a| a.started_ms)
    }

    /// The outcome of the last recording, once (for the status line).
    pub fn take_done(&self) -> Option<Result<String, String>> {
        self.done.lock().ok().and_then(|mut d| d.take())
    }
}
