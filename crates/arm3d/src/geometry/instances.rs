//! Per-instance data of the meshes: one [`Instance`] per drawn part, bucketed by mesh kind.

use bytemuck::{Pod, Zeroable};
use nalgebra::Matrix4;

use super::mesh::{MeshKind, MESH_KINDS};

/// One mesh instance, as the shader's `MeshIn` locations 2 to 9 read it (eight `vec4`s).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct Instance {
    /// Unit mesh → world, column-major (`[column][row]`).
    pub model: [[f32; 4]; 4],
    /// Normal matrix (inverse transpose of the model's 3×3 part), columns padded to `vec4`.
    pub normal: [[f32; 4]; 3],
    /// sRGB colour, unmultiplied alpha.
    pub color: [f32; 4],
}

/// Instance data of one frame, bucketed by mesh kind so that each bucket is one instanced draw.
#[derive(Default, Clone)]
pub struct Buckets {
    /// The instances of each [`MeshKind`], by index.
    pub mesh: [Vec<Instance>; MESH_KINDS],
}

impl Buckets {
    /// Empties the buckets, keeping their capacity.
    pub fn clear(&mut self) {
        for b in &mut self.mesh {
            b.clear();
        }
    }

    /// Number of instances of one kind.
    pub fn count(&self, kind: MeshKind) -> usize {
        self.mesh[kind as usize].len()
    }

    /// Adds one instance with a world transform `model` (unit mesh → world). Returns false
    /// (and adds nothing) if the transform is singular or not finite.
    pub fn push(&mut self, kind: MeshKind, model: &Matrix4<f64>, color: [f32; 4]) -> bool {
        if !model.iter().all(|x| x.is_finite()) {
            return false;
        }
        let lin = model.fixed_view::<3, 3>(0, 0).into_owned();
        let Some(inv) = lin.try_inverse() else {
            return false;
        };
        let nm = inv.transpose().cast::<f32>();
        let column = |c: usize| [nm[(0, c)], nm[(1, c)], nm[(2, c)], 0.0];
        self.mesh[kind as usize].push(Instance {
            model: model.cast::<f32>().into(),
            normal: [column(0), column(1), column(2)],
            color,
        });
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    #[test]
    fn instances_hold_the_model_and_normal_matrices_by_column() {
        let mut b = Buckets::default();
        let model = Matrix4::new_translation(&Vector3::new(1.0, 2.0, 3.0))
            * Matrix4::new_nonuniform_scaling(&Vector3::new(2.0, 4.0, 0.5));
        assert!(b.push(MeshKind::Sphere, &model, [0.1, 0.2, 0.3, 0.4]));
        assert_eq!(b.count(MeshKind::Sphere), 1);
        assert_eq!(b.count(MeshKind::Cube), 0);
        let i = b.mesh[MeshKind::Sphere as usize][0];
        assert_eq!(
            i.model[3],
            [1.0, 2.0, 3.0, 1.0],
            "translation is the 4th column"
        );
        assert_eq!(i.model[1], [0.0, 4.0, 0.0, 0.0]);
        // Normals scale by the inverse of the model's scale.
        assert_eq!(
            i.normal,
            [
                [0.5, 0.0, 0.0, 0.0],
                [0.0, 0.25, 0.0, 0.0],
                [0.0, 0.0, 2.0, 0.0]
            ]
        );
        assert_eq!(i.color, [0.1, 0.2, 0.3, 0.4]);
        // Singular or non-finite transforms are refused.
        assert!(!b.push(MeshKind::Cube, &Matrix4::zeros(), [1.0; 4]));
        let mut nan = Matrix4::identity();
        nan[(0, 3)] = f64::NAN;
        assert!(!b.push(MeshKind::Cube, &nan, [1.0; 4]));
        assert_eq!(b.count(MeshKind::Cube), 0);
        b.clear();
        assert_eq!(b.count(MeshKind::Sphere), 0);
    }
}
