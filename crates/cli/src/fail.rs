//! Failures with their exit code, and how they are printed: at most [`MAX_PROBLEMS`] problems,
//! then a count, every control character escaped.

use smclab_core::params::ParamError;

/// Problems printed before "… and N more".
pub const MAX_PROBLEMS: usize = 20;

/// A failure: exit code, a message, and the problems found (a file may hold thousands).
#[derive(Debug)]
pub struct Fail {
    pub code: u8,
    pub msg: String,
    pub problems: Vec<ParamError>,
}

impl Fail {
    /// Bad input: exit code 2.
    pub fn bad(msg: impl Into<String>) -> Fail {
        Fail {
            code: 2,
            msg: msg.into(),
            problems: Vec::new(),
        }
    }

    /// Bad input with the keys that were rejected, under a heading (may be empty).
    pub fn params(heading: impl Into<String>, problems: Vec<ParamError>) -> Fail {
        Fail {
            code: 2,
            msg: heading.into(),
            problems,
        }
    }

    /// Output that could not be written: exit code 1.
    pub fn output(msg: impl Into<String>) -> Fail {
        Fail {
            code: 1,
            msg: msg.into(),
            problems: Vec::new(),
        }
    }

    /// The text for stderr, one `smclab: error:` line per line of the message and per problem
    /// (the first [`MAX_PROBLEMS`]), then a count of the rest.
    pub fn report(&self) -> String {
        let mut lines: Vec<String> = self.msg.lines().map(escape_controls).collect();
        for p in self.problems.iter().take(MAX_PROBLEMS) {
            lines.push(escape_controls(&p.to_string()));
        }
        if self.problems.len() > MAX_PROBLEMS {
            lines.push(format!(
                "… and {} more (the first {MAX_PROBLEMS} of {} are shown)",
                self.problems.len() - MAX_PROBLEMS,
                self.problems.len()
            ));
        }
        let mut out = String::new();
        for l in lines {
            out.push_str("smclab: error: ");
            out.push_str(&l);
            out.push('\n');
        }
        if self.code == 2 {
            out.push_str("(see `smclab help`)\n");
        }
        out
    }
}

/// Every control character as a visible escape (`\u{1b}`, the core's form), so that input
/// echoed in a message cannot move the cursor, recolour or clear the terminal. Newlines split
/// lines before this.
pub fn escape_controls(s: &str) -> String {
    smclab_core::params::escape_controls(s.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_report_is_bounded_and_counts_the_rest() {
        let problems = (0..1000)
            .map(|i| ParamError::new(format!("k{i}"), "unknown key"))
            .collect();
        let r = Fail::params("--scenario f.json:", problems).report();
        assert_eq!(r.lines().count(), 1 + MAX_PROBLEMS + 1 + 1, "{r}");
        assert!(r.contains("k19: unknown key") && !r.contains("k20:"), "{r}");
        assert!(r.contains("… and 980 more"), "{r}");
    }

    #[test]
    fn control_characters_are_escaped() {
        assert_eq!(escape_controls("a\u{1b}[2Jb\tc"), "a\\u{1b}[2Jb\\u{9}c");
        let r = Fail::bad("bad \u{7} bell").report();
        assert!(!r.contains('\u{7}') && r.contains("\\u{7}"), "{r}");
    }
}
