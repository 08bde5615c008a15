//! The platform glue, behind this one `cfg`: in the browser (`web.rs`) the address bar
//! (`location.hash`, `history.pushState/replaceState`, `hashchange`/`popstate`), the clipboard,
//! downloads, `localStorage`, the file picker, the clock, publishing the test hook and the
//! error box of the page; natively (`native.rs`) the same functions over files, egui's
//! clipboard and a pretend address bar. Nothing else in the crate mentions `target_arch`.

#[cfg(not(target_arch = "wasm32"))]
mod native;
#[cfg(target_arch = "wasm32")]
mod web;

#[cfg(not(target_arch = "wasm32"))]
pub use native::*;
#[cfg(target_arch = "wasm32")]
pub use web::*;

/// Outcome of a copy to the clipboard (`None` while the browser decides).
pub type CopyResult = std::sync::Arc<std::sync::Mutex<Option<Result<(), String>>>>;

/// Files that arrived (picker, drop): name and text, or why it could not be read.
pub type Inbox = std::sync::Arc<std::sync::Mutex<Vec<(String, Result<String, String>)>>>;

/// Largest file imported (bytes).
pub const MAX_IMPORT_BYTES: usize = 2 * 1024 * 1024;
