//! The core's JSON parser against serde_json (issue 12: a parse spread over frames must read
//! exactly what serde_json reads). Random texts, most of them almost JSON (odd numbers, escapes,
//! trailing commas, missing colons, repeated keys, cut or altered bytes):
//! * accepted by `json::parse` ⇔ accepted by serde_json with no key repeated in an object, and
//!   then the same `Value`;
//! * a repeated key is reported (keyed by its dotted path) when serde_json accepts the text
//!   and an object of it repeats a key (checked apart, on serde_json's tokens), or when
//!   serde_json fails later than that key;
//! * parsing in steps of any byte budget gives the same result as one call.
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::unwrap_used)]

use proptest::prelude::*;
use serde_json::Value;
use smclab_core::json::{self, Parsing};

/// Number tokens, valid and not, as a user's file may hold them.
const NUMBERS: &[&str] = &[
    "0",
    "-0",
    "1",
    "-1",
    "12",
    "0.5",
    "-0.0",
    "1e3",
    "1E+3",
    "2.5e-3",
    "1e400",
    "-1e400",
    "1e-400",
    "18446744073709551615",
    "18446744073709551616",
    "-9223372036854775808",
    "-9223372036854775809",
    "01",
    "1.",
    ".5",
    "-",
    "+1",
    "1e",
    "1e+",
    "0x10",
    "1.2.3",
    "--1",
    "3.141592653589793238462643383279",
    "NaN",
    "Infinity",
];
/// String tokens, valid and not.
const STRINGS: &[&str] = &[
    r#""""#,
    r#""a""#,
    r#""c""#,
    r#""é""#,
    r#""\"""#,
    r#""\\""#,
    r#""\n\t\r\b\f\/""#,
    r#""\u00e9""#,
    r#""\ud83d\ude00""#,
    r#""\ud83d""#,
    r#""\ude00x""#,
    r#""\x""#,
    r#""\u12""#,
    "\"a\u{1}b\"",
    "\"tab\there\"",
    "\"line\nbreak\"",
    r#""unterminated"#,
    r#""k0""#,
];
const LITERALS: &[&str] = &["true", "false", "null", "tru", "nul", "True", "nulls"];
/// White space between tokens, JSON's and not.
const BLANKS: &[&str] = &["", " ", "\n", "\t", "\r\n", "  ", "\u{a0}", "\u{FEFF}"];

fn leaf() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => prop::sample::select(NUMBERS).prop_map(str::to_owned),
        4 => prop::sample::select(STRINGS).prop_map(str::to_owned),
        2 => prop::sample::select(LITERALS).prop_map(str::to_owned),
        1 => "[-0-9.eE+]{1,6}",
    ]
}

fn blank() -> impl Strategy<Value = &'static str> {
    prop_oneof![6 => Just(""), 3 => Just(" "), 1 => prop::sample::select(BLANKS)]
}

/// A key: a few names, so that repeats are common; sometimes not a string.
fn key() -> impl Strategy<Value = String> {
    prop_oneof![
        8 => prop::sample::select(&["\"a\"", "\"b\"", "\"c\"", "\"\"", "\"\\u0061\""][..]).prop_map(str::to_owned),
        1 => Just("1".to_owned()),
        1 => Just("a".to_owned()),
    ]
}

fn text() -> impl Strategy<Value = String> {
    leaf().prop_recursive(5, 64, 6, |inner| {
        prop_oneof![
            (
                prop::collection::vec((inner.clone(), blank()), 0..6),
                any::<u8>()
            )
                .prop_map(|(items, odd)| {
                    let body: Vec<String> =
                        items.iter().map(|(v, b)| format!("{b}{v}{b}")).collect();
                    let mut t = format!("[{}", body.join(","));
                    if odd % 13 == 0 {
                        t.push(',');
                    }
                    if odd % 17 != 1 {
                        t.push(']');
                    }
                    t
                }),
            (
                prop::collection::vec((key(), inner, blank(), any::<u8>()), 0..6),
                any::<u8>()
            )
                .prop_map(|(members, odd)| {
                    let body: Vec<String> = members
                        .iter()
                        .map(|(k, v, b, o)| {
                            let colon = if o % 29 == 0 { "" } else { ":" };
                            format!("{b}{k}{b}{colon}{b}{v}{b}")
                        })
                        .collect();
                    let mut t = format!("{{{}", body.join(","));
                    if odd % 13 == 0 {
                        t.push(',');
                    }
                    if odd % 17 != 1 {
                        t.push('}');
                    }
                    t
                }),
        ]
    })
}

/// A text, sometimes with a byte cut out or put in (at a character boundary).
fn altered() -> impl Strategy<Value = String> {
    (
        text(),
        blank(),
        blank(),
        any::<u16>(),
        prop::sample::select(&["", "x", ",", "}", "]", "\"", ":", "{", "["][..]),
    )
        .prop_map(|(t, pre, post, at, put)| {
            let mut t = format!("{pre}{t}{post}");
            if at % 5 == 0 && !t.is_empty() {
                let mut i = at as usize % t.len();
                while !t.is_char_boundary(i) {
                    i -= 1;
                }
                t.insert_str(i, put);
            }
            t
        })
}

/// serde_json's reading of a text, the byte-order mark skipped as the core does.
fn theirs(text: &str) -> Result<Value, serde_json::Error> {
    serde_json::from_str(text.strip_prefix('\u{FEFF}').unwrap_or(text))
}

/// Whether an object of the text repeats a key (read by serde_json's tokenizer, the keys
/// compared here): an oracle for the duplicate check that does not share its code.
fn repeats_a_key(text: &str) -> bool {
    use serde::de::{DeserializeSeed, Deserializer, MapAccess, SeqAccess, Visitor};
    use std::cell::Cell;
    #[derive(Clone, Copy)]
    struct Seen<'a>(&'a Cell<bool>);
    impl<'de> DeserializeSeed<'de> for Seen<'_> {
        type Value = ();
        fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
            d.deserialize_any(self)
        }
    }
    impl<'de> Visitor<'de> for Seen<'_> {
        type Value = ();
        fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str("JSON")
        }
        fn visit_bool<E>(self, _: bool) -> Result<(), E> {
            Ok(())
        }
        fn visit_i64<E>(self, _: i64) -> Result<(), E> {
            Ok(())
        }
        fn visit_u64<E>(self, _: u64) -> Result<(), E> {
            Ok(())
        }
        fn visit_f64<E>(self, _: f64) -> Result<(), E> {
            Ok(())
        }
        fn visit_str<E>(self, _: &str) -> Result<(), E> {
            Ok(())
        }
        fn visit_unit<E>(self) -> Result<(), E> {
            Ok(())
        }
        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
            while seq.next_element_seed(self)?.is_some() {}
            Ok(())
        }
        fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<(), A::Error> {
            let mut keys = std::collections::HashSet::new();
            while let Some(k) = map.next_key::<String>()? {
                if !keys.insert(k) {
                    self.0.set(true);
                }
                map.next_value_seed(self)?;
            }
            Ok(())
        }
    }
    let found = Cell::new(false);
    let text = text.strip_prefix('\u{FEFF}').unwrap_or(text);
    let mut de = serde_json::Deserializer::from_str(text);
    let _ = Seen(&found).deserialize(&mut de);
    found.get()
}

fn stepped(text: &str, budget: usize) -> Result<Value, smclab_core::params::ParamError> {
    let mut p = Parsing::new(text);
    let mut calls = 0;
    loop {
        calls += 1;
        assert!(calls <= text.len() + 2, "a step reads at least one token");
        if let Some(r) = p.step(budget) {
            return r;
        }
    }
}

proptest! {
    // 4 000 texts a run (PROPTEST_CASES=… for more); they are random, so each run tries new ones.
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|n| n.parse().ok()).unwrap_or(4000),
        ..ProptestConfig::default()
    })]

    #[test]
    fn reads_what_serde_json_reads(text in altered()) {
        let mine = json::parse(&text);
        match (&mine, theirs(&text)) {
            (Ok(a), Ok(b)) => {
                prop_assert_eq!(a, &b, "{:?}", text);
                prop_assert!(!repeats_a_key(&text), "{:?}: a repeated key accepted", text);
            }
            (Ok(a), Err(e)) => prop_assert!(false, "{:?}: accepted as {} but serde_json says {}", text, a, e),
            (Err(e), Ok(v)) => {
                // Only a repeated key, which serde_json keeps silently.
                prop_assert!(e.key != "json", "{:?}: {} but serde_json reads {}", text, e, v);
                prop_assert!(e.message.contains("more than once"), "{}", e);
                prop_assert!(repeats_a_key(&text), "{:?}: {} but no key repeats", text, e);
            }
            (Err(e), Err(_)) => {
                prop_assert!(e.key == "json" || e.message.contains("more than once"), "{}", e);
                prop_assert!(!e.message.contains(" at line 1 column 0"), "{}", e);
            }
        }
        for budget in [1, 3, 64] {
            let s = stepped(&text, budget);
            match (&mine, &s) {
                (Ok(a), Ok(b)) => prop_assert_eq!(a, b),
                (Err(a), Err(b)) => prop_assert_eq!(a.to_string(), b.to_string()),
                _ => prop_assert!(false, "{:?}: {:?} in one call, {:?} in steps of {}", text, mine, s, budget),
            }
        }
    }
}

#[test]
fn errors_say_where() {
    let e = json::parse("{\n  \"a\": 1,\n  \"b\" 2\n}").unwrap_err();
    assert_eq!(e.key, "json");
    assert_eq!(e.message, "malformed JSON: expected `:` at line 3 column 7");
    let e = json::parse("[1, 2,]").unwrap_err();
    assert_eq!(
        e.message,
        "malformed JSON: trailing comma at line 1 column 7"
    );
    let e = json::parse("{\"a\": \"\\x\"}").unwrap_err();
    assert!(
        e.message
            .starts_with("malformed JSON: invalid escape at line 1 column"),
        "{e}"
    );
    let e = json::parse("{\"a\": {\"b\": 1, \"b\": 2}}").unwrap_err();
    assert_eq!(e.key, "a.b");
    assert!(e.message.contains("(line 1, column 16)"), "{e}");
    // The first repeat in the text is named, though serde_json's value has neither: a later
    // "a" (the same key as "\u0061") replaces the object holding the repeated "".
    let e = json::parse(r#"{"\u0061":{"":[],"":0},"a":0}"#).unwrap_err();
    assert_eq!(e.key, "a.");
}

#[test]
fn nesting_past_the_limit_is_an_error_not_an_overflow() {
    let ok = format!(
        "{}{}",
        "[".repeat(json::MAX_DEPTH),
        "]".repeat(json::MAX_DEPTH)
    );
    assert!(json::parse(&ok).is_ok());
    assert!(theirs(&ok).is_ok());
    let deep = "[".repeat(1_000_000);
    let e = json::parse(&deep).unwrap_err();
    assert!(e.message.contains("recursion limit exceeded"), "{e}");
    let too = format!(
        "{}{}",
        "[".repeat(json::MAX_DEPTH + 1),
        "]".repeat(json::MAX_DEPTH + 1)
    );
    assert!(json::parse(&too).is_err() && theirs(&too).is_err());
}

#[test]
fn a_big_text_is_read_over_steps_with_its_progress() {
    let mut text = String::from("{");
    for i in 0..20_000 {
        text.push_str(&format!(
            "\"k{i}\": [{i}, \"v\\u00e9\", {{\"x\": -1.5e3}}],"
        ));
    }
    text.push_str("\"end\": true}");
    let mut p = Parsing::new(&text);
    let mut steps = 0;
    let mut last = 0;
    let v = loop {
        if let Some(r) = p.step(64 * 1024) {
            break r.unwrap();
        }
        steps += 1;
        let (done, total) = p.progress();
        assert!(done > last && done < total && total == text.len());
        // A step stops soon after its budget (a token is read whole).
        assert!(done - last < 64 * 1024 + 64, "{}", done - last);
        last = done;
    };
    assert!(steps >= text.len() / (64 * 1024) - 1, "{steps} steps");
    assert_eq!(v, theirs(&text).unwrap());
}
