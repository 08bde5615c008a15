//! Issue 12 item 5, JSON files through the core's reader (`smclab_core::json::parse`): a
//! UTF-8 BOM is accepted, a key given twice is refused by name, control characters of the
//! file are printed escaped.

#![allow(clippy::unwrap_used)]
mod common;
use common::*;

fn file(name: &str, bytes: &[u8]) -> String {
    let p = tmp(name);
    std::fs::write(&p, bytes).unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn a_utf8_bom_is_accepted() {
    let mut bytes = b"\xEF\xBB\xBF".to_vec();
    bytes.extend_from_slice(
        br#"{"t_end": 0.2, "ftsmc": {"alpha": 0.75}, "controllers": ["ftsmc"]}"#,
    );
    let f = file("bom.json", &bytes);
    let o = smclab(&["run", "--scenario", &f, "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let doc: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(doc["scenario"]["ftsmc"]["alpha"], 0.75);
    assert_eq!(doc["scenario"]["t_end"], 0.2);
}

#[test]
fn a_duplicate_key_exits_2_naming_it() {
    let f = file(
        "dup.json",
        br#"{"t_end": 1, "ftsmc": {"alpha": 0.7, "alpha": 0.8}}"#,
    );
    expect_bad(
        &["run", "--scenario", &f],
        &["dup.json", "ftsmc.alpha", "more than once"],
    );
    let f = file("dup-top.json", br#"{"t_end": 1, "t_end": 2}"#);
    expect_bad(&["run", "--scenario", &f], &["t_end", "more than once"]);
}

#[test]
fn control_characters_of_a_file_are_printed_escaped() {
    // JSON escapes: the decoded key holds ESC, the value BEL.
    let f = file(
        "ctl.json",
        br#"{"smc": {"c\u001b[31m": 1}, "q0": "1\u0007"}"#,
    );
    let err = expect_bad(&["run", "--scenario", &f], &["smc.c\\u{1b}[31m"]);
    assert!(!err.contains('\u{1b}') && !err.contains('\u{7}'), "{err:?}");
    assert!(err.contains("\\u{7}"), "{err}");
}
