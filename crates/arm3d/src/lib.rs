//! # smclab-arm3d: the 3D view of SMC Lab
//!
//! Draws one or more PUMA560 arms (pedestal, shoulder, upper arm, forearm, wrist), placed by
//! [`smclab_core::kinematics::link_frames`] with the real link dimensions, over a floor grid,
//! plus a translucent "ghost" arm at the desired pose and end-effector trails. Drawing is wgpu
//! inside egui through an [`egui_wgpu::CallbackTrait`] paint callback (as egui's
//! `custom3d_wgpu` demo): `prepare` uploads the uniforms and instance buffers, `paint` draws;
//! pipelines and buffers live in the renderer's `callback_resources`.
//!
//! ```ignore
//! // Once, at app creation (cc: &eframe::CreationContext):
//! let view = smclab_arm3d::Arm3dView::new(cc.wgpu_render_state.as_ref().unwrap());
//! // Every frame:
//! let scene = smclab_arm3d::Scene {
//!     arms: vec![
//!         ArmPose { q: [0.0, 0.1, 0.2], color: [0.9, 0.3, 0.2, 1.0], ghost: false },
//!         ArmPose { q: qd, color: [1.0, 1.0, 1.0, 0.35], ghost: true },
//!     ],
//!     trails: vec![Trail { points, color: [0.9, 0.3, 0.2, 1.0] }],
//! };
//! view.ui(ui, &scene); // fills the available space; orbit, zoom, reset built in
//! ```
//!
//! ## Depth buffer: what the app must set
//! The pipelines test and write depth, so the egui render pass must have a depth attachment of
//! the format the pipelines were built for. eframe derives it with
//! `egui_wgpu::depth_format_from_bits(depth_buffer, stencil_buffer)` (the web build always
//! passes stencil 0): 16 → `Depth16Unorm`, 24 → `Depth24Plus`, 24+8 → `Depth24PlusStencil8`,
//! 32 → `Depth32Float`, 32+8 → `Depth32FloatStencil8`. The renderer does not expose its format
//! afterwards, so:
//! - [`Arm3dView::new`] assumes [`DEPTH_FORMAT`] = `Depth32Float`: set
//!   `depth_buffer: smclab_arm3d::DEPTH_BUFFER_BITS` (32) and leave `stencil_buffer` at 0 and
//!   `multisampling` at 0 in `NativeOptions`, and `depth_buffer: 32` in `WebOptions`.
//! - Any other choice: [`Arm3dView::with_targets`] with the same format
//!   (`depth_format_from_bits(bits, stencil)`) and the native `multisampling` count.
//!   `None` draws without a depth test (wrong occlusion, but no validation error).
//!
//! The first view created fixes the formats of the shared pipelines.
//!
//! ## Colours
//! Colours are gamma-space sRGB with unmultiplied alpha, as egui's `Color32` shows them (see
//! [`rgba`]), so an arm matches its plot line. Lighting is done in linear space (Lambert from a
//! fixed key light plus a head light, plus ambient) and encoded for the target format, whether
//! it is an sRGB format or not.
//!
//! ## Portability
//! WebGPU, WebGL2 (wgpu's GL backend) and native Vulkan/GL: one 144-byte uniform block per view,
//! no storage buffers, per-instance vertex attributes (10 attributes in all), absolute `u32`
//! indices (no base vertex), instance ranges selected by offsetting the vertex buffer (no first
//! instance), lines widened to quads in the vertex shader (no wide-line feature).
//!
//! ## Per frame
//! [`Arm3dView::ui`] refills buffers it owns (their capacity is kept); GPU buffers grow by
//! powers of two and are otherwise reused. Trails are decimated to at most
//! [`geometry::TRAIL_MAX_SEGMENTS`] segments each, with points at least
//! [`geometry::TRAIL_MIN_STEP`] apart. An arm with a non-finite joint angle is skipped; a
//! non-finite trail point breaks the trail.

pub mod camera;
pub mod geometry;
mod render;

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use egui_wgpu::wgpu;

pub use camera::Camera;
use geometry::{Buckets, TRAIL_MAX_SEGMENTS, TRAIL_MIN_STEP};
use render::{Arm3dCallback, Arm3dResources, FrameData, SharedFrame};

/// Depth-buffer bits the app should request (`NativeOptions::depth_buffer`,
/// `WebOptions::depth_buffer`) for [`Arm3dView::new`].
pub const DEPTH_BUFFER_BITS: u8 = 32;
/// The depth format [`Arm3dView::new`] builds its pipelines for: what eframe 0.37 creates for
/// `depth_buffer = 32, stencil_buffer = 0`.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// What to draw in one frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    /// Arms, drawn in order; ghosts after all opaque geometry.
    pub arms: Vec<ArmPose>,
    /// End-effector trails (world metres, e.g. from `smclab_core::kinematics::end_effector`).
    pub trails: Vec<Trail>,
}

/// One arm.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmPose {
    /// Joint angles θ1..θ3 (rad), the core's convention. Non-finite: the arm is not drawn.
    pub q: [f64; 3],
    /// sRGB colour, unmultiplied alpha (alpha is ignored for opaque arms).
    pub color: [f32; 4],
    /// Translucent (e.g. the desired pose): alpha blended, drawn last, depth write off. Its
    /// alpha is `color[3]`, or [`GHOST_ALPHA`] if that is 1.
    pub ghost: bool,
}

/// Alpha of a ghost arm whose colour is opaque.
pub const GHOST_ALPHA: f32 = 0.35;

/// One end-effector trail: a polyline in world coordinates (m).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Trail {
    /// Points in order; a non-finite point breaks the line.
    pub points: Vec<[f32; 3]>,
    /// sRGB colour, unmultiplied alpha.
    pub color: [f32; 4],
}

/// egui colour → the `[f32; 4]` (sRGB, unmultiplied alpha) this crate takes.
pub fn rgba(c: egui::Color32) -> [f32; 4] {
    let [r, g, b, a] = c.to_srgba_unmultiplied();
    [
        r as f32 / 255.0,
        g as f32 / 255.0,
        b as f32 / 255.0,
        a as f32 / 255.0,
    ]
}

/// Colours of the surroundings (sRGB).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Style {
    /// Background gradient, top of the view.
    pub background_top: [f32; 4],
    /// Background gradient, bottom of the view.
    pub background_bottom: [f32; 4],
    /// Floor slab.
    pub floor: [f32; 4],
    /// Grid lines every 0.1 m.
    pub grid_minor: [f32; 4],
    /// Grid lines every 0.5 m.
    pub grid_major: [f32; 4],
    /// The fixed pedestal.
    pub pedestal: [f32; 4],
    /// Trail width (points).
    pub trail_width: f32,
}

impl Style {
    /// For egui's dark theme.
    pub fn dark() -> Self {
        Self {
            background_top: [0.13, 0.15, 0.19, 1.0],
            background_bottom: [0.05, 0.055, 0.07, 1.0],
            floor: [0.22, 0.23, 0.26, 1.0],
            grid_minor: [0.36, 0.38, 0.42, 1.0],
            grid_major: [0.52, 0.54, 0.6, 1.0],
            pedestal: [0.55, 0.56, 0.6, 1.0],
            trail_width: 2.5,
        }
    }

    /// For egui's light theme.
    pub fn light() -> Self {
        Self {
            background_top: [0.93, 0.95, 0.98, 1.0],
            background_bottom: [0.78, 0.81, 0.86, 1.0],
            floor: [0.86, 0.87, 0.89, 1.0],
            grid_minor: [0.7, 0.72, 0.76, 1.0],
            grid_major: [0.5, 0.52, 0.57, 1.0],
            pedestal: [0.45, 0.46, 0.5, 1.0],
            trail_width: 2.5,
        }
    }
}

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
        let frame = FrameData::default();
        let mut view = Self {
            camera: Camera::default(),
            style: None,
            show_reset_button: true,
            id,
            frame: Arc::new(Mutex::new(frame)),
            renderer: render_state.renderer.clone(),
        };
        view.set_target_srgb(render_state.target_format.is_srgb());
        view
    }

    fn set_target_srgb(&mut self, srgb: bool) {
        if let Ok(mut f) = self.frame.lock() {
            f.uniforms[26] = if srgb { 1.0 } else { 0.0 };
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
            fill_frame(
                &mut f,
                &self.camera,
                &style,
                scene,
                aspect,
                [vis.width() * ppp, vis.height() * ppp],
                ppp,
            );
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

/// Orbit / pan / zoom / reset from this frame's input over the view's `response`.
fn camera_input(
    cam: &mut Camera,
    ui: &egui::Ui,
    response: &egui::Response,
    height: f32,
    aspect: f32,
) {
    let d = response.drag_delta();
    // Two fingers: pinch zooms (below, through zoom_delta) and the pair's motion pans.
    let touch = ui.input(|i| i.multi_touch());
    if let Some(t) = touch.filter(|_| response.contains_pointer() || response.dragged()) {
        cam.pan(t.translation_delta.x, t.translation_delta.y, height, aspect);
    } else if response.dragged_by(egui::PointerButton::Primary) && !ui.input(|i| i.modifiers.shift)
    {
        cam.orbit(d.x, d.y);
    } else if response.dragged_by(egui::PointerButton::Secondary)
        || response.dragged_by(egui::PointerButton::Middle)
        || response.dragged_by(egui::PointerButton::Primary)
    {
        cam.pan(d.x, d.y, height, aspect);
    }
    if response.double_clicked() {
        cam.reset();
    }
    let mut changed = response.dragged();
    if response.contains_pointer() || response.dragged() {
        let (zoom, scroll) = ui.input(|i| (i.zoom_delta(), i.smooth_scroll_delta.y));
        if zoom != 1.0 {
            cam.zoom_by(zoom);
            changed = true;
        }
        if scroll != 0.0 && response.contains_pointer() {
            cam.zoom_by((scroll * 0.0025).exp());
            // The view used the wheel: do not also scroll an enclosing ScrollArea.
            ui.ctx().input_mut(|i| i.smooth_scroll_delta.y = 0.0);
            changed = true;
        }
    }
    if changed {
        ui.ctx().request_repaint();
    }
}

/// The "Reset view" button in the top-right corner of `rect`, in a child `Ui` that allocates
/// nothing in `ui` (`Ui::put` would move a top-down layout's cursor back up into the view).
fn reset_button(ui: &mut egui::Ui, rect: egui::Rect) -> bool {
    if rect.width() <= 90.0 || rect.height() <= 40.0 {
        return false;
    }
    let r = egui::Rect::from_min_max(
        rect.right_top() + egui::vec2(-96.0, 6.0),
        rect.right_top() + egui::vec2(-6.0, 30.0),
    );
    let mut child = ui.new_child(
        egui::UiBuilder::new()
            .max_rect(r)
            .layout(egui::Layout::right_to_left(egui::Align::Min)),
    );
    child
        .add(egui::Button::new("Reset view").small())
        .on_hover_text("Reset the camera (or double-click the view)")
        .clicked()
}

/// Fills one frame's uniforms, instances and segments (all CPU; reuses the buffers' capacity).
fn fill_frame(
    f: &mut FrameData,
    cam: &Camera,
    style: &Style,
    scene: &Scene,
    aspect: f32,
    viewport_px: [f32; 2],
    ppp: f32,
) {
    let vp = cam.view_proj(aspect);
    let eye = cam.eye(aspect);
    let light = camera::normalize([0.45, -0.55, 0.85]);
    let u = &mut f.uniforms;
    for c in 0..4 {
        u[c * 4..c * 4 + 4].copy_from_slice(&vp[c]);
    }
    u[16..20].copy_from_slice(&[eye[0], eye[1], eye[2], 1.0]);
    u[20..24].copy_from_slice(&[light[0], light[1], light[2], 0.22]);
    u[24] = viewport_px[0].max(1.0);
    u[25] = viewport_px[1].max(1.0);
    // u[26]: sRGB target flag, set at creation.
    u[28..32].copy_from_slice(&style.background_top);
    u[32..36].copy_from_slice(&style.background_bottom);

    f.opaque.clear();
    f.ghost.clear();
    f.segments.clear();
    geometry::push_floor(&mut f.opaque, style.floor);
    geometry::push_pedestal(&mut f.opaque, style.pedestal);
    let mut n_opaque = 0usize;
    for arm in &scene.arms {
        if arm.ghost {
            let a = if arm.color[3] >= 0.999 {
                GHOST_ALPHA
            } else {
                arm.color[3].clamp(0.02, 0.95)
            };
            let c = [arm.color[0], arm.color[1], arm.color[2], a];
            geometry::push_arm(&mut f.ghost, &arm.q, c, 1.06);
        } else {
            let c = [arm.color[0], arm.color[1], arm.color[2], 1.0];
            // Coincident arms (tiny tracking errors) would z-fight: each later one is a hair larger.
            if geometry::push_arm(&mut f.opaque, &arm.q, c, 1.0 + 0.012 * n_opaque as f64) {
                n_opaque += 1;
            }
        }
    }
    geometry::push_grid(
        &mut f.segments,
        style.grid_minor,
        style.grid_major,
        ppp.max(1.0),
    );
    for t in &scene.trails {
        geometry::push_trail(
            &mut f.segments,
            &t.points,
            TRAIL_MIN_STEP,
            TRAIL_MAX_SEGMENTS,
            style.trail_width * ppp,
            t.color,
        );
    }
}

/// Clears `buckets` (for tests and tools that want the raw instance data of a scene).
#[doc(hidden)]
pub fn scene_instances(scene: &Scene) -> (Buckets, Buckets, Vec<f32>) {
    let mut f = FrameData::default();
    fill_frame(
        &mut f,
        &Camera::default(),
        &Style::dark(),
        scene,
        1.5,
        [800.0, 600.0],
        1.0,
    );
    (f.opaque, f.ghost, f.segments)
}

#[cfg(test)]
mod tests {
    use super::*;
    use geometry::MeshKind;

    #[test]
    fn scene_skips_non_finite_arms_and_separates_ghosts() {
        let scene = Scene {
            arms: vec![
                ArmPose {
                    q: [0.0; 3],
                    color: [1.0, 0.0, 0.0, 1.0],
                    ghost: false,
                },
                ArmPose {
                    q: [f64::NAN, 0.0, 0.0],
                    color: [0.0, 1.0, 0.0, 1.0],
                    ghost: false,
                },
                ArmPose {
                    q: [0.1, 0.2, 0.3],
                    color: [1.0, 1.0, 1.0, 1.0],
                    ghost: true,
                },
            ],
            trails: vec![Trail {
                points: vec![[0.0, 0.0, 1.0], [0.1, 0.0, 1.0]],
                color: [1.0; 4],
            }],
        };
        let (opaque, ghost, segs) = scene_instances(&scene);
        let one_arm = {
            let mut b = Buckets::default();
            geometry::push_arm(&mut b, &[0.0; 3], [1.0; 4], 1.0);
            b
        };
        // Floor (cube) + pedestal (2 cylinders) + one arm.
        assert_eq!(
            opaque.count(MeshKind::Cube),
            1 + one_arm.count(MeshKind::Cube)
        );
        assert_eq!(
            opaque.count(MeshKind::Cylinder),
            2 + one_arm.count(MeshKind::Cylinder)
        );
        assert_eq!(
            ghost.count(MeshKind::Cylinder),
            one_arm.count(MeshKind::Cylinder)
        );
        // Ghost alpha defaults for an opaque colour.
        let g = &ghost.mesh[MeshKind::Cube as usize];
        assert_eq!(g[geometry::INSTANCE_FLOATS - 1], GHOST_ALPHA);
        let mut grid = Vec::new();
        geometry::push_grid(&mut grid, [0.0; 4], [0.0; 4], 1.0);
        assert_eq!(segs.len(), grid.len() + geometry::SEGMENT_FLOATS);
        assert!(opaque
            .mesh
            .iter()
            .chain(ghost.mesh.iter())
            .flatten()
            .all(|x| x.is_finite()));
    }

    #[test]
    fn reset_button_leaves_the_layout_below_the_view() {
        let ctx = egui::Context::default();
        let mut below = None;
        let mut view_rect = None;
        let mut out = ctx.run_ui(Default::default(), |ui| {
            let (rect, _) =
                ui.allocate_exact_size(egui::vec2(300.0, 200.0), egui::Sense::click_and_drag());
            reset_button(ui, rect);
            below = Some(ui.label("next").rect);
            view_rect = Some(rect);
        });
        out.textures_delta.clear();
        let (below, view_rect) = (
            below.unwrap_or(egui::Rect::NOTHING),
            view_rect.unwrap_or(egui::Rect::NOTHING),
        );
        assert!(
            below.top() >= view_rect.bottom(),
            "next widget at {below:?}, view {view_rect:?}"
        );
    }

    /// Runs frames of a 300×200 view at the origin, feeding `events` one frame each.
    fn drive(cam: &mut Camera, frames: Vec<Vec<egui::Event>>) {
        let ctx = egui::Context::default();
        for events in frames {
            let input = egui::RawInput {
                screen_rect: Some(egui::Rect::from_min_size(
                    egui::Pos2::ZERO,
                    egui::vec2(400.0, 300.0),
                )),
                events,
                ..Default::default()
            };
            let mut out = ctx.run_ui(input, |ui| {
                let (rect, response) =
                    ui.allocate_exact_size(egui::vec2(300.0, 200.0), egui::Sense::click_and_drag());
                camera_input(cam, ui, &response, rect.height(), 1.5);
            });
            out.textures_delta.clear();
        }
    }

    #[test]
    fn drag_orbits_and_wheel_zooms() {
        let at = |x: f32, y: f32| egui::Event::PointerMoved(egui::pos2(x, y));
        let button = |x: f32, y: f32, pressed: bool| egui::Event::PointerButton {
            pos: egui::pos2(x, y),
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: Default::default(),
        };
        let mut cam = Camera::default();
        drive(
            &mut cam,
            vec![
                vec![at(100.0, 100.0)],
                vec![button(100.0, 100.0, true)],
                vec![at(120.0, 110.0)],
                vec![at(160.0, 120.0)],
                vec![button(160.0, 120.0, false)],
            ],
        );
        assert!(
            cam.yaw != Camera::default().yaw && cam.pitch > Camera::default().pitch,
            "{cam:?}"
        );
        assert_eq!(cam.zoom, 1.0);

        let mut cam = Camera::default();
        let wheel = egui::Event::MouseWheel {
            unit: egui::MouseWheelUnit::Point,
            delta: egui::vec2(0.0, 120.0),
            phase: egui::TouchPhase::Move,
            source: egui::MouseWheelSource::Wheel,
            modifiers: Default::default(),
        };
        drive(
            &mut cam,
            vec![
                vec![at(100.0, 100.0)],
                vec![wheel.clone()],
                vec![],
                vec![],
                vec![],
                vec![],
            ],
        );
        assert!(cam.zoom < 1.0, "wheel up zooms in: {cam:?}");
        // Outside the view the wheel does nothing.
        let mut cam = Camera::default();
        drive(
            &mut cam,
            vec![vec![at(350.0, 250.0)], vec![wheel], vec![], vec![]],
        );
        assert_eq!(cam.zoom, 1.0);
    }

    #[test]
    fn rgba_unmultiplies() {
        let c = rgba(egui::Color32::from_rgba_unmultiplied(255, 128, 0, 128));
        assert!((c[0] - 1.0).abs() < 0.02 && (c[1] - 0.5).abs() < 0.02 && c[2] == 0.0);
        assert!((c[3] - 128.0 / 255.0).abs() < 1e-6);
    }
}

/// Renders a scene offscreen through the real pipelines and the callback's `prepare`/`paint`, on
/// whatever adapter wgpu finds (lavapipe/llvmpipe on CI), with WebGL2's limits. Skips (passes
/// with a note) when the machine has no adapter.
#[cfg(all(test, not(target_arch = "wasm32")))]
mod gpu_tests {
    use super::*;
    use egui_wgpu::CallbackTrait as _;

    fn block_on<F: std::future::Future>(f: F) -> F::Output {
        let mut f = std::pin::pin!(f);
        let mut cx = std::task::Context::from_waker(std::task::Waker::noop());
        loop {
            if let std::task::Poll::Ready(v) = f.as_mut().poll(&mut cx) {
                return v;
            }
            std::thread::yield_now();
        }
    }

    const W: u32 = 320;
    const H: u32 = 240;

    /// Returns RGBA8 pixels, or None without an adapter.
    fn render(scene: &Scene, camera: &Camera) -> Option<Vec<u8>> {
        let instance =
            wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
        let adapter =
            block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default())).ok()?;
        eprintln!("gpu test adapter: {:?}", adapter.get_info());
        let (device, queue) = block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("arm3d test"),
            required_limits:
                wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits()),
            ..Default::default()
        }))
        .ok()?;
        let format = wgpu::TextureFormat::Rgba8Unorm;
        let tex = |format, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: None,
                size: wgpu::Extent3d {
                    width: W,
                    height: H,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let color = tex(
            format,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        );
        let depth = tex(DEPTH_FORMAT, wgpu::TextureUsages::RENDER_ATTACHMENT);
        let mut res = egui_wgpu::CallbackResources::default();
        res.insert(render::Arm3dResources::new(
            &device,
            format,
            Some(DEPTH_FORMAT),
            1,
        ));

        let frame: SharedFrame = Arc::new(Mutex::new(FrameData::default()));
        if let Ok(mut f) = frame.lock() {
            fill_frame(
                &mut f,
                camera,
                &Style::dark(),
                scene,
                W as f32 / H as f32,
                [W as f32, H as f32],
                1.0,
            );
        }
        let cb = Arm3dCallback { id: 7, frame };
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: [W, H],
            pixels_per_point: 1.0,
        };
        cb.prepare(&device, &queue, &screen, &mut encoder, &mut res);
        {
            let cv = color.create_view(&Default::default());
            let dv = depth.create_view(&Default::default());
            let mut pass = encoder
                .begin_render_pass(&wgpu::RenderPassDescriptor {
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: &cv,
                        depth_slice: None,
                        resolve_target: None,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color::RED),
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                        view: &dv,
                        depth_ops: Some(wgpu::Operations {
                            load: wgpu::LoadOp::Clear(1.0),
                            store: wgpu::StoreOp::Store,
                        }),
                        stencil_ops: None,
                    }),
                    ..Default::default()
                })
                .forget_lifetime();
            pass.set_viewport(0.0, 0.0, W as f32, H as f32, 0.0, 1.0);
            let rect = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(W as f32, H as f32));
            let info = egui::PaintCallbackInfo {
                viewport: rect,
                clip_rect: rect,
                pixels_per_point: 1.0,
                screen_size_px: [W, H],
            };
            cb.paint(info, &mut pass, &res);
        }
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: None,
            size: (W * H * 4) as u64,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        encoder.copy_texture_to_buffer(
            color.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(W * 4),
                    rows_per_image: Some(H),
                },
            },
            wgpu::Extent3d {
                width: W,
                height: H,
                depth_or_array_layers: 1,
            },
        );
        queue.submit([encoder.finish()]);
        readback.map_async(wgpu::MapMode::Read, .., |r| r.expect("map"));
        device
            .poll(wgpu::PollType::Wait {
                submission_index: None,
                timeout: None,
            })
            .expect("poll");
        let data = readback.get_mapped_range(..).expect("mapped").to_vec();
        Some(data)
    }

    fn pixel(img: &[u8], cam: &Camera, p: [f32; 3]) -> [u8; 3] {
        let c = camera::transform_point(&cam.view_proj(W as f32 / H as f32), p);
        let x = ((c[0] / c[3] + 1.0) * 0.5 * W as f32) as usize;
        let y = ((1.0 - c[1] / c[3]) * 0.5 * H as f32) as usize;
        let i = (y.min(H as usize - 1) * W as usize + x.min(W as usize - 1)) * 4;
        [img[i], img[i + 1], img[i + 2]]
    }

    #[test]
    fn renders_a_shaded_depth_tested_arm() {
        let green = [0.1, 0.85, 0.2, 1.0];
        let scene = Scene {
            arms: vec![
                ArmPose {
                    q: [0.0; 3],
                    color: green,
                    ghost: false,
                },
                ArmPose {
                    q: [0.0, f64::NAN, 0.0],
                    color: [1.0, 0.0, 1.0, 1.0],
                    ghost: false,
                },
            ],
            trails: vec![],
        };
        let cam = Camera::default();
        let Some(img) = render(&scene, &cam) else {
            eprintln!("no wgpu adapter on this machine: GPU test skipped");
            return;
        };
        // The clear colour (red) is fully covered by the background gradient.
        assert!(
            img.chunks(4)
                .all(|p| !(p[0] > 200 && p[1] < 50 && p[2] < 50)),
            "background not drawn"
        );
        // Upper-arm middle and forearm middle are the arm's green.
        for p in [[0.216, 0.2435, 0.6718], [0.42, 0.15, 0.89]] {
            let c = pixel(&img, &cam, p);
            assert!(c[1] > c[0] + 40 && c[1] > c[2] + 40, "{p:?} -> {c:?}");
        }
        // Depth test: the pedestal hides the floor drawn after it (pedestal is brighter grey).
        let ped = pixel(&img, &cam, [0.0, -0.05, 0.3]);
        let floor = pixel(&img, &cam, [0.6, -0.6, 0.0]);
        assert!(
            ped[0] as i32 > floor[0] as i32 + 40,
            "pedestal {ped:?} vs floor {floor:?}"
        );
        // Shading: the green pixels are not one flat colour.
        let greens: Vec<u8> = img
            .chunks(4)
            .filter(|p| p[1] as i32 > p[0] as i32 + 30 && p[1] as i32 > p[2] as i32 + 30)
            .map(|p| p[1])
            .collect();
        assert!(greens.len() > 500, "{} green pixels", greens.len());
        let (lo, hi) = (
            greens.iter().min().copied().unwrap_or(0),
            greens.iter().max().copied().unwrap_or(0),
        );
        assert!(hi as i32 - lo as i32 > 60, "flat shading: green {lo}..{hi}");
        // The NaN arm (magenta) is not drawn.
        assert!(
            !img.chunks(4).any(|p| p[0] > 150 && p[2] > 150 && p[1] < 60),
            "non-finite arm drawn"
        );
    }
}
