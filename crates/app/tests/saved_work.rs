//! Saved work through the app's session (`Session`): what a user imports survives a reload, and
//! nothing the app does overwrites data it could not read (issue 12, item 1).

mod common;
use common::Shared;
use smclab_app::session::Session;
use smclab_app::storage::{Backend, Memory, KEY};

fn presets_file(names: &[String]) -> String {
    serde_json::json!({
        "schema": 1,
        "presets": names.iter().map(|n| serde_json::json!({"name": n, "scenario": {"smc": {"c": 2.5}}})).collect::<Vec<_>>(),
    })
    .to_string()
}

#[test]
fn imported_presets_survive_a_reload_in_a_browser_sized_quota() {
    // Chromium's localStorage holds about 5 M characters per origin.
    let store = Shared::new(Memory::with_quota(5_000_000));
    let (mut w, _) = Session::startup(Box::new(store.clone()), "");
    let names: Vec<String> = (0..2800).map(|i| format!("p{i}")).collect();
    assert_eq!(w.import_text("many.json", &presets_file(&names), 0.0), None);
    assert_eq!(w.store.saved().presets.len(), 2800);
    let doc = store.stored().expect("written");
    assert!(doc.len() < 250_000, "{} bytes", doc.len());
    // Reload.
    let (w2, _) = Session::startup(Box::new(store.clone()), "");
    assert!(w2.banner.is_empty(), "{:?}", w2.banner);
    assert_eq!(w2.store.saved().presets.len(), 2800);
    assert_eq!(w2.store.saved().presets[2799].name, "p2799");
    assert_eq!(w2.store.saved().presets[2799].scenario.smc.c, [2.5; 3]);
}

#[test]
fn an_import_that_would_not_fit_is_refused_whole_and_the_old_presets_kept() {
    let store = Shared::new(Memory::default());
    let (mut w, _) = Session::startup(Box::new(store.clone()), "");
    assert_eq!(
        w.import_text("one.json", &presets_file(&["mine".into()]), 0.0),
        None
    );
    let before = store.stored();
    // 17 000 distinct 80-character names: a file under the 2 MB import limit whose presets
    // would take more than the 2 MB document limit once stored (each also names its preset).
    let names: Vec<String> = (0..17_000).map(|i| format!("{i:0>80}")).collect();
    let file = presets_file(&names);
    assert!(
        file.len() < smclab_app::platform::MAX_IMPORT_BYTES,
        "{}",
        file.len()
    );
    w.import_text("big.json", &file, 0.0);
    assert_eq!(w.store.saved().presets.len(), 1, "nothing imported");
    assert_eq!(store.stored(), before, "the stored document unchanged");
    assert!(
        w.banner
            .iter()
            .flat_map(|n| n.items.iter())
            .any(|e| e.message.contains("not imported") && e.message.contains("limit")),
        "{:?}",
        w.banner
    );
}

#[test]
fn data_that_cannot_be_read_nor_backed_up_is_never_overwritten() {
    let junk = "x".repeat(4_500_000);
    let mut m = Memory::with_quota(5_000_000);
    m.set(KEY, &junk).expect("set");
    let store = Shared::new(m);
    let (mut w, _) = Session::startup(Box::new(store.clone()), "");
    assert!(w.store.held().is_some());
    assert!(
        w.banner
            .iter()
            .flat_map(|n| n.items.iter())
            .any(|e| e.message.contains("download")),
        "{:?}",
        w.banner
    );
    // A preset import is refused, not written over the data (the debounced save of the running
    // scenario goes through the same `Store::commit`, tested in storage/tests.rs).
    w.import_text("one.json", &presets_file(&["mine".into()]), 0.0);
    assert!(w.store.saved().presets.is_empty(), "refused while held");
    let (w2, _) = Session::startup(Box::new(store.clone()), "");
    assert_eq!(store.stored().map(|t| t.len()), Some(junk.len()));
    assert!(w2.store.held().is_some(), "still held on the next load");
}
