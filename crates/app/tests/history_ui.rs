//! Native UI tests (egui_kittest) of undo/redo, the "modified" preset label and the pinned
//! reference: a slider is dragged with pointer events and undone with Ctrl+Z, as a user does.
//! Time is egui's frame time: each step is [`STEP_S`] long.

mod common;
use common::settle;
use egui::{Event, Key, Modifiers, PointerButton, Pos2};
use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use smclab_app::TunerApp;
use smclab_core::{ControllerId, Scenario};

const STEP_S: f32 = 0.05;

fn harness() -> Harness<'static, TunerApp> {
    let mut scn = Scenario::paper();
    scn.t_end = 0.5;
    let app = TunerApp::with_scenario(scn, "test".into());
    Harness::builder()
        .with_size(egui::vec2(1280.0, 720.0))
        .with_step_dt(STEP_S)
        .build_ui_state(|ui, app: &mut TunerApp| app.frame_ui(ui), app)
}

fn rect(h: &Harness<'static, TunerApp>, name: &str) -> [f32; 4] {
    *h.state()
        .hook()
        .widgets
        .get(name)
        .unwrap_or_else(|| panic!("widget {name} on screen"))
}

fn button(h: &mut Harness<'static, TunerApp>, pos: Pos2, pressed: bool) {
    h.event(Event::PointerButton {
        pos,
        button: PointerButton::Primary,
        pressed,
        modifiers: Modifiers::NONE,
    });
}

/// Drags the slider `name` from near its left end to `frac` of its width, over several frames.
fn drag_slider(h: &mut Harness<'static, TunerApp>, name: &str, frac: f32) {
    let r = rect(h, name);
    let y = r[1] + r[3] / 2.0;
    let start = Pos2::new(r[0] + 6.0, y);
    h.hover_at(start);
    h.step();
    button(h, start, true);
    h.step();
    for i in 1..=8 {
        let x = r[0] + 6.0 + (r[2] * frac - 6.0) * i as f32 / 8.0;
        h.hover_at(Pos2::new(x, y));
        h.step();
    }
    let end = Pos2::new(r[0] + r[2] * frac, y);
    button(h, end, false);
    h.step();
}

fn e(h: &Harness<'static, TunerApp>, c: ControllerId) -> [f64; 3] {
    h.state()
        .runs
        .slot(c)
        .summary
        .as_ref()
        .expect("a run")
        .mean_abs_error
}

#[test]
fn a_slider_drag_is_one_step_and_ctrl_z_restores_the_exact_scenario_and_runs() {
    let mut h = harness();
    settle(&mut h);
    let before = h.state().edit.clone();
    let frag0 = h.state().session.fragment().to_string();
    let e0 = e(&h, ControllerId::Ftsmc);
    assert!(!h.state().hook().can_undo);
    // The test's short horizon already leaves the preset.
    assert_eq!(h.state().hook().preset_changes, vec!["t_end: 30 → 0.5"]);

    drag_slider(&mut h, "slider:ftsmc.mu1", 0.5);
    settle(&mut h);
    for _ in 0..10 {
        h.step(); // past the debounce: the address bar took the edit
    }
    let dragged = h.state().edit.clone();
    assert_ne!(dragged.ftsmc.mu1, before.ftsmc.mu1, "the drag changed μ1");
    assert_eq!(h.state().runs.scenario, dragged);
    assert_eq!(
        h.state().history.lens(),
        (1, 0),
        "ten frames of drag: one step"
    );
    assert_eq!(
        h.state().hook().undo_what.as_deref(),
        Some("edit of ftsmc.mu1")
    );
    assert_ne!(h.state().session.fragment(), frag0);
    assert_ne!(e(&h, ControllerId::Ftsmc), e0);
    // The strip says the preset was left, and how.
    assert!(h.state().hook().preset_modified);
    let changes = &h.state().hook().preset_changes;
    assert_eq!(changes.len(), 2);
    assert!(changes[1].starts_with("ftsmc.mu1: 1.2 → "), "{changes:?}");
    assert!(h.query_by_label("Paper (Table 1) — modified").is_some());

    // Ctrl+Z (the slider keeps the focus after the drag: it must not swallow the key).
    let (pushes, _) = h.state().session.history_counts();
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.step();
    assert_eq!(h.state().edit, before, "the exact scenario before the drag");
    settle(&mut h);
    assert_eq!(h.state().runs.scenario, before);
    assert_eq!(e(&h, ControllerId::Ftsmc), e0, "the same E_j, bit for bit");
    assert_eq!(
        h.state().session.fragment(),
        frag0,
        "the address bar follows at once"
    );
    assert_eq!(
        h.state().session.history_counts().0,
        pushes,
        "undo replaces the entry, it pushes none"
    );
    assert_eq!(h.state().hook().preset_changes, vec!["t_end: 30 → 0.5"]);
    assert_eq!(h.state().history.lens(), (0, 1));

    // Ctrl+Shift+Z redoes it; the Undo button undoes it again.
    h.key_press_modifiers(Modifiers::COMMAND | Modifiers::SHIFT, Key::Z);
    h.step();
    assert_eq!(h.state().edit, dragged);
    h.get_by_label("Undo").click();
    h.step();
    h.step();
    assert_eq!(h.state().edit, before);
    h.key_press_modifiers(Modifiers::COMMAND, Key::Y);
    h.step();
    assert_eq!(h.state().edit, dragged, "Ctrl+Y redoes too");
}

#[test]
fn ctrl_z_in_a_text_field_does_not_undo_the_scenario() {
    let mut h = harness();
    settle(&mut h);
    drag_slider(&mut h, "slider:ftsmc.mu1", 0.4);
    settle(&mut h);
    let dragged = h.state().edit.clone();
    assert_eq!(h.state().history.lens(), (1, 0));
    let f = rect(&h, "text:ftsmc.alpha");
    let at = Pos2::new(f[0] + f[2] / 2.0, f[1] + f[3] / 2.0);
    h.hover_at(at);
    h.step();
    button(&mut h, at, true);
    button(&mut h, at, false);
    h.step();
    h.event(Event::Text("7".into()));
    h.step();
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.step();
    h.step();
    assert_eq!(
        h.state().edit,
        dragged,
        "the text field's undo, not the scenario's"
    );
    assert_eq!(h.state().history.lens(), (1, 0));
}

#[test]
fn a_pinned_reference_shows_the_change_in_table_2_and_goes_with_the_horizon() {
    let mut h = harness();
    settle(&mut h);
    let e0 = e(&h, ControllerId::Ftsmc);
    h.get_by_label("Pin reference").click();
    h.step();
    h.step();
    assert!(h.state().hook().reference_pinned);
    assert_eq!(h.state().hook().reference_runs, 3);
    drag_slider(&mut h, "slider:ftsmc.mu1", 0.5);
    settle(&mut h);
    let hook = h.state().hook().clone();
    let ft = &hook.controllers["ftsmc"];
    let e1 = e(&h, ControllerId::Ftsmc);
    assert_eq!(ft.ref_e, Some(e0));
    let d = ft.delta_e.expect("a change");
    for j in 0..3 {
        assert_eq!(d[j], e1[j] - e0[j]);
    }
    assert!(d.iter().any(|x| *x != 0.0));
    assert_eq!(
        hook.controllers["smc"].delta_e,
        Some([0.0; 3]),
        "SMC did not re-run"
    );
    // The joint columns fit the metrics area at 1280×720 (the joint-3 column was clipped).
    let area = rect(&h, "metrics");
    for j in 1..=3 {
        let c = rect(&h, &format!("metrics_joint:{j}"));
        assert!(
            c[0] >= area[0] && c[0] + c[2] <= area[0] + area[2] + 0.5,
            "joint {j} header {c:?} inside the metrics area {area:?}; {:?}",
            (1..=3)
                .map(|j| rect(&h, &format!("metrics_joint:{j}")))
                .collect::<Vec<_>>()
        );
    }
    // Table 2 draws the Δ rows.
    // One window ([0, 0.5 s]): FTSMC changed (a Δ and a % row), SMC and NFTSMC did not (a Δ
    // row of zeros each).
    assert_eq!(h.query_all_by_label("    Δ").count(), 3);
    assert_eq!(h.query_all_by_label("    Δ %").count(), 1);
    // A new horizon drops it, with a notice.
    h.state_mut().edit.t_end = 0.4;
    settle(&mut h);
    assert!(!h.state().hook().reference_pinned);
    assert!(h
        .state()
        .hook()
        .reference_notice
        .as_deref()
        .is_some_and(|n| n.contains("horizon")));
    assert!(h.query_by_label("    Δ").is_none());
}

#[test]
fn the_papers_rows_show_only_where_they_apply_and_the_label_says_modified() {
    let mut scn = Scenario::paper();
    scn.t_end = 0.5;
    let app = TunerApp::with_scenario(scn, "test".into());
    let mut h = common::harness_for(app);
    settle(&mut h);
    // The horizon is not a difference for the paper's rows, but it is one from the preset.
    assert!(h.query_by_label("Paper (Table 1) — modified").is_some());
    assert!(h.state().hook().controllers.values().all(|c| c.paper_rows));
    assert_eq!(h.query_all_by_label("  paper, 10 s").count(), 3);
    h.state_mut().edit.ftsmc.alpha = [0.75; 3];
    settle(&mut h);
    let hook = h.state().hook().clone();
    assert!(!hook.controllers["ftsmc"].paper_rows);
    assert!(hook.controllers["smc"].paper_rows && hook.controllers["nftsmc"].paper_rows);
    assert_eq!(h.query_all_by_label("  paper, 10 s").count(), 2);
    assert!(h
        .query_by_label_contains(
            "Not shown for FTSMC (proposed) (ftsmc.alpha): differs from Table 1."
        )
        .is_some());
    // Back at the preset, the label drops "modified".
    h.state_mut().edit = Scenario::paper();
    settle(&mut h);
    assert!(!h.state().hook().preset_modified);
    assert!(h.query_by_label("Paper (Table 1)").is_some());
}

/// A file dropped on the window.
#[derive(Debug)]
struct Dropped {
    path: std::path::PathBuf,
    bytes: Vec<u8>,
}

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &std::path::Path {
        &self.path
    }
    fn bytes(&self) -> Result<Vec<u8>, String> {
        Ok(self.bytes.clone())
    }
}

#[test]
fn a_reset_a_preset_a_saved_preset_and_an_import_are_each_one_undo_step() {
    let mut h = harness();
    settle(&mut h);
    let mut states = vec![h.state().edit.clone()];
    // Reset all: back to the paper's 30 s.
    h.get_by_label("Reset all").click();
    h.step();
    h.step();
    assert_eq!(
        h.state().hook().undo_what.as_deref(),
        Some("reset of every key")
    );
    states.push(h.state().edit.clone());
    // A preset from the presets window.
    h.get_by_label("Presets").click();
    h.step();
    h.step();
    h.get_by_label_contains("Chattering").click();
    h.step();
    h.step();
    assert_eq!(h.state().edit.preset, "chattering");
    assert!(h
        .state()
        .hook()
        .undo_what
        .as_deref()
        .is_some_and(|w| w.starts_with("preset ")));
    states.push(h.state().edit.clone());
    // Save it as a preset, go to the paper's preset, then load the saved one (the window
    // closes after a built-in preset is chosen: it is opened again each time).
    h.get_by_label("Presets").click();
    h.step();
    h.step();
    h.get_by_label("Save current scenario").click();
    h.step();
    h.step();
    assert_eq!(h.state().history.lens().0, 2, "saving is no change");
    h.get_by_label("Paper (Table 1)").click();
    h.step();
    h.step();
    assert_eq!(h.state().edit.preset, "paper");
    states.push(h.state().edit.clone());
    h.get_by_label("Presets").click();
    h.step();
    h.step();
    h.get_by_label("Load").click();
    h.step();
    h.step();
    assert_eq!(h.state().edit, states[2]);
    assert_eq!(
        h.state().hook().undo_what.as_deref(),
        Some("loading a saved preset")
    );
    states.push(h.state().edit.clone());
    // A scenario file dropped on the window.
    let mut file = Scenario::paper();
    file.smc.xi = [0.02; 3];
    h.input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped {
            path: "x.json".into(),
            bytes: file.to_json_pretty().into_bytes(),
        }));
    // An import is read over a few frames (`session/import/`): it loads in its last one.
    for _ in 0..30 {
        h.step();
        if h.state().edit == file {
            break;
        }
    }
    assert_eq!(h.state().edit, file);
    assert_eq!(h.state().hook().undo_what.as_deref(), Some("file import"));
    states.push(h.state().edit.clone());
    // Undo walks back through every state, exactly; redo forward again.
    h.remove_cursor();
    for want in states.iter().rev().skip(1) {
        h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
        h.step();
        assert_eq!(&h.state().edit, want);
    }
    assert!(!h.state().hook().can_undo);
    for want in states.iter().skip(1) {
        h.key_press_modifiers(Modifiers::COMMAND, Key::Y);
        h.step();
        assert_eq!(&h.state().edit, want);
    }
}
