//! One frame on the CPU: the uniforms, the mesh instances and the line segments a view hands to
//! its paint callback, filled from the camera, the style and the scene.

use std::sync::{Arc, Mutex};

use nalgebra::Vector3;

use crate::camera::Camera;
use crate::geometry::{self, Buckets, Segment, TRAIL_MAX_SEGMENTS, TRAIL_MIN_STEP};
use crate::scene::{Scene, GHOST_ALPHA};
use crate::style::Style;
use crate::uniforms::Uniforms;

/// What one view hands to the GPU each frame. Filled by `Arm3dView::ui` (reusing capacity),
/// read by the callback's `prepare`.
#[derive(Default)]
pub(crate) struct FrameData {
    pub uniforms: Uniforms,
    pub opaque: Buckets,
    pub ghost: Buckets,
    pub segments: Vec<Segment>,
}

/// The frame shared between a view (writes in `ui`) and its paint callback (reads in `prepare`).
pub(crate) type SharedFrame = Arc<Mutex<FrameData>>;

/// Direction towards the key light (world), before normalisation.
const LIGHT_DIR: [f32; 3] = [0.45, -0.55, 0.85];
/// Ambient light factor.
const AMBIENT: f32 = 0.22;

/// Where the frame is drawn.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Target {
    /// Width / height of the visible part of the view.
    pub aspect: f32,
    /// Its size in physical pixels.
    pub viewport_px: [f32; 2],
    /// Physical pixels per point.
    pub pixels_per_point: f32,
    /// The target format is sRGB (the hardware encodes the output).
    pub srgb: bool,
}

/// Fills one frame's uniforms, instances and segments (all CPU; reuses the buffers' capacity).
pub(crate) fn fill_frame(
    f: &mut FrameData,
    cam: &Camera,
    style: &Style,
    scene: &Scene,
    target: &Target,
) {
    let ppp = target.pixels_per_point;
    f.uniforms = Uniforms {
        view_proj: cam.view_proj(target.aspect).into(),
        eye: cam.eye(target.aspect).into(),
        light_dir: Vector3::from(LIGHT_DIR).normalize().into(),
        ambient: AMBIENT,
        viewport_px: target.viewport_px.map(|x| x.max(1.0)),
        srgb_target: target.srgb.into(),
        bg_top: style.background_top,
        bg_bottom: style.background_bottom,
        ..Uniforms::default()
    };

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

/// The raw instance data of a scene under the default camera and dark style (opaque, ghost,
/// segments), for tests and tools.
#[doc(hidden)]
pub fn scene_instances(scene: &Scene) -> (Buckets, Buckets, Vec<Segment>) {
    let mut f = FrameData::default();
    let target = Target {
        aspect: 1.5,
        viewport_px: [800.0, 600.0],
        pixels_per_point: 1.0,
        srgb: false,
    };
    fill_frame(&mut f, &Camera::default(), &Style::dark(), scene, &target);
    (f.opaque, f.ghost, f.segments)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Instance, MeshKind};
    use crate::scene::{ArmPose, Trail};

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
        assert_eq!(g[0].color[3], GHOST_ALPHA);
        let mut grid = Vec::new();
        geometry::push_grid(&mut grid, [0.0; 4], [0.0; 4], 1.0);
        assert_eq!(segs.len(), grid.len() + 1);
        assert!(opaque
            .mesh
            .iter()
            .chain(ghost.mesh.iter())
            .flat_map(|b| bytemuck::cast_slice::<Instance, f32>(b.as_slice()))
            .all(|x| x.is_finite()));
    }

    #[test]
    fn uniforms_follow_camera_style_and_target() {
        let cam = Camera::default();
        let style = Style::light();
        let mut f = FrameData::default();
        let target = Target {
            aspect: 2.0,
            viewport_px: [640.0, 0.0],
            pixels_per_point: 2.0,
            srgb: true,
        };
        fill_frame(&mut f, &cam, &style, &Scene::default(), &target);
        let u = f.uniforms;
        let vp: nalgebra::Matrix4<f32> = u.view_proj.into();
        assert_eq!(vp, cam.view_proj(2.0));
        assert_eq!(nalgebra::Point3::from(u.eye), cam.eye(2.0));
        assert!((Vector3::from(u.light_dir).norm() - 1.0).abs() < 1e-6);
        assert!(u.light_dir[2] > 0.5, "the key light is above");
        assert_eq!(u.viewport_px, [640.0, 1.0], "clamped to a pixel");
        assert_eq!(u.srgb_target, 1);
        assert_eq!(
            (u.bg_top, u.bg_bottom),
            (style.background_top, style.background_bottom)
        );
        fill_frame(
            &mut f,
            &cam,
            &style,
            &Scene::default(),
            &Target {
                srgb: false,
                ..target
            },
        );
        assert_eq!(f.uniforms.srgb_target, 0);
    }
}
