//! Writes that only write, for thousands of saved presets: a big import names its presets and
//! derives their stored texts over frames ([`Store::namer`], [`Store::keep_compact`]) and its
//! last frame only writes the document ([`Store::append`]); saving the running scenario writes
//! the kept texts ([`Store::save_last`]). No copy of the saved work, no name claimed, no
//! difference derived in those frames.

use super::{document, Namer, SaveError, Store, UserPreset, KEY, MAX_SAVE_BYTES};
use smclab_core::Scenario;

/// Where the saved presets' names stood when an import named its presets against them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NamesAt(u64);

impl Store {
    /// A namer holding the saved presets' names, and when they were these: names claimed from
    /// it are unique as long as [`Store::append`] is given the same [`NamesAt`].
    pub fn namer(&self) -> (Namer, NamesAt) {
        let names = self.saved.presets.iter().map(|p| p.name.as_str());
        (Namer::new(names), NamesAt(self.names_changed))
    }

    /// Derives the stored text of up to `n` more saved presets whose text is not kept yet
    /// (after opening, none is); how many are still missing.
    pub fn keep_compact(&mut self, n: usize) -> usize {
        let have = self.compact.len();
        let upto = have.saturating_add(n).min(self.saved.presets.len());
        let more = self.saved.presets[have..upto]
            .iter()
            .map(|p| document::compact_text(&p.scenario));
        self.compact.extend(more.collect::<Vec<_>>());
        self.saved.presets.len() - self.compact.len()
    }

    /// Adds presets named from [`Store::namer`] at `at`, `compact[i]` being
    /// [`document::compact_text`] of `incoming[i]`'s scenario; all or none. When the saved
    /// presets' names changed since `at` (a preset renamed, deleted or saved meanwhile), the
    /// names are claimed again ([`Store::add_compacted`]). Returns the names given.
    pub fn append(
        &mut self,
        incoming: Vec<UserPreset>,
        compact: Vec<String>,
        at: NamesAt,
    ) -> Result<Vec<String>, SaveError> {
        let kept = self.compact.len() == self.saved.presets.len();
        if at != NamesAt(self.names_changed) || !kept || compact.len() != incoming.len() {
            return self.add_compacted(incoming, compact);
        }
        if self.held.is_some() {
            return Err(SaveError::Held);
        }
        let names = self
            .saved
            .presets
            .iter()
            .chain(&incoming)
            .map(|p| p.name.as_str());
        let texts = self.compact.iter().chain(&compact).map(String::as_str);
        let pairs: Vec<(&str, &str)> = names.zip(texts).collect();
        let (last, view) = (self.saved.last.as_ref(), self.saved.view.as_str());
        let doc = document::stored_entries(last, view, pairs.into_iter());
        if doc.len() > MAX_SAVE_BYTES {
            return Err(SaveError::TooLarge { bytes: doc.len() });
        }
        self.backend.set(KEY, &doc).map_err(SaveError::Store)?;
        let given = incoming.iter().map(|p| p.name.clone()).collect();
        self.saved.presets.extend(incoming);
        self.compact.extend(compact);
        self.names_changed += 1;
        Ok(given)
    }
}

impl Store {
    /// Saves `last` as the running scenario and `view` as the view shown with it: what
    /// [`Store::commit`] of [`Store::with_last`] writes, without copying the presets when their
    /// stored texts are kept.
    pub fn save_last(&mut self, last: &Scenario, view: &str) -> Result<(), SaveError> {
        if self.compact.len() != self.saved.presets.len() {
            return self.commit(self.with_last(last, view));
        }
        if self.held.is_some() {
            return Err(SaveError::Held);
        }
        self.write(Some((last, view)), &[], &[])?;
        self.saved.last = Some(last.clone());
        self.saved.view = view.to_string();
        Ok(())
    }

    /// Writes the document of `last`, the saved presets (their texts kept) and `more`, or
    /// writes nothing and says why.
    fn write(
        &mut self,
        last: Option<(&Scenario, &str)>,
        more: &[UserPreset],
        texts: &[String],
    ) -> Result<(), SaveError> {
        let names = self
            .saved
            .presets
            .iter()
            .chain(more)
            .map(|p| p.name.as_str());
        let kept = self.compact.iter().chain(texts).map(String::as_str);
        let pairs: Vec<(&str, &str)> = names.zip(kept).collect();
        let (last, view) = last.map_or((None, ""), |(s, v)| (Some(s), v));
        let doc = document::stored_entries(last, view, pairs.into_iter());
        if doc.len() > MAX_SAVE_BYTES {
            return Err(SaveError::TooLarge { bytes: doc.len() });
        }
        self.backend.set(KEY, &doc).map_err(SaveError::Store)
    }
}
