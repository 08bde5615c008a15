//! Where saved work is kept: a key-value store of strings — `localStorage` on the web, one file
//! per key natively, memory in tests (and when the browser refuses `localStorage`).

use std::collections::BTreeMap;

/// A key-value store of strings (localStorage, files, or memory in tests).
pub trait Backend {
    /// The value under `key`; `Err` when the store has one that cannot be read (the caller
    /// must then treat it as present and never overwrite it blindly).
    fn get(&self, key: &str) -> Result<Option<String>, String>;
    fn set(&mut self, key: &str, value: &str) -> Result<(), String>;
    fn remove(&mut self, key: &str);
    /// Where the data lives, for messages.
    fn describe(&self) -> String;
}

/// An in-memory store (tests; and the fallback when the browser refuses `localStorage`). With a
/// quota it refuses a write that would take the total size of keys and values past it, as
/// `localStorage` does (`QuotaExceededError`), and keeps the old value.
#[derive(Clone, Debug, Default)]
pub struct Memory {
    pub map: BTreeMap<String, String>,
    pub quota: Option<usize>,
}

impl Memory {
    /// A store that holds at most `bytes` of keys and values together.
    pub fn with_quota(bytes: usize) -> Memory {
        Memory {
            map: BTreeMap::new(),
            quota: Some(bytes),
        }
    }

    fn used_without(&self, key: &str) -> usize {
        self.map
            .iter()
            .filter(|(k, _)| k.as_str() != key)
            .map(|(k, v)| k.len() + v.len())
            .sum()
    }
}

impl Backend for Memory {
    fn get(&self, key: &str) -> Result<Option<String>, String> {
        Ok(self.map.get(key).cloned())
    }
    fn set(&mut self, key: &str, value: &str) -> Result<(), String> {
        if let Some(q) = self.quota {
            if self.used_without(key) + key.len() + value.len() > q {
                return Err(format!(
                    "QuotaExceededError: {key} does not fit in {q} bytes"
                ));
            }
        }
        self.map.insert(key.to_string(), value.to_string());
        Ok(())
    }
    fn remove(&mut self, key: &str) {
        self.map.remove(key);
    }
    fn describe(&self) -> String {
        "memory (not kept across reloads)".into()
    }
}

/// The browser's `localStorage`.
#[cfg(target_arch = "wasm32")]
pub struct LocalStorage(web_sys::Storage);

#[cfg(target_arch = "wasm32")]
impl LocalStorage {
    pub fn open() -> Option<LocalStorage> {
        web_sys::window()?
            .local_storage()
            .ok()
            .flatten()
            .map(LocalStorage)
    }
}

#[cfg(target_arch = "wasm32")]
impl Backend for LocalStorage {
    fn get(&self, key: &str) -> Result<Option<String>, String> {
        self.0
            .get_item(key)
            .map_err(|e| format!("localStorage refused to read {key}: {e:?}"))
    }
    fn set(&mut self, key: &str, value: &str) -> Result<(), String> {
        self.0
            .set_item(key, value)
            .map_err(|e| format!("localStorage refused to store {key}: {e:?}"))
    }
    fn remove(&mut self, key: &str) {
        let _ = self.0.remove_item(key);
    }
    fn describe(&self) -> String {
        "localStorage".into()
    }
}

/// One file per key in a directory (native).
#[cfg(not(target_arch = "wasm32"))]
pub struct Files(pub std::path::PathBuf);

#[cfg(not(target_arch = "wasm32"))]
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

#[cfg(not(target_arch = "wasm32"))]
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
        let cap = super::MAX_DOC_BYTES as u64;
        let mut bytes = Vec::new();
        file.take(cap + 1)
            .read_to_end(&mut bytes)
            .map_err(|e| format!("{}: {e}", p.display()))?;
        if bytes.len() as u64 > cap {
            return Err(format!(
                "{} is larger than the {}-byte limit",
                p.display(),
                super::MAX_DOC_BYTES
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

/// The store for this platform (memory when the browser refuses localStorage).
pub fn default_backend() -> Box<dyn Backend> {
    #[cfg(target_arch = "wasm32")]
    {
        match LocalStorage::open() {
            Some(s) => Box::new(s),
            None => Box::new(Memory::default()),
        }
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        Box::new(Files(Files::default_dir()))
    }
}
