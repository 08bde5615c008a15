//! The shader on WebGL2: validated by naga without optional capabilities and translated to
//! GLSL ES 3.00, as wgpu's GL backend does in the browser.

use egui_wgpu::wgpu::naga;

/// The shader must validate without optional capabilities and translate to GLSL ES 3.00 for
/// WebGL2 (what wgpu's GL backend does in the browser), every entry point.
#[test]
fn shader_translates_for_webgl2() {
    let module = naga::front::wgsl::parse_str(include_str!("../shader.wgsl")).expect("WGSL parses");
    let info = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .expect("validates with no optional capabilities");
    let options = naga::back::glsl::Options {
        version: naga::back::glsl::Version::Embedded {
            version: 300,
            is_webgl: true,
        },
        ..Default::default()
    };
    let mut n = 0;
    for ep in &module.entry_points {
        let pipeline = naga::back::glsl::PipelineOptions {
            shader_stage: ep.stage,
            entry_point: ep.name.clone(),
            multiview: None,
        };
        let mut out = String::new();
        let mut w = naga::back::glsl::Writer::new(
            &mut out,
            &module,
            &info,
            &options,
            &pipeline,
            naga::proc::BoundsCheckPolicies::default(),
        )
        .unwrap_or_else(|e| panic!("{}: {e}", ep.name));
        w.write().unwrap_or_else(|e| panic!("{}: {e}", ep.name));
        assert!(
            out.starts_with("#version 300 es"),
            "{}",
            &out[..40.min(out.len())]
        );
        assert!(
            !out.contains("buffer "),
            "{}: no storage buffers on WebGL2",
            ep.name
        );
        n += 1;
    }
    assert_eq!(n, 7, "vs/fs for mesh, ghost, segments, background");
}
