//! JSON text as the core reads it (issue 12): a UTF-8 byte-order mark is accepted, a key given
//! twice in one object is an error naming the key (as a repeated link key is), per-key work is
//! linear with every rejection named, and control characters never reach a message raw.

#![allow(clippy::unwrap_used)]
use smclab_core::{json, Scenario};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

#[test]
fn a_byte_order_mark_is_accepted() {
    let s = Scenario::from_json("\u{FEFF}{\"t_end\": 5, \"smc\": {\"c\": 3}}").unwrap();
    assert_eq!((s.t_end, s.smc.c), (5.0, [3.0; 3]));
    assert!(json::parse("\u{FEFF}[1]").is_ok());
    // Only at the start: elsewhere it is not JSON whitespace.
    assert!(json::parse("{\"a\": 1}\u{FEFF}").is_err());
}

#[test]
fn a_duplicate_key_is_an_error_naming_the_key() {
    for (text, key) in [
        (r#"{"t_end": 5, "t_end": 6}"#, "t_end"),
        (r#"{"smc": {"c": 1, "xi": 0.1, "c": 2}}"#, "smc.c"),
        (
            r#"{"smc": {"c": 1}, "t_end": 5, "smc": {"xi": 0.1}}"#,
            "smc",
        ),
        (r#"{"a": [{"b": {"x": 1, "x": 1}}]}"#, "a.b.x"),
    ] {
        let err = json::parse(text).unwrap_err();
        assert_eq!(err.key, key, "{text}: {err}");
        assert!(err.message.contains("more than once"), "{err}");
        let errs = Scenario::from_json(text).unwrap_err();
        assert!(errs.iter().any(|e| e.key == key), "{text}: {errs:?}");
    }
    // The same key in different objects is fine.
    let s =
        Scenario::from_json(r#"{"smc": {"c": 3}, "nftsmc": {"sigma": 5}, "ftsmc": {"sigma1": 5}}"#)
            .unwrap();
    assert_eq!(s.smc.c, [3.0; 3]);
    // Other malformed text is still `json`.
    assert_eq!(json::parse("{\"t_end\": ").unwrap_err().key, "json");
    assert_eq!(json::parse("").unwrap_err().key, "json");
}

#[test]
fn json_values_read_as_before() {
    let text = r#"{"n": -1.5e-3, "i": 12, "s": "x\u00e9", "a": [1, "b", null, true], "o": {}}"#;
    let mine = json::parse(text).unwrap();
    let theirs: serde_json::Value = serde_json::from_str(text).unwrap();
    assert_eq!(mine, theirs);
}

/// A scenario file of `n` unknown keys `k0`, `k1`, … (≈ 11 bytes a key), as issue 12 imported.
fn many_unknown_keys(n: usize) -> String {
    let mut text = String::from("{");
    for i in 0..n {
        if i > 0 {
            text.push(',');
        }
        text.push_str(&format!("\"k{i}\":1"));
    }
    text.push('}');
    text
}

#[test]
fn every_one_of_150_000_unknown_keys_is_rejected_by_name() {
    // The time is measured by `cargo bench -p smclab-core --bench scenario_json` (docs/
    // benchmarks.md); here: every rejection is reported, each naming its key, and the rest of
    // the file still applies.
    let n = 150_000;
    let text = many_unknown_keys(n).replacen('{', "{\"t_end\":7,", 1);
    assert!(text.len() > 1_600_000, "{}", text.len());
    let (s, errs) = Scenario::from_json_lenient(&text);
    assert_eq!(s.t_end, 7.0);
    assert_eq!(errs.len(), n);
    let mut named = vec![false; n];
    for e in &errs {
        assert_eq!(e.message, "unknown key", "{e}");
        let i: usize = e
            .key
            .strip_prefix('k')
            .and_then(|d| d.parse().ok())
            .unwrap();
        named[i] = true;
    }
    assert!(named.iter().all(|&x| x), "every key is named once");
}
