//! `smclab lesson check`: the shipped lessons hold; a lesson file with a false claim or a bad
//! scenario is exit code 2 naming the lesson, the step and the claim or key.

#![allow(clippy::unwrap_used)]
mod common;
use common::*;

#[test]
fn every_shipped_lesson_checks() {
    let o = smclab(&["lesson", "check"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.contains("paper-in-six-steps — The paper in six steps"),
        "{out}"
    );
    assert!(
        out.contains("step 6 · Where eq. 23 stops holding: scenario valid"),
        "{out}"
    );
    assert!(
        out.contains("ok     FTSMC's E1 is below NFTSMC's (ftsmc.E1 = "),
        "{out}"
    );
    assert!(
        out.contains("4 lessons, 17 steps,") && out.ends_with("claims: all hold\n"),
        "{out}"
    );
    assert!(!out.contains("FAILED"), "{out}");
    let one = smclab(&["lesson", "check", "alpha"]);
    assert!(one.status.success(), "{}", stderr(&one));
    assert!(
        stdout(&one).contains("1 lessons, 3 steps,"),
        "{}",
        stdout(&one)
    );
    let list = stdout(&smclab(&["lesson", "list"]));
    assert!(
        list.contains("tuning-sigma") && list.contains("(4 steps)"),
        "{list}"
    );
}

fn temp_file(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("smclab-lesson-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn a_false_claim_fails_naming_lesson_step_and_claim() {
    let p = temp_file(
        "wrong.json",
        r#"{"title": "t", "summary": "s", "steps": [
            {"title": "fine", "text": "x", "scenario": {"t_end": 2}},
            {"title": "wrong", "text": "x", "scenario": {"t_end": 2},
             "checks": [{"claim": "SMC beats FTSMC", "lt": ["smc.E1", "ftsmc.E1"]}]}]}"#,
    );
    let o = smclab(&["lesson", "check", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stdout(&o));
    let err = stderr(&o);
    assert!(
        err.contains(
            "lesson 'wrong', step 2 (wrong): claim 'SMC beats FTSMC' does not hold: smc.E1 = "
        ),
        "{err}"
    );
}

#[test]
fn a_bad_lesson_is_refused_by_name() {
    let p = temp_file(
        "bad.json",
        r#"{"title": "t", "summary": "s", "steps": [{"title": "a", "text": "x", "scenario": {"ftsmc.alpha": 1.5}}]}"#,
    );
    let o = smclab(&["lesson", "check", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("lesson 'bad', step 1, scenario.ftsmc.alpha:"),
        "{}",
        stderr(&o)
    );
    let o = smclab(&["lesson", "check", "nope"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o)
            .contains("unknown lesson 'nope' (one of: paper-in-six-steps, tuning-sigma, alpha"),
        "{}",
        stderr(&o)
    );
}
