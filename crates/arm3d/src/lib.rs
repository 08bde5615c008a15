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
//! ## Layout
//! [`view`](Arm3dView) (the widget) → `input` (camera from egui input) and `frame` (one frame on
//! the CPU: `#[repr(C)]` `Pod` uniforms mirroring the shader's block, mesh instances from
//! [`geometry`], line segments) → `render` (pipelines, buffers, the paint callback). The crate's
//! README has the file map.
//!
//! ## Per frame
//! [`Arm3dView::ui`] refills buffers it owns (their capacity is kept); GPU buffers grow by
//! powers of two and are otherwise reused. Trails are decimated to at most
//! [`geometry::TRAIL_MAX_SEGMENTS`] segments each, with points at least
//! [`geometry::TRAIL_MIN_STEP`] apart. An arm with a non-finite joint angle is skipped; a
//! non-finite trail point breaks the trail.

pub mod camera;
mod frame;
pub mod geometry;
mod input;
mod render;
mod scene;
mod style;
mod uniforms;
mod view;

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests;

pub use camera::Camera;
#[doc(hidden)]
pub use frame::scene_instances;
pub use scene::{rgba, ArmPose, Scene, Trail, GHOST_ALPHA};
pub use style::Style;
pub use view::{Arm3dView, DEPTH_BUFFER_BITS, DEPTH_FORMAT};
