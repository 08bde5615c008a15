//! The platform glue, behind this one `cfg`: in the browser (`web.rs`) the address bar
//! (`location.hash`, `history.pushState/replaceState`, `hashchange`/`popstate`), the clipboard,
//! downloads, `localStorage`, the file picker, the clock, publishing the test hook (and taking
//! the pool probe's tasks) and the error box of the page; natively (`native.rs`) the same
//! functions over files, egui's clipboard and a pretend address bar. The pool of workers
//! (`pool.rs`: its contract) is threads natively (`pool_native.rs`) and Web Workers of
//! `crates/worker` in the browser (`pool_web/`). Nothing else in the crate mentions
//! `target_arch`.

#[cfg(not(target_arch = "wasm32"))]
mod native;
pub mod pool;
#[cfg(not(target_arch = "wasm32"))]
mod pool_native;
#[cfg(target_arch = "wasm32")]
mod pool_web;
#[cfg(target_arch = "wasm32")]
mod record_web;
#[cfg(target_arch = "wasm32")]
mod web;

#[cfg(not(target_arch = "wasm32"))]
pub use native::*;
#[cfg(not(target_arch = "wasm32"))]
pub use pool_native::Pool;
#[cfg(target_arch = "wasm32")]
pub use pool_web::Pool;
#[cfg(target_arch = "wasm32")]
pub use record_web::Recorder;
#[cfg(target_arch = "wasm32")]
pub use web::*;

/// The outcome of a file offered for download later (a recording), `None` until known.
pub type SaveResult = std::sync::Arc<std::sync::Mutex<Option<Result<String, String>>>>;

/// Outcome of a copy to the clipboard (`None` while the browser decides).
pub type CopyResult = std::sync::Arc<std::sync::Mutex<Option<Result<(), String>>>>;

/// Files that arrived (picker, drop): name and text, or why it could not be read.
pub type Inbox = std::sync::Arc<std::sync::Mutex<Vec<(String, Result<String, String>)>>>;

/// Largest file imported (bytes).
pub const MAX_IMPORT_BYTES: usize = 2 * 1024 * 1024;

/// The page's renderer: `?renderer=webgl2` asks for WebGL2 even where WebGPU is available
/// (the link the start-up failure offers); anything else lets wgpu choose (WebGPU first).
pub const WEBGL2_QUERY: &str = "renderer=webgl2";

/// What the page says when the renderer cannot start (`web.rs` shows it): what happened and
/// what to try in words, a link to the other renderer, and the technical detail last.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StartFailure {
    pub headline: String,
    pub advice: String,
    /// The link's text and its query (`?…`, the fragment is kept by the page).
    pub link_text: String,
    pub link_query: String,
    pub details: String,
}

/// The message for a renderer that failed, `webgl2` when WebGL2 was forced.
pub fn start_failure(webgl2: bool, detail: &str) -> StartFailure {
    let (tried, link_text, link_query) = if webgl2 {
        ("WebGL2", "Try the WebGPU renderer", String::new())
    } else {
        (
            "WebGPU or WebGL2",
            "Try the WebGL2 renderer",
            format!("?{WEBGL2_QUERY}"),
        )
    };
    StartFailure {
        headline: "SMC Lab could not start its graphics.".into(),
        advice: format!(
            "The browser gave it no {tried} drawing surface: graphics acceleration may be \
             switched off or blocked for this page. Try the link below, turn on hardware \
             acceleration in the browser's settings, or open the page in another browser."
        ),
        link_text: link_text.into(),
        link_query,
        details: format!("Details: {detail}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_start_failure_speaks_plainly_and_offers_the_other_renderer() {
        let f = start_failure(false, "WebGpuError(no adapter)");
        assert_eq!(f.link_query, "?renderer=webgl2");
        assert!(f.advice.contains("another browser"));
        assert!(
            !f.headline.contains("renderer"),
            "no jargon in the headline"
        );
        assert!(f.details.ends_with("WebGpuError(no adapter)"));
        let g = start_failure(true, "x");
        assert_eq!(g.link_query, "", "from WebGL2 back to the default");
        assert!(g.link_text.contains("WebGPU"));
    }
}
