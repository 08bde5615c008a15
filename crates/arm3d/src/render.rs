//! GPU side: pipelines and buffers kept in egui_wgpu's `callback_resources`, and the paint
//! callback (`prepare` uploads, `paint` draws).

use std::collections::HashMap;
use std::mem::size_of;
use std::num::NonZeroU64;

use egui_wgpu::wgpu;
use wgpu::util::DeviceExt as _;

use crate::frame::SharedFrame;
use crate::geometry::{Instance, Meshes, Segment, Vertex, MESH_KINDS};
use crate::uniforms::UNIFORM_BYTES;

/// Per-view buffers.
struct ViewGpu {
    uniform: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    instances: wgpu::Buffer,
    instance_cap: u64,
    segments: wgpu::Buffer,
    segment_cap: u64,
    /// (byte offset, count) of each opaque bucket then each ghost bucket.
    draws: [(u64, u32); 2 * MESH_KINDS],
    segment_count: u32,
}

/// Everything the view keeps on the GPU, stored once in `Renderer::callback_resources`.
pub(crate) struct Arm3dResources {
    bind_group_layout: wgpu::BindGroupLayout,
    bg: wgpu::RenderPipeline,
    opaque: wgpu::RenderPipeline,
    ghost: wgpu::RenderPipeline,
    segments: wgpu::RenderPipeline,
    mesh_vertices: wgpu::Buffer,
    mesh_indices: wgpu::Buffer,
    mesh_ranges: [(u32, u32); MESH_KINDS],
    views: HashMap<u64, ViewGpu>,
}

const INSTANCE_BYTES: u64 = size_of::<Instance>() as u64;
const SEGMENT_BYTES: u64 = size_of::<Segment>() as u64;

impl Arm3dResources {
    pub(crate) fn new(
        device: &wgpu::Device,
        target_format: wgpu::TextureFormat,
        depth_format: Option<wgpu::TextureFormat>,
        msaa_samples: u32,
    ) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("smclab_arm3d"),
            source: wgpu::ShaderSource::Wgsl(include_str!("shader.wgsl").into()),
        });
        let bind_group_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("smclab_arm3d_uniforms"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: NonZeroU64::new(UNIFORM_BYTES),
                },
                count: None,
            }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("smclab_arm3d"),
            bind_group_layouts: &[Some(&bind_group_layout)],
            immediate_size: 0,
        });

        let mesh_attrs = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];
        let inst_attrs = wgpu::vertex_attr_array![
            2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4,
            6 => Float32x4, 7 => Float32x4, 8 => Float32x4, 9 => Float32x4
        ];
        let seg_attrs = wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x4, 2 => Float32x4];
        let mesh_buffers = [
            Some(wgpu::VertexBufferLayout {
                array_stride: size_of::<Vertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &mesh_attrs,
            }),
            Some(wgpu::VertexBufferLayout {
                array_stride: INSTANCE_BYTES,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &inst_attrs,
            }),
        ];
        let seg_buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: SEGMENT_BYTES,
            step_mode: wgpu::VertexStepMode::Instance,
            attributes: &seg_attrs,
        })];

        let premultiplied = wgpu::BlendState {
            color: wgpu::BlendComponent {
                src_factor: wgpu::BlendFactor::One,
                dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
                operation: wgpu::BlendOperation::Add,
            },
            alpha: wgpu::BlendComponent {
                src_factor: wgpu::BlendFactor::One,
                dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
                operation: wgpu::BlendOperation::Add,
            },
        };
        let depth = |write: bool, compare: wgpu::CompareFunction| {
            depth_format.map(|format| wgpu::DepthStencilState {
                format,
                depth_write_enabled: Some(write),
                depth_compare: Some(compare),
                stencil: wgpu::StencilState::default(),
                bias: wgpu::DepthBiasState::default(),
            })
        };
        let pipeline = |label: &str,
                        vs: &str,
                        fs: &str,
                        buffers: &[Option<wgpu::VertexBufferLayout<'_>>],
                        topology: wgpu::PrimitiveTopology,
                        cull: Option<wgpu::Face>,
                        blend: Option<wgpu::BlendState>,
                        depth_stencil: Option<wgpu::DepthStencilState>| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some(vs),
                    buffers,
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                },
                primitive: wgpu::PrimitiveState {
                    topology,
                    strip_index_format: None,
                    front_face: wgpu::FrontFace::Ccw,
                    cull_mode: cull,
                    unclipped_depth: false,
                    polygon_mode: wgpu::PolygonMode::Fill,
                    conservative: false,
                },
                depth_stencil,
                multisample: wgpu::MultisampleState {
                    count: msaa_samples.max(1),
                    mask: !0,
                    alpha_to_coverage_enabled: false,
                },
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some(fs),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: target_format,
                        blend,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        use wgpu::CompareFunction::{Always, Less, LessEqual};
        use wgpu::PrimitiveTopology::{TriangleList, TriangleStrip};
        let bg = pipeline(
            "smclab_arm3d_bg",
            "vs_bg",
            "fs_bg",
            &[],
            TriangleList,
            None,
            None,
            depth(false, Always),
        );
        let opaque = pipeline(
            "smclab_arm3d_opaque",
            "vs_mesh",
            "fs_mesh",
            &mesh_buffers,
            TriangleList,
            Some(wgpu::Face::Back),
            None,
            depth(true, Less),
        );
        let ghost = pipeline(
            "smclab_arm3d_ghost",
            "vs_mesh",
            "fs_ghost",
            &mesh_buffers,
            TriangleList,
            Some(wgpu::Face::Back),
            Some(premultiplied),
            depth(false, Less),
        );
        let segments = pipeline(
            "smclab_arm3d_segments",
            "vs_seg",
            "fs_seg",
            &seg_buffers,
            TriangleStrip,
            None,
            Some(premultiplied),
            depth(true, LessEqual),
        );

        let meshes = Meshes::new();
        let mesh_vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("smclab_arm3d_mesh_vertices"),
            contents: bytemuck::cast_slice(&meshes.vertices),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let mesh_indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("smclab_arm3d_mesh_indices"),
            contents: bytemuck::cast_slice(&meshes.indices),
            usage: wgpu::BufferUsages::INDEX,
        });
        Self {
            bind_group_layout,
            bg,
            opaque,
            ghost,
            segments,
            mesh_vertices,
            mesh_indices,
            mesh_ranges: meshes.ranges,
            views: HashMap::new(),
        }
    }

    pub(crate) fn add_view(&mut self, device: &wgpu::Device, id: u64) {
        let uniform = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("smclab_arm3d_uniforms"),
            size: UNIFORM_BYTES,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("smclab_arm3d_uniforms"),
            layout: &self.bind_group_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniform.as_entire_binding(),
            }],
        });
        let instance_cap = 64 * INSTANCE_BYTES;
        let segment_cap = 1024 * SEGMENT_BYTES;
        self.views.insert(
            id,
            ViewGpu {
                uniform,
                bind_group,
                instances: vertex_buffer(device, "smclab_arm3d_instances", instance_cap),
                instance_cap,
                segments: vertex_buffer(device, "smclab_arm3d_segments", segment_cap),
                segment_cap,
                draws: [(0, 0); 2 * MESH_KINDS],
                segment_count: 0,
            },
        );
    }

    pub(crate) fn remove_view(&mut self, id: u64) {
        self.views.remove(&id);
    }
}

fn vertex_buffer(device: &wgpu::Device, label: &str, size: u64) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// Grows to the next power of two (so growth is rare).
fn grown(cap: u64, needed: u64) -> Option<u64> {
    (needed > cap).then(|| needed.next_power_of_two())
}

/// The paint callback of one view for one frame.
pub(crate) struct Arm3dCallback {
    pub id: u64,
    pub frame: SharedFrame,
}

impl egui_wgpu::CallbackTrait for Arm3dCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen_descriptor: &egui_wgpu::ScreenDescriptor,
        _egui_encoder: &mut wgpu::CommandEncoder,
        callback_resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(res) = callback_resources.get_mut::<Arm3dResources>() else {
            return Vec::new();
        };
        if !res.views.contains_key(&self.id) {
            res.add_view(device, self.id);
        }
        let Some(view) = res.views.get_mut(&self.id) else {
            return Vec::new();
        };
        let Ok(frame) = self.frame.lock() else {
            return Vec::new();
        };

        queue.write_buffer(&view.uniform, 0, bytemuck::bytes_of(&frame.uniforms));

        let buckets = frame.opaque.mesh.iter().chain(frame.ghost.mesh.iter());
        let total: u64 = buckets
            .clone()
            .map(|b| b.len() as u64 * INSTANCE_BYTES)
            .sum();
        if let Some(cap) = grown(view.instance_cap, total) {
            view.instances = vertex_buffer(device, "smclab_arm3d_instances", cap);
            view.instance_cap = cap;
        }
        let mut offset = 0u64;
        for (k, b) in buckets.enumerate() {
            let count = b.len() as u32;
            view.draws[k] = (offset, count);
            if count > 0 {
                queue.write_buffer(&view.instances, offset, bytemuck::cast_slice(b));
            }
            offset += b.len() as u64 * INSTANCE_BYTES;
        }

        let seg_bytes = frame.segments.len() as u64 * SEGMENT_BYTES;
        if let Some(cap) = grown(view.segment_cap, seg_bytes) {
            view.segments = vertex_buffer(device, "smclab_arm3d_segments", cap);
            view.segment_cap = cap;
        }
        view.segment_count = frame.segments.len() as u32;
        if view.segment_count > 0 {
            queue.write_buffer(&view.segments, 0, bytemuck::cast_slice(&frame.segments));
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        callback_resources: &egui_wgpu::CallbackResources,
    ) {
        let Some(res) = callback_resources.get::<Arm3dResources>() else {
            return;
        };
        let Some(view) = res.views.get(&self.id) else {
            return;
        };
        pass.set_bind_group(0, &view.bind_group, &[]);

        pass.set_pipeline(&res.bg);
        pass.draw(0..3, 0..1);

        let meshes = |pass: &mut wgpu::RenderPass<'static>, draws: &[(u64, u32)]| {
            pass.set_vertex_buffer(0, res.mesh_vertices.slice(..));
            pass.set_index_buffer(res.mesh_indices.slice(..), wgpu::IndexFormat::Uint32);
            for (k, &(offset, count)) in draws.iter().enumerate() {
                if count == 0 {
                    continue;
                }
                // Offset the instance buffer instead of using a first instance (portable to GL).
                let end = offset + count as u64 * INSTANCE_BYTES;
                pass.set_vertex_buffer(1, view.instances.slice(offset..end));
                let (first, n) = res.mesh_ranges[k];
                pass.draw_indexed(first..first + n, 0, 0..count);
            }
        };

        pass.set_pipeline(&res.opaque);
        meshes(pass, &view.draws[..MESH_KINDS]);

        if view.segment_count > 0 {
            pass.set_pipeline(&res.segments);
            pass.set_vertex_buffer(
                0,
                view.segments
                    .slice(..view.segment_count as u64 * SEGMENT_BYTES),
            );
            pass.draw(0..4, 0..view.segment_count);
        }

        // Translucent arms last, depth-tested but not written.
        if view.draws[MESH_KINDS..].iter().any(|d| d.1 > 0) {
            pass.set_pipeline(&res.ghost);
            meshes(pass, &view.draws[MESH_KINDS..]);
        }
    }
}
