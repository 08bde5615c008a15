//! The share link in the address bar: the URL fragment follows the running scenario
//! (`smclab_core::share::encode`: format version, preset, only the keys that differ from it).
//!
//! [`FragmentSync`] is the policy, as a plain state machine (tested natively): edits (a slider
//! being dragged, a value typed) replace the current history entry, debounced by
//! [`DEBOUNCE_MS`], so dragging never adds history entries; deliberate actions (choosing a
//! preset, loading or importing a file, a reset) push one entry, after flushing a pending
//! replacement so that *back* returns to the state before the action. A fragment that changes
//! under the app (back/forward, an edited address bar) is reported by [`FragmentSync::external`]
//! and decoded by the caller.
//!
//! The browser calls (`location.hash`, `history.replaceState/pushState`, the `hashchange` and
//! `popstate` listeners) are in `platform`.

/// Quiet time after the last edit before the fragment is rewritten (ms).
pub const DEBOUNCE_MS: f64 = 300.0;

/// A change to write to the browser's history.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Nav {
    /// `history.replaceState` with this fragment.
    Replace(String),
    /// `history.pushState` with this fragment.
    Push(String),
}

impl Nav {
    pub fn fragment(&self) -> &str {
        match self {
            Nav::Replace(f) | Nav::Push(f) => f,
        }
    }
}

/// What the address bar shows and what it should show.
#[derive(Clone, Debug, Default)]
pub struct FragmentSync {
    /// The fragment in the address bar (without `#`).
    shown: String,
    /// A replacement waiting for the debounce, and when it is due.
    pending: Option<(String, f64)>,
    /// Counts of history writes (the test hook shows them).
    pub pushes: u32,
    pub replaces: u32,
}

impl FragmentSync {
    /// Starts from what the address bar holds.
    pub fn new(shown: &str) -> FragmentSync {
        FragmentSync {
            shown: shown.to_string(),
            ..Default::default()
        }
    }

    /// The fragment in the address bar.
    pub fn shown(&self) -> &str {
        &self.shown
    }

    /// The fragment the address bar will hold once pending writes are done.
    pub fn wanted(&self) -> &str {
        self.pending.as_ref().map_or(&self.shown, |(f, _)| f)
    }

    /// Whether a replacement is waiting.
    pub fn is_pending(&self) -> bool {
        self.pending.is_some()
    }

    /// The scenario's fragment is now `frag`. An edit schedules a replacement `DEBOUNCE_MS`
    /// after `now` (restarting the wait); a deliberate action flushes any pending replacement
    /// and pushes an entry; `immediate` replaces at once (a decoded link made canonical).
    pub fn change(&mut self, frag: &str, now: f64, kind: Change) -> Vec<Nav> {
        match kind {
            Change::Deliberate => {
                let mut out = self.flush();
                if frag != self.shown {
                    self.shown = frag.to_string();
                    self.pushes += 1;
                    out.push(Nav::Push(frag.to_string()));
                }
                out
            }
            Change::Immediate => {
                self.pending = None;
                if frag == self.shown {
                    return Vec::new();
                }
                self.shown = frag.to_string();
                self.replaces += 1;
                vec![Nav::Replace(frag.to_string())]
            }
            Change::Edit => {
                if frag == self.shown {
                    self.pending = None;
                } else {
                    self.pending = Some((frag.to_string(), now + DEBOUNCE_MS));
                }
                Vec::new()
            }
        }
    }

    /// Writes a pending replacement whose wait is over.
    pub fn tick(&mut self, now: f64) -> Vec<Nav> {
        match &self.pending {
            Some((_, due)) if now >= *due => self.flush(),
            _ => Vec::new(),
        }
    }

    /// Writes a pending replacement now.
    pub fn flush(&mut self) -> Vec<Nav> {
        match self.pending.take() {
            Some((f, _)) if f != self.shown => {
                self.shown = f.clone();
                self.replaces += 1;
                vec![Nav::Replace(f)]
            }
            _ => Vec::new(),
        }
    }

    /// The address bar holds `url_frag`. Returns true when that is not what the app wrote
    /// (back/forward or a typed URL): the caller decodes and applies it. A pending
    /// replacement is dropped (the user navigated away from it).
    pub fn external(&mut self, url_frag: &str) -> bool {
        if url_frag == self.shown {
            return false;
        }
        self.shown = url_frag.to_string();
        self.pending = None;
        true
    }

    /// The browser normalised what was written (percent-encoding): remember its form.
    pub fn normalised(&mut self, url_frag: &str) {
        self.shown = url_frag.to_string();
    }
}

/// How a scenario change reaches the history.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Change {
    /// A slider or a typed value: debounced `replaceState`.
    Edit,
    /// A preset, a file, a reset: `pushState`.
    Deliberate,
    /// Canonicalising the address bar after a link was opened: `replaceState` now.
    Immediate,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dragging_replaces_once_after_the_debounce() {
        let mut s = FragmentSync::new("v=1&preset=paper");
        // A drag: a new value every 16 ms for a second.
        let mut writes = Vec::new();
        for i in 0..60 {
            let now = i as f64 * 16.0;
            assert!(s
                .change(
                    &format!("v=1&preset=paper&ftsmc.mu1={i}"),
                    now,
                    Change::Edit
                )
                .is_empty());
            writes.extend(s.tick(now));
        }
        assert!(
            writes.is_empty(),
            "nothing written while the values keep coming: {writes:?}"
        );
        assert_eq!(s.wanted(), "v=1&preset=paper&ftsmc.mu1=59");
        assert!(s.tick(59.0 * 16.0 + DEBOUNCE_MS - 1.0).is_empty());
        assert_eq!(
            s.tick(59.0 * 16.0 + DEBOUNCE_MS),
            vec![Nav::Replace("v=1&preset=paper&ftsmc.mu1=59".into())]
        );
        assert!(s.tick(5000.0).is_empty());
        assert_eq!((s.pushes, s.replaces), (0, 1));
        assert_eq!(s.shown(), "v=1&preset=paper&ftsmc.mu1=59");
    }

    #[test]
    fn a_slow_drag_writes_every_pause_but_never_pushes() {
        let mut s = FragmentSync::new("");
        let mut navs = Vec::new();
        for i in 0..5 {
            let now = i as f64 * 1000.0;
            navs.extend(s.change(&format!("a={i}"), now, Change::Edit));
            navs.extend(s.tick(now + 400.0));
        }
        assert_eq!(navs.len(), 5);
        assert!(navs.iter().all(|n| matches!(n, Nav::Replace(_))));
        assert_eq!(s.pushes, 0);
    }

    #[test]
    fn a_deliberate_action_flushes_then_pushes() {
        let mut s = FragmentSync::new("v=1&preset=paper");
        s.change("v=1&preset=paper&smc.c=3", 0.0, Change::Edit);
        let navs = s.change("v=1&preset=chattering", 100.0, Change::Deliberate);
        assert_eq!(
            navs,
            vec![
                Nav::Replace("v=1&preset=paper&smc.c=3".into()),
                Nav::Push("v=1&preset=chattering".into())
            ]
        );
        assert!(!s.is_pending());
        assert!(s.tick(1000.0).is_empty());
        // The same state again: no entry.
        assert!(s
            .change("v=1&preset=chattering", 2000.0, Change::Deliberate)
            .is_empty());
        assert_eq!(s.pushes, 1);
    }

    #[test]
    fn an_edit_back_to_what_is_shown_cancels_the_pending_write() {
        let mut s = FragmentSync::new("a=1");
        s.change("a=2", 0.0, Change::Edit);
        s.change("a=1", 10.0, Change::Edit);
        assert!(s.tick(1000.0).is_empty());
        assert_eq!(s.replaces, 0);
    }

    #[test]
    fn back_and_forward_are_external_and_drop_the_pending_write() {
        let mut s = FragmentSync::new("a=1");
        s.change("a=2", 0.0, Change::Deliberate);
        assert!(!s.external("a=2"), "what the app wrote");
        s.change("a=3", 10.0, Change::Edit);
        assert!(s.external("a=1"), "back");
        assert_eq!(s.shown(), "a=1");
        assert!(
            s.tick(1000.0).is_empty(),
            "the edit of the page we left is not written over this one"
        );
        // After applying the link, canonicalising it replaces at once.
        assert_eq!(
            s.change("a=1&b=0", 1001.0, Change::Immediate),
            vec![Nav::Replace("a=1&b=0".into())]
        );
        assert!(s.change("a=1&b=0", 1002.0, Change::Immediate).is_empty());
    }
}
