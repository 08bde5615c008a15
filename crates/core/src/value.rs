//! Values by key, below every other module: errors that name the key, the parser for values
//! (plain decimals, per-joint triples, a few symbolic forms such as `pi/6`), their formatting,
//! and the description of a gain as a law declares it. The key table itself is `params`, which
//! assembles it from the laws' rows in `registry` (so the laws use this module, not `params`).

use std::fmt;

/// A rejected key or value, named as in PARAMETERS.md.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParamError {
    /// The key (or `json`, `file`, `fragment` for errors above the key level).
    pub key: String,
    pub message: String,
}

impl ParamError {
    /// An error for `key`. Control characters (of the user's input quoted in a key or message)
    /// are escaped as `\u{1b}`, so a message never moves a terminal's cursor or breaks a line.
    pub fn new(key: impl Into<String>, message: impl Into<String>) -> Self {
        ParamError {
            key: escape_controls(key.into()),
            message: escape_controls(message.into()),
        }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.key, self.message)
    }
}

impl std::error::Error for ParamError {}

/// `text` with every control character written as its `\u{…}` escape.
pub fn escape_controls(text: String) -> String {
    if !text.chars().any(char::is_control) {
        return text;
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if c.is_control() {
            out.extend(c.escape_unicode());
        } else {
            out.push(c);
        }
    }
    out
}

/// At most 40 characters of user text for a message (`…` when cut).
pub fn clip(s: &str) -> String {
    let mut out: String = s.chars().take(40).collect();
    if s.chars().nth(40).is_some() {
        out.push('…');
    }
    out
}

/// Formats a list of errors one per line.
pub fn join_errors(errs: &[ParamError]) -> String {
    errs.iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join("\n")
}

/// Pushes an error for `key` if any joint value fails `ok`.
pub fn check(
    errs: &mut Vec<ParamError>,
    key: &str,
    v: &[f64],
    ok: impl Fn(f64) -> bool,
    what: &str,
) {
    if let Some((i, x)) = v.iter().enumerate().find(|(_, &x)| !ok(x)) {
        let joint = if v.len() > 1 {
            format!(" (joint {}: {})", i + 1, fmt_num(*x))
        } else {
            format!(" (got {})", fmt_num(*x))
        };
        errs.push(ParamError::new(key, format!("{what}{joint}")));
    }
}

/// What kind of value a key holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// One number.
    Scalar,
    /// One number for all three joints, or three comma-separated numbers.
    Joint,
    /// An identifier or a list of identifiers.
    Text,
}

/// A gain as its law's file declares it (`<law>::KEYS`): the key (`<prefix>.<name>`), the same
/// description as the key table's entries but no group (the controller's row gives it) and
/// no kind (a gain is per joint: one number or three).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GainKey {
    pub key: &'static str,
    pub symbol: &'static str,
    pub unit: &'static str,
    /// What it does (the UI's tooltip, `smclab params`).
    pub doc: &'static str,
    /// A sensible slider range (validation is separate and may accept more).
    pub slider: (f64, f64),
    /// Slider on a log scale.
    pub log: bool,
}

/// A [`GainKey`], in the argument order of the key tables.
pub const fn gain(
    key: &'static str,
    symbol: &'static str,
    unit: &'static str,
    slider: (f64, f64),
    log: bool,
    doc: &'static str,
) -> GainKey {
    GainKey {
        key,
        symbol,
        unit,
        doc,
        slider,
        log,
    }
}

/// Longest value text accepted (a guard against hostile input).
pub const MAX_VALUE_LEN: usize = 256;

/// Parses one number: a decimal (`0.75`, `-1e-3`), a fraction (`1/3`) or a multiple of π
/// (`pi`, `-pi/2`, `0.2pi`, `2*pi/3`, `π/6`). Rejects non-finite results.
pub fn parse_number(text: &str) -> Result<f64, String> {
    let s = text.trim();
    if s.is_empty() {
        return Err("empty value".into());
    }
    if s.len() > MAX_VALUE_LEN {
        return Err(format!("value too long ({} characters)", s.len()));
    }
    let lower = s.to_ascii_lowercase().replace('π', "pi");
    let v = if let Some(pos) = lower.find("pi") {
        let (before, after) = (&lower[..pos], &lower[pos + 2..]);
        let coef_txt = before.trim().trim_end_matches('*').trim();
        let coef = match coef_txt {
            "" | "+" => 1.0,
            "-" => -1.0,
            t => plain(t).map_err(|_| format!("cannot read '{s}' as a number"))?,
        };
        let after = after.trim();
        let den = if after.is_empty() {
            1.0
        } else if let Some(d) = after.strip_prefix('/') {
            plain(d.trim()).map_err(|_| format!("cannot read '{s}' as a number"))?
        } else {
            return Err(format!("cannot read '{s}' as a number"));
        };
        coef * std::f64::consts::PI / den
    } else if let Some((n, d)) = lower.split_once('/') {
        let n = plain(n.trim()).map_err(|_| format!("cannot read '{s}' as a number"))?;
        let d = plain(d.trim()).map_err(|_| format!("cannot read '{s}' as a number"))?;
        n / d
    } else {
        plain(&lower).map_err(|_| format!("cannot read '{s}' as a number"))?
    };
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("'{s}' is out of range (not a finite number)"))
    }
}

/// A plain decimal. Rust's parser also takes "inf" and "nan"; those are refused here.
fn plain(s: &str) -> Result<f64, ()> {
    if s.is_empty()
        || !s
            .bytes()
            .all(|b| b.is_ascii_digit() || matches!(b, b'.' | b'-' | b'+' | b'e' | b'E'))
    {
        return Err(());
    }
    s.parse::<f64>().map_err(|_| ())
}

/// Parses a per-joint value: one number for all joints, or three comma-separated numbers.
pub fn parse_joint(text: &str) -> Result<[f64; 3], String> {
    if text.len() > MAX_VALUE_LEN {
        return Err(format!("value too long ({} characters)", text.len()));
    }
    let parts: Vec<&str> = text.split(',').collect();
    match parts.len() {
        1 => parse_number(parts[0]).map(|v| [v; 3]),
        3 => {
            let mut out = [0.0; 3];
            for (i, t) in parts.iter().enumerate() {
                out[i] = parse_number(t).map_err(|e| format!("joint {}: {e}", i + 1))?;
            }
            Ok(out)
        }
        n => Err(format!(
            "expected one number or three comma-separated numbers, got {n} values"
        )),
    }
}

/// Formats a number as short text that parses back to the same f64: the plain decimal, or
/// the exponent form when that is more than two characters shorter (`1e-7`, not `0.0000001`).
pub fn fmt_num(x: f64) -> String {
    let a = format!("{x}");
    let b = format!("{x:e}");
    if b.len() + 2 < a.len() {
        b
    } else {
        a
    }
}

/// Formats a per-joint value: one number when all joints agree, else three.
pub fn fmt_joint(v: &[f64; 3]) -> String {
    if v[0].to_bits() == v[1].to_bits() && v[1].to_bits() == v[2].to_bits() {
        fmt_num(v[0])
    } else {
        format!("{},{},{}", fmt_num(v[0]), fmt_num(v[1]), fmt_num(v[2]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn numbers_and_symbolic_forms() {
        assert_eq!(parse_number("0.75"), Ok(0.75));
        assert_eq!(parse_number(" -1e-3 "), Ok(-1e-3));
        assert_eq!(parse_number("pi/6"), Ok(PI / 6.0));
        assert_eq!(parse_number("-pi/2"), Ok(-PI / 2.0));
        assert_eq!(parse_number("0.2pi"), Ok(0.2 * PI));
        assert_eq!(parse_number("0.2*pi"), Ok(0.2 * PI));
        assert_eq!(parse_number("π"), Ok(PI));
        assert_eq!(parse_number("1/4"), Ok(0.25));
    }

    #[test]
    fn bad_numbers_are_refused_with_a_reason() {
        for bad in [
            "banana",
            "",
            "1e400",
            "inf",
            "NaN",
            "-infinity",
            "1/0",
            "pi/0",
            "2pix",
            "0x10",
            "1,2",
        ] {
            assert!(parse_number(bad).is_err(), "{bad} accepted");
        }
        assert!(parse_number(&"9".repeat(1000))
            .unwrap_err()
            .contains("too long"));
    }

    #[test]
    fn joint_values() {
        assert_eq!(parse_joint("0.2"), Ok([0.2; 3]));
        assert_eq!(parse_joint("0.2,-0.3,0.1"), Ok([0.2, -0.3, 0.1]));
        assert!(parse_joint("1,2").is_err());
        assert!(parse_joint("1,2,x").unwrap_err().contains("joint 3"));
    }

    #[test]
    fn formatting_round_trips_and_is_short() {
        for x in [0.1, 1e-7, 1e300, -2.5, PI / 6.0, 0.0, 123456.0, 5e-324] {
            assert_eq!(parse_number(&fmt_num(x)), Ok(x), "{x}");
        }
        assert_eq!(fmt_num(1e-7), "1e-7");
        assert_eq!(fmt_num(0.75), "0.75");
        assert_eq!(fmt_num(0.001), "0.001");
        assert_eq!(fmt_joint(&[1.0, 1.0, 1.0]), "1");
        assert_eq!(fmt_joint(&[1.0, 2.0, 3.0]), "1,2,3");
    }
}
