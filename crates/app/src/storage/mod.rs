//! Saved work: the last scenario and the user's named presets, kept in `localStorage` on the
//! web and in files natively (`$SMCLAB_DATA_DIR`, else `$XDG_DATA_HOME/smclab`, else
//! `~/.local/share/smclab`).
//!
//! Losing saved work is the worst thing this app can do, so:
//! - a write is checked first: a document over [`MAX_SAVE_BYTES`] is refused with a message and
//!   the old document stays, in the store and in memory ([`Store::commit`] is all or nothing);
//!   a store that refuses the write (quota) leaves the old document too;
//! - a stored document that cannot be read (malformed, unknown shape, written by a newer
//!   version) is copied under a backup key (`smclab.backup.<n>`) before anything else is
//!   written; when even the backup does not fit, the document is *held*: kept in memory,
//!   offered for download in the banner, and nothing is written to the store until the user
//!   has downloaded it ([`Store::held`], [`Store::release`]);
//! - scenarios are stored as their differences from the preset, as links carry them, so a
//!   preset costs tens of bytes, not kilobytes ([`document`]).
//!
//! The stored document carries a schema version (`"schema": 1`); older documents are migrated
//! (format 0: see [`document::Reading`]). The same document shape is the presets
//! export/import file.

mod append;
pub mod backend;
pub mod document;
pub mod names;

pub use append::NamesAt;
pub use backend::{Backend, Memory};
pub use document::{
    is_document, json_message, parse_document, parse_json, stored_text, to_document, to_stored,
    Reading,
};
pub use names::{unique_name, Namer};

use smclab_core::params::ParamError;
use smclab_core::Scenario;

/// The schema this code writes.
pub const SCHEMA: u64 = 1;
/// Where the current document lives.
pub const KEY: &str = "smclab.saved";
/// Where format 0 (before schema versions) kept its state.
pub const KEY_V0: &str = "smclab";
/// Prefix of the backup keys (`smclab.backup.1`, `.2`, …).
pub const BACKUP_PREFIX: &str = "smclab.backup.";
/// Largest document written (bytes of UTF-8, at least the UTF-16 units `localStorage` counts):
/// the document and one backup of the same size stay inside a browser's ~5 M-character quota.
pub const MAX_SAVE_BYTES: usize = 2 * 1024 * 1024;
/// Largest document read (bytes): more than is ever written, so that whatever an earlier
/// version or another tab wrote is still read.
pub const MAX_DOC_BYTES: usize = 16 * 1024 * 1024;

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
    /// The view shown with the last scenario, in a link's grammar (`view.figures=theta,e&…`,
    /// decoded by the session as a link's view); empty for the default view.
    pub view: String,
    pub presets: Vec<UserPreset>,
}

/// A stored document this version could not read and could not back up: left in the store
/// untouched, and kept here so that the user can download it.
#[derive(Clone, Debug, PartialEq)]
pub struct Held {
    /// The document's text (`None` when the store would not even give it to us).
    pub text: Option<String>,
    /// Why it could not be read.
    pub why: String,
}

/// Why a write did not happen. The saved work is then unchanged, in memory and in the store.
#[derive(Clone, Debug, PartialEq)]
pub enum SaveError {
    /// The document would be larger than [`MAX_SAVE_BYTES`].
    TooLarge { bytes: usize },
    /// An unreadable document is held (see [`Held`]): nothing is written until it is
    /// downloaded.
    Held,
    /// The store refused the write (for example `QuotaExceededError`).
    Store(String),
}

impl std::fmt::Display for SaveError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SaveError::TooLarge { bytes } => write!(
                f,
                "the saved work would take {}, more than the {} limit; nothing was changed \
                 (delete or export some presets first)",
                crate::format::human_bytes(*bytes),
                crate::format::human_bytes(MAX_SAVE_BYTES)
            ),
            SaveError::Held => f.write_str(
                "the saved data found at start-up could not be read and is kept as it was: \
                 download it from the banner first, then saving resumes",
            ),
            SaveError::Store(e) => write!(
                f,
                "the browser refused to store it ({e}); nothing was changed"
            ),
        }
    }
}

/// The saved work and where it lives.
pub struct Store {
    backend: Box<dyn Backend>,
    saved: Saved,
    held: Option<Held>,
    /// The compact JSON text of each of `saved.presets`' scenarios as last written (empty
    /// before the first write): a save reuses the text of every preset whose scenario did not
    /// change, so saving 14 000 presets does not re-derive 14 000 differences every time.
    compact: Vec<String>,
    /// Counts the changes of the presets' names (see [`Store::append`]).
    names_changed: u64,
}

fn note(msg: impl Into<String>) -> ParamError {
    ParamError::new("saved work", msg)
}

/// Copies `text` under the first free backup key; returns the key.
fn backup(b: &mut dyn Backend, text: &str) -> Result<String, String> {
    let key = (1..10_000)
        .map(|n| format!("{BACKUP_PREFIX}{n}"))
        .find(|k| matches!(b.get(k), Ok(None)))
        .ok_or("no free backup key")?;
    b.set(&key, text).map(|()| key)
}

impl Store {
    /// A store without saved work (tests; and what `TunerApp::with_scenario` uses).
    pub fn memory() -> Store {
        Store {
            backend: Box::new(Memory::default()),
            saved: Saved::default(),
            held: None,
            compact: Vec::new(),
            names_changed: 0,
        }
    }

    /// Loads the saved work, migrating or backing up as needed. Notes go to the banner.
    pub fn open(mut backend: Box<dyn Backend>) -> (Store, Vec<ParamError>) {
        let mut notes = Vec::new();
        let b = backend.as_mut();
        let (saved, held) = match b.get(KEY) {
            Err(why) => {
                notes.push(note(format!(
                    "the saved data could not be read ({why}); it is left as it is and nothing \
                     will be saved in this session"
                )));
                (Saved::default(), Some(Held { text: None, why }))
            }
            Ok(Some(text)) => match parse_document(&text) {
                Ok((saved, n)) => {
                    notes.extend(n);
                    (saved, None)
                }
                Err(why) => match backup(b, &text) {
                    Ok(k) => {
                        notes.push(note(format!(
                            "the saved data could not be read: {why}; it was kept under '{k}' \
                             in {}; starting afresh",
                            b.describe()
                        )));
                        (Saved::default(), None)
                    }
                    Err(e) => {
                        notes.push(note(format!(
                            "the saved data could not be read: {why}; there is no room to back \
                             it up ({e}), so it is left untouched and nothing will be saved \
                             until you download a copy (Download, in this banner)"
                        )));
                        (
                            Saved::default(),
                            Some(Held {
                                text: Some(text),
                                why,
                            }),
                        )
                    }
                },
            },
            Ok(None) => (open_v0(b, &mut notes), None),
        };
        (
            Store {
                backend,
                saved,
                held,
                compact: Vec::new(),
                names_changed: 0,
            },
            notes,
        )
    }

    /// The saved work as it is (in memory; the store holds the same unless a write failed).
    pub fn saved(&self) -> &Saved {
        &self.saved
    }

    /// Where the data lives, for messages.
    pub fn describe(&self) -> String {
        self.backend.describe()
    }

    /// An unreadable document that blocks writing, if any.
    pub fn held(&self) -> Option<&Held> {
        self.held.as_ref()
    }

    /// The user has a copy of the held document: writing may resume (the next write
    /// overwrites it).
    pub fn release(&mut self) {
        self.held = None;
    }

    /// Replaces the saved work with `next` and writes it, or changes nothing and says why.
    pub fn commit(&mut self, next: Saved) -> Result<(), SaveError> {
        self.commit_with(next, Vec::new())
    }

    /// [`Store::commit`], `tail[k]` being the compact text of preset `n + k` of `next` where the
    /// saved work has `n` presets (computed by the caller, over frames for a big import).
    fn commit_with(&mut self, next: Saved, tail: Vec<String>) -> Result<(), SaveError> {
        if self.held.is_some() {
            return Err(SaveError::Held);
        }
        let n = self.saved.presets.len();
        let mut tail = tail.into_iter();
        let compact: Vec<String> = next
            .presets
            .iter()
            .enumerate()
            .map(
                |(i, p)| match (self.saved.presets.get(i), self.compact.get(i)) {
                    (Some(was), Some(text)) if was.scenario == p.scenario => text.clone(),
                    _ if i >= n => tail
                        .next()
                        .unwrap_or_else(|| document::compact_text(&p.scenario)),
                    _ => document::compact_text(&p.scenario),
                },
            )
            .collect();
        let doc = stored_text(&next, &compact);
        if doc.len() > MAX_SAVE_BYTES {
            return Err(SaveError::TooLarge { bytes: doc.len() });
        }
        self.backend.set(KEY, &doc).map_err(SaveError::Store)?;
        let renamed = next.presets.len() != self.saved.presets.len()
            || next
                .presets
                .iter()
                .zip(&self.saved.presets)
                .any(|(a, b)| a.name != b.name);
        self.names_changed += u64::from(renamed);
        self.saved = next;
        self.compact = compact;
        Ok(())
    }

    /// Writes the saved work as it is (after [`Store::release`]).
    pub fn flush(&mut self) -> Result<(), SaveError> {
        self.commit(self.saved.clone())
    }

    /// Adds presets (names made unique against the ones there and each other), all or none.
    /// Returns the names given.
    pub fn add_presets(&mut self, incoming: Vec<UserPreset>) -> Result<Vec<String>, SaveError> {
        self.add_compacted(incoming, Vec::new())
    }

    /// [`Store::add_presets`], `compact[i]` being [`document::compact_text`] of `incoming[i]`'s
    /// scenario (computed by the caller, over frames for a big import).
    pub fn add_compacted(
        &mut self,
        incoming: Vec<UserPreset>,
        compact: Vec<String>,
    ) -> Result<Vec<String>, SaveError> {
        let mut namer = Namer::new(self.saved.presets.iter().map(|p| p.name.as_str()));
        let mut next = self.saved.clone();
        let mut names = Vec::with_capacity(incoming.len());
        for p in incoming {
            let name = namer.claim(&p.name);
            names.push(name.clone());
            next.presets.push(UserPreset {
                name,
                scenario: p.scenario,
            });
        }
        self.commit_with(next, compact).map(|()| names)
    }

    /// Renames preset `i` (to a unique name); returns the name given.
    pub fn rename(&mut self, i: usize, name: &str) -> Result<String, SaveError> {
        let mut next = self.saved.clone();
        let unique = unique_name(&next.presets, name, Some(i));
        if let Some(p) = next.presets.get_mut(i) {
            p.name = unique.clone();
        }
        self.commit(next).map(|()| unique)
    }

    /// Deletes preset `i`; returns it.
    pub fn delete(&mut self, i: usize) -> Result<Option<UserPreset>, SaveError> {
        if i >= self.saved.presets.len() {
            return Ok(None);
        }
        let mut next = self.saved.clone();
        let p = next.presets.remove(i);
        self.commit(next).map(|()| Some(p))
    }

    /// Records the running scenario (written by the caller's debounce through
    /// [`Store::commit`] of [`Store::with_last`]).
    pub fn with_last(&self, last: &Scenario, view: &str) -> Saved {
        Saved {
            last: Some(last.clone()),
            view: view.to_string(),
            presets: self.saved.presets.clone(),
        }
    }
}

/// Format 0 under [`KEY_V0`], if any: migrated to the current document and its original kept
/// under a backup key.
fn open_v0(b: &mut dyn Backend, notes: &mut Vec<ParamError>) -> Saved {
    let text = match b.get(KEY_V0) {
        Ok(Some(t)) => t,
        Ok(None) => return Saved::default(),
        Err(e) => {
            notes.push(note(format!(
                "old saved data could not be read ({e}); it is left under '{KEY_V0}'"
            )));
            return Saved::default();
        }
    };
    match parse_document(&text) {
        Ok((saved, n)) => {
            notes.extend(n);
            let written = backup(b, &text).and_then(|k| {
                let doc = to_stored(&saved);
                if doc.len() > MAX_SAVE_BYTES {
                    return Err(SaveError::TooLarge { bytes: doc.len() }.to_string());
                }
                b.set(KEY, &doc).map(|()| k)
            });
            match written {
                Ok(k) => {
                    b.remove(KEY_V0);
                    notes.push(note(format!("the format-0 original is kept under '{k}'")));
                }
                Err(e) => notes.push(note(format!(
                    "the migrated data could not be written ({e}); the original stays under \
                     '{KEY_V0}'"
                ))),
            }
            saved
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
            Saved::default()
        }
    }
}

#[cfg(test)]
mod tests;
