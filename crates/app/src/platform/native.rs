//! The native side of `platform`: files in the working directory, egui's clipboard, no
//! address bar.

use super::{CopyResult, Inbox};
use crate::share::Nav;

/// Whether the app runs in a browser (an address bar to follow).
pub const IS_WEB: bool = false;

/// A monotonic clock in milliseconds.
pub fn now_ms() -> f64 {
    use std::sync::OnceLock;
    use std::time::Instant;
    static START: OnceLock<Instant> = OnceLock::new();
    START.get_or_init(Instant::now).elapsed().as_secs_f64() * 1e3
}

/// The fragment in the address bar, without `#` (none natively).
pub fn read_fragment() -> String {
    String::new()
}

/// The page's address without fragment (a placeholder natively).
pub fn page_url() -> String {
    "http://127.0.0.1:8080/".to_string()
}

/// Writes a history change (nothing natively).
pub fn write_history(_nav: &Nav) {}

/// Repaints when the address bar changes under the app (nothing natively).
pub fn listen_navigation(_ctx: &egui::Context) {}

/// Copies `text` with egui's clipboard.
pub fn copy_to_clipboard(ctx: &egui::Context, text: &str, result: CopyResult) {
    ctx.copy_text(text.to_string());
    if let Ok(mut g) = result.lock() {
        *g = Some(Ok(()));
    }
}

/// Writes `bytes` into the working directory. Returns where it went (for the status line).
pub fn save_file(name: &str, _mime: &str, bytes: &[u8]) -> Result<String, String> {
    let dir = std::env::current_dir().map_err(|e| e.to_string())?;
    let path = dir.join(name);
    std::fs::write(&path, bytes).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(format!(
        "wrote {} ({})",
        path.display(),
        crate::format::human_bytes(bytes.len())
    ))
}

/// Reads a dropped file into the inbox.
pub fn read_dropped(
    _ctx: &egui::Context,
    file: egui::DroppedFileHandle,
    name: String,
    inbox: &Inbox,
) {
    let r = file
        .bytes()
        .map(|b| String::from_utf8_lossy(&b).into_owned());
    if let Ok(mut q) = inbox.lock() {
        q.push((name, r));
    }
}

/// Publishes the test hook (nothing natively: tests read the app's state).
pub fn publish_hook(_json: &str, _ready: bool) {}

/// No file picker natively: the presets window's path field does the job.
#[derive(Default)]
pub struct FilePicker {}

impl FilePicker {
    /// `Ok(false)`: there is no picker here.
    pub fn open(&mut self, _ctx: &egui::Context, _inbox: &Inbox) -> Result<bool, String> {
        Ok(false)
    }
}

/// Reads a file by path.
pub fn read_file(path: &str) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| e.to_string())
}

/// The wasm memory's size in bytes (0 natively).
pub fn memory_bytes() -> u64 {
    0
}
