//! Where an import stands, as the status line and the hook tell it.

/// Where an import stands, for the status line and the hook.
#[derive(Clone, Debug, PartialEq)]
pub struct ImportProgress {
    pub name: String,
    /// What is being counted: "keys", "presets", "rejected entries".
    pub what: &'static str,
    pub done: usize,
    pub total: usize,
    /// Files waiting behind it.
    pub queued: usize,
}

impl ImportProgress {
    /// "Importing big.json… 4 200 of 10 000 presets".
    pub fn text(&self) -> String {
        let mut t = format!(
            "Importing {}… {} of {} {}",
            self.name,
            group(self.done),
            group(self.total),
            self.what
        );
        if self.queued > 0 {
            t.push_str(&format!(" ({} more file(s) waiting)", self.queued));
        }
        t
    }
}

/// `12345` as `12 345`.
fn group(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(c);
    }
    out
}
