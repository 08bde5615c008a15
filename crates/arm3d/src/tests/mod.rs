//! Tests that need more than one module: the GPU render and the shader's WebGL2 translation.
//! Native only (wgpu's adapters and naga's GLSL writer).

mod gpu;
mod shader;
