//! The browser side of `platform`: `web_sys` calls for the address bar, the clipboard,
//! downloads, dropped files, the clock, the test hook and the page's error box.

use super::{CopyResult, Inbox};
use crate::share::Nav;
use crate::storage::{Backend, Memory};
use wasm_bindgen::JsCast as _;
use wasm_bindgen::JsValue;

/// Whether the app runs in a browser (an address bar to follow).
pub const IS_WEB: bool = true;

/// A monotonic clock in milliseconds (`performance.now()`; `std::time::Instant` does not exist
/// in the browser).
pub fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map(|p| p.now())
        .unwrap_or_else(js_sys::Date::now)
}

/// The fragment in the address bar, without `#`.
pub fn read_fragment() -> String {
    let h = web_sys::window()
        .and_then(|w| w.location().hash().ok())
        .unwrap_or_default();
    h.strip_prefix('#').map(str::to_string).unwrap_or(h)
}

/// The page's address without fragment.
pub fn page_url() -> String {
    let href = web_sys::window()
        .and_then(|w| w.location().href().ok())
        .unwrap_or_default();
    href.split('#').next().unwrap_or("").to_string()
}

/// Writes a history change (`history.replaceState` / `pushState`).
pub fn write_history(nav: &Nav) {
    let Some(history) = web_sys::window().and_then(|w| w.history().ok()) else {
        return;
    };
    let url = format!("#{}", nav.fragment());
    let r = match nav {
        Nav::Replace(_) => history.replace_state_with_url(&JsValue::NULL, "", Some(&url)),
        Nav::Push(_) => history.push_state_with_url(&JsValue::NULL, "", Some(&url)),
    };
    if let Err(e) = r {
        log::warn!("history write failed: {e:?}");
    }
}

/// Repaints when the fragment changes under the app (back/forward, a typed address), so a
/// paused app notices it.
pub fn listen_navigation(ctx: &egui::Context) {
    use wasm_bindgen::closure::Closure;
    let Some(window) = web_sys::window() else {
        return;
    };
    for event in ["hashchange", "popstate"] {
        let ctx = ctx.clone();
        let cb = Closure::<dyn FnMut()>::new(move || ctx.request_repaint());
        let _ = window.add_event_listener_with_callback(event, cb.as_ref().unchecked_ref());
        cb.forget();
    }
}

/// Copies `text` with `navigator.clipboard.writeText`; the outcome lands in `result` and a
/// repaint is requested.
pub fn copy_to_clipboard(ctx: &egui::Context, text: &str, result: CopyResult) {
    let set = |r: Result<(), String>| {
        if let Ok(mut g) = result.lock() {
            *g = Some(r);
        }
    };
    let promise = (|| -> Result<js_sys::Promise, String> {
        let window = web_sys::window().ok_or("no window")?;
        let nav = js_sys::Reflect::get(&window, &JsValue::from_str("navigator"))
            .map_err(|_| "no navigator")?;
        let clip = js_sys::Reflect::get(&nav, &JsValue::from_str("clipboard"))
            .map_err(|_| "no clipboard")?;
        if clip.is_undefined() || clip.is_null() {
            return Err(
                "the clipboard API is not available here (it needs https or localhost)".into(),
            );
        }
        let f: js_sys::Function = js_sys::Reflect::get(&clip, &JsValue::from_str("writeText"))
            .ok()
            .and_then(|f| f.dyn_into().ok())
            .ok_or("no clipboard.writeText")?;
        f.call1(&clip, &JsValue::from_str(text))
            .ok()
            .and_then(|p| p.dyn_into::<js_sys::Promise>().ok())
            .ok_or_else(|| "clipboard.writeText failed".to_string())
    })();
    match promise {
        Err(e) => {
            set(Err(e));
            ctx.request_repaint();
        }
        Ok(p) => {
            let ctx = ctx.clone();
            wasm_bindgen_futures::spawn_local(async move {
                let r = wasm_bindgen_futures::JsFuture::from(p).await;
                if let Ok(mut g) = result.lock() {
                    *g = Some(r.map(|_| ()).map_err(|e| {
                        e.as_string()
                            .unwrap_or_else(|| "the browser refused the clipboard".into())
                    }));
                }
                ctx.request_repaint();
            });
        }
    }
}

/// Offers `bytes` as a download named `name` (Blob + `<a download>`). Returns what happened
/// (for the status line).
pub fn save_file(name: &str, mime: &str, bytes: &[u8]) -> Result<String, String> {
    let array = js_sys::Uint8Array::from(bytes);
    let parts = js_sys::Array::of1(&array);
    let opts = web_sys::BlobPropertyBag::new();
    opts.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &opts)
        .map_err(|e| format!("{e:?}"))?;
    download_blob(name, &blob)?;
    Ok(format!(
        "downloaded {name} ({})",
        crate::format::human_bytes(bytes.len())
    ))
}

/// Offers a blob as a download named `name` (`<a download>`; the URL revoked a minute later).
pub(super) fn download_blob(name: &str, blob: &web_sys::Blob) -> Result<(), String> {
    let window = web_sys::window().ok_or("no window")?;
    let document = window.document().ok_or("no document")?;
    let url = web_sys::Url::create_object_url_with_blob(blob).map_err(|e| format!("{e:?}"))?;
    let a: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .map_err(|e| format!("{e:?}"))?
        .dyn_into()
        .map_err(|_| "no <a>")?;
    a.set_href(&url);
    a.set_download(name);
    let _ = a.style().set_property("display", "none");
    if let Some(body) = document.body() {
        let _ = body.append_child(&a);
    }
    a.click();
    a.remove();
    // Revoke later: the download reads the blob asynchronously.
    let revoke = wasm_bindgen::closure::Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    let _ = window
        .set_timeout_with_callback_and_timeout_and_arguments_0(revoke.unchecked_ref(), 60_000);
    Ok(())
}

/// The wasm memory's size in bytes: what any input may grow it to is bounded, and the browser
/// tests check it.
pub fn memory_bytes() -> u64 {
    core::arch::wasm32::memory_size(0) as u64 * 65_536
}

/// Reads a dropped file into the inbox (asynchronously; a repaint follows).
pub fn read_dropped(
    ctx: &egui::Context,
    file: egui::DroppedFileHandle,
    name: String,
    inbox: &Inbox,
) {
    let inbox = inbox.clone();
    let ctx = ctx.clone();
    wasm_bindgen_futures::spawn_local(async move {
        let r = file
            .bytes_async()
            .await
            .map(|b| String::from_utf8_lossy(&b).into_owned());
        if let Ok(mut q) = inbox.lock() {
            q.push((name, r));
        }
        ctx.request_repaint();
    });
}

/// Publishes the test hook's JSON as `window.__smclab` (keeping a panic message written by the
/// panic hook) and mirrors a short status into the page title.
/// The tasks a page script left in `window.__smclab_pool_probe` (`[{id, fragment,
/// controller}]`; `probe.rs`), removed as they are taken; an entry without the three is skipped.
pub fn take_pool_probe() -> Vec<(u64, String, String)> {
    let Some(window) = web_sys::window() else {
        return Vec::new();
    };
    let key = JsValue::from_str("__smclab_pool_probe");
    let Ok(asked) = js_sys::Reflect::get(&window, &key) else {
        return Vec::new();
    };
    if asked.is_undefined() {
        return Vec::new();
    }
    let _ = js_sys::Reflect::delete_property(&window, &key);
    if !js_sys::Array::is_array(&asked) {
        return Vec::new();
    }
    let get = |v: &JsValue, k: &str| js_sys::Reflect::get(v, &JsValue::from_str(k)).ok();
    js_sys::Array::from(&asked)
        .iter()
        .filter_map(|t| {
            let id = get(&t, "id")?.as_f64().filter(|x| *x >= 0.0)?;
            Some((
                id as u64,
                get(&t, "fragment")?.as_string()?,
                get(&t, "controller")?.as_string()?,
            ))
        })
        .collect()
}

pub fn publish_hook(text: &str, ready: bool) {
    let Some(window) = web_sys::window() else {
        return;
    };
    if let Ok(value) = js_sys::JSON::parse(text) {
        // Keep a panic message written by the panic hook.
        let prev = js_sys::Reflect::get(&window, &JsValue::from_str("__smclab")).ok();
        if let Some(prev) = prev.filter(|p| p.is_object()) {
            if let Ok(err) = js_sys::Reflect::get(&prev, &JsValue::from_str("panic")) {
                if !err.is_undefined() {
                    let _ = js_sys::Reflect::set(&value, &JsValue::from_str("panic"), &err);
                }
            }
        }
        let _ = js_sys::Reflect::set(&window, &JsValue::from_str("__smclab"), &value);
    }
    if let Some(doc) = window.document() {
        let title = if ready {
            "SMC Lab — ready"
        } else {
            "SMC Lab — computing"
        };
        if doc.title() != title {
            doc.set_title(title);
        }
    }
}

/// Writes a message into the page's error box and into `window.__smclab.last_error`/`panic`.
pub fn report_error(msg: &str, is_panic: bool) {
    web_sys::console::error_1(&JsValue::from_str(msg));
    let Some(window) = web_sys::window() else {
        return;
    };
    let hook = js_sys::Reflect::get(&window, &JsValue::from_str("__smclab"))
        .ok()
        .filter(|h| h.is_object())
        .unwrap_or_else(|| {
            let o: JsValue = js_sys::Object::new().into();
            let _ = js_sys::Reflect::set(&window, &JsValue::from_str("__smclab"), &o);
            o
        });
    let _ = js_sys::Reflect::set(
        &hook,
        &JsValue::from_str("last_error"),
        &JsValue::from_str(msg),
    );
    if is_panic {
        let _ = js_sys::Reflect::set(&hook, &JsValue::from_str("panic"), &JsValue::from_str(msg));
    }
    if let Some(doc) = window.document() {
        if let Some(el) = doc.get_element_by_id("error_text") {
            el.set_text_content(Some(&format!("SMC Lab stopped: {msg}")));
            if let Some(el) = el.dyn_ref::<web_sys::HtmlElement>() {
                let _ = el.style().set_property("display", "block");
            }
        }
        if let Some(el) = doc.get_element_by_id("loading_text") {
            el.remove();
        }
    }
}

/// Whether the page asked for WebGL2 (`?renderer=webgl2`).
pub fn webgl2_requested() -> bool {
    web_sys::window()
        .and_then(|w| w.location().search().ok())
        .is_some_and(|q| {
            q.trim_start_matches('?')
                .split('&')
                .any(|p| p == super::WEBGL2_QUERY)
        })
}

/// The renderer did not start: the page's error box says so in words, links the other
/// renderer (keeping the scenario in the fragment) and ends with the technical detail.
pub fn report_start_failure(detail: &str) {
    let f = super::start_failure(webgl2_requested(), detail);
    report_error(&format!("{} {}", f.headline, f.details), false);
    let Some(doc) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    let Some(el) = doc.get_element_by_id("error_text") else {
        return;
    };
    el.set_text_content(None);
    let line = |tag: &str, text: &str| {
        if let Ok(e) = doc.create_element(tag) {
            e.set_text_content(Some(text));
            let _ = el.append_child(&e);
        }
    };
    line("strong", &f.headline);
    line("p", &f.advice);
    if let Ok(a) = doc.create_element("a") {
        let hash = doc
            .location()
            .and_then(|l| l.hash().ok())
            .unwrap_or_default();
        let path = doc
            .location()
            .and_then(|l| l.pathname().ok())
            .unwrap_or_default();
        let _ = a.set_attribute("href", &format!("{path}{}{hash}", f.link_query));
        let _ = a.set_attribute("id", "other_renderer");
        a.set_text_content(Some(&f.link_text));
        let _ = el.append_child(&a);
    }
    line("p", &f.details);
}

/// The browser's file picker: a hidden `<input type="file">`, made on first use; what it reads
/// arrives in the inbox.
#[derive(Default)]
pub struct FilePicker {
    input: Option<web_sys::HtmlInputElement>,
}

impl FilePicker {
    /// Opens the picker. `Ok(false)` would mean "no picker on this platform".
    pub fn open(&mut self, ctx: &egui::Context, inbox: &Inbox) -> Result<bool, String> {
        if self.input.is_none() {
            self.input = make_file_input(ctx, inbox.clone());
        }
        match &self.input {
            Some(input) => {
                input.click();
                Ok(true)
            }
            None => Err("the browser has no file picker here".into()),
        }
    }
}

/// Reads a file by path (there is no file system in the browser).
pub fn read_file(path: &str) -> Result<String, String> {
    Err(format!("{path}: no file system in the browser"))
}

fn make_file_input(ctx: &egui::Context, inbox: Inbox) -> Option<web_sys::HtmlInputElement> {
    use wasm_bindgen::closure::Closure;
    let document = web_sys::window()?.document()?;
    let input: web_sys::HtmlInputElement =
        document.create_element("input").ok()?.dyn_into().ok()?;
    input.set_type("file");
    input.set_accept(".json,application/json");
    input.set_id("smclab_import");
    let _ = input.style().set_property("display", "none");
    document.body()?.append_child(&input).ok()?;
    let ctx = ctx.clone();
    let el = input.clone();
    let cb = Closure::<dyn FnMut()>::new(move || {
        let Some(files) = el.files() else { return };
        for i in 0..files.length() {
            let Some(file) = files.get(i) else { continue };
            let inbox = inbox.clone();
            let ctx = ctx.clone();
            wasm_bindgen_futures::spawn_local(async move {
                let name = file.name();
                let r = if file.size() > super::MAX_IMPORT_BYTES as f64 {
                    Err(format!(
                        "{} is larger than the {} limit",
                        crate::format::human_bytes(file.size() as usize),
                        crate::format::human_bytes(super::MAX_IMPORT_BYTES)
                    ))
                } else {
                    wasm_bindgen_futures::JsFuture::from(file.text())
                        .await
                        .map(|v| v.as_string().unwrap_or_default())
                        .map_err(|e| format!("{e:?}"))
                };
                if let Ok(mut q) = inbox.lock() {
                    q.push((name, r));
                }
                ctx.request_repaint();
            });
        }
        el.set_value("");
    });
    input.set_onchange(Some(cb.as_ref().unchecked_ref()));
    cb.forget();
    Some(input)
}

/// The browser's `localStorage`.
pub struct LocalStorage(web_sys::Storage);

impl LocalStorage {
    pub fn open() -> Option<LocalStorage> {
        web_sys::window()?
            .local_storage()
            .ok()
            .flatten()
            .map(LocalStorage)
    }
}

impl Backend for LocalStorage {
    fn get(&self, key: &str) -> Result<Option<String>, String> {
        self.0
            .get_item(key)
            .map_err(|e| format!("localStorage refused to read {key}: {e:?}"))
    }
    fn set(&mut self, key: &str, value: &str) -> Result<(), String> {
        self.0
            .set_item(key, value)
            .map_err(|e| format!("localStorage refused to store {key}: {e:?}"))
    }
    fn remove(&mut self, key: &str) {
        let _ = self.0.remove_item(key);
    }
    fn describe(&self) -> String {
        "localStorage".into()
    }
}

/// The store for saved work: `localStorage`, else memory (when the browser refuses it).
pub fn default_backend() -> Box<dyn Backend> {
    match LocalStorage::open() {
        Some(s) => Box::new(s),
        None => Box::new(Memory::default()),
    }
}
