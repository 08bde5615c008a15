//! Orbit camera: yaw/pitch about a target point, distance fitted to the viewport, z up.

use nalgebra::{Matrix4, Point3, Vector3};

/// Default point the camera looks at (m, world frame: z up, origin on the floor below the
/// shoulder): the middle of the space the arm can reach above the floor (shoulder 0.67 m,
/// reach 0.86 m).
pub const DEFAULT_TARGET: Point3<f32> = Point3::new(0.0, 0.05, 0.72);
/// Default azimuth (rad): the camera sits on the −y side, slightly towards +x, so that the upper
/// arm (along +x at q = 0) points to the right of the screen.
pub const DEFAULT_YAW: f32 = -1.25;
/// Default elevation (rad) above the horizontal.
pub const DEFAULT_PITCH: f32 = 0.3;
/// Default vertical field of view (rad).
pub const DEFAULT_FOV_Y: f32 = 0.70;
/// Radius (m) of the sphere around the target that the default camera keeps in view.
pub const FRAME_RADIUS: f32 = 0.92;

/// An orbit camera. `zoom` multiplies the distance that fits [`FRAME_RADIUS`] into the
/// viewport, so the default view frames the arm at any aspect ratio (a phone's portrait too).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Point orbited around (m, world).
    pub target: Point3<f32>,
    /// Azimuth (rad) of the eye about the world z axis, measured from +x.
    pub yaw: f32,
    /// Elevation (rad) of the eye above the target's horizontal plane.
    pub pitch: f32,
    /// Distance multiplier: 1 frames the arm, < 1 is closer.
    pub zoom: f32,
    /// Vertical field of view (rad).
    pub fov_y: f32,
}

impl Default for Camera {
    fn default() -> Self {
        Self {
            target: DEFAULT_TARGET,
            yaw: DEFAULT_YAW,
            pitch: DEFAULT_PITCH,
            zoom: 1.0,
            fov_y: DEFAULT_FOV_Y,
        }
    }
}

/// Limits of the interactive camera.
pub const PITCH_LIMITS: (f32, f32) = (-0.6, 1.52);
/// Limits of [`Camera::zoom`].
pub const ZOOM_LIMITS: (f32, f32) = (0.12, 8.0);

impl Camera {
    /// Back to the default view.
    pub fn reset(&mut self) {
        *self = Self::default();
    }

    /// Distance from target to eye for a viewport of this aspect ratio (width / height).
    pub fn distance(&self, aspect: f32) -> f32 {
        let aspect = sane_aspect(aspect);
        let half_y = 0.5 * self.fov_y;
        let half_x = (aspect * half_y.tan()).atan();
        FRAME_RADIUS / half_y.min(half_x).sin() * self.zoom
    }

    /// Unit vector from the target towards the eye.
    pub fn back(&self) -> Vector3<f32> {
        let (sp, cp) = self.pitch.sin_cos();
        let (sy, cy) = self.yaw.sin_cos();
        Vector3::new(cp * cy, cp * sy, sp)
    }

    /// Eye position (m, world).
    pub fn eye(&self, aspect: f32) -> Point3<f32> {
        self.target + self.back() * self.distance(aspect)
    }

    /// Camera right and up unit vectors in world coordinates.
    pub fn right_up(&self) -> (Vector3<f32>, Vector3<f32>) {
        let f = -self.back();
        // Looking straight up or down (only if `pitch` is set to ±π/2 by hand) leaves f × z
        // undefined: take the right vector the yaw gives at any other pitch.
        let right = f
            .cross(&Vector3::z())
            .try_normalize(f32::EPSILON)
            .unwrap_or_else(|| Vector3::new(-self.yaw.sin(), self.yaw.cos(), 0.0));
        let up = right.cross(&f);
        (right, up)
    }

    /// Near and far clip distances for this aspect ratio.
    pub fn near_far(&self, aspect: f32) -> (f32, f32) {
        let d = self.distance(aspect);
        (0.02 * d, 20.0 * d + 10.0)
    }

    /// View matrix (world → eye), right-handed, looking down −z of the eye frame.
    pub fn view(&self, aspect: f32) -> Matrix4<f32> {
        let eye = self.eye(aspect).coords;
        let b = self.back();
        let (r, u) = self.right_up();
        Matrix4::from_row_slice(&[
            r.x,
            r.y,
            r.z,
            -r.dot(&eye), //
            u.x,
            u.y,
            u.z,
            -u.dot(&eye), //
            b.x,
            b.y,
            b.z,
            -b.dot(&eye), //
            0.0,
            0.0,
            0.0,
            1.0,
        ])
    }

    /// Perspective projection with wgpu's clip depth range 0..1 (near → 0, far → 1), unlike
    /// nalgebra's `Perspective3` (OpenGL's −1..1).
    pub fn projection(&self, aspect: f32) -> Matrix4<f32> {
        let aspect = sane_aspect(aspect);
        let (n, far) = self.near_far(aspect);
        let f = 1.0 / (0.5 * self.fov_y).tan();
        Matrix4::from_row_slice(&[
            f / aspect,
            0.0,
            0.0,
            0.0, //
            0.0,
            f,
            0.0,
            0.0, //
            0.0,
            0.0,
            far / (n - far),
            n * far / (n - far), //
            0.0,
            0.0,
            -1.0,
            0.0,
        ])
    }

    /// projection · view.
    pub fn view_proj(&self, aspect: f32) -> Matrix4<f32> {
        self.projection(aspect) * self.view(aspect)
    }

    /// Orbit by a drag of (dx, dy) points.
    pub fn orbit(&mut self, dx: f32, dy: f32) {
        self.yaw -= dx * 0.008;
        self.yaw = self.yaw.rem_euclid(std::f32::consts::TAU);
        self.pitch = (self.pitch + dy * 0.008).clamp(PITCH_LIMITS.0, PITCH_LIMITS.1);
    }

    /// Pan the target by a drag of (dx, dy) points in a viewport `height` points tall.
    pub fn pan(&mut self, dx: f32, dy: f32, height: f32, aspect: f32) {
        let height = height.max(1.0);
        let scale = 2.0 * self.distance(aspect) * (0.5 * self.fov_y).tan() / height;
        let (r, u) = self.right_up();
        self.target += (-dx * r + dy * u) * scale;
    }

    /// Multiply the distance by `1 / factor` (factor > 1 zooms in).
    pub fn zoom_by(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.zoom = (self.zoom / factor).clamp(ZOOM_LIMITS.0, ZOOM_LIMITS.1);
        }
    }
}

/// A usable aspect ratio: 1 for a non-finite or (near) zero one.
fn sane_aspect(aspect: f32) -> f32 {
    if aspect.is_finite() && aspect > 1e-3 {
        aspect
    } else {
        1.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ndc(m: &Matrix4<f32>, p: impl Into<Point3<f32>>) -> [f32; 3] {
        let c = m * p.into().to_homogeneous();
        [c[0] / c[3], c[1] / c[3], c[2] / c[3]]
    }

    #[test]
    fn target_projects_to_the_centre_with_depth_in_range() {
        for aspect in [0.5, 1.0, 16.0 / 9.0] {
            let cam = Camera::default();
            let m = cam.view_proj(aspect);
            let p = ndc(&m, cam.target);
            assert!(p[0].abs() < 1e-5 && p[1].abs() < 1e-5, "{p:?}");
            assert!(p[2] > 0.0 && p[2] < 1.0, "{p:?}");
        }
    }

    #[test]
    fn nearer_points_have_smaller_depth_and_up_is_up() {
        let cam = Camera::default();
        let m = cam.view_proj(1.5);
        let eye = cam.eye(1.5);
        let t = cam.target;
        let mid = [
            (eye[0] + t[0]) / 2.0,
            (eye[1] + t[1]) / 2.0,
            (eye[2] + t[2]) / 2.0,
        ];
        assert!(ndc(&m, mid)[2] < ndc(&m, t)[2]);
        // A point above the target is above it on screen (+y in NDC).
        assert!(ndc(&m, [t[0], t[1], t[2] + 0.3])[1] > 0.1);
        // At the default yaw, +x world points to the right of the screen.
        assert!(ndc(&m, [t[0] + 0.3, t[1], t[2]])[0] > 0.1);
    }

    #[test]
    fn default_view_frames_the_arm_at_any_aspect() {
        // Floor under the shoulder, shoulder, the wrist at q = 0, the horizontal reach, and the
        // arm stretched straight up (1.53 m, 1.6 m with the flange): all on screen.
        let pts = [
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 0.67],
            [0.41, 0.15, 1.16],
            [0.86, 0.15, 0.67],
            [0.0, 0.15, 1.6],
            [-0.86, -0.15, 0.67],
        ];
        for aspect in [0.45, 1.0, 2.5] {
            let m = Camera::default().view_proj(aspect);
            for p in pts {
                let q = ndc(&m, p);
                assert!(
                    q[0].abs() < 1.0 && q[1].abs() < 1.0 && (0.0..1.0).contains(&q[2]),
                    "{aspect} {p:?} -> {q:?}"
                );
            }
        }
    }

    #[test]
    fn zoom_and_pitch_are_clamped_and_reset_restores() {
        let mut cam = Camera::default();
        cam.orbit(0.0, 1e6);
        assert_eq!(cam.pitch, PITCH_LIMITS.1);
        cam.zoom_by(1e9);
        assert_eq!(cam.zoom, ZOOM_LIMITS.0);
        cam.zoom_by(f32::NAN);
        assert_eq!(cam.zoom, ZOOM_LIMITS.0);
        cam.pan(10.0, 5.0, 300.0, 1.0);
        cam.reset();
        assert_eq!(cam, Camera::default());
    }

    fn assert_close(got: &Matrix4<f32>, want: &Matrix4<f32>, what: &str) {
        let err = (got - want).abs().max();
        assert!(err < 1e-5, "{what}: max error {err}\ngot {got}want {want}");
    }

    /// Rows of the wgpu (depth 0..1) perspective matrix, written out from its definition:
    /// x' = f/a·x, y' = f·y, z' = (far·z + n·far)/(n − far), w' = −z.
    fn perspective(fov_y: f32, aspect: f32, n: f32, far: f32) -> Matrix4<f32> {
        let f = 1.0 / (0.5 * fov_y).tan();
        let (a, b) = (far / (n - far), n * far / (n - far));
        Matrix4::from_row_slice(&[
            f / aspect,
            0.0,
            0.0,
            0.0, //
            0.0,
            f,
            0.0,
            0.0, //
            0.0,
            0.0,
            a,
            b, //
            0.0,
            0.0,
            -1.0,
            0.0,
        ])
    }

    #[test]
    fn view_projection_of_known_cameras() {
        // 1. Eye on the −y axis looking along +y at the origin, 90° field of view, aspect 2:
        //    the frame radius fits the (narrower) vertical half-angle of 45°, so
        //    d = 0.92 / sin 45° and, in eye space, x = x, y = z, z = −y − d.
        let cam = Camera {
            target: Point3::origin(),
            yaw: -std::f32::consts::FRAC_PI_2,
            pitch: 0.0,
            zoom: 1.0,
            fov_y: std::f32::consts::FRAC_PI_2,
        };
        let d = 0.92 * std::f32::consts::SQRT_2;
        assert!((cam.distance(2.0) - d).abs() < 1e-5);
        let (n, far) = (0.02 * d, 20.0 * d + 10.0);
        let (a, b) = (far / (n - far), n * far / (n - far));
        let want = Matrix4::from_row_slice(&[
            0.5,
            0.0,
            0.0,
            0.0, //
            0.0,
            0.0,
            1.0,
            0.0, //
            0.0,
            -a,
            0.0,
            b - a * d, //
            0.0,
            1.0,
            0.0,
            d,
        ]);
        assert_close(&cam.view_proj(2.0), &want, "camera on −y");

        // 2. Eye on +x of a target at (1, 2, 3), half the distance, 60° field of view, portrait
        //    (aspect 0.5: the horizontal half-angle atan(0.5 tan 30°) is the narrower one).
        //    Eye space: x = y − 2, y = z − 3, z = x − 1 − d.
        let cam = Camera {
            target: Point3::new(1.0, 2.0, 3.0),
            yaw: 0.0,
            pitch: 0.0,
            zoom: 0.5,
            fov_y: std::f32::consts::FRAC_PI_3,
        };
        let half_x = (0.5 * (std::f32::consts::FRAC_PI_6).tan()).atan();
        let d = 0.5 * 0.92 / half_x.sin();
        let view = Matrix4::from_row_slice(&[
            0.0,
            1.0,
            0.0,
            -2.0, //
            0.0,
            0.0,
            1.0,
            -3.0, //
            1.0,
            0.0,
            0.0,
            -1.0 - d, //
            0.0,
            0.0,
            0.0,
            1.0,
        ]);
        let want = perspective(cam.fov_y, 0.5, 0.02 * d, 20.0 * d + 10.0) * view;
        assert_close(&cam.view_proj(0.5), &want, "camera on +x");

        // 3. The default camera against nalgebra's own look-at (a different construction):
        //    eye = target + d (cos p cos y, cos p sin y, sin p), z up.
        let cam = Camera::default();
        let aspect = 16.0 / 9.0;
        let d = cam.distance(aspect);
        let (p, y) = (DEFAULT_PITCH, DEFAULT_YAW);
        let eye = DEFAULT_TARGET + d * Vector3::new(p.cos() * y.cos(), p.cos() * y.sin(), p.sin());
        let view = Matrix4::look_at_rh(&eye, &DEFAULT_TARGET, &Vector3::z());
        let want = perspective(DEFAULT_FOV_Y, aspect, 0.02 * d, 20.0 * d + 10.0) * view;
        assert_close(&cam.view_proj(aspect), &want, "default camera");
    }

    #[test]
    fn straight_down_view_is_finite() {
        let cam = Camera {
            pitch: std::f32::consts::FRAC_PI_2,
            ..Camera::default()
        };
        assert!(cam.view_proj(1.0).iter().all(|x| x.is_finite()));
    }
}
