//! Share links: the scenario in a URL fragment (format in PARAMETERS.md):
//! `#v=1&preset=paper&ftsmc.alpha=0.75&q0=0.2,-0.3,0.1` — a format version, the preset, then
//! only the keys whose values differ from the preset, in PARAMETERS.md's order.
//!
//! Keys under [`VIEW_PREFIX`] (`view.figures=theta,e`, `view.t=12.3`, …) are the app's view
//! state, not the scenario: [`decode`] returns them separately in [`Decoded::view`], as read
//! (percent-decoded, the last of a repeated key), and the scenario is decoded as if they were
//! not there. The core does not know figures; the app checks them. The lesson bar's
//! [`LESSON_KEYS`] (`lesson=paper-in-six-steps&step=3`) are view state too and come back the
//! same way.
//!
//! Decoding never fails: every entry that cannot be used (unknown key, bad value, broken
//! percent-encoding, an invalid combination, anything past the size limits) is reported by name
//! and skipped, and the rest applies. The app and `smclab run --url` use this same code, and
//! since the core's arithmetic is bit-identical on every platform, a link gives the same run
//! in the browser as on the command line.

use crate::params::{clip, ParamError};
use crate::presets;
use crate::scenario::Scenario;

/// The fragment format this code writes and reads.
pub const FORMAT_VERSION: u32 = 1;
/// Longest fragment read (bytes); the rest is ignored and reported.
pub const MAX_FRAGMENT_BYTES: usize = 16 * 1024;
/// Most `key=value` entries read; the rest are ignored and reported.
pub const MAX_ENTRIES: usize = 128;

/// The reserved prefix of view keys (the app's figures, joints, zoom, playback time, …).
pub const VIEW_PREFIX: &str = "view.";

/// The lesson bar's keys: which lesson is open and at which step (1-based). View state, not
/// the scenario, returned with the `view.*` entries.
pub const LESSON_KEYS: [&str; 2] = ["lesson", "step"];

/// The prefix of a gain map's entries (`sweep::codec`): view state too, the map the page shows.
pub const SWEEP_PREFIX: &str = "sweep.";

/// Whether a link's key is view state (a `view.*` key, one of [`LESSON_KEYS`], or a
/// `sweep.*` entry).
pub fn is_view_key(k: &str) -> bool {
    k.starts_with(VIEW_PREFIX) || LESSON_KEYS.contains(&k) || k.starts_with(SWEEP_PREFIX)
}

/// A decoded link: the scenario to run, what was rejected (empty for a clean link) and the
/// view entries, untouched.
#[derive(Clone, Debug, PartialEq)]
pub struct Decoded {
    pub scenario: Scenario,
    pub rejected: Vec<ParamError>,
    /// The `view.*`, [`LESSON_KEYS`] and `sweep.*` entries (key with its prefix, value), in
    /// the link's order; never applied to the scenario nor checked here.
    pub view: Vec<(String, String)>,
}

/// The fragment for a scenario, without the leading `#`.
pub fn encode(scn: &Scenario) -> String {
    let (preset, base) = match presets::base(&scn.preset) {
        Some(base) => (scn.preset.as_str(), base),
        None => ("paper", presets::paper()),
    };
    let mut out = format!("v={FORMAT_VERSION}&preset={}", percent_encode(preset));
    for (k, v) in scn.diff(&base) {
        out.push('&');
        out.push_str(k);
        out.push('=');
        out.push_str(&percent_encode(&v));
    }
    out
}

/// A full link: `base_url` (page address, any fragment dropped) + `#` + [`encode`].
pub fn link(base_url: &str, scn: &Scenario) -> String {
    let page = base_url.split('#').next().unwrap_or("");
    format!("{page}#{}", encode(scn))
}

/// Decodes a link, a `#fragment` or a bare fragment.
pub fn decode(input: &str) -> Decoded {
    let mut rejected = Vec::new();
    let fragment = match input.find('#') {
        Some(i) => &input[i + 1..],
        None if input.contains("://") => "",
        None => input,
    };
    let fragment = fragment.trim();
    let mut text = fragment;
    if text.len() > MAX_FRAGMENT_BYTES {
        // Cut at the last entry boundary inside the limit (or at a char boundary).
        let mut cut = MAX_FRAGMENT_BYTES;
        while !text.is_char_boundary(cut) {
            cut -= 1;
        }
        if let Some(amp) = text[..cut].rfind('&') {
            cut = amp;
        }
        rejected.push(ParamError::new(
            "fragment",
            format!(
                "{} bytes past the {MAX_FRAGMENT_BYTES}-byte limit were ignored",
                fragment.len() - cut
            ),
        ));
        text = &text[..cut];
    }

    // Split into entries, percent-decode, keep the last value of a repeated key.
    let mut entries: Vec<(String, String)> = Vec::new();
    // How often each key was read (at most MAX_ENTRIES keys: the searches below stay small).
    let mut counts: Vec<(String, usize)> = Vec::new();
    let (mut seen, mut skipped) = (0usize, 0usize);
    // The keys of the entries past the cap: the first few by name, with how often each was cut.
    let mut cut_keys: Vec<(String, usize)> = Vec::new();
    let mut cut_others = 0usize;
    for part in text.split('&').filter(|p| !p.trim().is_empty()) {
        seen += 1;
        if seen > MAX_ENTRIES {
            skipped += 1;
            let k = part.split_once('=').map_or(part, |(k, _)| k);
            let k = percent_decode(k).map_or_else(|_| clip(k), |k| clip(k.trim()));
            if let Some((_, n)) = cut_keys.iter_mut().find(|(name, _)| *name == k) {
                *n += 1;
            } else if cut_keys.len() < 5 {
                cut_keys.push((k, 1));
            } else {
                cut_others += 1;
            }
            continue;
        }
        let (k, v) = match part.split_once('=') {
            Some(kv) => kv,
            None => {
                rejected.push(ParamError::new(clip(part), "expected key=value"));
                continue;
            }
        };
        let (key, value) = match (percent_decode(k), percent_decode(v)) {
            (Ok(key), Ok(value)) => (key.trim().to_string(), value),
            (Err(e), _) => {
                rejected.push(ParamError::new(
                    clip(k),
                    format!("broken percent-encoding in the key: {e}"),
                ));
                continue;
            }
            (Ok(key), Err(e)) => {
                rejected.push(ParamError::new(
                    clip(&key),
                    format!("broken percent-encoding in the value: {e}"),
                ));
                continue;
            }
        };
        match counts.iter_mut().find(|(k, _)| *k == key) {
            Some((_, n)) => *n += 1,
            None => counts.push((key.clone(), 1)),
        }
        if let Some(pos) = entries.iter().position(|(k, _)| *k == key) {
            entries.remove(pos);
        }
        entries.push((key, value));
    }
    // One message per repeated key, naming the value that applies.
    for (key, n) in counts.iter().filter(|(_, n)| *n > 1) {
        let value = entries
            .iter()
            .find(|(k, _)| k == key)
            .map_or("", |(_, v)| v.as_str());
        rejected.push(ParamError::new(
            clip(key),
            format!(
                "given {n} times: the last value read, '{}', applies",
                clip(value)
            ),
        ));
    }
    if skipped > 0 {
        let mut names: Vec<String> = cut_keys
            .iter()
            .map(|(k, n)| {
                if *n > 1 {
                    format!("{k} ×{n}")
                } else {
                    k.clone()
                }
            })
            .collect();
        if cut_others > 0 {
            names.push(format!("{cut_others} more"));
        }
        rejected.push(ParamError::new(
            "fragment",
            format!(
                "{skipped} entries past the first {MAX_ENTRIES} were ignored: {}",
                names.join(", ")
            ),
        ));
    }

    // Version and preset first, then the keys on top.
    let mut scenario = Scenario::paper();
    if let Some((_, v)) = entries.iter().find(|(k, _)| k == "v") {
        if v.trim() != FORMAT_VERSION.to_string() {
            rejected.push(ParamError::new(
                "v",
                format!("unknown link format '{}' (this version reads {FORMAT_VERSION}); the keys were read as format {FORMAT_VERSION}", clip(v)),
            ));
        }
    }
    if let Some((_, name)) = entries.iter().find(|(k, _)| k == "preset") {
        match presets::base(name) {
            Some(s) => scenario = s,
            None => rejected.push(ParamError::new(
                "preset",
                format!(
                    "unknown preset '{}' (one of: {}); the paper's is used",
                    clip(name),
                    presets::names().join(", ")
                ),
            )),
        }
    }
    let (view, entries): (Vec<_>, Vec<_>) = entries.into_iter().partition(|(k, _)| is_view_key(k));
    for (k, v) in entries.iter().filter(|(k, _)| k != "v" && k != "preset") {
        if let Err(e) = scenario.set(k, v) {
            rejected.push(e);
        }
    }
    let scenario = scenario.repaired(&mut rejected);
    Decoded {
        scenario,
        rejected,
        view,
    }
}

/// Percent-encodes everything outside the characters a fragment value needs.
pub fn percent_encode(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || b"-._~,+*/:".contains(&b) {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// Decodes `%XX` escapes (UTF-8). `+` stays `+` (it is not a space in a fragment).
pub fn percent_decode(s: &str) -> Result<String, String> {
    if !s.contains('%') {
        return Ok(s.to_string());
    }
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .ok_or_else(|| format!("'%' at byte {i} is not followed by two hex digits"))?;
            let h = std::str::from_utf8(hex)
                .ok()
                .and_then(|h| u8::from_str_radix(h, 16).ok());
            let Some(b) = h else {
                return Err(format!(
                    "'%{}' is not a hex escape",
                    String::from_utf8_lossy(hex)
                ));
            };
            out.push(b);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| "the escapes do not form valid UTF-8".to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn the_paper_preset_encodes_to_version_and_preset_only() {
        assert_eq!(encode(&Scenario::paper()), "v=1&preset=paper");
    }

    #[test]
    fn view_keys_come_back_untouched_and_leave_the_scenario_alone() {
        let plain = decode("#v=1&preset=paper&ftsmc.alpha=0.75&t_end=5");
        let with_view = decode(
            "#v=1&view.figures=theta,e&preset=paper&ftsmc.alpha=0.75&view.t=9%2E5&t_end=5&view.bogus=%01x&view.t=12.3",
        );
        assert_eq!(with_view.scenario, plain.scenario);
        assert!(plain.view.is_empty());
        let view: Vec<(&str, &str)> = with_view
            .view
            .iter()
            .map(|(k, v)| (k.as_str(), v.as_str()))
            .collect();
        assert_eq!(
            view,
            [
                ("view.figures", "theta,e"),
                ("view.bogus", "\u{1}x"),
                ("view.t", "12.3")
            ]
        );
        // Only the repeated key is reported; the view keys themselves are not the core's to judge.
        let keys: Vec<&str> = with_view.rejected.iter().map(|e| e.key.as_str()).collect();
        assert_eq!(keys, ["view.t"]);
        // Encoding never writes a view key.
        assert!(!encode(&with_view.scenario).contains(VIEW_PREFIX));
    }

    #[test]
    fn percent_coding() {
        assert_eq!(percent_decode("0.2%2C-0.3"), Ok("0.2,-0.3".into()));
        assert_eq!(percent_decode("%CF%80%2F6"), Ok("π/6".into()));
        assert!(percent_decode("%zz").is_err());
        assert!(percent_decode("abc%2").is_err());
        assert!(percent_decode("%E2%82").is_err());
        assert_eq!(percent_encode("a b&c=d#"), "a%20b%26c%3Dd%23");
        assert_eq!(
            percent_decode(&percent_encode("π/6 & x")),
            Ok("π/6 & x".into())
        );
    }
}
