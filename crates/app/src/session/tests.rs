//! Tests of the session without UI.
use super::*;
use crate::storage::{self, Memory, Saved};

fn mem_with(key: &str, text: &str) -> Box<dyn Backend> {
    let mut m = Memory::default();
    m.set(key, text).expect("set");
    Box::new(m)
}

#[test]
fn a_link_wins_over_the_saved_scenario() {
    let mut saved = Scenario::paper();
    saved.smc.c = [4.0; 3];
    let doc = storage::to_document(&Saved {
        last: Some(saved.clone()),
        view: String::new(),
        presets: vec![],
    });
    let (w, scn) = Session::startup(
        mem_with(storage::KEY, &doc),
        "v=1&preset=paper&ftsmc.alpha=0.7",
    );
    assert_eq!(scn.ftsmc.alpha, [0.7; 3]);
    assert_eq!(scn.smc.c, [2.0; 3]);
    assert!(w.banner.is_empty());
    let (_, scn) = Session::startup(mem_with(storage::KEY, &doc), "");
    assert_eq!(scn, saved, "no link: the saved scenario");
    let (_, scn) = Session::startup(Box::new(Memory::default()), "");
    assert_eq!(scn, Scenario::paper());
}

#[test]
fn hostile_links_fill_the_banner_and_apply_the_rest() {
    let junk = "x".repeat(100_000);
    for frag in [
        "v=1&preset=paper&bogus=1&smc.c=3",
        "v=1&ftsmc.alpha=banana&smc.c=3",
        "v=1&q0=1e400&smc.c=3",
        "v=1&ftsmc.sigma1=-5&smc.c=3",
        "v=1&smc.c=3&ftsmc.mu1=%zz",
        "v=1&smc.c=3&ftsmc.al",
        junk.as_str(),
    ] {
        let (w, scn) = Session::startup(Box::new(Memory::default()), frag);
        assert_eq!(w.banner.len(), 1, "{}", &frag[..frag.len().min(60)]);
        assert_eq!(w.banner.notices()[0].source, Source::Link);
        assert!(scn.validate().is_ok());
        if frag.len() < 1000 {
            assert_eq!(scn.smc.c, [3.0; 3], "{frag}: the rest applies");
        }
    }
}

#[test]
fn unreadable_saved_data_is_reported_in_the_banner() {
    let (w, scn) = Session::startup(mem_with(storage::KEY, "{broken"), "");
    assert_eq!(scn, Scenario::paper());
    assert_eq!(w.banner.len(), 1);
    assert!(
        w.banner.notices()[0].items[0]
            .message
            .contains("smclab.backup.1"),
        "{:?}",
        w.banner
    );
}

#[test]
fn importing_a_scenario_or_a_presets_file() {
    let mut w = Session::default();
    // A scenario file (the JSON export) with one bad key.
    let mut s = Scenario::paper();
    s.ftsmc.sigma1 = [33.0; 3];
    let mut v: serde_json::Value = serde_json::from_str(&s.to_json_pretty()).expect("json");
    v["ftsmc"]["alpha"] = serde_json::json!("banana");
    let edit = w
        .import_text("s.json", &v.to_string(), 0.0)
        .expect("a scenario");
    assert_eq!(edit.ftsmc.sigma1, [33.0; 3]);
    assert_eq!(edit.ftsmc.alpha, [0.6; 3]);
    assert_eq!(w.banner.len(), 1);
    assert_eq!(w.banner.notices()[0].source, Source::Import);
    // The exported JSON of a scenario imports back to the same scenario.
    let mut w = Session::default();
    let e2 = w.import_text("t.json", &s.to_json_pretty(), 0.0);
    assert_eq!(e2, Some(s.clone()));
    assert!(w.banner.is_empty());
    // A presets file: added, names made unique, scenario untouched.
    w.store
        .add_presets(vec![UserPreset {
            name: "mine".into(),
            scenario: Scenario::paper(),
        }])
        .expect("saved");
    let doc = storage::to_document(&Saved {
        last: None,
        view: String::new(),
        presets: vec![UserPreset {
            name: "mine".into(),
            scenario: s.clone(),
        }],
    });
    assert_eq!(w.import_text("p.json", &doc, 0.0), None);
    assert_eq!(
        w.store
            .saved()
            .presets
            .iter()
            .map(|p| p.name.as_str())
            .collect::<Vec<_>>(),
        ["mine", "mine (2)"]
    );
    assert_eq!(w.store.saved().presets[1].scenario, s);
    // Garbage: nothing applied, the banner says why.
    assert_eq!(w.import_text("g.json", "\u{0}\u{1}garbage", 0.0), None);
    assert!(w
        .banner
        .iter()
        .any(|n| n.items.iter().any(|e| e.message.contains("not valid JSON"))));
    // The status line names the failed import, not the previous one.
    let status = w
        .status
        .as_ref()
        .map(|s| s.text.clone())
        .unwrap_or_default();
    assert!(
        status.contains("import of g.json failed"),
        "status: {status}"
    );
}
