//! Saved work: the last scenario and the user's named presets, kept in `localStorage` on the
//! web and in files natively (`$SMCLAB_DATA_DIR`, else `$XDG_DATA_HOME/smclab`, else
//! `~/.local/share/smclab`).
//!
//! The stored document carries a schema version (`"schema": 1`). Older documents are migrated
//! (format 0: see [`migrate_v0`]); a document that cannot be read (malformed, unknown shape,
//! written by a newer version) is never dropped silently: its text is copied under a backup key
//! (`smclab.backup.<n>`) and the reason is reported in the app's banner.
//!
//! The same document shape is the presets export/import file.

use serde_json::{json, Value};
use smclab_core::params::ParamError;
use smclab_core::Scenario;
use std::collections::BTreeMap;

/// The schema this code writes.
pub const SCHEMA: u64 = 1;
/// Where the current document lives.
pub const KEY: &str = "smclab.saved";
/// Where format 0 (before schema versions) kept its state.
pub const KEY_V0: &str = "smclab";
/// Prefix of the backup keys (`smclab.backup.1`, `.2`, …).
pub const BACKUP_PREFIX: &str = "smclab.backup.";
/// Largest document read (bytes).
pub const MAX_DOC_BYTES: usize = 4 * 1024 * 1024;

/// A named scenario saved by the user.
#[derive(Clone, Debug, PartialEq)]
pub struct UserPreset {
    pub name: String,
    pub scenario: Scenario,
}

/// Everything that is saved.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Saved {
    pub last: Option<Scenario>,
    pub presets: Vec<UserPreset>,
}

/// A key-value store of strings (localStorage, files, or memory in tests).
pub trait Backend {
    fn get(&self, key: &str) -> Option<String>;
    fn set(&mut self, key: &str, value: &str) -> Result<(), String>;
    fn remove(&mut self, key: &str);
    /// Where the data lives, for messages.
    fn describe(&self) -> String;
}

/// An in-memory store (tests; and the fallback when the browser refuses localStorage).
#[derive(Clone, Debug, Default)]
pub struct Memory(pub BTreeMap<String, String>);

impl Backend for Memory {
    fn get(&self, key: &str) -> Option<String> {
        self.0.get(key).cloned()
    }
    fn set(&mut self, key: &str, value: &str) -> Result<(), String> {
        self.0.insert(key.to_string(), value.to_string());
        Ok(())
    }
    fn remove(&mut self, key: &str) {
        self.0.remove(key);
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
    fn get(&self, key: &str) -> Option<String> {
        self.0.get_item(key).ok().flatten()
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
    fn get(&self, key: &str) -> Option<String> {
        std::fs::read_to_string(self.path(key)).ok()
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

fn note(msg: impl Into<String>) -> ParamError {
    ParamError::new("saved work", msg)
}

/// A scenario from its stored JSON, leniently (a key this version no longer knows is reported
/// and skipped, the rest applies).
fn scenario_of(v: &Value, what: &str, notes: &mut Vec<ParamError>) -> Scenario {
    let (scn, errs) = Scenario::from_json_lenient(&v.to_string());
    for e in errs {
        notes.push(ParamError::new(format!("{what}: {}", e.key), e.message));
    }
    scn
}

/// The stored/exported document for `saved`.
pub fn to_document(saved: &Saved) -> String {
    let scn = |s: &Scenario| serde_json::to_value(s).unwrap_or(Value::Null);
    let doc = json!({
        "schema": SCHEMA,
        "app": "smclab",
        "last": saved.last.as_ref().map(scn),
        "presets": saved.presets.iter().map(|p| json!({ "name": p.name, "scenario": scn(&p.scenario) })).collect::<Vec<_>>(),
    });
    serde_json::to_string_pretty(&doc).unwrap_or_default()
}

/// Whether a JSON value looks like a saved-work / presets document (rather than a scenario).
pub fn is_document(v: &Value) -> bool {
    v.get("schema").is_some() || v.get("presets").is_some() || v.get("last_link").is_some()
}

/// Reads a document of any known schema. `Err` when it cannot be read at all; otherwise the
/// saved work and notes (migration, keys skipped).
pub fn parse_document(text: &str) -> Result<(Saved, Vec<ParamError>), String> {
    if text.len() > MAX_DOC_BYTES {
        return Err(format!(
            "{} bytes is larger than the {MAX_DOC_BYTES}-byte limit",
            text.len()
        ));
    }
    let v: Value = serde_json::from_str(text).map_err(|e| format!("not valid JSON ({e})"))?;
    if !v.is_object() {
        return Err("not a JSON object".into());
    }
    match v.get("schema") {
        None => {
            let (saved, mut notes) = migrate_v0(&v)?;
            notes.insert(
                0,
                note(format!(
                    "migrated from format 0 (no schema version) to schema {SCHEMA}: {} preset(s)",
                    saved.presets.len()
                )),
            );
            Ok((saved, notes))
        }
        Some(s) => match s.as_u64() {
            Some(1) => parse_v1(&v),
            Some(n) if n > SCHEMA => Err(format!(
                "written by a newer SMC Lab (schema {n}; this version reads up to {SCHEMA})"
            )),
            _ => Err(format!("unknown schema {s}")),
        },
    }
}

fn parse_v1(v: &Value) -> Result<(Saved, Vec<ParamError>), String> {
    let mut notes = Vec::new();
    let last = match v.get("last") {
        None | Some(Value::Null) => None,
        Some(s @ Value::Object(_)) => Some(scenario_of(s, "last scenario", &mut notes)),
        Some(_) => {
            notes.push(note("the last scenario is not a JSON object; skipped"));
            None
        }
    };
    let mut presets = Vec::new();
    match v.get("presets") {
        None | Some(Value::Null) => {}
        Some(Value::Array(items)) => {
            for (i, item) in items.iter().enumerate() {
                let name = item
                    .get("name")
                    .and_then(Value::as_str)
                    .map(str::trim)
                    .filter(|n| !n.is_empty());
                match (name, item.get("scenario")) {
                    (Some(name), Some(s @ Value::Object(_))) => {
                        let scenario = scenario_of(s, &format!("preset '{name}'"), &mut notes);
                        presets.push(UserPreset {
                            name: clip_name(name),
                            scenario,
                        });
                    }
                    _ => notes.push(note(format!(
                        "preset #{} has no name or no scenario object; skipped",
                        i + 1
                    ))),
                }
            }
        }
        Some(_) => return Err("'presets' is not a list".into()),
    }
    Ok((Saved { last, presets }, notes))
}

/// Format 0, written before the document had a schema version: the state as share-link
/// fragments, `{"last_link": "v=1&preset=paper&…", "presets": {"<name>": "<fragment>", …}}`.
/// Migrated by decoding every fragment with the share-link decoder (rejections become notes);
/// presets come out sorted by name (a JSON object has no order).
pub fn migrate_v0(v: &Value) -> Result<(Saved, Vec<ParamError>), String> {
    let mut notes = Vec::new();
    let decode = |frag: &str, what: &str, notes: &mut Vec<ParamError>| {
        let d = smclab_core::share::decode(frag);
        for e in d.rejected {
            notes.push(ParamError::new(format!("{what}: {}", e.key), e.message));
        }
        d.scenario
    };
    let last = match v.get("last_link") {
        None | Some(Value::Null) => None,
        Some(Value::String(s)) => Some(decode(s, "last scenario", &mut notes)),
        Some(_) => return Err("format 0: 'last_link' is not a string".into()),
    };
    let mut presets = Vec::new();
    match v.get("presets") {
        None | Some(Value::Null) => {}
        Some(Value::Object(map)) => {
            let mut names: Vec<&String> = map.keys().collect();
            names.sort();
            for name in names {
                match map.get(name.as_str()) {
                    Some(Value::String(frag)) if !name.trim().is_empty() => {
                        let scenario = decode(frag, &format!("preset '{name}'"), &mut notes);
                        presets.push(UserPreset {
                            name: clip_name(name.trim()),
                            scenario,
                        });
                    }
                    _ => notes.push(note(format!(
                        "format 0: preset '{name}' is not a link fragment; skipped"
                    ))),
                }
            }
        }
        Some(_) => return Err("format 0: 'presets' is not an object".into()),
    }
    if last.is_none()
        && presets.is_empty()
        && v.get("last_link").is_none()
        && v.get("presets").is_none()
    {
        return Err(
            "no schema version and not format 0 (neither 'last_link' nor 'presets')".into(),
        );
    }
    Ok((Saved { last, presets }, notes))
}

fn clip_name(s: &str) -> String {
    s.chars().filter(|c| !c.is_control()).take(80).collect()
}

/// Copies `text` under the first free backup key; returns the key.
fn backup(b: &mut dyn Backend, text: &str) -> Result<String, String> {
    let key = (1..)
        .map(|n| format!("{BACKUP_PREFIX}{n}"))
        .find(|k| b.get(k).is_none())
        .unwrap_or_else(|| format!("{BACKUP_PREFIX}x"));
    b.set(&key, text).map(|()| key)
}

/// Loads the saved work, migrating or backing up as needed. Notes go to the banner.
pub fn load(b: &mut dyn Backend) -> (Saved, Vec<ParamError>) {
    let mut notes = Vec::new();
    if let Some(text) = b.get(KEY) {
        match parse_document(&text) {
            Ok((saved, n)) => return (saved, n),
            Err(why) => {
                let kept = match backup(b, &text) {
                    Ok(k) => format!("kept under '{k}' in {}", b.describe()),
                    Err(e) => format!("and could not be backed up ({e})"),
                };
                notes.push(note(format!(
                    "the saved data could not be read: {why}; it was {kept}; starting afresh"
                )));
                return (Saved::default(), notes);
            }
        }
    }
    if let Some(text) = b.get(KEY_V0) {
        match parse_document(&text) {
            Ok((saved, n)) => {
                notes.extend(n);
                match backup(b, &text).and_then(|k| save(b, &saved).map(|()| k)) {
                    Ok(k) => {
                        b.remove(KEY_V0);
                        notes.push(note(format!("the format-0 original is kept under '{k}'")));
                    }
                    Err(e) => notes.push(note(format!("the migrated data could not be written ({e}); the original stays under '{KEY_V0}'"))),
                }
                return (saved, notes);
            }
            Err(why) => {
                let kept = match backup(b, &text) {
                    Ok(k) => {
                        b.remove(KEY_V0);
                        format!("kept under '{k}'")
                    }
                    Err(e) => format!("left under '{KEY_V0}' ({e})"),
                };
                notes.push(note(format!(
                    "old saved data could not be read: {why}; it was {kept}"
                )));
            }
        }
    }
    (Saved::default(), notes)
}

/// Writes the saved work.
pub fn save(b: &mut dyn Backend, saved: &Saved) -> Result<(), String> {
    b.set(KEY, &to_document(saved))
}

/// A name not yet taken: `name`, else `name (2)`, `name (3)`, …
pub fn unique_name(presets: &[UserPreset], name: &str, except: Option<usize>) -> String {
    let taken = |n: &str| {
        presets
            .iter()
            .enumerate()
            .any(|(i, p)| Some(i) != except && p.name == n)
    };
    let base = clip_name(name.trim());
    let base = if base.is_empty() {
        "untitled".to_string()
    } else {
        base
    };
    if !taken(&base) {
        return base;
    }
    (2..)
        .map(|k| format!("{base} ({k})"))
        .find(|n| !taken(n))
        .unwrap_or(base)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gains(alpha: f64) -> Scenario {
        let mut s = Scenario::paper();
        s.ftsmc.alpha = [alpha; 3];
        s
    }

    #[test]
    fn a_saved_document_round_trips() {
        let mut chat = smclab_core::presets::get("chattering")
            .expect("preset")
            .scenario();
        chat.smc.sigma = [33.0; 3];
        let saved = Saved {
            last: Some(gains(0.75)),
            presets: vec![
                UserPreset {
                    name: "mine".into(),
                    scenario: chat,
                },
                UserPreset {
                    name: "b".into(),
                    scenario: gains(0.55),
                },
            ],
        };
        let mut m = Memory::default();
        save(&mut m, &saved).expect("save");
        let text = m.get(KEY).expect("stored");
        assert!(text.contains("\"schema\": 1"), "{text}");
        let (back, notes) = load(&mut m);
        assert_eq!(notes, vec![]);
        assert_eq!(back, saved);
    }

    #[test]
    fn format_0_is_migrated_and_its_original_kept() {
        let mut m = Memory::default();
        let v0 = r#"{"last_link": "v=1&preset=paper&ftsmc.alpha=0.75&q0=0.2,-0.3,0.1",
                     "presets": {"zeta": "v=1&preset=chattering&smc.sigma=30", "alpha": "v=1&preset=paper&ftsmc.alpha=banana&smc.c=3"}}"#;
        m.set(KEY_V0, v0).expect("set");
        let (saved, notes) = load(&mut m);
        let last = saved.last.clone().expect("last scenario migrated");
        assert_eq!(last.ftsmc.alpha, [0.75; 3]);
        assert_eq!(last.q0, [0.2, -0.3, 0.1]);
        let names: Vec<&str> = saved.presets.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["alpha", "zeta"], "sorted by name");
        assert_eq!(saved.presets[0].scenario.smc.c, [3.0; 3]);
        assert_eq!(
            saved.presets[0].scenario.ftsmc.alpha, [0.6; 3],
            "the bad value skipped"
        );
        assert_eq!(saved.presets[1].scenario.preset, "chattering");
        assert_eq!(saved.presets[1].scenario.smc.sigma, [30.0; 3]);
        let text: Vec<String> = notes.iter().map(|n| n.to_string()).collect();
        assert!(
            text.iter().any(|n| n.contains("migrated from format 0")),
            "{text:?}"
        );
        assert!(
            text.iter()
                .any(|n| n.contains("preset 'alpha': ftsmc.alpha")),
            "{text:?}"
        );
        assert!(
            text.iter().any(|n| n.contains("smclab.backup.1")),
            "{text:?}"
        );
        // The new document is written, the old key moved to the backup.
        assert!(m.get(KEY_V0).is_none());
        assert_eq!(m.get("smclab.backup.1").as_deref(), Some(v0));
        let (again, notes2) = load(&mut m);
        assert_eq!(again, saved);
        assert_eq!(
            notes2
                .iter()
                .filter(|n| n.message.contains("migrated"))
                .count(),
            0,
            "migrated once"
        );
    }

    #[test]
    fn unreadable_data_is_backed_up_and_reported_never_dropped() {
        for bad in [
            "{not json",
            "[1,2]",
            r#"{"schema": 7, "presets": []}"#,
            r#"{"schema": "x"}"#,
            r#"{"schema": 1, "presets": 5}"#,
            r#"{"hello": 1}"#,
        ] {
            let mut m = Memory::default();
            m.set(KEY, bad).expect("set");
            m.set("smclab.backup.1", "an older backup").expect("set");
            let (saved, notes) = load(&mut m);
            assert_eq!(saved, Saved::default(), "{bad}");
            assert_eq!(notes.len(), 1, "{bad}: {notes:?}");
            assert!(
                notes[0].message.contains("smclab.backup.2"),
                "{bad}: {}",
                notes[0]
            );
            assert_eq!(m.get("smclab.backup.2").as_deref(), Some(bad));
            assert_eq!(
                m.get("smclab.backup.1").as_deref(),
                Some("an older backup"),
                "earlier backups kept"
            );
        }
        let mut m = Memory::default();
        m.set(KEY, r#"{"schema": 9}"#).expect("set");
        let (_, notes) = load(&mut m);
        assert!(notes[0].message.contains("newer"), "{}", notes[0]);
    }

    #[test]
    fn bad_entries_inside_a_readable_document_are_skipped_by_name() {
        let doc = r#"{"schema": 1, "last": {"preset": "paper", "ftsmc": {"alpha": 0.7}, "bogus": 1},
                      "presets": [{"name": "ok", "scenario": {"smc": {"c": 4}}}, {"name": ""}, 3]}"#;
        let (saved, notes) = parse_document(doc).expect("readable");
        assert_eq!(saved.last.as_ref().map(|s| s.ftsmc.alpha), Some([0.7; 3]));
        assert_eq!(saved.presets.len(), 1);
        assert_eq!(saved.presets[0].scenario.smc.c, [4.0; 3]);
        let text: Vec<String> = notes.iter().map(|n| n.to_string()).collect();
        assert!(text.iter().any(|n| n.contains("bogus")), "{text:?}");
        assert_eq!(
            text.iter().filter(|n| n.contains("has no name")).count(),
            2,
            "{text:?}"
        );
    }

    #[test]
    fn names_are_made_unique() {
        let p = |n: &str| UserPreset {
            name: n.into(),
            scenario: Scenario::paper(),
        };
        let list = vec![p("a"), p("a (2)"), p("b")];
        assert_eq!(unique_name(&list, "a", None), "a (3)");
        assert_eq!(unique_name(&list, " c ", None), "c");
        assert_eq!(
            unique_name(&list, "b", Some(2)),
            "b",
            "renaming to its own name"
        );
        assert_eq!(unique_name(&list, "  ", None), "untitled");
    }

    #[cfg(not(target_arch = "wasm32"))]
    #[test]
    fn files_backend_writes_and_reads() {
        let dir = std::env::temp_dir().join(format!("smclab-storage-test-{}", std::process::id()));
        let mut f = Files(dir.clone());
        assert_eq!(f.get(KEY), None);
        let saved = Saved {
            last: Some(gains(0.8)),
            presets: vec![],
        };
        save(&mut f, &saved).expect("save");
        assert_eq!(load(&mut f).0, saved);
        f.remove(KEY);
        assert_eq!(f.get(KEY), None);
        let _ = std::fs::remove_dir_all(dir);
    }
}
