//! `load::Applying`, the one path of a scenario file's keys: applied in slices of any size it
//! gives what `Scenario::from_json_lenient` gives at once (the app spreads a big file over
//! frames with it).

#![allow(clippy::unwrap_used)]
use smclab_core::load::Applying;
use smclab_core::{json, Scenario};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

#[test]
fn slices_of_any_size_give_the_one_shot_result() {
    let mut text = String::from(
        r#"{"preset": "chattering", "t_end": 3, "smc": {"c": 4, "xi": "banana"}, "nftsmc": {"l": 5}, "ftsmc": {"alpha": [0.5, 0.6, 0.7]}, "bogus": true"#,
    );
    for i in 0..500 {
        text.push_str(&format!(r#", "k{i}": {i}"#));
    }
    text.push('}');
    let (once, once_errs) = Scenario::from_json_lenient(&text);
    let value = json::parse(&text).unwrap();
    for n in [1, 7, 100, 499, 10_000] {
        let mut a = Applying::new(Scenario::paper(), &value);
        let (_, total) = a.progress();
        let mut slices = 0;
        while !a.step(n) {
            slices += 1;
            let (done, t) = a.progress();
            assert_eq!((done, t), (slices * n, total), "slice {slices} of {n}");
        }
        assert_eq!(a.progress(), (total, total));
        let (scn, mut errs) = a.finish();
        let scn = scn.repaired(&mut errs);
        assert_eq!(scn, once, "slices of {n}");
        assert_eq!(errs, once_errs, "slices of {n}");
    }
    assert_eq!(once.preset, "chattering", "the preset applied first");
    assert_eq!((once.t_end, once.smc.c), (3.0, [4.0; 3]));
    assert!(once_errs.iter().any(|e| e.key == "smc.xi"));
    assert!(once_errs.iter().any(|e| e.key == "bogus"));
}
