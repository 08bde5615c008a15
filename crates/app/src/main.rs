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

#[cfg(target_arch = "wasm32")]
fn main() {
    smclab_app::web::start();
}
