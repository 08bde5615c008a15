//! The banner: what a link, a file or the saved data could not carry, grouped by where it came
//! from. Pure data; `ui/banner.rs` draws it.

use smclab_core::params::ParamError;
use std::collections::HashMap;

/// Where a group of banner lines came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// A share link (at start-up or typed / back-forward in the address bar).
    Link,
    /// An imported file.
    Import,
    /// The stored saved work found at start-up (unreadable, migrated).
    SavedWork,
    /// A write of the saved work that failed.
    Saving,
}

impl Source {
    /// The name in the test hook (`banner_sources`).
    pub fn as_str(self) -> &'static str {
        match self {
            Source::Link => "link",
            Source::Import => "import",
            Source::SavedWork => "saved work",
            Source::Saving => "saving",
        }
    }
}

/// A group of lines in the banner.
#[derive(Clone, Debug, PartialEq)]
pub struct Notice {
    pub source: Source,
    /// Heading, e.g. "This link: 2 entries were rejected, the rest applies".
    pub title: String,
    pub items: Vec<ParamError>,
    /// `items` as lines with repeats folded into a count (computed once, not per frame).
    pub lines: Vec<(String, usize)>,
}

/// The banner's notices, at most one per source.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Banner(pub Vec<Notice>);

impl Banner {
    /// Replaces the lines from `source` (removed when `items` is empty).
    pub fn notify(&mut self, source: Source, items: Vec<ParamError>) {
        let mut folder = Folder::default();
        folder.fold(&items);
        self.notify_folded(source, items, folder);
    }

    /// [`Banner::notify`] with the lines already folded (an import folds 150 000 of them a
    /// slice per frame); `folder` has folded exactly `items`.
    pub fn notify_folded(&mut self, source: Source, items: Vec<ParamError>, folder: Folder) {
        self.0.retain(|n| n.source != source);
        if items.is_empty() {
            return;
        }
        let n = items.len();
        let title = match source {
            Source::Link => format!(
                "This link: {n} entr{} could not be used and {} skipped; the rest applies.",
                if n == 1 { "y" } else { "ies" },
                if n == 1 { "was" } else { "were" }
            ),
            Source::Import => format!(
                "Imported file: {n} entr{} could not be used; the rest applies.",
                if n == 1 { "y" } else { "ies" }
            ),
            Source::SavedWork => "Saved work:".to_string(),
            Source::Saving => "Your work was not saved:".to_string(),
        };
        let lines = folder.lines;
        self.0.push(Notice {
            source,
            title,
            items,
            lines,
        });
    }

    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    pub fn len(&self) -> usize {
        self.0.len()
    }

    pub fn clear(&mut self) {
        self.0.clear();
    }

    pub fn notices(&self) -> &[Notice] {
        &self.0
    }

    pub fn iter(&self) -> std::slice::Iter<'_, Notice> {
        self.0.iter()
    }

    /// Drops the lines from `source`.
    pub fn remove(&mut self, source: Source) {
        self.0.retain(|n| n.source != source);
    }

    /// Every entry, for the download of the full list.
    pub fn full_text(&self) -> String {
        let mut text = String::new();
        for n in &self.0 {
            text.push_str(&n.title);
            text.push('\n');
            for e in &n.items {
                text.push_str(&format!("{}: {}\n", e.key, e.message));
            }
        }
        text
    }
}

/// The banner's lines, `key: reason`, with repeats of the same line folded into a count (a
/// link of junk repeats one complaint many times), in first-seen order; linear in the number
/// of items. Resumable: items can be folded a slice at a time.
#[derive(Default)]
pub struct Folder {
    lines: Vec<(String, usize)>,
    at: HashMap<String, usize>,
}

impl Folder {
    /// Folds `items` in after those folded before.
    pub fn fold(&mut self, items: &[ParamError]) {
        for e in items {
            let line = format!("{}: {}", e.key, e.message);
            match self.at.get(&line) {
                Some(&i) => self.lines[i].1 += 1,
                None => {
                    self.at.insert(line.clone(), self.lines.len());
                    self.lines.push((line, 1));
                }
            }
        }
    }
}

/// The folded lines of `items` at once (see [`Folder`]).
pub fn dedup_lines(items: &[ParamError]) -> Vec<(String, usize)> {
    let mut f = Folder::default();
    f.fold(items);
    f.lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn repeated_banner_lines_are_counted() {
        let e = |k: &str| ParamError::new(k, "expected key=value");
        let lines = dedup_lines(&[e("junk"), e("x"), e("junk"), e("junk")]);
        assert_eq!(
            lines,
            vec![
                ("junk: expected key=value".to_string(), 3),
                ("x: expected key=value".to_string(), 1)
            ]
        );
    }

    #[test]
    fn one_notice_per_source() {
        let mut b = Banner::default();
        b.notify(Source::Link, vec![ParamError::new("a", "x")]);
        b.notify(Source::Import, vec![ParamError::new("b", "y")]);
        b.notify(Source::Link, vec![ParamError::new("c", "z")]);
        assert_eq!(b.len(), 2);
        assert_eq!(b.notices()[1].items[0].key, "c");
        b.notify(Source::Import, vec![]);
        assert_eq!(b.len(), 1);
    }
}
