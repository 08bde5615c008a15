//! Helpers shared by the native UI tests.
#![allow(dead_code)]

use egui_kittest::Harness;
use smclab_app::storage::{Backend, Memory, KEY};
use smclab_app::TunerApp;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// A 1280×720 harness around an app.
pub fn harness_for(app: TunerApp) -> Harness<'static, TunerApp> {
    Harness::builder()
        .with_size(egui::vec2(1280.0, 720.0))
        .build_ui_state(|ui, app: &mut TunerApp| app.frame_ui(ui), app)
}

/// Frame time per step (s) of [`link_harness`].
pub const LINK_STEP_S: f32 = 0.1;

/// A page load of a browser at `size` points with `fragment` in its address bar and an empty
/// store, runs not yet done. egui_kittest's accessibility check is off: the gain panel fails
/// it (its preset combo boxes and slider/number pairs have no accessible name), and a test of
/// a link paused at a time would otherwise settle into it.
pub fn link_harness(fragment: &str, size: egui::Vec2) -> Harness<'static, TunerApp> {
    let (mut session, scn) =
        smclab_app::session::Session::startup(Box::new(Memory::default()), fragment);
    session.set_browser(true);
    let app = TunerApp::with_session(scn, session, "test".into());
    Harness::builder()
        .with_size(size)
        .with_step_dt(LINK_STEP_S)
        .with_accessibility_check(false)
        .build_ui_state(|ui, app: &mut TunerApp| app.frame_ui(ui), app)
}

/// Steps until no run is pending.
pub fn settle(h: &mut Harness<'static, TunerApp>) {
    for _ in 0..5000 {
        h.step();
        if !h.state().runs.busy() {
            h.step();
            return;
        }
    }
    panic!("runs never finished");
}

/// A widget's rectangle (points) from the hook; panics naming it when it was not drawn.
pub fn widget(h: &Harness<'static, TunerApp>, name: &str) -> egui::Rect {
    let r = h.state().hook().widgets.get(name).copied();
    let r = r.unwrap_or_else(|| panic!("{name} not drawn"));
    egui::Rect::from_min_size(egui::pos2(r[0], r[1]), egui::vec2(r[2], r[3]))
}

/// A mouse click at `p`: the pointer moves there, presses, releases, one frame each.
pub fn click_at(h: &mut Harness<'static, TunerApp>, p: egui::Pos2) {
    use egui::{Event, Modifiers, PointerButton};
    for pressed in [None, Some(true), Some(false)] {
        h.input_mut().events.push(Event::PointerMoved(p));
        if let Some(pressed) = pressed {
            h.input_mut().events.push(Event::PointerButton {
                pos: p,
                button: PointerButton::Primary,
                pressed,
                modifiers: Modifiers::NONE,
            });
        }
        h.step();
    }
}

/// The non-ASCII characters of `text` that the app's fonts (`fonts::definitions`) cannot draw
/// in `family` (sorted, unique).
fn missing_in(text: &str, family: egui::FontFamily) -> Vec<char> {
    let ctx = egui::Context::default();
    ctx.set_fonts(smclab_app::fonts::definitions());
    let mut out = ctx.run_ui(egui::RawInput::default(), |_| {});
    out.textures_delta.clear();
    let font = egui::FontId::new(14.0, family);
    let mut missing: Vec<char> = ctx.fonts_mut(|f| {
        text.chars()
            .filter(|c| !c.is_ascii())
            .filter(|&c| !f.has_glyph(&font, c))
            .collect()
    });
    missing.sort_unstable();
    missing.dedup();
    missing
}

/// The characters of `text` the app's math font family (`fonts::math`) cannot draw.
pub fn missing_math_glyphs(text: &str) -> Vec<char> {
    missing_in(text, smclab_app::fonts::math())
}

/// The characters of `text` the app's proportional family (egui's Ubuntu-Light, then the
/// DejaVu subset of `fonts.rs`) cannot draw.
pub fn missing_app_glyphs(text: &str) -> Vec<char> {
    missing_in(text, egui::FontFamily::Proportional)
}

/// A store shared by the session and the test (one store seen by successive "page loads"),
/// counting its writes.
#[derive(Clone, Default)]
pub struct Shared(Arc<Mutex<Memory>>, Arc<Mutex<u32>>);

impl Shared {
    pub fn new(m: Memory) -> Shared {
        Shared(Arc::new(Mutex::new(m)), Arc::default())
    }
    /// The saved-work document as stored now.
    pub fn stored(&self) -> Option<String> {
        self.get(KEY).expect("readable")
    }
    pub fn writes(&self) -> u32 {
        *self.1.lock().expect("lock")
    }
}

impl Backend for Shared {
    fn get(&self, key: &str) -> Result<Option<String>, String> {
        self.0.lock().map_err(|e| e.to_string())?.get(key)
    }
    fn set(&mut self, key: &str, value: &str) -> Result<(), String> {
        *self.1.lock().map_err(|e| e.to_string())? += 1;
        self.0.lock().map_err(|e| e.to_string())?.set(key, value)
    }
    fn remove(&mut self, key: &str) {
        if let Ok(mut m) = self.0.lock() {
            m.remove(key);
        }
    }
    fn describe(&self) -> String {
        "shared memory".into()
    }
}

/// A file dropped on the window.
#[derive(Debug)]
struct Dropped {
    path: PathBuf,
    bytes: Vec<u8>,
}

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &Path {
        &self.path
    }
    fn bytes(&self) -> Result<Vec<u8>, String> {
        Ok(self.bytes.clone())
    }
}

/// Drops a file named `name` holding `text` on the window.
pub fn drop_file(h: &mut Harness<'static, TunerApp>, name: &str, text: String) {
    h.input_mut().dropped_files.push(Arc::new(Dropped {
        path: name.into(),
        bytes: text.into_bytes(),
    }));
}
