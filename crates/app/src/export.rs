//! Export: the current runs' traces as CSV (exactly what `smclab run --trace` writes for the
//! same scenario: `smclab_core::run::runs_to_csv`), the scenario as JSON, and a PNG of the
//! window. On the web a file is offered as a download (Blob + `<a download>`); natively it is
//! written into the working directory.

use crate::runs::Runs;
use smclab_core::Run;

/// The CSV of the runs on screen, in the scenario's controller order. `None` while a run is
/// being recomputed (the traces would mix two scenarios).
pub fn csv(runs: &Runs) -> Option<String> {
    if runs.busy() {
        return None;
    }
    let list: Vec<&Run> = runs
        .scenario
        .controllers
        .iter()
        .filter_map(|&c| runs.slot(c).run.as_deref())
        .collect();
    if list.len() != runs.scenario.controllers.len() {
        return None;
    }
    Some(smclab_core::run::runs_to_csv(list))
}

/// Offers `bytes` as a file named `name`. Returns where it went (for the status line).
pub fn save_file(name: &str, mime: &str, bytes: &[u8]) -> Result<String, String> {
    #[cfg(target_arch = "wasm32")]
    {
        use wasm_bindgen::JsCast as _;
        let window = web_sys::window().ok_or("no window")?;
        let document = window.document().ok_or("no document")?;
        let array = js_sys::Uint8Array::from(bytes);
        let parts = js_sys::Array::of1(&array);
        let opts = web_sys::BlobPropertyBag::new();
        opts.set_type(mime);
        let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &opts)
            .map_err(|e| format!("{e:?}"))?;
        let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(|e| format!("{e:?}"))?;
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
        Ok(format!("downloaded {name} ({})", human_bytes(bytes.len())))
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let _ = mime;
        let dir = std::env::current_dir().map_err(|e| e.to_string())?;
        let path = dir.join(name);
        std::fs::write(&path, bytes).map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(format!(
            "wrote {} ({})",
            path.display(),
            human_bytes(bytes.len())
        ))
    }
}

pub fn human_bytes(n: usize) -> String {
    if n >= 1 << 20 {
        format!("{:.1} MB", n as f64 / (1u64 << 20) as f64)
    } else if n >= 1 << 10 {
        format!("{:.1} kB", n as f64 / 1024.0)
    } else {
        format!("{n} B")
    }
}

/// A file name stem from a preset name (letters, digits, `-`, `_`).
pub fn file_stem(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '-'
            }
        })
        .collect();
    let s = s.trim_matches('-').to_string();
    if s.is_empty() {
        "scenario".into()
    } else {
        s.chars().take(60).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use smclab_core::{ControllerId, Scenario, Simulator};

    #[test]
    fn the_csv_is_the_cli_trace_of_the_same_scenario() {
        let mut scn = Scenario::paper();
        scn.t_end = 0.2;
        scn.controllers = vec![ControllerId::Ftsmc, ControllerId::Smc];
        let mut runs = Runs::new(scn.clone());
        assert_eq!(csv(&runs), None, "not while computing");
        while runs.work(50.0) {}
        let got = csv(&runs).expect("csv");
        // What the CLI does: one simulation per controller, in the scenario's order.
        let want: Vec<Run> = scn
            .controllers
            .iter()
            .map(|&c| {
                let mut s = Simulator::new(&scn, c).expect("valid");
                while !s.advance(10_000) {}
                s.into_run()
            })
            .collect();
        assert_eq!(got, smclab_core::run::runs_to_csv(&want));
        assert_eq!(
            got.lines().count(),
            1 + 2 * 201,
            "header + 201 samples per run"
        );
    }

    #[test]
    fn names() {
        assert_eq!(file_stem("my gains: α=0.7"), "my-gains----0-7");
        assert_eq!(file_stem("///"), "scenario");
        assert_eq!(human_bytes(2048), "2.0 kB");
    }
}
