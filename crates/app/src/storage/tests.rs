use super::*;

fn gains(alpha: f64) -> Scenario {
    let mut s = Scenario::paper();
    s.ftsmc.alpha = [alpha; 3];
    s
}

/// A store over a copy of `m` (the store owns its backend; `peek` reads what it wrote).
fn open(m: &Memory) -> (Store, Vec<ParamError>) {
    Store::open(Box::new(m.clone()))
}

/// What the store's backend holds now.
fn peek(s: &Store, key: &str) -> Option<String> {
    s.backend.get(key).expect("readable")
}

fn preset(name: &str, scenario: Scenario) -> UserPreset {
    UserPreset {
        name: name.into(),
        scenario,
    }
}

#[test]
fn a_saved_document_round_trips_bit_for_bit() {
    let mut chat = smclab_core::presets::get("chattering")
        .expect("preset")
        .scenario();
    chat.smc.sigma = [33.0; 3];
    // Values that only survive a round trip when written exactly.
    let mut odd = gains(0.1 + 0.2);
    odd.q0 = [1e-300, -std::f64::consts::PI / 7.0, 0.1 + 0.7];
    odd.ftsmc.sigma1 = [12.345678901234567, 100.0 / 3.0, 7.0];
    let saved = Saved {
        last: Some(gains(0.75)),
        view: String::new(),
        presets: vec![preset("mine", chat), preset("b", odd)],
    };
    let (mut s, _) = open(&Memory::default());
    s.commit(saved.clone()).expect("save");
    let text = peek(&s, KEY).expect("stored");
    assert!(text.contains("\"schema\":1"), "{text}");
    let (back, notes) = Store::open(Box::new(Memory {
        map: [(KEY.to_string(), text)].into(),
        quota: None,
    }));
    assert_eq!(notes, vec![]);
    assert_eq!(back.saved(), &saved);
    let bits = |s: &Scenario| s.q0.map(f64::to_bits);
    assert_eq!(
        bits(&back.saved().presets[1].scenario),
        bits(&saved.presets[1].scenario)
    );
}

#[test]
fn a_preset_is_stored_as_its_difference_from_its_base() {
    let mut s = Scenario::paper();
    s.smc.c = [2.5; 3];
    let doc = to_stored(&Saved {
        last: None,
        view: String::new(),
        presets: vec![preset("p0", s)],
    });
    // One changed key: the document stays small (it was ~1.5 kB per preset with every key).
    assert!(doc.len() < 150, "{} bytes: {doc}", doc.len());
    assert!(doc.contains("\"smc.c\":\"2.5\""), "{doc}");
    // 2 800 such presets fit easily under the write limit.
    let many = Saved {
        last: Some(Scenario::paper()),
        view: String::new(),
        presets: (0..2800)
            .map(|i| {
                let mut s = Scenario::paper();
                s.smc.c = [2.0 + i as f64 / 1000.0; 3];
                preset(&format!("p{i}"), s)
            })
            .collect(),
    };
    let n = to_stored(&many).len();
    assert!(n < MAX_SAVE_BYTES / 8, "{n} bytes");
}

#[test]
fn a_full_document_of_an_earlier_version_still_reads() {
    // Earlier versions wrote every key of every scenario.
    let full = serde_json::json!({
        "schema": 1,
        "last": serde_json::to_value(gains(0.7)).expect("json"),
        "presets": [{"name": "old", "scenario": serde_json::to_value(gains(0.65)).expect("json")}],
    });
    let (saved, notes) = parse_document(&full.to_string()).expect("readable");
    assert_eq!(notes, vec![]);
    assert_eq!(saved.last, Some(gains(0.7)));
    assert_eq!(saved.presets, vec![preset("old", gains(0.65))]);
}

#[test]
fn format_0_is_migrated_and_its_original_kept() {
    let mut m = Memory::default();
    let v0 = r#"{"last_link": "v=1&preset=paper&ftsmc.alpha=0.75&q0=0.2,-0.3,0.1",
                 "presets": {"zeta": "v=1&preset=chattering&smc.sigma=30", "alpha": "v=1&preset=paper&ftsmc.alpha=banana&smc.c=3"}}"#;
    m.set(KEY_V0, v0).expect("set");
    let (store, notes) = open(&m);
    let saved = store.saved().clone();
    let last = saved.last.clone().expect("last scenario migrated");
    assert_eq!(last.ftsmc.alpha, [0.75; 3]);
    assert_eq!(last.q0, [0.2, -0.3, 0.1]);
    let names: Vec<&str> = saved.presets.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["alpha", "zeta"], "sorted by name");
    assert_eq!(saved.presets[0].scenario.smc.c, [3.0; 3]);
    assert_eq!(
        saved.presets[0].scenario.ftsmc.alpha, [0.6; 3],
        "the bad value skipped"
    );
    assert_eq!(saved.presets[1].scenario.preset, "chattering");
    assert_eq!(saved.presets[1].scenario.smc.sigma, [30.0; 3]);
    let text: Vec<String> = notes.iter().map(|n| n.to_string()).collect();
    assert!(
        text.iter().any(|n| n.contains("migrated from format 0")),
        "{text:?}"
    );
    assert!(
        text.iter()
            .any(|n| n.contains("preset 'alpha': ftsmc.alpha")),
        "{text:?}"
    );
    assert!(
        text.iter().any(|n| n.contains("smclab.backup.1")),
        "{text:?}"
    );
    // The new document is written, the old key moved to the backup.
    assert_eq!(peek(&store, KEY_V0), None);
    assert_eq!(peek(&store, "smclab.backup.1").as_deref(), Some(v0));
    let (again, notes2) = Store::open(Box::new(Memory {
        map: store_map(&store),
        quota: None,
    }));
    assert_eq!(again.saved(), &saved);
    assert_eq!(
        notes2
            .iter()
            .filter(|n| n.message.contains("migrated"))
            .count(),
        0,
        "migrated once"
    );
}

/// Every key the store's backend holds (the tests' backends are `Memory`).
fn store_map(s: &Store) -> std::collections::BTreeMap<String, String> {
    [KEY, KEY_V0, "smclab.backup.1", "smclab.backup.2"]
        .into_iter()
        .filter_map(|k| peek(s, k).map(|v| (k.to_string(), v)))
        .collect()
}

#[test]
fn unreadable_data_is_backed_up_and_reported_never_dropped() {
    for bad in [
        "{not json",
        "[1,2]",
        r#"{"schema": 7, "presets": []}"#,
        r#"{"schema": "x"}"#,
        r#"{"schema": 1, "presets": 5}"#,
        r#"{"hello": 1}"#,
    ] {
        let mut m = Memory::default();
        m.set(KEY, bad).expect("set");
        m.set("smclab.backup.1", "an older backup").expect("set");
        let (store, notes) = open(&m);
        assert_eq!(store.saved(), &Saved::default(), "{bad}");
        assert!(store.held().is_none(), "backed up: nothing held");
        assert_eq!(notes.len(), 1, "{bad}: {notes:?}");
        let msg = &notes[0].message;
        assert!(msg.contains("smclab.backup.2"), "{bad}: {msg}");
        assert!(msg.contains("it was kept under"), "a sentence: {msg}");
        assert_eq!(peek(&store, "smclab.backup.2").as_deref(), Some(bad));
        assert_eq!(
            peek(&store, "smclab.backup.1").as_deref(),
            Some("an older backup"),
            "earlier backups kept"
        );
    }
    let mut m = Memory::default();
    m.set(KEY, r#"{"schema": 9}"#).expect("set");
    let (_, notes) = open(&m);
    assert!(notes[0].message.contains("newer"), "{}", notes[0]);
}

#[test]
fn unreadable_data_that_cannot_be_backed_up_is_held_and_never_overwritten() {
    // 4.5 MB that is not a document, in a store with room for little more (the browser's
    // quota): the backup fails.
    let junk = "x".repeat(4_500_000);
    let mut m = Memory::with_quota(5_000_000);
    m.set(KEY, &junk).expect("set");
    let (mut store, notes) = open(&m);
    let held = store.held().cloned().expect("held");
    assert_eq!(held.text.as_deref(), Some(junk.as_str()), "kept in memory");
    assert!(
        notes[0].message.contains("download"),
        "the banner says what to do: {}",
        notes[0]
    );
    // Any write is refused while it is held: the original stays.
    let next = store.with_last(&gains(0.7), "");
    assert_eq!(store.commit(next.clone()), Err(SaveError::Held));
    assert_eq!(
        store.add_presets(vec![preset("a", gains(0.8))]),
        Err(SaveError::Held)
    );
    assert_eq!(peek(&store, KEY).map(|t| t.len()), Some(junk.len()));
    assert_eq!(store.saved(), &Saved::default());
    // Downloaded: writing resumes.
    store.release();
    store.commit(next.clone()).expect("written after release");
    assert_eq!(store.saved(), &next);
    assert!(peek(&store, KEY).expect("doc").contains("\"schema\":1"));
}

#[test]
fn a_document_that_does_not_fit_is_refused_and_the_old_one_kept() {
    let (mut store, _) = open(&Memory::default());
    store
        .add_presets(vec![preset("keep me", gains(0.7))])
        .expect("small");
    let before_doc = peek(&store, KEY);
    let before = store.saved().clone();
    // Names are clipped to 80 characters, so the size comes from many presets of distinct
    // long names and many changed keys.
    let big: Vec<UserPreset> = (0..20_000)
        .map(|i| {
            let mut s = gains(0.5 + (i % 400) as f64 / 1000.0);
            s.q0 = [i as f64 / 7.0, 1.0 / (i as f64 + 3.0), 0.1];
            s.smc.c = [1.0 + i as f64 / 9999.0, 2.5, 3.25];
            preset(&format!("{i:0>70}"), s)
        })
        .collect();
    let err = store.add_presets(big).expect_err("too large");
    assert!(matches!(err, SaveError::TooLarge { .. }), "{err:?}");
    assert!(err.to_string().contains("nothing was changed"), "{err}");
    assert_eq!(store.saved(), &before, "memory unchanged");
    assert_eq!(peek(&store, KEY), before_doc, "store unchanged");
}

#[test]
fn a_store_that_refuses_the_write_keeps_the_old_document() {
    let mut m = Memory::with_quota(2_000);
    m.set(KEY, &to_stored(&Saved::default())).expect("set");
    let (mut store, _) = open(&m);
    store
        .add_presets(vec![preset("one", gains(0.7))])
        .expect("fits");
    let before = peek(&store, KEY);
    let many: Vec<UserPreset> = (0..100)
        .map(|i| preset(&format!("p{i}"), gains(0.61)))
        .collect();
    let err = store.add_presets(many).expect_err("over the quota");
    assert!(matches!(err, SaveError::Store(_)), "{err:?}");
    assert_eq!(peek(&store, KEY), before);
    assert_eq!(store.saved().presets.len(), 1);
}

#[test]
fn an_old_large_document_is_read_and_rewritten_small() {
    // What an earlier version could write: 2 800 presets with every key (~4 M characters).
    let full: Vec<serde_json::Value> = (0..2800)
        .map(|i| {
            let mut s = Scenario::paper();
            s.smc.c = [2.0 + i as f64; 3];
            serde_json::json!({"name": format!("p{i}"), "scenario": serde_json::to_value(s).expect("json")})
        })
        .collect();
    let text = serde_json::to_string_pretty(&serde_json::json!({"schema": 1, "presets": full}))
        .expect("json");
    assert!(text.len() > 2_000_000, "{}", text.len());
    let mut m = Memory::default();
    m.set(KEY, &text).expect("set");
    let (mut store, notes) = open(&m);
    assert_eq!(notes, vec![]);
    assert_eq!(store.saved().presets.len(), 2800);
    store.flush().expect("rewritten");
    let small = peek(&store, KEY).expect("doc");
    assert!(small.len() < text.len() / 10, "{} bytes", small.len());
    let (again, _) = Store::open(Box::new(Memory {
        map: [(KEY.to_string(), small)].into(),
        quota: None,
    }));
    assert_eq!(again.saved(), store.saved());
}

#[test]
fn bad_entries_inside_a_readable_document_are_skipped_by_name() {
    let doc = r#"{"schema": 1, "last": {"preset": "paper", "ftsmc": {"alpha": 0.7}, "bogus": 1},
                  "presets": [{"name": "ok", "scenario": {"smc": {"c": 4}}}, {"name": ""}, 3]}"#;
    let (saved, notes) = parse_document(doc).expect("readable");
    assert_eq!(saved.last.as_ref().map(|s| s.ftsmc.alpha), Some([0.7; 3]));
    assert_eq!(saved.presets.len(), 1);
    assert_eq!(saved.presets[0].scenario.smc.c, [4.0; 3]);
    let text: Vec<String> = notes.iter().map(|n| n.to_string()).collect();
    assert!(text.iter().any(|n| n.contains("bogus")), "{text:?}");
    assert_eq!(
        text.iter().filter(|n| n.contains("has no name")).count(),
        2,
        "{text:?}"
    );
}

#[test]
fn a_byte_order_mark_is_accepted() {
    let doc = "\u{feff}{\"schema\": 1, \"presets\": [{\"name\": \"b\", \"scenario\": {\"smc.c\": \"3\"}}]}";
    let (saved, _) = parse_document(doc).expect("readable");
    assert_eq!(saved.presets[0].scenario.smc.c, [3.0; 3]);
}

#[test]
fn imported_names_are_unique_against_the_saved_ones() {
    let (mut store, _) = open(&Memory::default());
    store
        .add_presets(vec![preset("dup", gains(0.7))])
        .expect("one");
    let names = store
        .add_presets((0..4000).map(|_| preset("dup", gains(0.7))).collect())
        .expect("4000");
    assert_eq!(names[0], "dup (2)");
    assert_eq!(names[3999], "dup (4001)");
    assert_eq!(store.saved().presets.len(), 4001);
}

/// Saved work with a key given twice cannot come from this app's writes (serde_json never
/// writes one): it is treated as any unreadable document — the key is named, the text is
/// backed up byte for byte before anything is written, or held (downloadable, never
/// overwritten) when the backup does not fit. It is not read with one of the two values
/// picked silently.
#[test]
fn saved_work_with_a_key_given_twice_is_refused_by_name_and_kept() {
    let doc =
        r#"{"schema":1,"last":null,"presets":[{"name":"a","scenario":{"smc.c":"3","smc.c":"4"}}]}"#;
    let err = parse_document(doc).expect_err("refused");
    assert!(
        err.contains("'presets.scenario.smc.c'") && err.contains("more than once"),
        "{err}"
    );
    let mut m = Memory::default();
    m.set(KEY, doc).expect("set");
    let (mut store, notes) = open(&m);
    assert!(store.held().is_none());
    assert_eq!(store.saved(), &Saved::default());
    assert!(
        notes[0].message.contains("presets.scenario.smc.c")
            && notes[0].message.contains("smclab.backup.1"),
        "{}",
        notes[0]
    );
    assert_eq!(peek(&store, "smclab.backup.1").as_deref(), Some(doc));
    // No room for the backup: held, and no write goes over it.
    let padded = format!("{doc}{}", " ".repeat(3_000_000));
    let mut m = Memory::with_quota(5_000_000);
    m.set(KEY, &padded).expect("set");
    let (mut held, notes) = open(&m);
    assert!(held.held().is_some(), "{notes:?}");
    assert!(
        notes[0].message.contains("presets.scenario.smc.c"),
        "{}",
        notes[0]
    );
    assert_eq!(
        held.commit(held.with_last(&gains(0.7), "")),
        Err(SaveError::Held)
    );
    assert_eq!(peek(&held, KEY).as_deref(), Some(padded.as_str()));
    store
        .flush()
        .expect("the first store writes afresh after its backup");
}

/// The writer's own tests: the fast diff, the compact text, reused preset texts.
mod writes;

/// `Store::append` and `Store::save_last` (storage/append.rs).
mod append;
