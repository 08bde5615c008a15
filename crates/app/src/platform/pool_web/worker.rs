//! A worker of the browser's pool: its start, and its events routed to the pool's `Inner`
//! (held weakly, so a pool dropped meanwhile is not kept alive by its workers).

use super::{Inner, Slot, State};
use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::{Rc, Weak};
use wasm_bindgen::closure::Closure;
use wasm_bindgen::{JsCast as _, JsValue};

/// The worker's start script (web/smclab-worker_loader.js), relative to the page.
const SCRIPT: &str = "smclab-worker_loader.js";

pub(super) type OnMessage = Closure<dyn FnMut(web_sys::MessageEvent)>;
pub(super) type OnError = Closure<dyn FnMut(web_sys::Event)>;

/// A new worker for slot `index`, its handlers holding the pool weakly.
pub(super) fn spawn(inner: &Rc<RefCell<Inner>>, index: usize) -> Result<Slot, String> {
    let worker = web_sys::Worker::new(SCRIPT).map_err(|e| js_text(&e))?;
    let weak: Weak<RefCell<Inner>> = Rc::downgrade(inner);
    let on_message = Closure::<dyn FnMut(web_sys::MessageEvent)>::new({
        let weak = weak.clone();
        move |ev: web_sys::MessageEvent| {
            with_inner(&weak, |inner, _| inner.on_message(index, &ev.data()));
        }
    });
    let on_error = Closure::<dyn FnMut(web_sys::Event)>::new(move |ev: web_sys::Event| {
        // An uncaught error inside the worker: not the page's too.
        ev.prevent_default();
        let what = ev
            .dyn_ref::<web_sys::ErrorEvent>()
            .map(|e| e.message())
            .filter(|m| !m.is_empty())
            .unwrap_or_else(|| format!("its script {SCRIPT} did not load"));
        with_inner(&weak, |inner, rc| inner.on_error(index, &what, rc));
    });
    worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
    worker.set_onerror(Some(on_error.as_ref().unchecked_ref()));
    Ok(Slot {
        worker,
        state: State::Starting,
        busy: VecDeque::new(),
        handlers: (on_message, on_error),
    })
}

/// Runs `f` on the pool if it still exists, then asks for a repaint (outside the borrow).
pub(super) fn with_inner(
    weak: &Weak<RefCell<Inner>>,
    f: impl FnOnce(&mut Inner, &Rc<RefCell<Inner>>),
) {
    let Some(rc) = weak.upgrade() else { return };
    let ctx = {
        let Ok(mut inner) = rc.try_borrow_mut() else {
            return;
        };
        f(&mut inner, &rc);
        inner.ctx.clone()
    };
    ctx.request_repaint();
}

pub(super) fn js_text(v: &JsValue) -> String {
    v.as_string()
        .or_else(|| {
            v.dyn_ref::<js_sys::Error>()
                .map(|e| String::from(e.message()))
        })
        .unwrap_or_else(|| format!("{v:?}"))
}

pub(super) fn get(data: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(data, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
}
