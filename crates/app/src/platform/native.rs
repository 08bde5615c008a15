//! The native side of `platform`: files in the working directory, egui's clipboard, no
//! address bar.

use super::{CopyResult, Inbox};
use crate::share::Nav;
use crate::storage::Backend;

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

/// Natively no page script asks the pool's probe for anything (`probe.rs`).
pub fn take_pool_probe() -> Vec<(u64, String, String)> {
    Vec::new()
}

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

/// One file per key in a directory (native).
pub struct Files(pub std::path::PathBuf);

impl Files {
    /// `$SMCLAB_DATA_DIR`, `$XDG_DATA_HOME/smclab`, `~/.local/share/smclab`, else `./.smclab`.
    pub fn default_dir() -> std::path::PathBuf {
        let env = |k: &str| {
            std::env::var_os(k)
                .filter(|v| !v.is_empty())
                .map(std::path::PathBuf::from)
        };
        env("SMCLAB_DATA_DIR")
            .or_else(|| env("XDG_DATA_HOME").map(|d| d.join("smclab")))
            .or_else(|| env("HOME").map(|d| d.join(".local/share/smclab")))
            .unwrap_or_else(|| std::path::PathBuf::from(".smclab"))
    }
    fn path(&self, key: &str) -> std::path::PathBuf {
        let safe: String = key
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || c == '.' || c == '-' || c == '_' {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        self.0.join(format!("{safe}.json"))
    }
}

impl Backend for Files {
    fn get(&self, key: &str) -> Result<Option<String>, String> {
        use std::io::Read as _;
        let p = self.path(key);
        let file = match std::fs::File::open(&p) {
            Ok(f) => f,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => return Err(format!("{}: {e}", p.display())),
        };
        // Never more than the largest document read (a huge or endless file is refused, not
        // read whole).
        let cap = crate::storage::MAX_DOC_BYTES as u64;
        let mut bytes = Vec::new();
        file.take(cap + 1)
            .read_to_end(&mut bytes)
            .map_err(|e| format!("{}: {e}", p.display()))?;
        if bytes.len() as u64 > cap {
            return Err(format!(
                "{} is larger than the {}-byte limit",
                p.display(),
                crate::storage::MAX_DOC_BYTES
            ));
        }
        String::from_utf8(bytes)
            .map(Some)
            .map_err(|_| format!("{}: not UTF-8 text", p.display()))
    }
    fn set(&mut self, key: &str, value: &str) -> Result<(), String> {
        let p = self.path(key);
        std::fs::create_dir_all(&self.0).map_err(|e| format!("{}: {e}", self.0.display()))?;
        let tmp = p.with_extension("json.tmp");
        std::fs::write(&tmp, value)
            .and_then(|()| std::fs::rename(&tmp, &p))
            .map_err(|e| format!("{}: {e}", p.display()))
    }
    fn remove(&mut self, key: &str) {
        let _ = std::fs::remove_file(self.path(key));
    }
    fn describe(&self) -> String {
        self.0.display().to_string()
    }
}

/// The store for saved work: files under [`Files::default_dir`].
pub fn default_backend() -> Box<dyn Backend> {
    Box::new(Files(Files::default_dir()))
}

/// Video recording needs the browser's MediaRecorder: natively it does not start.
pub struct Recorder;

impl Recorder {
    pub fn start(_fps: f64) -> Result<Recorder, String> {
        Err("recording a video needs the browser (MediaRecorder); natively, export PNGs".into())
    }

    pub fn stop(self, _name: String, done: super::SaveResult, _ctx: egui::Context) {
        if let Ok(mut d) = done.lock() {
            *d = Some(Err("no recording".into()));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::storage::{SaveError, Saved, Store, KEY, MAX_DOC_BYTES};
    use smclab_core::Scenario;

    fn gains(alpha: f64) -> Scenario {
        let mut s = Scenario::paper();
        s.ftsmc.alpha = [alpha; 3];
        s
    }

    #[test]
    fn files_backend_writes_and_reads_and_refuses_a_huge_file() {
        let dir = std::env::temp_dir().join(format!("smclab-storage-test-{}", std::process::id()));
        let mut f = Files(dir.clone());
        assert_eq!(f.get(KEY), Ok(None));
        let saved = Saved {
            last: Some(gains(0.8)),
            view: "view.joints=1,2".into(),
            presets: vec![],
        };
        let (mut store, _) = Store::open(Box::new(Files(dir.clone())));
        store.commit(saved.clone()).expect("save");
        assert_eq!(Store::open(Box::new(Files(dir.clone()))).0.saved(), &saved);
        // A file larger than anything read: refused, left alone, and nothing is written over it.
        let path = dir.join(format!("{KEY}.json"));
        let file = std::fs::File::create(&path).expect("create");
        file.set_len(MAX_DOC_BYTES as u64 + 10)
            .expect("sparse file");
        let (mut store, notes) = Store::open(Box::new(Files(dir.clone())));
        assert!(store.held().is_some(), "{notes:?}");
        assert!(notes[0].message.contains("limit"), "{}", notes[0]);
        assert_eq!(store.commit(saved), Err(SaveError::Held));
        assert_eq!(
            std::fs::metadata(&path).map(|m| m.len()).ok(),
            Some(MAX_DOC_BYTES as u64 + 10)
        );
        f.remove(KEY);
        let _ = std::fs::remove_dir_all(dir);
    }
}
