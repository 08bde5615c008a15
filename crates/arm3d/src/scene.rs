//! What the app hands the view each frame: the arms, the trails, and its colours.

/// What to draw in one frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    /// Arms, drawn in order; ghosts after all opaque geometry.
    pub arms: Vec<ArmPose>,
    /// End-effector trails (world metres, e.g. from `smclab_core::kinematics::end_effector`).
    pub trails: Vec<Trail>,
}

/// One arm.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmPose {
    /// Joint angles θ1..θ3 (rad), the core's convention. Non-finite: the arm is not drawn.
    pub q: [f64; 3],
    /// sRGB colour, unmultiplied alpha (alpha is ignored for opaque arms).
    pub color: [f32; 4],
    /// Translucent (e.g. the desired pose): alpha blended, drawn last, depth write off. Its
    /// alpha is `color[3]`, or [`GHOST_ALPHA`] if that is 1.
    pub ghost: bool,
}

/// Alpha of a ghost arm whose colour is opaque.
pub const GHOST_ALPHA: f32 = 0.35;

/// One end-effector trail: a polyline in world coordinates (m).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Trail {
    /// Points in order; a non-finite point breaks the line.
    pub points: Vec<[f32; 3]>,
    /// sRGB colour, unmultiplied alpha.
    pub color: [f32; 4],
}

/// egui colour → the `[f32; 4]` (sRGB, unmultiplied alpha) this crate takes.
pub fn rgba(c: egui::Color32) -> [f32; 4] {
    let [r, g, b, a] = c.to_srgba_unmultiplied();
    [
        r as f32 / 255.0,
        g as f32 / 255.0,
        b as f32 / 255.0,
        a as f32 / 255.0,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rgba_unmultiplies() {
        let c = rgba(egui::Color32::from_rgba_unmultiplied(255, 128, 0, 128));
        assert!((c[0] - 1.0).abs() < 0.02 && (c[1] - 0.5).abs() < 0.02 && c[2] == 0.0);
        assert!((c[3] - 128.0 / 255.0).abs() < 1e-6);
    }
}
