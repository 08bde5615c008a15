//! Recording the canvas as a WebM video (the browser's `MediaRecorder` on
//! `canvas.captureStream`): started and stopped by the app's recording, the chunks
//! collected as they come, the file offered as a download once the recorder has handed over its
//! last chunk.

use super::SaveResult;
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::JsCast;

/// The video type asked for.
pub const VIDEO_MIME: &str = "video/webm";

/// A recording in progress.
pub struct Recorder {
    rec: web_sys::MediaRecorder,
    chunks: Rc<RefCell<Vec<web_sys::Blob>>>,
    on_data: Closure<dyn FnMut(web_sys::BlobEvent)>,
}

impl Recorder {
    /// Starts recording the page's canvas at up to `fps` frames per second.
    pub fn start(fps: f64) -> Result<Recorder, String> {
        if !web_sys::MediaRecorder::is_type_supported(VIDEO_MIME) {
            return Err("this browser cannot record WebM video (MediaRecorder)".into());
        }
        let document = web_sys::window()
            .and_then(|w| w.document())
            .ok_or("no document")?;
        let canvas: web_sys::HtmlCanvasElement = document
            .get_element_by_id("the_canvas_id")
            .ok_or("no canvas")?
            .dyn_into()
            .map_err(|_| "the canvas is not a canvas")?;
        let stream = canvas
            .capture_stream_with_frame_request_rate(fps)
            .map_err(|e| format!("the canvas cannot be captured: {e:?}"))?;
        let opts = web_sys::MediaRecorderOptions::new();
        opts.set_mime_type(VIDEO_MIME);
        let rec = web_sys::MediaRecorder::new_with_media_stream_and_media_recorder_options(
            &stream, &opts,
        )
        .map_err(|e| format!("the recorder did not start: {e:?}"))?;
        let chunks: Rc<RefCell<Vec<web_sys::Blob>>> = Rc::default();
        let sink = chunks.clone();
        let on_data =
            Closure::<dyn FnMut(web_sys::BlobEvent)>::new(move |e: web_sys::BlobEvent| {
                if let Some(b) = e.data().filter(|b| b.size() > 0.0) {
                    sink.borrow_mut().push(b);
                }
            });
        rec.set_ondataavailable(Some(on_data.as_ref().unchecked_ref()));
        // A chunk every 250 ms: a long recording is never one huge buffer in the recorder.
        rec.start_with_time_slice(250)
            .map_err(|e| format!("the recorder did not start: {e:?}"))?;
        Ok(Recorder {
            rec,
            chunks,
            on_data,
        })
    }

    /// Stops; once the last chunk is in, offers the video as `name` and reports in `done`.
    pub fn stop(self, name: String, done: SaveResult, ctx: egui::Context) {
        let Recorder {
            rec,
            chunks,
            on_data,
        } = self;
        let reported = done.clone();
        let on_stop = Closure::once_into_js(move || {
            // Keeps the data handler alive until the last chunk arrived (it comes before stop).
            drop(on_data);
            let parts = js_sys::Array::new();
            let mut bytes = 0.0;
            for b in chunks.borrow().iter() {
                bytes += b.size();
                parts.push(b);
            }
            let opts = web_sys::BlobPropertyBag::new();
            opts.set_type(VIDEO_MIME);
            let out = web_sys::Blob::new_with_blob_sequence_and_options(&parts, &opts)
                .map_err(|e| format!("{e:?}"))
                .and_then(|blob| super::web::download_blob(&name, &blob))
                .map(|()| {
                    format!(
                        "downloaded {name} ({})",
                        crate::format::human_bytes(bytes as usize)
                    )
                });
            if let Ok(mut d) = done.lock() {
                *d = Some(out);
            }
            ctx.request_repaint();
        });
        rec.set_onstop(Some(on_stop.unchecked_ref()));
        if let Err(e) = rec.stop() {
            if let Ok(mut d) = reported.lock() {
                *d = Some(Err(format!("the recorder did not stop: {e:?}")));
            }
        }
    }
}
