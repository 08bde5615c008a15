//! An import spread over frames (issue 12: "no frame spends more than ~100 ms of UI work on any
//! input"): the file is parsed, then applied or read, at most `UNITS_PER_FRAME` units a
//! frame with its progress shown; the result is the one-shot import's, and it takes effect in
//! the last frame only, all or nothing. Frame times are made up: no clock decides anything.

mod common;
use common::{drop_file, settle, Shared};
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use serde_json::json;
use smclab_app::action::{Action, Why};
use smclab_app::session::{Session, MAX_QUEUED, PARSE_BYTES, PRESET_UNITS, UNITS_PER_FRAME};
use smclab_app::TunerApp;
use smclab_core::Scenario;

/// `{"k0": 1, …, "k<n-1>": 1, "smc": {"c": 3}, "ftsmc": {"alpha": "banana"}}`, the keys
/// padded to `width` characters.
fn unknown_keys(n: usize, width: usize) -> String {
    let mut m = serde_json::Map::new();
    for i in 0..n {
        m.insert(format!("k{i:0>width$}"), json!(1));
    }
    m.insert("smc".into(), json!({"c": 3}));
    m.insert("ftsmc".into(), json!({"alpha": "banana"}));
    serde_json::Value::Object(m).to_string()
}

/// A presets document; every 10th preset also has an unknown key.
fn presets_file(names: &[String]) -> String {
    let presets: Vec<_> = names
        .iter()
        .enumerate()
        .map(|(i, n)| {
            let scenario = if i % 10 == 0 {
                json!({"smc": {"c": 2.5}, "bogus": i})
            } else {
                json!({"preset": "chattering", "smc": {"sigma": i % 50 + 1}})
            };
            json!({"name": n, "scenario": scenario})
        })
        .collect();
    json!({"schema": 1, "presets": presets}).to_string()
}

fn banner_items(s: &Session) -> Vec<String> {
    s.banner
        .iter()
        .flat_map(|n| n.items.iter().map(|e| e.to_string()))
        .collect()
}

/// Frames until the import is done (at most `max`); the load it ended in, if any, and the
/// progress seen after each frame.
fn run_frames(
    s: &mut Session,
    max: usize,
    mut each: impl FnMut(&Session),
) -> (Option<Action>, usize) {
    for frame in 1..=max {
        let out = s.import_frame(frame as f64 * 100.0);
        if out.is_some() || (s.import_progress().is_none()) {
            return (out, frame);
        }
        each(s);
    }
    panic!("the import did not end in {max} frames");
}

#[test]
fn a_scenario_file_is_applied_over_frames_with_progress_and_equals_the_one_shot_import() {
    let n = 3 * UNITS_PER_FRAME + 500;
    // Long keys, so that the parse takes several frames.
    let text = unknown_keys(n, 40);
    let bytes = UNITS_PER_FRAME * PARSE_BYTES;
    assert!(text.len() > 3 * bytes, "{}", text.len());
    let mut s = Session::default();
    s.queue_import("big.json".into(), text.clone(), 0.0);
    assert!(s.import_progress().is_none(), "taken up at the next frame");
    let mut seen = Vec::new();
    let (load, frames) = run_frames(&mut s, 100, |s| {
        let p = s.import_progress().expect("running");
        let status = s
            .status
            .as_ref()
            .map(|t| t.text.clone())
            .unwrap_or_default();
        assert!(s.banner.is_empty(), "nothing shown before the end");
        seen.push((p.what, p.done, p.total, status));
    });
    // Each frame works for UNITS_PER_FRAME units: the text parsed (PARSE_BYTES a unit, a token
    // read whole), the keys applied (n unknown ones, smc.c and the bad alpha), the banner
    // lines folded (n + 1); a stage that ends leaves the rest of its frame to the next one.
    let keys = n + 2;
    let lines = n + 1;
    let work = text.len().div_ceil(PARSE_BYTES) + keys + lines;
    let least = work.div_ceil(UNITS_PER_FRAME);
    assert!(
        (least..=least + 2).contains(&frames),
        "{frames} frames for {work} units"
    );
    let token = 64;
    assert_eq!((seen[0].0, seen[0].2), ("bytes read", text.len()));
    assert!((bytes..bytes + token).contains(&seen[0].1), "{:?}", seen[0]);
    assert_eq!(
        seen[0].3,
        format!(
            "Importing big.json… {} of {} bytes read",
            group(seen[0].1),
            group(text.len())
        )
    );
    let k = seen
        .iter()
        .position(|p| p.0 == "keys")
        .expect("keys applied");
    assert_eq!(seen[k + 1].0, "keys");
    assert_eq!(seen[k + 1].1 - seen[k].1, UNITS_PER_FRAME, "one slice");
    assert_eq!(
        seen[k + 1].3,
        format!(
            "Importing big.json… {} of {} keys",
            group(seen[k + 1].1),
            group(keys)
        )
    );
    assert!(seen
        .iter()
        .any(|p| p.0 == "rejected entries" && p.1 > 0 && p.1 < lines));
    for w in seen.windows(2) {
        let (step, most) = match (w[0].0 == w[1].0, w[1].0) {
            (true, "bytes read") => (w[1].1 - w[0].1, bytes + token),
            (true, _) => (w[1].1 - w[0].1, UNITS_PER_FRAME),
            (false, _) => (w[1].1, UNITS_PER_FRAME),
        };
        assert!(step <= most, "{w:?}");
    }
    // The result: what the one-shot import and the core's reader give.
    let Some(Action::Load { scenario, why }) = load else {
        panic!("a load, got {load:?}")
    };
    assert_eq!(why, Why::File);
    let (expected, errs) = Scenario::from_json_lenient(&text);
    assert_eq!(scenario, expected);
    assert_eq!(scenario.smc.c, [3.0; 3]);
    let expected_lines: Vec<String> = errs.iter().map(|e| e.to_string()).collect();
    assert_eq!(banner_items(&s), expected_lines);
    let mut once = Session::default();
    assert_eq!(
        once.import_text("big.json", &text, 0.0),
        Some(scenario),
        "the one-shot import"
    );
    assert_eq!(
        once.banner, s.banner,
        "the same banner, lines folded the same"
    );
    assert_eq!(
        s.status.as_ref().map(|t| t.text.as_str()),
        Some("loaded big.json")
    );
}

fn group(n: usize) -> String {
    let d = n.to_string();
    d.chars()
        .enumerate()
        .flat_map(|(i, c)| {
            let sep = (i > 0 && (d.len() - i).is_multiple_of(3)).then_some(' ');
            sep.into_iter().chain(std::iter::once(c))
        })
        .collect()
}

#[test]
fn presets_are_read_over_frames_and_committed_once_at_the_end() {
    let store = Shared::default();
    let (mut s, _) = Session::startup(Box::new(store.clone()), "");
    s.import_text("mine.json", &presets_file(&["dup".into()]), 0.0);
    let before = store.stored();
    let writes = store.writes();
    let count = 5 * UNITS_PER_FRAME / PRESET_UNITS;
    let names: Vec<String> = (0..count)
        .map(|i| {
            if i % 2 == 0 {
                "dup".into()
            } else {
                format!("p{i}")
            }
        })
        .collect();
    let text = presets_file(&names);
    s.queue_import("many.json".into(), text.clone(), 0.0);
    let per_frame = UNITS_PER_FRAME / PRESET_UNITS;
    let mut dones = Vec::new();
    let (load, frames) = run_frames(&mut s, 100, |s| {
        let p = s.import_progress().expect("running");
        if p.what == "presets" {
            dones.push(p.done);
        }
        assert_eq!(s.presets().len(), 1, "nothing added before the end");
        assert_eq!(store.stored(), before, "nothing written before the end");
    });
    assert!(load.is_none(), "a presets file loads no scenario");
    // After the parse, a frame reads UNITS_PER_FRAME / PRESET_UNITS presets (the first frame
    // of the stage what its parse left).
    assert!(dones.len() >= 4, "{dones:?}");
    assert!(dones[0] <= per_frame, "{dones:?}");
    assert!(
        dones.windows(2).all(|w| w[1] - w[0] == per_frame),
        "{dones:?}"
    );
    assert!(frames > count / per_frame, "{frames} frames");
    assert_eq!(store.writes(), writes + 1, "one write, at the end");
    assert_eq!(s.presets().len(), count + 1);
    // Identical to the one-shot import into the same saved work.
    let store2 = Shared::default();
    let (mut once, _) = Session::startup(Box::new(store2.clone()), "");
    once.import_text("mine.json", &presets_file(&["dup".into()]), 0.0);
    once.import_text("many.json", &text, 0.0);
    assert_eq!(once.presets(), s.presets());
    assert_eq!(once.banner, s.banner);
    assert_eq!(store2.stored(), store.stored());
    assert_eq!(s.presets()[1].name, "dup (2)");
    assert_eq!(
        s.status.as_ref().map(|t| t.text.as_str()),
        Some(format!("imported {count} preset(s) from many.json").as_str())
    );
    // Every 10th preset's unknown key is named, with the preset.
    assert_eq!(banner_items(&s).len(), count / 10);
    assert!(
        banner_items(&s)[0].starts_with("preset 'dup': bogus: unknown key"),
        "{:?}",
        banner_items(&s)[0]
    );
}

#[test]
fn a_refused_import_changes_nothing_after_its_frames() {
    // Presets that would take more than the 2 MB document limit once stored: read over
    // frames, then refused whole at the end.
    let store = Shared::default();
    let (mut s, _) = Session::startup(Box::new(store.clone()), "");
    s.import_text("one.json", &presets_file(&["mine".into()]), 0.0);
    let before = store.stored();
    let presets_before = s.presets().to_vec();
    let names: Vec<String> = (0..17_000).map(|i| format!("{i:0>80}")).collect();
    let presets: Vec<_> = names
        .iter()
        .map(|n| json!({"name": n, "scenario": {"smc": {"c": 2.5}}}))
        .collect();
    let text = json!({"schema": 1, "presets": presets}).to_string();
    assert!(text.len() < smclab_app::platform::MAX_IMPORT_BYTES);
    s.queue_import("big.json".into(), text, 0.0);
    let (_, frames) = run_frames(&mut s, 1000, |s| assert_eq!(s.presets(), presets_before));
    assert!(frames > 10, "{frames} frames");
    assert_eq!(s.presets(), presets_before, "nothing imported");
    assert_eq!(store.stored(), before, "the stored document unchanged");
    let items = banner_items(&s);
    assert!(
        items.len() == 1
            && items[0].contains("17000 preset(s) not imported")
            && items[0].contains("limit"),
        "{items:?}"
    );
    let status = s
        .status
        .as_ref()
        .map(|t| t.text.clone())
        .unwrap_or_default();
    assert!(status.starts_with("import of big.json failed"), "{status}");
    // A file with a key given twice is refused before any frame of work, naming the key.
    let dup = r#"{"schema":1,"presets":[{"name":"a","scenario":{"smc":{"c":2}},"name":"b"}]}"#;
    s.queue_import("dup.json".into(), dup.into(), 0.0);
    assert_eq!(s.import_frame(0.0), None);
    assert!(s.import_progress().is_none(), "refused at once");
    assert_eq!(s.presets(), presets_before);
    let items = banner_items(&s);
    assert!(
        items[0].starts_with("dup.json: the key 'presets.name' is given more than once"),
        "{items:?}"
    );
    assert_eq!(store.stored(), before);
}

#[test]
fn a_file_arriving_during_an_import_waits_its_turn_and_too_many_are_refused() {
    let mut s = Session::default();
    let names: Vec<String> = (0..3 * UNITS_PER_FRAME / PRESET_UNITS)
        .map(|i| format!("p{i}"))
        .collect();
    s.queue_import("presets.json".into(), presets_file(&names), 0.0);
    s.import_frame(0.0);
    assert_eq!(
        s.import_progress().map(|p| p.name),
        Some("presets.json".into())
    );
    let mut scn = Scenario::paper();
    scn.smc.c = [4.0; 3];
    s.queue_import("scenario.json".into(), scn.to_json_pretty(), 0.0);
    let p = s.import_progress().expect("running");
    assert_eq!((p.name.as_str(), p.queued), ("presets.json", 1));
    s.import_frame(100.0);
    let status = s
        .status
        .as_ref()
        .map(|t| t.text.clone())
        .unwrap_or_default();
    assert!(status.ends_with("(1 more file(s) waiting)"), "{status}");
    // The queue is bounded: the files past MAX_QUEUED are refused with a message.
    for i in 1..MAX_QUEUED {
        s.queue_import(format!("wait{i}.json"), "{}".into(), 0.0);
    }
    s.queue_import("one-too-many.json".into(), "{}".into(), 0.0);
    let items = banner_items(&s);
    assert!(
        items.iter().any(|l| l.starts_with("one-too-many.json:")
            && l.contains("already waiting behind presets.json")),
        "{items:?}"
    );
    // The first ends, then the scenario file is taken up and loads, in order.
    let mut loads = Vec::new();
    for f in 0..200 {
        if let Some(Action::Load { scenario, .. }) = s.import_frame(200.0 + f as f64) {
            loads.push(scenario);
        }
    }
    assert_eq!(
        s.presets().len(),
        names.len(),
        "the presets file was imported first"
    );
    assert_eq!(
        loads.len(),
        MAX_QUEUED,
        "the scenario file, then the empty ones"
    );
    assert_eq!(loads[0].smc.c, [4.0; 3]);
}

fn harness() -> Harness<'static, TunerApp> {
    let mut scn = Scenario::paper();
    scn.t_end = 1.0;
    let app = TunerApp::with_scenario(scn, "test".into());
    Harness::builder()
        .with_size(egui::vec2(1280.0, 720.0))
        .with_step_dt(0.1)
        .build_ui_state(|ui, app: &mut TunerApp| app.frame_ui(ui), app)
}

#[test]
fn choosing_a_preset_during_a_scenario_import_cancels_it_but_not_a_presets_import() {
    let mut h = harness();
    settle(&mut h);
    drop_file(&mut h, "big.json", unknown_keys(8 * UNITS_PER_FRAME, 1));
    for _ in 0..4 {
        h.step();
    }
    let p = h.state().session.import_progress().expect("under way");
    assert!(p.what == "keys" && p.done > 0, "{p:?}");
    // The user picks a preset meanwhile: it wins, the file is cancelled with a message.
    h.get_by_label("Presets").click();
    h.step();
    h.step();
    h.get_by_label_contains("Chattering").click();
    for _ in 0..20 {
        h.step();
    }
    let app = h.state();
    assert!(app.session.import_progress().is_none());
    assert_eq!(app.edit.preset, "chattering");
    assert_eq!(
        app.edit.smc.c,
        Scenario::paper().smc.c,
        "nothing of the file applied"
    );
    let items = banner_items(&app.session);
    assert_eq!(items.len(), 1, "{:?}", &items[..items.len().min(3)]);
    assert!(
        items[0].starts_with("big.json: cancelled: the scenario was changed"),
        "{items:?}"
    );
    // A presets import is not affected by a change of the scenario (the app's `load` calls
    // `scenario_replaced`, as the preset click above showed).
    let names: Vec<String> = (0..8 * UNITS_PER_FRAME / PRESET_UNITS)
        .map(|i| format!("p{i}"))
        .collect();
    drop_file(&mut h, "presets.json", presets_file(&names));
    for _ in 0..4 {
        h.step();
    }
    assert!(h.state().session.import_progress().is_some());
    h.state_mut().session.scenario_replaced(Why::Preset);
    assert!(h.state().session.import_progress().is_some(), "goes on");
    for _ in 0..20 {
        h.step();
    }
    assert!(h.state().session.import_progress().is_none());
    assert_eq!(h.state().session.presets().len(), names.len());
    assert!(
        h.query_by_label_contains(&format!(
            "imported {} preset(s) from presets.json",
            names.len()
        ))
        .is_some(),
        "the status line in the strip"
    );
}

#[test]
fn a_change_while_the_text_is_parsed_cancels_a_scenario_file_once_its_parse_ends() {
    let bytes = UNITS_PER_FRAME * PARSE_BYTES;
    let mut s = Session::default();
    let text = unknown_keys(4 * UNITS_PER_FRAME, 40);
    assert!(text.len() > 3 * bytes);
    s.queue_import("big.json".into(), text, 0.0);
    assert_eq!(s.import_frame(100.0), None);
    assert_eq!(s.import_progress().expect("under way").what, "bytes read");
    // The scenario changes while the parse is under way: what the file is, is not known yet.
    s.scenario_replaced(Why::Preset);
    assert!(s.import_progress().is_some(), "the parse goes on");
    let (load, _) = run_frames(&mut s, 100, |_| {});
    assert_eq!(load, None, "nothing of the file applied");
    let items = banner_items(&s);
    assert_eq!(items.len(), 1, "{:?}", &items[..items.len().min(3)]);
    assert!(
        items[0].starts_with("big.json: cancelled: the scenario was changed"),
        "{items:?}"
    );
    // A presets file parsed meanwhile is not affected.
    let names: Vec<String> = (0..bytes / 20).map(|i| format!("p{i}")).collect();
    let text = presets_file(&names);
    assert!(text.len() > 3 * bytes);
    s.queue_import("presets.json".into(), text, 0.0);
    s.import_frame(100.0);
    assert_eq!(s.import_progress().expect("under way").what, "bytes read");
    s.scenario_replaced(Why::Preset);
    let (load, _) = run_frames(&mut s, 1000, |_| {});
    assert_eq!(load, None);
    assert_eq!(s.presets().len(), names.len());
}
