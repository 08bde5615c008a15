//! Messages of rejected input (issue 12, item 5): control characters of the input are escaped,
//! the link entry cap says what it cut and what applies is what the message says, and a reset
//! names the keys it reset.

#![allow(clippy::unwrap_used)]
use smclab_core::params::ParamError;
use smclab_core::share::{decode, MAX_ENTRIES};
use smclab_core::Scenario;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

fn assert_no_raw_controls(errs: &[ParamError], what: &str) {
    assert!(!errs.is_empty(), "{what}: expected a rejection");
    for e in errs {
        let shown = e.to_string();
        assert!(
            !shown.chars().any(char::is_control),
            "{what}: raw control character in {shown:?}"
        );
    }
}

#[test]
fn control_characters_of_the_input_are_escaped_in_messages() {
    let mut s = Scenario::paper();
    for (k, v) in [
        ("smc.c", "ban\nana"),
        ("q0", "1,\u{1b}[31m2,3"),
        ("integrator", "ode\r3"),
        ("controllers", "smc,\u{7}pid"),
        ("preset", "x\u{0}y"),
        ("smc.\u{1b}[2Jc", "1"),
        ("\u{85}t_end", "1"),
    ] {
        let e = s.set(k, v).unwrap_err();
        assert_no_raw_controls(&[e], &format!("set {k:?}={v:?}"));
    }
    let (_, errs) = Scenario::from_json_lenient(
        "{\"k\\u001b[31m\": 1, \"smc\": {\"c\": \"x\\ty\"}, \"t_end\": null}",
    );
    assert_no_raw_controls(&errs, "scenario file");
    assert!(errs.iter().any(|e| e.key.contains("\\u{1b}")), "{errs:?}");
    let d = decode("v=1&smc.c=%1B%5B31m&%07bell=1&preset=a%0Ab&noequals%0D&q0=%E2%80%A8");
    assert_no_raw_controls(&d.rejected, "link");
}

#[test]
fn the_entry_cap_says_what_it_cut_and_what_applies_is_what_it_says() {
    let link: String = (1..=200).map(|i| format!("smc.c={i}&")).collect();
    let d = decode(&format!("v=1&{link}"));
    // The cap counts entries: v and the first 127 values of smc.c are read.
    let applied = d.scenario.smc.c[0];
    assert_eq!(applied, (MAX_ENTRIES - 1) as f64);
    let repeated: Vec<_> = d.rejected.iter().filter(|e| e.key == "smc.c").collect();
    assert_eq!(
        repeated.len(),
        1,
        "one message per repeated key: {repeated:?}"
    );
    assert!(
        repeated[0]
            .message
            .contains(&format!("value read, '{applied}', applies")),
        "{}",
        repeated[0].message
    );
    let cut = d.rejected.iter().find(|e| e.key == "fragment").unwrap();
    assert!(
        cut.message.contains("73 entries") && cut.message.contains("smc.c"),
        "{}",
        cut.message
    );
}

#[test]
fn a_reset_names_the_keys_it_reset() {
    // γ1 = 5e-324 passes γ1 > 0 but ϕ = (γ2/γ1)^(1/(1−α)) overflows: the combination is reset.
    let d = decode("v=1&ftsmc.gamma1=5e-324");
    assert_eq!(d.scenario.ftsmc.gamma1, [1.0; 3]);
    let all: String = d.rejected.iter().map(|e| format!("{e}\n")).collect();
    assert!(all.contains("ftsmc.gamma1"), "{all}");
    let (s, errs) = Scenario::from_json_lenient(r#"{"ftsmc": {"gamma1": 5e-324, "alpha": 0.9}}"#);
    assert_eq!((s.ftsmc.gamma1, s.ftsmc.alpha), ([1.0; 3], [0.6; 3]));
    let all: String = errs.iter().map(|e| format!("{e}\n")).collect();
    assert!(
        all.contains("ftsmc.gamma1") && all.contains("ftsmc.alpha"),
        "{all}"
    );
    // A plain bad value names only itself.
    let d = decode("v=1&smc.c=0");
    assert_eq!(d.rejected.len(), 1);
    assert!(
        !d.rejected[0].message.contains("reset"),
        "{}",
        d.rejected[0]
    );
}
