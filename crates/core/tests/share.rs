//! Share links: every bad-input class of the issue gives a named rejection and applies the rest.

#![allow(clippy::unwrap_used)]
mod common;
use smclab_core::share::{decode, encode, link, MAX_ENTRIES, MAX_FRAGMENT_BYTES};
use smclab_core::{presets, Scenario};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

fn keys(d: &smclab_core::share::Decoded) -> Vec<&str> {
    d.rejected.iter().map(|e| e.key.as_str()).collect()
}

#[test]
fn the_spec_example_decodes() {
    let d = decode("#v=1&preset=paper&ftsmc.alpha=0.75&q0=0.2,-0.3,0.1");
    assert!(d.rejected.is_empty(), "{:?}", d.rejected);
    assert_eq!(d.scenario.ftsmc.alpha, [0.75; 3]);
    assert_eq!(d.scenario.q0, [0.2, -0.3, 0.1]);
    assert_eq!(
        encode(&d.scenario),
        "v=1&preset=paper&q0=0.2,-0.3,0.1&ftsmc.alpha=0.75"
    );
}

#[test]
fn full_links_and_bare_fragments_and_symbolic_values() {
    let a = decode("http://127.0.0.1:8080/?x=1#v=1&traj.omega=pi/3");
    let b = decode("traj.omega=pi/3");
    assert!(a.rejected.is_empty() && b.rejected.is_empty());
    assert_eq!(a.scenario, b.scenario);
    assert_eq!(a.scenario.traj.omega, [std::f64::consts::PI / 3.0; 3]);
    assert_eq!(decode("http://127.0.0.1:8080/").scenario, Scenario::paper());
    let l = link("http://h/p#old", &a.scenario);
    assert!(
        l.starts_with("http://h/p#v=1&preset=paper&traj.omega="),
        "{l}"
    );
    assert_eq!(decode(&l).scenario, a.scenario);
}

#[test]
fn every_preset_round_trips_through_its_link() {
    for p in presets::all() {
        let s = p.scenario();
        let frag = encode(&s);
        assert_eq!(frag, format!("v=1&preset={}", p.name));
        let d = decode(&frag);
        assert!(d.rejected.is_empty());
        assert_eq!(d.scenario, s);
    }
}

#[test]
fn unknown_key_is_named_and_the_rest_applies() {
    let d = decode("v=1&ftsmc.alpah=0.5&smc.c=3");
    assert_eq!(keys(&d), ["ftsmc.alpah"]);
    assert_eq!(d.scenario.smc.c, [3.0; 3]);
}

#[test]
fn unparsable_and_out_of_range_values_are_named() {
    let d = decode("v=1&ftsmc.alpha=banana&q0=1e400&ftsmc.sigma1=-5&ftsmc.gamma1=2");
    let k = keys(&d);
    assert!(
        k.contains(&"ftsmc.alpha") && k.contains(&"q0") && k.contains(&"ftsmc.sigma1"),
        "{k:?}"
    );
    assert!(d
        .rejected
        .iter()
        .find(|e| e.key == "ftsmc.alpha")
        .unwrap()
        .message
        .contains("banana"));
    assert_eq!(
        d.scenario.ftsmc.gamma1, [2.0; 3],
        "valid entries still apply"
    );
    assert_eq!(
        d.scenario.ftsmc.sigma1, [40.0; 3],
        "an invalid value leaves the preset's"
    );
    assert_eq!(d.scenario.q0, [0.0; 3]);
    assert!(d.scenario.validate().is_ok());
}

#[test]
fn invalid_combinations_fall_back_to_the_preset() {
    let d = decode("v=1&nftsmc.l=4&t_end=5");
    assert_eq!(keys(&d), ["nftsmc.l"]);
    assert_eq!(d.scenario.nftsmc.l, [5.0; 3]);
    assert_eq!(d.scenario.t_end, 5.0);
    let d = decode("v=1&nftsmc.l=9&nftsmc.q=3"); // 3 > 2
    assert!(keys(&d).contains(&"nftsmc.l"));
    assert!(d.scenario.validate().is_ok());
}

#[test]
fn a_hundred_kilobytes_of_junk_is_bounded_and_reported() {
    let junk: String = (0..100_000)
        .map(|i| (b"a=&%#;x\x7f"[i % 8]) as char)
        .collect();
    let d = decode(&junk);
    assert!(
        d.rejected.len() <= MAX_ENTRIES + 4,
        "{} rejections",
        d.rejected.len()
    );
    assert!(d.scenario.validate().is_ok());
    let long = format!("v=1&{}", "smc.c=3&".repeat(20_000));
    let d = decode(&long);
    assert!(keys(&d).contains(&"fragment"));
    assert!(d
        .rejected
        .iter()
        .any(|e| e.message.contains(&MAX_FRAGMENT_BYTES.to_string())));
    assert_eq!(d.scenario.smc.c, [3.0; 3]);
    let many: String = (0..1000).map(|i| format!("k{i}=1&")).collect();
    let d = decode(&many);
    assert!(d.rejected.len() <= MAX_ENTRIES + 2);
    assert!(d
        .rejected
        .iter()
        .any(|e| e.message.contains("entries past")));
}

#[test]
fn truncated_links_and_broken_percent_encoding() {
    let full = "v=1&preset=paper&ftsmc.alpha=0.75&q0=0.2,-0.3,0.1";
    for cut in 1..full.len() {
        let d = decode(&full[..cut]);
        assert!(d.scenario.validate().is_ok(), "cut at {cut}");
    }
    let d = decode("v=1&q0=0.2,-0.3"); // truncated per-joint value
    assert_eq!(keys(&d), ["q0"]);
    let d = decode("v=1&q0=%zz&smc.c=%33");
    assert_eq!(keys(&d), ["q0"]);
    assert!(d.rejected[0].message.contains("percent"));
    assert_eq!(d.scenario.smc.c, [3.0; 3]);
    let d = decode("v=1&smc.%E2%82=1");
    assert!(d.rejected[0].message.contains("percent"));
}

#[test]
fn other_oddities() {
    let d = decode("v=2&smc.c=3");
    assert_eq!(keys(&d), ["v"]);
    assert_eq!(d.scenario.smc.c, [3.0; 3]);
    let d = decode("preset=nonesuch&smc.c=3");
    assert_eq!(keys(&d), ["preset"]);
    let d = decode("smc.c=3&smc.c=4");
    assert_eq!(d.scenario.smc.c, [4.0; 3]);
    let d = decode("noequals&&=&smc.c");
    assert!(d.rejected.len() >= 2);
    let d = decode("preset=chattering&t_end=12");
    assert_eq!(d.scenario.preset, "chattering");
    assert_eq!(d.scenario.smc.sigma, [60.0; 3]);
    assert_eq!(encode(&d.scenario), "v=1&preset=chattering&t_end=12");
}
