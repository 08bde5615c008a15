//! The uniform block of one view: the Rust mirror of `struct Uniforms` in `shader.wgsl`, field
//! for field, with WGSL's alignment made explicit (`vec3<f32>` and `mat4x4<f32>` align to 16
//! bytes, `vec2<f32>` to 8). The test below checks it against the layout naga computes for the
//! shader, so the two cannot drift apart silently.

use bytemuck::{Pod, Zeroable};

/// 144 bytes, far inside WebGL2's 16 KiB uniform block limit.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub(crate) struct Uniforms {
    /// projection · view, column-major (`[column][row]`), as WGSL's `mat4x4<f32>`.
    pub view_proj: [[f32; 4]; 4],
    /// Eye position (m, world).
    pub eye: [f32; 3],
    /// WGSL pads `eye` to 16 bytes: `light_dir` is a `vec3`, aligned to 16.
    pub _pad_eye: f32,
    /// Unit vector towards the key light.
    pub light_dir: [f32; 3],
    /// Ambient light factor (fills `light_dir`'s 16-byte slot).
    pub ambient: f32,
    /// Viewport size in physical pixels.
    pub viewport_px: [f32; 2],
    /// 1 if the target format is sRGB (the hardware encodes), 0 if the shader encodes.
    pub srgb_target: u32,
    /// WGSL pads to 16 bytes before the `vec4` `bg_top`.
    pub _pad_viewport: u32,
    /// Background gradient, top (sRGB, unmultiplied alpha).
    pub bg_top: [f32; 4],
    /// Background gradient, bottom.
    pub bg_bottom: [f32; 4],
}

/// Size of the block in bytes (the binding's minimum size and the buffer's size).
pub(crate) const UNIFORM_BYTES: u64 = std::mem::size_of::<Uniforms>() as u64;

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use egui_wgpu::wgpu::naga;
    use std::mem::{offset_of, size_of, size_of_val};

    /// (name, byte offset, byte size) of each field of the Rust struct, padding excluded.
    fn rust_fields() -> Vec<(&'static str, usize, usize)> {
        let u = Uniforms::zeroed();
        macro_rules! fields {
            ($($f:ident),*) => {
                vec![$((stringify!($f), offset_of!(Uniforms, $f), size_of_val(&u.$f))),*]
            };
        }
        fields![
            view_proj,
            eye,
            light_dir,
            ambient,
            viewport_px,
            srgb_target,
            bg_top,
            bg_bottom
        ]
    }

    /// (name, byte offset, byte size) of each member of `struct Uniforms` in the shader, and the
    /// struct's size, as naga lays them out.
    fn wgsl_fields() -> (Vec<(String, usize, usize)>, usize) {
        let module =
            naga::front::wgsl::parse_str(include_str!("shader.wgsl")).expect("WGSL parses");
        let mut layouter = naga::proc::Layouter::default();
        layouter.update(module.to_ctx()).expect("layout");
        let (handle, ty) = module
            .types
            .iter()
            .find(|(_, t)| t.name.as_deref() == Some("Uniforms"))
            .expect("struct Uniforms in shader.wgsl");
        let naga::TypeInner::Struct { members, span } = &ty.inner else {
            panic!("Uniforms is not a struct");
        };
        assert_eq!(layouter[handle].size, *span);
        let fields = members
            .iter()
            .map(|m| {
                (
                    m.name.clone().unwrap_or_default(),
                    m.offset as usize,
                    layouter[m.ty].size as usize,
                )
            })
            .collect();
        (fields, *span as usize)
    }

    #[test]
    fn rust_uniforms_match_the_wgsl_layout() {
        let (wgsl, wgsl_size) = wgsl_fields();
        let rust: Vec<(String, usize, usize)> = rust_fields()
            .into_iter()
            .map(|(n, o, s)| (n.to_string(), o, s))
            .collect();
        assert_eq!(rust, wgsl, "(field, offset, size): Rust vs WGSL");
        assert_eq!(size_of::<Uniforms>(), wgsl_size, "struct size");
        assert_eq!(UNIFORM_BYTES, 144);
    }

    #[test]
    fn the_shader_declares_the_block_it_is_bound_with() {
        // The one uniform global is of type Uniforms at group 0, binding 0 (what render.rs binds).
        let module =
            naga::front::wgsl::parse_str(include_str!("shader.wgsl")).expect("WGSL parses");
        let globals: Vec<_> = module
            .global_variables
            .iter()
            .filter(|(_, g)| g.space == naga::AddressSpace::Uniform)
            .map(|(_, g)| {
                (
                    module.types[g.ty].name.clone(),
                    g.binding.as_ref().map(|b| (b.group, b.binding)),
                )
            })
            .collect();
        assert_eq!(globals, vec![(Some("Uniforms".to_string()), Some((0, 0)))]);
    }
}
