// SMC Lab 3D view. One uniform block (WebGL2-safe: no storage buffers, 144 bytes), instanced
// meshes, screen-space-width line segments and a background gradient.

// Mirrored field for field by `Uniforms` in uniforms.rs (a test compares the two layouts).
struct Uniforms {
    view_proj: mat4x4<f32>,
    eye: vec3<f32>,
    // Unit vector towards the key light.
    light_dir: vec3<f32>,
    ambient: f32,
    // Viewport size in physical pixels.
    viewport_px: vec2<f32>,
    // 1 if the target is an sRGB format (the hardware encodes), 0 if the shader must.
    srgb_target: u32,
    bg_top: vec4<f32>,
    bg_bottom: vec4<f32>,
};

@group(0) @binding(0) var<uniform> u: Uniforms;

fn srgb_to_linear(c: vec3<f32>) -> vec3<f32> {
    let lo = c / 12.92;
    let hi = pow((c + vec3<f32>(0.055)) / 1.055, vec3<f32>(2.4));
    return select(hi, lo, c <= vec3<f32>(0.04045));
}

fn linear_to_srgb(c: vec3<f32>) -> vec3<f32> {
    let x = clamp(c, vec3<f32>(0.0), vec3<f32>(1.0));
    let lo = x * 12.92;
    let hi = 1.055 * pow(x, vec3<f32>(1.0 / 2.4)) - vec3<f32>(0.055);
    return select(hi, lo, x <= vec3<f32>(0.0031308));
}

// Linear colour → what the target expects, premultiplied by alpha (egui's blending convention).
fn encode(lin: vec3<f32>, a: f32) -> vec4<f32> {
    var c = lin;
    if (u.srgb_target == 0u) {
        c = linear_to_srgb(lin);
    }
    return vec4<f32>(c * a, a);
}

// ---------------------------------------------------------------------------------------------
// Meshes

struct MeshIn {
    @location(0) pos: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) m0: vec4<f32>,
    @location(3) m1: vec4<f32>,
    @location(4) m2: vec4<f32>,
    @location(5) m3: vec4<f32>,
    @location(6) n0: vec4<f32>,
    @location(7) n1: vec4<f32>,
    @location(8) n2: vec4<f32>,
    @location(9) color: vec4<f32>,
};

struct MeshOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
};

@vertex
fn vs_mesh(v: MeshIn) -> MeshOut {
    let model = mat4x4<f32>(v.m0, v.m1, v.m2, v.m3);
    let nmat = mat3x3<f32>(v.n0.xyz, v.n1.xyz, v.n2.xyz);
    let world = model * vec4<f32>(v.pos, 1.0);
    var out: MeshOut;
    out.clip = u.view_proj * world;
    out.world = world.xyz;
    out.normal = nmat * v.normal;
    out.color = v.color;
    return out;
}

fn shade(f: MeshOut) -> vec3<f32> {
    let n = normalize(f.normal);
    let to_eye = normalize(u.eye - f.world);
    let key = max(dot(n, u.light_dir), 0.0);
    let head = max(dot(n, to_eye), 0.0);
    let k = u.ambient + 0.62 * key + 0.28 * head;
    return srgb_to_linear(f.color.rgb) * k;
}

@fragment
fn fs_mesh(f: MeshOut) -> @location(0) vec4<f32> {
    return encode(shade(f), 1.0);
}

@fragment
fn fs_ghost(f: MeshOut) -> @location(0) vec4<f32> {
    return encode(shade(f), f.color.a);
}

// ---------------------------------------------------------------------------------------------
// Line segments: one instance per segment, a 4-vertex strip widened in screen space.

struct SegIn {
    @builtin(vertex_index) vi: u32,
    // xyz: start, w: width in physical pixels.
    @location(0) p0: vec4<f32>,
    @location(1) p1: vec4<f32>,
    @location(2) color: vec4<f32>,
};

struct SegOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
};

@vertex
fn vs_seg(v: SegIn) -> SegOut {
    var out: SegOut;
    out.color = v.color;
    let c0 = u.view_proj * vec4<f32>(v.p0.xyz, 1.0);
    let c1 = u.view_proj * vec4<f32>(v.p1.xyz, 1.0);
    if (c0.w < 1e-4 || c1.w < 1e-4) {
        // Behind the eye: collapse (zero-area strip).
        out.clip = vec4<f32>(2.0, 2.0, 2.0, 1.0);
        return out;
    }
    let half_vp = 0.5 * max(u.viewport_px, vec2<f32>(1.0));
    let s0 = c0.xy / c0.w * half_vp;
    let s1 = c1.xy / c1.w * half_vp;
    var d = s1 - s0;
    let len = length(d);
    if (len < 1e-4) {
        d = vec2<f32>(1.0, 0.0);
    } else {
        d = d / len;
    }
    let nrm = vec2<f32>(-d.y, d.x);
    let end = f32(v.vi / 2u);
    let side = f32(v.vi % 2u) * 2.0 - 1.0;
    let hw = 0.5 * v.p0.w;
    let off = nrm * side * hw + d * (end * 2.0 - 1.0) * hw;
    var c = c0;
    if (end > 0.5) {
        c = c1;
    }
    out.clip = vec4<f32>(c.xy + off / half_vp * c.w, c.z, c.w);
    return out;
}

@fragment
fn fs_seg(f: SegOut) -> @location(0) vec4<f32> {
    return encode(srgb_to_linear(f.color.rgb), f.color.a);
}

// ---------------------------------------------------------------------------------------------
// Background: one triangle covering the viewport, a vertical gradient.

struct BgOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) t: f32,
};

@vertex
fn vs_bg(@builtin(vertex_index) vi: u32) -> BgOut {
    var out: BgOut;
    let x = f32(i32(vi & 1u) * 4 - 1);
    let y = f32(i32(vi & 2u) * 2 - 1);
    out.clip = vec4<f32>(x, y, 1.0, 1.0);
    out.t = 0.5 * (y + 1.0);
    return out;
}

@fragment
fn fs_bg(f: BgOut) -> @location(0) vec4<f32> {
    let top = srgb_to_linear(u.bg_top.rgb);
    let bottom = srgb_to_linear(u.bg_bottom.rgb);
    return encode(mix(bottom, top, clamp(f.t, 0.0, 1.0)), 1.0);
}
