//! CPU-side geometry: unit meshes (cylinder, box, sphere), the arm's parts placed by the core's
//! forward kinematics, the floor grid and decimated end-effector trails. Nothing here touches the
//! GPU, so all of it is unit-tested. The vertex, instance and segment types are `#[repr(C)]` and
//! `Pod`: the GPU buffers are their bytes.

mod arm;
mod floor;
mod instances;
mod lines;
mod mesh;

pub use arm::{dims, push_arm, push_pedestal, PEDESTAL_TOP};
pub use floor::{push_floor, push_grid, FLOOR_HALF};
pub use instances::{Buckets, Instance};
pub use lines::{push_segment, push_trail, Segment, TRAIL_MAX_SEGMENTS, TRAIL_MIN_STEP};
pub use mesh::{MeshKind, Meshes, Vertex, MESH_KINDS};
