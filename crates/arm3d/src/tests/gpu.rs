//! Renders a scene offscreen through the real pipelines and the callback's `prepare`/`paint`, on
//! whatever adapter wgpu finds (Mesa's lavapipe on CI), with WebGL2's limits. Skips (passes
//! with a note) when the machine has no adapter.

use std::sync::{Arc, Mutex};

use egui_wgpu::wgpu;
use egui_wgpu::CallbackTrait as _;
use nalgebra::Point3;

use crate::frame::{fill_frame, FrameData, SharedFrame, Target};
use crate::render::{Arm3dCallback, Arm3dResources};
use crate::{ArmPose, Camera, Scene, Style, DEPTH_FORMAT};

const W: u32 = 320;
const H: u32 = 240;

/// Returns RGBA8 pixels, or None without an adapter.
fn render(scene: &Scene, camera: &Camera) -> Option<Vec<u8>> {
    let instance =
        wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
    let adapter =
        pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default()))
            .ok()?;
    eprintln!("gpu test adapter: {:?}", adapter.get_info());
    let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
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
    res.insert(Arm3dResources::new(&device, format, Some(DEPTH_FORMAT), 1));

    let target = Target {
        aspect: W as f32 / H as f32,
        viewport_px: [W as f32, H as f32],
        pixels_per_point: 1.0,
        srgb: format.is_srgb(),
    };
    let mut f = FrameData::default();
    fill_frame(&mut f, camera, &Style::dark(), scene, &target);
    let frame: SharedFrame = Arc::new(Mutex::new(f));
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
    let c = cam.view_proj(W as f32 / H as f32) * Point3::from(p).to_homogeneous();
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
