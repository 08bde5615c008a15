//! The store's writer: the diff it formats, the document it writes piece by piece, the preset
//! texts it reuses between saves.

use super::*;

/// The store's `diff` (formatting only the keys that differ) is `Scenario::diff`, key for key
/// and text for text, also for values whose bits differ but whose text does not (and the other
/// way round: -0 and 0).
#[test]
fn the_fast_diff_is_the_scenarios_diff() {
    let mut cases: Vec<Scenario> = smclab_core::presets::all()
        .iter()
        .map(|p| p.scenario())
        .collect();
    let mut s = gains(0.1 + 0.2);
    s.q0 = [-0.0, 1e-300, 0.1];
    s.smc.c = [2.0, 2.0, 2.000_000_000_000_000_4];
    s.controllers
        .retain(|c| *c != smclab_core::ControllerId::Smc);
    cases.push(s);
    let mut t = Scenario::paper();
    t.dt = 0.002;
    t.integrator = smclab_core::Integrator::Rk4;
    t.preset = "chattering".into();
    cases.push(t);
    for s in &cases {
        for base in smclab_core::presets::all().iter().map(|p| p.scenario()) {
            assert_eq!(
                document::diff(s, &base),
                s.diff(&base),
                "{} on {}",
                s.preset,
                base.preset
            );
        }
    }
}

/// The stored document, written piece by piece, is the exported one without the indentation.
#[test]
fn the_stored_document_is_the_exported_one_compacted() {
    let mut chat = smclab_core::presets::get("chattering")
        .expect("preset")
        .scenario();
    chat.smc.sigma = [33.0; 3];
    for saved in [
        Saved::default(),
        Saved {
            last: Some(gains(0.75)),
            view: String::new(),
            presets: vec![
                preset("a \"quoted\" \\ name\u{e9}", chat),
                preset("b", gains(0.7)),
            ],
        },
    ] {
        let stored: serde_json::Value = serde_json::from_str(&to_stored(&saved)).expect("json");
        let exported: serde_json::Value = serde_json::from_str(&to_document(&saved)).expect("json");
        assert_eq!(stored, exported);
        let (back, notes) = parse_document(&to_stored(&saved)).expect("readable");
        assert_eq!((back, notes), (saved, vec![]));
    }
}

/// A save reuses the texts of the presets whose scenarios did not change since the last write:
/// what it writes is what a fresh write of the same saved work would be, after every kind of
/// change (add, rename, delete, the last scenario, a preset replaced in place).
#[test]
fn a_save_reusing_the_presets_texts_writes_what_a_fresh_write_would() {
    let (mut store, _) = open(&Memory::default());
    let fresh = |s: &Store| to_stored(s.saved());
    store
        .add_presets(vec![preset("a", gains(0.7)), preset("b", gains(0.8))])
        .expect("add");
    assert_eq!(peek(&store, KEY), Some(fresh(&store)));
    store
        .add_presets(vec![preset("c", gains(0.9))])
        .expect("add");
    store.rename(0, "z").expect("rename");
    assert_eq!(peek(&store, KEY), Some(fresh(&store)));
    store.delete(0).expect("delete");
    assert_eq!(
        peek(&store, KEY),
        Some(fresh(&store)),
        "the texts after it shift"
    );
    store
        .commit(store.with_last(&gains(0.65), ""))
        .expect("last");
    assert_eq!(peek(&store, KEY), Some(fresh(&store)));
    let mut next = store.saved().clone();
    next.presets[1].scenario = gains(0.55);
    store.commit(next).expect("replaced in place");
    assert_eq!(peek(&store, KEY), Some(fresh(&store)));
    assert!(peek(&store, KEY).expect("doc").contains("0.55"));
}
