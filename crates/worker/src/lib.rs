//! The Web Worker of SMC Lab's pool (`crates/app/src/platform/pool_web/`): its own wasm build
//! of the core, one job at a time. The messages (plain objects):
//!
//! - on start, to the page: `{hello: true, protocol: job::PROTOCOL, build: job::BUILD}`;
//! - from the page: `{id, fragment, controller}` (`job::request`);
//! - to the page: `{id, floats: Float64Array}` (`Outcome::to_floats`) or `{id, error: string}`.
//!
//! The page refuses a worker whose protocol or build differs from its own (a cached old worker
//! beside a new page). web/smclab-worker_loader.js loads this module and reports a failed load
//! as `{hello: false, error}`.

use js_sys::{Float64Array, Object, Reflect};
use smclab_core::job;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{DedicatedWorkerGlobalScope, MessageEvent};

fn set(obj: &Object, key: &str, value: &JsValue) {
    // Setting a property of a fresh plain object cannot fail.
    let _ = Reflect::set(obj, &JsValue::from_str(key), value);
}

fn field(data: &JsValue, key: &str) -> Option<String> {
    Reflect::get(data, &JsValue::from_str(key))
        .ok()
        .and_then(|v| v.as_string())
}

/// The answer to one request (its `id` echoed).
pub fn answer(data: &JsValue) -> Object {
    let reply = Object::new();
    let id = Reflect::get(data, &JsValue::from_str("id")).unwrap_or(JsValue::NULL);
    set(&reply, "id", &id);
    let outcome = match (field(data, "fragment"), field(data, "controller")) {
        (Some(fragment), Some(controller)) => job::run(&fragment, &controller),
        _ => Err("a request needs a fragment and a controller (strings)".to_string()),
    };
    match outcome {
        Ok(o) => set(
            &reply,
            "floats",
            &Float64Array::from(o.to_floats().as_slice()),
        ),
        Err(e) => set(&reply, "error", &JsValue::from_str(&e)),
    }
    reply
}

/// What the worker says first: its protocol and build.
pub fn hello() -> Object {
    let msg = Object::new();
    set(&msg, "hello", &JsValue::TRUE);
    set(&msg, "protocol", &JsValue::from(job::PROTOCOL));
    set(&msg, "build", &JsValue::from_str(job::BUILD));
    msg
}

#[wasm_bindgen(start)]
pub fn start() {
    let scope: DedicatedWorkerGlobalScope = js_sys::global().unchecked_into();
    let reply_to = scope.clone();
    let on_message = Closure::<dyn FnMut(MessageEvent)>::new(move |ev: MessageEvent| {
        let reply = answer(&ev.data());
        // Posting a plain object with a typed array cannot fail to clone.
        let _ = reply_to.post_message(&reply);
    });
    scope.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
    // The handler lives as long as the worker.
    on_message.forget();
    let _ = scope.post_message(&hello());
}
