// The start of SMC Lab's Web Worker (crates/worker), what trunk's `data-loader-shim` writes
// plus a report of a failed load: the page (crates/app/src/platform/pool_web.rs) starts
// `new Worker("smclab-worker_loader.js")`. A script that does not load fails here at once (an
// error event at the page); a .wasm that does not load or start is posted as {hello: false}
// rather than left as an unhandled rejection inside the worker, which the page never sees.
importScripts("./smclab-worker.js");
wasm_bindgen("./smclab-worker_bg.wasm").catch(function (e) {
  postMessage({ hello: false, error: "its WebAssembly did not start: " + e });
});
