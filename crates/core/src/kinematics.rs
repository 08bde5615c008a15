//! Forward kinematics of the PUMA560 link frames, for drawing the arm (not used by the dynamics).
//!
//! Modified (Craig) Denavit–Hartenberg parameters from EQUATIONS.md ("Geometry for drawing"),
//! same angle convention as the dynamics: frame i is reached from frame i−1 by
//! RotX(α_{i−1}) · TransX(a_{i−1}) · RotZ(θ_i) · TransZ(d_i). World frame: z up, origin on the
//! floor below the shoulder; frame 0 sits [`SHOULDER_HEIGHT`] above the floor.

use crate::NJ;
use nalgebra::{Matrix4, Point3, Vector3};

/// d_i (m) for frames 1..4.
pub const DH_D: [f64; 4] = [0.0, 0.2435, -0.0934, 0.4331];
/// a_{i−1} (m) for frames 1..4.
pub const DH_A: [f64; 4] = [0.0, 0.0, 0.4318, -0.0203];
/// α_{i−1} (rad) for frames 1..4.
pub const DH_ALPHA: [f64; 4] = [
    0.0,
    -std::f64::consts::FRAC_PI_2,
    0.0,
    std::f64::consts::FRAC_PI_2,
];
/// Height of the shoulder (frames 0 and 1) above the floor (m).
pub const SHOULDER_HEIGHT: f64 = 0.6718;
/// Distance from the wrist centre to the tool flange along the last axis (m), for drawing.
pub const WRIST_TO_FLANGE: f64 = 0.0563;

/// One modified-DH link transform.
pub fn mdh(alpha: f64, a: f64, theta: f64, d: f64) -> Matrix4<f64> {
    let (sa, ca) = alpha.sin_cos();
    let (st, ct) = theta.sin_cos();
    Matrix4::new(
        ct,
        -st,
        0.0,
        a, //
        st * ca,
        ct * ca,
        -sa,
        -sa * d, //
        st * sa,
        ct * sa,
        ca,
        ca * d, //
        0.0,
        0.0,
        0.0,
        1.0,
    )
}

/// World transforms of the link frames: `[0]` shoulder base (frame 0), `[1]`..`[3]` frames 1–3,
/// `[4]` the wrist centre (frame 4, joints 4–6 locked at 0), `[5]` the tool flange.
pub fn link_frames(q: &[f64; NJ]) -> [Matrix4<f64>; 6] {
    let mut out = [Matrix4::identity(); 6];
    let mut t = Matrix4::new_translation(&Vector3::new(0.0, 0.0, SHOULDER_HEIGHT));
    out[0] = t;
    for k in 0..4 {
        let theta = if k < NJ { q[k] } else { 0.0 };
        t *= mdh(DH_ALPHA[k], DH_A[k], theta, DH_D[k]);
        out[k + 1] = t;
    }
    out[5] = t * Matrix4::new_translation(&Vector3::new(0.0, 0.0, WRIST_TO_FLANGE));
    out
}

/// Position of a frame's origin.
pub fn origin(t: &Matrix4<f64>) -> Point3<f64> {
    Point3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)])
}

/// The tool-flange position (the end-effector trail of the 3D view).
pub fn end_effector(q: &[f64; NJ]) -> Point3<f64> {
    origin(&link_frames(q)[5])
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn zero_pose_matches_the_dh_table() {
        // θ = 0: upper arm horizontal along x, forearm pointing up (perpendicular to it).
        let f = link_frames(&[0.0; 3]);
        let p = |k: usize| origin(&f[k]);
        assert!((p(1) - Point3::new(0.0, 0.0, SHOULDER_HEIGHT)).norm() < 1e-12);
        // shoulder offset d2 sideways (+y), then along the upper arm a2 (+x), back by d3.
        let elbow = p(3);
        assert!(
            (elbow - Point3::new(0.4318, 0.2435 - 0.0934, SHOULDER_HEIGHT)).norm() < 1e-12,
            "{elbow}"
        );
        let wrist = p(4);
        assert!(
            (wrist - Point3::new(0.4318 - 0.0203, 0.2435 - 0.0934, SHOULDER_HEIGHT + 0.4331))
                .norm()
                < 1e-12,
            "{wrist}"
        );
    }

    #[test]
    fn link_lengths_do_not_depend_on_the_pose() {
        for q in [[0.3, -1.0, 0.4], [2.0, 0.5, -2.5], [-1.2, -2.0, 1.0]] {
            let f = link_frames(&q);
            let upper = (origin(&f[3]) - origin(&f[2])).norm();
            let fore = (origin(&f[4]) - origin(&f[3])).norm();
            assert!((upper - (0.4318f64.powi(2) + 0.0934f64.powi(2)).sqrt()).abs() < 1e-12);
            assert!((fore - (0.0203f64.powi(2) + 0.4331f64.powi(2)).sqrt()).abs() < 1e-12);
        }
    }

    #[test]
    fn positive_theta2_lowers_the_arm_as_gravity_does() {
        // G2 = g1 cos θ2 + … with g1 < 0: at θ2 = 0 gravity pulls toward positive θ2.
        let up = end_effector(&[0.0, -0.2, 0.0]);
        let down = end_effector(&[0.0, 0.2, 0.0]);
        assert!(down.z < up.z);
    }
}
