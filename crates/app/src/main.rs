//! SMC Lab tuner entry points: native (`cargo run -p smclab-app`) and web (trunk, `web/`).

#[cfg(not(target_arch = "wasm32"))]
fn main() -> eframe::Result {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_inner_size([1280.0, 720.0])
            .with_min_inner_size([360.0, 480.0])
            .with_title("SMC Lab"),
        depth_buffer: smclab_app::DEPTH_BITS,
        renderer: eframe::Renderer::Wgpu,
        ..Default::default()
    };
    eframe::run_native(
        "SMC Lab",
        options,
        Box::new(|cc| Ok(Box::new(smclab_app::TunerApp::from_cc(cc)))),
    )
}

/// The browser entry: panic and error reporting on the page and in `window.__smclab`, then
/// eframe's web runner on `#the_canvas_id`.
#[cfg(target_arch = "wasm32")]
fn main() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        smclab_app::platform::report_error(&format!("panic: {info}"), true);
        previous(info);
    }));
    eframe::WebLogger::init(log::LevelFilter::Info).ok();

    let mut web_options = eframe::WebOptions {
        depth_buffer: smclab_app::DEPTH_BITS,
        ..Default::default()
    };
    if smclab_app::platform::webgl2_requested() {
        if let egui_wgpu::WgpuSetup::CreateNew(setup) = &mut web_options.wgpu_options.wgpu_setup {
            setup.instance_descriptor.backends = egui_wgpu::wgpu::Backends::GL;
        }
    }
    wasm_bindgen_futures::spawn_local(async move {
        let Some(document) = web_sys::window().and_then(|w| w.document()) else {
            smclab_app::platform::report_error("no document", false);
            return;
        };
        let Some(canvas) = document.get_element_by_id("the_canvas_id").and_then(|e| {
            use wasm_bindgen::JsCast as _;
            e.dyn_into::<web_sys::HtmlCanvasElement>().ok()
        }) else {
            smclab_app::platform::report_error(
                "the page has no <canvas id=\"the_canvas_id\">",
                false,
            );
            return;
        };
        let result = eframe::WebRunner::new()
            .start(
                canvas,
                web_options,
                Box::new(|cc| Ok(Box::new(smclab_app::TunerApp::from_cc(cc)))),
            )
            .await;
        match result {
            Ok(()) => {
                if let Some(el) = document.get_element_by_id("loading_text") {
                    el.remove();
                }
            }
            Err(e) => smclab_app::platform::report_start_failure(&format!("{e:?}")),
        }
    });
}
