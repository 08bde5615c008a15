//! Orbit camera: yaw/pitch about a target point, distance fitted to the viewport, z up.

/// Column-major 4×4 matrix (`m[col][row]`), the layout WGSL's `mat4x4<f32>` expects.
pub type Mat4 = [[f32; 4]; 4];

/// Default point the camera looks at (m, world frame: z up, origin on the floor below the
/// shoulder): the middle of the space the arm can reach above the floor (shoulder 0.67 m,
/// reach 0.86 m).
pub const DEFAULT_TARGET: [f32; 3] = [0.0, 0.05, 0.72];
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
    pub target: [f32; 3],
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
        let aspect = if aspect.is_finite() && aspect > 1e-3 {
            aspect
        } else {
            1.0
        };
        let half_y = 0.5 * self.fov_y;
        let half_x = (aspect * half_y.tan()).atan();
        FRAME_RADIUS / half_y.min(half_x).sin() * self.zoom
    }

    /// Unit vector from the target towards the eye.
    pub fn back(&self) -> [f32; 3] {
        let (sp, cp) = self.pitch.sin_cos();
        let (sy, cy) = self.yaw.sin_cos();
        [cp * cy, cp * sy, sp]
    }

    /// Eye position (m, world).
    pub fn eye(&self, aspect: f32) -> [f32; 3] {
        let d = self.distance(aspect);
        let b = self.back();
        [
            self.target[0] + d * b[0],
            self.target[1] + d * b[1],
            self.target[2] + d * b[2],
        ]
    }

    /// Camera right and up unit vectors in world coordinates.
    pub fn right_up(&self) -> ([f32; 3], [f32; 3]) {
        let f = neg(self.back());
        let right = normalize(cross(f, [0.0, 0.0, 1.0]));
        let up = cross(right, f);
        (right, up)
    }

    /// Near and far clip distances for this aspect ratio.
    pub fn near_far(&self, aspect: f32) -> (f32, f32) {
        let d = self.distance(aspect);
        (0.02 * d, 20.0 * d + 10.0)
    }

    /// View matrix (world → eye), right-handed, looking down −z of the eye frame.
    pub fn view(&self, aspect: f32) -> Mat4 {
        let eye = self.eye(aspect);
        let f = neg(self.back());
        let (r, u) = self.right_up();
        [
            [r[0], u[0], -f[0], 0.0],
            [r[1], u[1], -f[1], 0.0],
            [r[2], u[2], -f[2], 0.0],
            [-dot(r, eye), -dot(u, eye), dot(f, eye), 1.0],
        ]
    }

    /// Perspective projection with wgpu's clip depth range 0..1 (near → 0, far → 1).
    pub fn projection(&self, aspect: f32) -> Mat4 {
        let aspect = if aspect.is_finite() && aspect > 1e-3 {
            aspect
        } else {
            1.0
        };
        let (n, far) = self.near_far(aspect);
        let f = 1.0 / (0.5 * self.fov_y).tan();
        [
            [f / aspect, 0.0, 0.0, 0.0],
            [0.0, f, 0.0, 0.0],
            [0.0, 0.0, far / (n - far), -1.0],
            [0.0, 0.0, n * far / (n - far), 0.0],
        ]
    }

    /// projection · view.
    pub fn view_proj(&self, aspect: f32) -> Mat4 {
        mul(&self.projection(aspect), &self.view(aspect))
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
        for k in 0..3 {
            self.target[k] += (-dx * r[k] + dy * u[k]) * scale;
        }
    }

    /// Multiply the distance by `1 / factor` (factor > 1 zooms in).
    pub fn zoom_by(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.zoom = (self.zoom / factor).clamp(ZOOM_LIMITS.0, ZOOM_LIMITS.1);
        }
    }
}

pub(crate) fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub(crate) fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
pub(crate) fn neg(a: [f32; 3]) -> [f32; 3] {
    [-a[0], -a[1], -a[2]]
}
pub(crate) fn normalize(a: [f32; 3]) -> [f32; 3] {
    let n = dot(a, a).sqrt();
    if n > 0.0 {
        [a[0] / n, a[1] / n, a[2] / n]
    } else {
        [0.0, 0.0, 1.0]
    }
}

/// a · b for column-major matrices.
pub fn mul(a: &Mat4, b: &Mat4) -> Mat4 {
    let mut out = [[0.0; 4]; 4];
    for c in 0..4 {
        for r in 0..4 {
            out[c][r] = (0..4).map(|k| a[k][r] * b[c][k]).sum();
        }
    }
    out
}

/// m · (x, y, z, 1): clip coordinates of a point.
pub fn transform_point(m: &Mat4, p: [f32; 3]) -> [f32; 4] {
    let mut out = [0.0; 4];
    for r in 0..4 {
        out[r] = m[0][r] * p[0] + m[1][r] * p[1] + m[2][r] * p[2] + m[3][r];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ndc(m: &Mat4, p: [f32; 3]) -> [f32; 3] {
        let c = transform_point(m, p);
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
}
