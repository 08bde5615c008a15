//! The arm's parts (trunk, shoulder, upper arm, elbow, forearm, wrist, flange) placed by the
//! core's forward kinematics, and the fixed pedestal under them.

use nalgebra::{Matrix4, Point3, Vector3};
use smclab_core::kinematics::{self, SHOULDER_HEIGHT};

use super::instances::Buckets;
use super::mesh::MeshKind;

/// Cross-section and joint dimensions of the drawn arm (m). Lengths come from the DH table.
pub mod dims {
    /// Pedestal column radius and top height.
    pub const PEDESTAL_RADIUS: f64 = 0.10;
    /// Base plate radius and thickness.
    pub const BASE_RADIUS: f64 = 0.22;
    /// Base plate thickness.
    pub const BASE_THICKNESS: f64 = 0.03;
    /// Rotating trunk (joint 1) radius and half-height about the shoulder.
    pub const TRUNK_RADIUS: f64 = 0.095;
    /// Half-height of the trunk.
    pub const TRUNK_HALF: f64 = 0.11;
    /// Shoulder drum (joint 2 axis) radius.
    pub const SHOULDER_RADIUS: f64 = 0.085;
    /// Upper-arm box height (in the arm's plane) and thickness (along the joint axes).
    pub const UPPER_HEIGHT: f64 = 0.11;
    /// Upper-arm thickness.
    pub const UPPER_THICK: f64 = 0.07;
    /// Elbow (joint 3 axis) radius.
    pub const ELBOW_RADIUS: f64 = 0.058;
    /// Forearm radius.
    pub const FOREARM_RADIUS: f64 = 0.042;
    /// Wrist ball radius.
    pub const WRIST_RADIUS: f64 = 0.05;
    /// Tool flange radius.
    pub const FLANGE_RADIUS: f64 = 0.035;
}

/// Top of the pedestal (m): the rotating trunk starts here.
pub const PEDESTAL_TOP: f64 = SHOULDER_HEIGHT - dims::TRUNK_HALF;

fn translation(x: f64, y: f64, z: f64) -> Matrix4<f64> {
    Matrix4::new_translation(&Vector3::new(x, y, z))
}
fn scaling(x: f64, y: f64, z: f64) -> Matrix4<f64> {
    Matrix4::new_nonuniform_scaling(&Vector3::new(x, y, z))
}
/// Unit cylinder → cylinder of radius r along the local z axis from z0 to z1.
fn cyl_z(z0: f64, z1: f64, r: f64) -> Matrix4<f64> {
    translation(0.0, 0.0, z0) * scaling(r, r, z1 - z0)
}
/// Unit cylinder → cylinder of radius r along the world segment p0 → p1.
fn cyl_between(p0: Vector3<f64>, p1: Vector3<f64>, r: f64) -> Matrix4<f64> {
    let d = p1 - p0;
    let len = d.norm();
    let z = if len > 0.0 { d / len } else { Vector3::z() };
    let helper = if z.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let x = helper.cross(&z).normalize();
    let y = z.cross(&x);
    let mut m = Matrix4::identity();
    m.fixed_view_mut::<3, 1>(0, 0).copy_from(&(x * r));
    m.fixed_view_mut::<3, 1>(0, 1).copy_from(&(y * r));
    m.fixed_view_mut::<3, 1>(0, 2).copy_from(&(z * len));
    m.fixed_view_mut::<3, 1>(0, 3).copy_from(&p0);
    m
}
fn pos(m: &Matrix4<f64>) -> Vector3<f64> {
    Vector3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)])
}

fn scaled(c: [f32; 4], k: f32) -> [f32; 4] {
    [c[0] * k, c[1] * k, c[2] * k, c[3]]
}

/// One drawn part: mesh, transform relative to a link frame (or world), colour factor.
struct Part {
    kind: MeshKind,
    model: Matrix4<f64>,
    shade: f32,
}

/// Adds the instances of one arm (trunk, shoulder, upper arm, elbow, forearm, wrist, flange; not
/// the shared pedestal) at joint angles `q`. Each part is scaled about its own centre by
/// `inflate` (1 = true size; slightly different values per arm keep coincident arms from
/// z-fighting, and a ghost a little larger shows as a skin). Returns false and adds nothing if
/// any angle is not finite.
pub fn push_arm(out: &mut Buckets, q: &[f64; 3], color: [f32; 4], inflate: f64) -> bool {
    if !q.iter().all(|x| x.is_finite()) || !inflate.is_finite() {
        return false;
    }
    use dims::*;
    let f = kinematics::link_frames(q);
    let (d2, d3) = (kinematics::DH_D[1], kinematics::DH_D[2]);
    let a2 = kinematics::DH_A[2];
    let joint = 0.72;
    let parts = [
        // Trunk: rotates with joint 1 about the vertical axis through the shoulder.
        Part {
            kind: MeshKind::Cylinder,
            model: f[1] * cyl_z(-TRUNK_HALF, TRUNK_HALF * 0.8, TRUNK_RADIUS),
            shade: joint,
        },
        // Shoulder drum on the joint-2 axis (frame 2's z), from the trunk axis out to the upper arm.
        Part {
            kind: MeshKind::Cylinder,
            model: f[2] * cyl_z(-d2, -UPPER_THICK * 0.4, SHOULDER_RADIUS),
            shade: joint,
        },
        // Upper arm: from joint 2 to joint 3 along frame 2's x axis (a2), in the plane z2 = 0.
        Part {
            kind: MeshKind::Cube,
            model: f[2] * translation(0.5 * a2, 0.0, 0.0) * scaling(a2, UPPER_HEIGHT, UPPER_THICK),
            shade: 1.0,
        },
        Part {
            kind: MeshKind::Cylinder,
            model: f[2] * cyl_z(-0.5 * UPPER_THICK, 0.5 * UPPER_THICK, 0.5 * UPPER_HEIGHT),
            shade: 1.0,
        },
        Part {
            kind: MeshKind::Cylinder,
            model: f[2]
                * translation(a2, 0.0, 0.0)
                * cyl_z(-0.5 * UPPER_THICK, 0.5 * UPPER_THICK, 0.5 * UPPER_HEIGHT),
            shade: 1.0,
        },
        // Elbow on the joint-3 axis: from the forearm's plane (z3 = 0) into the upper arm (z3 = −d3).
        Part {
            kind: MeshKind::Cylinder,
            model: f[3] * cyl_z(-0.8 * FOREARM_RADIUS, -d3, ELBOW_RADIUS),
            shade: joint,
        },
        // Forearm: joint 3 to the wrist centre.
        Part {
            kind: MeshKind::Cylinder,
            model: cyl_between(pos(&f[3]), pos(&f[4]), FOREARM_RADIUS),
            shade: 1.0,
        },
        // Wrist ball and the short stub to the tool flange.
        Part {
            kind: MeshKind::Sphere,
            model: f[4] * scaling(WRIST_RADIUS, WRIST_RADIUS, WRIST_RADIUS),
            shade: joint,
        },
        Part {
            kind: MeshKind::Cylinder,
            model: f[4] * cyl_z(0.0, kinematics::WRIST_TO_FLANGE, 0.7 * FLANGE_RADIUS),
            shade: 1.0,
        },
        Part {
            kind: MeshKind::Cylinder,
            model: f[5] * cyl_z(-0.008, 0.004, FLANGE_RADIUS),
            shade: 0.5,
        },
    ];
    for p in &parts {
        let c = p.kind.unit_centre();
        let local_centre = p.model.transform_point(&Point3::from(c)).coords;
        let model = if inflate == 1.0 {
            p.model
        } else {
            translation(local_centre.x, local_centre.y, local_centre.z)
                * Matrix4::new_scaling(inflate)
                * translation(-local_centre.x, -local_centre.y, -local_centre.z)
                * p.model
        };
        out.push(p.kind, &model, scaled(color, p.shade));
    }
    true
}

/// Adds the fixed pedestal (base plate and column up to [`PEDESTAL_TOP`]).
pub fn push_pedestal(out: &mut Buckets, color: [f32; 4]) {
    use dims::*;
    out.push(
        MeshKind::Cylinder,
        &cyl_z(0.0, BASE_THICKNESS, BASE_RADIUS),
        scaled(color, 0.85),
    );
    out.push(
        MeshKind::Cylinder,
        &cyl_z(0.0, PEDESTAL_TOP, PEDESTAL_RADIUS),
        color,
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    /// World-space corners of all instances of one bucket.
    fn instance_corners(b: &Buckets, kind: MeshKind) -> Vec<Vector3<f32>> {
        let unit: Vec<[f32; 3]> = match kind {
            MeshKind::Cylinder => {
                let mut v = Vec::new();
                for z in [0.0, 1.0] {
                    for k in 0..32 {
                        let a = std::f32::consts::TAU * k as f32 / 32.0;
                        v.push([a.cos(), a.sin(), z]);
                    }
                }
                v
            }
            MeshKind::Cube => (0..8)
                .map(|i| {
                    [
                        if i & 1 == 0 { -0.5 } else { 0.5 },
                        if i & 2 == 0 { -0.5 } else { 0.5 },
                        if i & 4 == 0 { -0.5 } else { 0.5 },
                    ]
                })
                .collect(),
            MeshKind::Sphere => vec![
                [1.0, 0.0, 0.0],
                [-1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, -1.0, 0.0],
                [0.0, 0.0, 1.0],
                [0.0, 0.0, -1.0],
            ],
        };
        let mut out = Vec::new();
        for inst in &b.mesh[kind as usize] {
            let m = |c: usize, r: usize| inst.model[c][r];
            for p in &unit {
                out.push(Vector3::new(
                    m(0, 0) * p[0] + m(1, 0) * p[1] + m(2, 0) * p[2] + m(3, 0),
                    m(0, 1) * p[0] + m(1, 1) * p[1] + m(2, 1) * p[2] + m(3, 1),
                    m(0, 2) * p[0] + m(1, 2) * p[1] + m(2, 2) * p[2] + m(3, 2),
                ));
            }
        }
        out
    }

    #[test]
    fn arm_at_zero_has_the_real_proportions() {
        let mut b = Buckets::default();
        assert!(push_arm(&mut b, &[0.0; 3], [1.0, 0.5, 0.2, 1.0], 1.0));
        // The upper-arm box spans x from 0 to a2 = 0.4318 at shoulder height (horizontal).
        let boxes = instance_corners(&b, MeshKind::Cube);
        assert_eq!(boxes.len(), 8);
        let xmin = boxes.iter().map(|p| p.x).fold(f32::INFINITY, f32::min);
        let xmax = boxes.iter().map(|p| p.x).fold(f32::NEG_INFINITY, f32::max);
        assert!(
            xmin.abs() < 1e-5 && (xmax - 0.4318).abs() < 1e-5,
            "{xmin} {xmax}"
        );
        let zc = boxes.iter().map(|p| p.z).sum::<f32>() / 8.0;
        assert!((zc - 0.6718).abs() < 1e-5, "upper arm centre height {zc}");
        // The whole arm reaches from the pedestal top to above the wrist (0.6718 + 0.4331).
        let all: Vec<_> = MeshKind::ALL
            .iter()
            .flat_map(|&k| instance_corners(&b, k))
            .collect();
        let ztop = all.iter().map(|p| p.z).fold(f32::NEG_INFINITY, f32::max);
        let zlow = all.iter().map(|p| p.z).fold(f32::INFINITY, f32::min);
        assert!(
            (ztop - (0.6718 + 0.4331 + 0.0563 + 0.004)).abs() < 0.02,
            "top {ztop}"
        );
        assert!((zlow - PEDESTAL_TOP as f32).abs() < 1e-4, "bottom {zlow}");
        // The forearm cylinder points up: its axis is (nearly) +z and 0.433 m long.
        let fore = &b.mesh[MeshKind::Cylinder as usize][5];
        let axis = Vector3::new(fore.model[2][0], fore.model[2][1], fore.model[2][2]);
        assert!((axis.norm() - (0.4331f32.powi(2) + 0.0203f32.powi(2)).sqrt()).abs() < 1e-5);
        assert!(axis.z / axis.norm() > 0.99, "{axis:?}");
    }

    #[test]
    fn non_finite_angles_draw_nothing() {
        let mut b = Buckets::default();
        assert!(!push_arm(&mut b, &[0.0, f64::NAN, 0.0], [1.0; 4], 1.0));
        assert!(!push_arm(&mut b, &[f64::INFINITY, 0.0, 0.0], [1.0; 4], 1.0));
        assert!(MeshKind::ALL.iter().all(|&k| b.count(k) == 0));
        // Singular transforms are refused too.
        assert!(!b.push(MeshKind::Cube, &Matrix4::zeros(), [1.0; 4]));
    }

    #[test]
    fn inflation_keeps_the_part_centres() {
        let mut a = Buckets::default();
        let mut b = Buckets::default();
        push_arm(&mut a, &[0.3, -0.5, 0.7], [1.0; 4], 1.0);
        push_arm(&mut b, &[0.3, -0.5, 0.7], [1.0; 4], 1.05);
        let ca = instance_corners(&a, MeshKind::Cube);
        let cb = instance_corners(&b, MeshKind::Cube);
        let mean = |v: &[Vector3<f32>]| v.iter().sum::<Vector3<f32>>() / v.len() as f32;
        assert!((mean(&ca) - mean(&cb)).norm() < 1e-5);
        let span = |v: &[Vector3<f32>]| v.iter().map(|p| (p - mean(v)).norm()).fold(0.0, f32::max);
        assert!((span(&cb) / span(&ca) - 1.05).abs() < 1e-4);
    }
}
