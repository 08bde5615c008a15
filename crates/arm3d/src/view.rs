//! [`Arm3dView`]: the widget. Registers the GPU resources once, then each frame takes the input,
//! fills the frame and adds the paint callback.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use egui_wgpu::wgpu;

use crate::camera::Camera;
use crate::frame::{fill_frame, FrameData, SharedFrame, Target};
use crate::input::{camera_input, reset_button};
use crate::render::{Arm3dCallback, Arm3dResources};
use crate::scene::Scene;
use crate::style::Style;

/// Depth-buffer bits the app should request (`NativeOptions::depth_buffer`,
/// `WebOptions::depth_buffer`) for [`Arm3dView::new`].
pub const DEPTH_BUFFER_BITS: u8 = 32;
/// The depth format [`Arm3dView::new`] builds its pipelines for: what eframe 0.37 creates for
/// `depth_buffer = 32, stencil_buffer = 0`.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

static NEXT_VIEW_ID: AtomicU64 = AtomicU64::new(1);

/// The interactive 3D view. Create once with the app's [`egui_wgpu::RenderState`], then call
/// [`Arm3dView::ui`] every frame. Drag (primary, or one finger) to orbit; drag with the
/// secondary or middle button, shift-drag or two fingers to pan; wheel, ctrl-wheel or pinch
/// (egui's `zoom_delta`) to zoom; double-click or the "Reset view" button to reset the camera.
pub struct Arm3dView {
    /// The camera; [`Camera::reset`] restores the default framing.
    pub camera: Camera,
    /// Colours; `None` follows `ui.visuals().dark_mode`.
    pub style: Option<Style>,
    /// Show the reset-view button in the top-right corner.
    pub show_reset_button: bool,
    id: u64,
    /// The target format is sRGB (the hardware encodes the shader's linear output).
    target_srgb: bool,
    frame: SharedFrame,
    renderer: Arc<egui::mutex::RwLock<egui_wgpu::Renderer>>,
}

impl Arm3dView {
    /// Registers the GPU resources for a render pass with a [`DEPTH_FORMAT`] depth buffer and
    /// no MSAA (eframe with `depth_buffer = 32`, `stencil_buffer = 0`, `multisampling = 0`).
    pub fn new(render_state: &egui_wgpu::RenderState) -> Self {
        Self::with_targets(render_state, Some(DEPTH_FORMAT), 1)
    }

    /// Registers the GPU resources for another depth format (`None`: no depth attachment) or
    /// MSAA sample count; both must equal what the egui renderer was created with.
    pub fn with_targets(
        render_state: &egui_wgpu::RenderState,
        depth_format: Option<wgpu::TextureFormat>,
        msaa_samples: u32,
    ) -> Self {
        let id = NEXT_VIEW_ID.fetch_add(1, Ordering::Relaxed);
        {
            let mut renderer = render_state.renderer.write();
            let res = &mut renderer.callback_resources;
            if res.get::<Arm3dResources>().is_none() {
                res.insert(Arm3dResources::new(
                    &render_state.device,
                    render_state.target_format,
                    depth_format,
                    msaa_samples,
                ));
            }
            if let Some(r) = res.get_mut::<Arm3dResources>() {
                r.add_view(&render_state.device, id);
            }
        }
        Self {
            camera: Camera::default(),
            style: None,
            show_reset_button: true,
            id,
            target_srgb: render_state.target_format.is_srgb(),
            frame: Arc::new(Mutex::new(FrameData::default())),
            renderer: render_state.renderer.clone(),
        }
    }

    /// Fills the available space with the view. See [`Arm3dView::ui_sized`].
    pub fn ui(&mut self, ui: &mut egui::Ui, scene: &Scene) -> egui::Response {
        let size = ui.available_size().max(egui::vec2(64.0, 64.0));
        self.ui_sized(ui, scene, size)
    }

    /// Allocates `size`, handles the camera input and adds the paint callback.
    pub fn ui_sized(
        &mut self,
        ui: &mut egui::Ui,
        scene: &Scene,
        size: egui::Vec2,
    ) -> egui::Response {
        let (rect, response) = ui.allocate_exact_size(size, egui::Sense::click_and_drag());
        // eframe clamps the viewport to the screen: frame the camera on what is visible.
        let vis = rect.intersect(ui.ctx().content_rect());
        let aspect = if vis.height() > 0.0 {
            vis.width() / vis.height()
        } else {
            1.0
        };

        camera_input(
            &mut self.camera,
            ui,
            &response,
            vis.height().max(1.0),
            aspect,
        );

        let style = self.style.unwrap_or_else(|| {
            if ui.visuals().dark_mode {
                Style::dark()
            } else {
                Style::light()
            }
        });
        let ppp = ui.ctx().pixels_per_point();
        if let Ok(mut f) = self.frame.lock() {
            let target = Target {
                aspect,
                viewport_px: [vis.width() * ppp, vis.height() * ppp],
                pixels_per_point: ppp,
                srgb: self.target_srgb,
            };
            fill_frame(&mut f, &self.camera, &style, scene, &target);
        }
        ui.painter().add(egui_wgpu::Callback::new_paint_callback(
            rect,
            Arm3dCallback {
                id: self.id,
                frame: self.frame.clone(),
            },
        ));
        // After the callback, so that it is painted on top of the 3D image.
        let clicked = self.show_reset_button && reset_button(ui, rect);
        if clicked {
            self.camera.reset();
            ui.ctx().request_repaint();
        }
        response
    }
}

impl Drop for Arm3dView {
    fn drop(&mut self) {
        // Do not drop a view from inside a paint callback (the renderer is locked there).
        if let Some(res) = self
            .renderer
            .write()
            .callback_resources
            .get_mut::<Arm3dResources>()
        {
            res.remove_view(self.id);
        }
    }
}
