//! Where saved work is kept: a key-value store of strings. Memory is here (tests, and the
//! fallback when the browser refuses `localStorage`); `localStorage` and one file per key
//! natively are in `platform` (`platform::default_backend`).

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
