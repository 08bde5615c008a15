//! The browser entry: panic and error reporting on the page and in `window.__smclab`, then
//! eframe's web runner on `#the_canvas_id`.

use wasm_bindgen::JsCast as _;
use wasm_bindgen::JsValue;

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

pub fn start() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        report_error(&format!("panic: {info}"), true);
        previous(info);
    }));
    eframe::WebLogger::init(log::LevelFilter::Info).ok();

    let web_options = eframe::WebOptions {
        depth_buffer: crate::DEPTH_BITS,
        ..Default::default()
    };
    wasm_bindgen_futures::spawn_local(async move {
        let Some(document) = web_sys::window().and_then(|w| w.document()) else {
            report_error("no document", false);
            return;
        };
        let Some(canvas) = document
            .get_element_by_id("the_canvas_id")
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            report_error("the page has no <canvas id=\"the_canvas_id\">", false);
            return;
        };
        let result = eframe::WebRunner::new()
            .start(
                canvas,
                web_options,
                Box::new(|cc| Ok(Box::new(crate::TunerApp::from_cc(cc)))),
            )
            .await;
        match result {
            Ok(()) => {
                if let Some(el) = document.get_element_by_id("loading_text") {
                    el.remove();
                }
            }
            Err(e) => report_error(&format!("the renderer failed to start: {e:?}"), false),
        }
    });
}
