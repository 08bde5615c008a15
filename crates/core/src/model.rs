//! The 3-DOF PUMA560 rigid-body model: M(θ), h = Q(θ,θ̇)θ̇ and G(θ) of the paper's eq. 1.
//!
//! Closed form of Armstrong, Khatib & Burdick (ICRA 1986), the paper's ref. \[39\], exactly as
//! reconstructed in `shared/spec/EQUATIONS.md` ("Plant (eq. 1)"). Angle convention: θ2 = 0 upper
//! arm horizontal, θ3 = 0 forearm perpendicular to the upper arm. θ1 does not enter.

use crate::math::sin_cos;
use crate::NJ;
use nalgebra::{Matrix3, Vector3};

/// Inertial constants I1..I23 (kg·m²), EQUATIONS.md.
pub const I_AKB: [f64; 23] = [
    1.43, 1.75, 1.38, 0.69, 0.372, 0.333, 0.298, -0.134, 0.0238, -0.0213, -0.0142, -0.011,
    -0.00379, 0.00164, 0.00125, 0.00124, 0.000642, 0.000431, 0.0003, -0.000202, -0.0001, -0.000058,
    0.00004,
];
/// Motor (reflected rotor) inertias Im1..Im3 (kg·m²).
pub const IM_AKB: [f64; NJ] = [1.14, 4.71, 0.827];
/// Gravity constants g1..g5 (N·m).
pub const G_AKB: [f64; 5] = [-37.2, -8.44, 1.02, 0.249, -0.0282];

/// A set of model constants. The true plant and the controllers' nominal model are both values
/// of this type; the plant's model error scales the constants (`plant.inertia_scale`,
/// `plant.gravity_scale`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Puma560 {
    /// I1..I23 (index 0 is I1).
    pub i: [f64; 23],
    /// Im1..Im3.
    pub im: [f64; NJ],
    /// g1..g5.
    pub g: [f64; 5],
}

impl Default for Puma560 {
    fn default() -> Self {
        Self::nominal()
    }
}

/// The sines and cosines every term of the model needs, computed once per state and shared by
/// the nominal and the true model.
#[derive(Clone, Copy, Debug)]
pub struct Trig {
    pub s2: f64,
    pub c2: f64,
    pub s3: f64,
    pub c3: f64,
    pub s23: f64,
    pub c23: f64,
    pub s223: f64,
    pub c223: f64,
}

impl Trig {
    #[inline]
    pub fn new(q: &[f64; NJ]) -> Self {
        let (s2, c2) = sin_cos(q[1]);
        let (s3, c3) = sin_cos(q[2]);
        let s23 = s2 * c3 + c2 * s3;
        let c23 = c2 * c3 - s2 * s3;
        let s223 = s2 * c23 + c2 * s23;
        let c223 = c2 * c23 - s2 * s23;
        Trig {
            s2,
            c2,
            s3,
            c3,
            s23,
            c23,
            s223,
            c223,
        }
    }
}

/// M, h and G at one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dynamics {
    pub m: Matrix3<f64>,
    pub h: Vector3<f64>,
    pub g: Vector3<f64>,
}

impl Puma560 {
    /// The AKB constants of EQUATIONS.md.
    pub const fn nominal() -> Self {
        Puma560 {
            i: I_AKB,
            im: IM_AKB,
            g: G_AKB,
        }
    }

    /// The constants with inertias scaled by `inertia_scale` and gravity by `gravity_scale`.
    pub fn scaled(inertia_scale: f64, gravity_scale: f64) -> Self {
        let mut p = Self::nominal();
        p.i.iter_mut().for_each(|x| *x *= inertia_scale);
        p.im.iter_mut().for_each(|x| *x *= inertia_scale);
        p.g.iter_mut().for_each(|x| *x *= gravity_scale);
        p
    }

    /// The constants grouped as the formulas use them (computed once per simulation).
    pub fn coeffs(&self) -> ModelCoeffs {
        let i = |n: usize| self.i[n - 1];
        let p3 = i(5) + i(16);
        ModelCoeffs {
            k11: self.im[0] + i(1),
            i3: i(3),
            p1: i(7) + i(21) + 2.0 * i(15),
            p2: i(10) + 2.0 * i(22),
            i11: i(11),
            p3,
            i12: i(12),
            i4: i(4),
            p4: i(8) - i(18),
            i9: i(9),
            i13: i(13),
            k22: self.im[1] + i(2) + i(6) + 2.0 * i(15),
            k23: i(6) + 2.0 * i(15),
            a33: self.im[2] + i(6) + 2.0 * i(15),
            g1: self.g[0],
            g3: self.g[2],
            g4: self.g[3],
            g25: self.g[1] + self.g[4],
        }
    }

    /// Inertia matrix M(θ) (symmetric positive definite).
    pub fn mass_matrix(&self, t: &Trig) -> Matrix3<f64> {
        self.coeffs().mass_matrix(t)
    }

    /// Coriolis and centrifugal torques h = Q(θ,θ̇)θ̇.
    pub fn coriolis(&self, t: &Trig, dq: &[f64; NJ]) -> Vector3<f64> {
        self.coeffs().coriolis(t, dq)
    }

    /// Gravity torques G(θ).
    pub fn gravity(&self, t: &Trig) -> Vector3<f64> {
        self.coeffs().gravity(t)
    }

    /// Potential energy V(θ) with ∂V/∂θ = G(θ) (used to check energy conservation).
    pub fn potential(&self, q: &[f64; NJ]) -> f64 {
        let [g1, g2, g3, g4, g5] = self.g;
        let (s2, c2) = sin_cos(q[1]);
        let (s23, c23) = sin_cos(q[1] + q[2]);
        g1 * s2 - g3 * c2 - (g2 + g5) * c23 + g4 * s23
    }

    /// M, h and G at (θ, θ̇).
    pub fn dynamics(&self, q: &[f64; NJ], dq: &[f64; NJ]) -> Dynamics {
        let t = Trig::new(q);
        Dynamics {
            m: self.mass_matrix(&t),
            h: self.coriolis(&t, dq),
            g: self.gravity(&t),
        }
    }
}

/// The AKB constants grouped by the trigonometric product they multiply, so that each term of
/// EQUATIONS.md's M, h and G costs one multiply. Regrouping only reorders the arithmetic: the
/// values agree with the literal formulas to rounding (`reference/dynamics.json` to 1e-9).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelCoeffs {
    /// Im1 + I1
    k11: f64,
    i3: f64,
    /// I7 + I21 + 2 I15 (the S23² and S23C23 terms)
    p1: f64,
    /// I10 + 2 I22
    p2: f64,
    i11: f64,
    /// I5 + I16
    p3: f64,
    i12: f64,
    i4: f64,
    /// I8 − I18
    p4: f64,
    i9: f64,
    i13: f64,
    /// Im2 + I2 + I6 + 2 I15
    k22: f64,
    /// I6 + 2 I15
    k23: f64,
    /// Im3 + I6 + 2 I15
    a33: f64,
    g1: f64,
    g3: f64,
    g4: f64,
    /// g2 + g5 (both multiply S23)
    g25: f64,
}

impl ModelCoeffs {
    /// M(θ) (eq. 1; EQUATIONS.md "Inertia matrix"):
    /// a11 = Im1 + I1 + I3 C2² + (I7 + I21 + 2I15) S23² + (I10 + 2I22) S23C23 + I11 S2C2
    ///       + 2(I5 + I16) C2S23 + 2 I12 C2C23, and so on.
    #[inline]
    pub fn mass_matrix(&self, t: &Trig) -> Matrix3<f64> {
        let Trig {
            s2,
            c2,
            s3,
            c3,
            s23,
            c23,
            ..
        } = *t;
        let a11 = self.k11
            + self.i3 * c2 * c2
            + self.p1 * s23 * s23
            + self.p2 * s23 * c23
            + self.i11 * s2 * c2
            + 2.0 * (self.p3 * c2 * s23 + self.i12 * c2 * c23);
        let a13 = self.p4 * c23 + self.i13 * s23;
        let a12 = self.i4 * s2 + self.i9 * c2 + a13;
        let a23 = self.k23 + self.p3 * s3 + self.i12 * c3;
        let a22 = self.k22 + 2.0 * (self.p3 * s3 + self.i12 * c3);
        Matrix3::new(a11, a12, a13, a12, a22, a23, a13, a23, self.a33)
    }

    /// h = Q(θ,θ̇)θ̇ (EQUATIONS.md "Coriolis and centrifugal terms", regrouped).
    #[inline]
    pub fn coriolis(&self, t: &Trig, dq: &[f64; NJ]) -> Vector3<f64> {
        let Trig {
            s2,
            c2,
            s3,
            c3,
            s23,
            c23,
            s223,
            c223,
        } = *t;
        let one_m_2s23sq = 1.0 - 2.0 * s23 * s23;
        let s23c23 = s23 * c23;
        let common = 2.0 * self.p1 * s23c23 + self.p2 * one_m_2s23sq;
        let b112 = 2.0 * (-self.i3 * s2 * c2 + self.p3 * c223 - self.i12 * s223)
            + common
            + self.i11 * (1.0 - 2.0 * s2 * s2);
        let b113 = 2.0 * (self.p3 * c2 * c23 - self.i12 * c2 * s23) + common;
        let b123 = 2.0 * (self.i13 * c23 - self.p4 * s23);
        let b223 = 2.0 * (self.p3 * c3 - self.i12 * s3);
        let c12 = self.i4 * c2 - self.i9 * s2 + self.i13 * c23 - self.p4 * s23;
        let c13 = 0.5 * b123;
        let c21 = -0.5 * b112;
        let c23c = 0.5 * b223;
        let c31 = -0.5 * b113;
        let c32 = -c23c;
        let [d1, d2, d3] = *dq;
        Vector3::new(
            b112 * d1 * d2 + b113 * d1 * d3 + b123 * d2 * d3 + c12 * d2 * d2 + c13 * d3 * d3,
            b223 * d2 * d3 + c21 * d1 * d1 + c23c * d3 * d3,
            c31 * d1 * d1 + c32 * d2 * d2,
        )
    }

    /// G(θ) = (0, g1 C2 + g2 S23 + g3 S2 + g4 C23 + g5 S23, g2 S23 + g4 C23 + g5 S23).
    #[inline]
    pub fn gravity(&self, t: &Trig) -> Vector3<f64> {
        let g3j = self.g25 * t.s23 + self.g4 * t.c23;
        Vector3::new(0.0, self.g1 * t.c2 + self.g3 * t.s2 + g3j, g3j)
    }
}

/// Solves M x = b for a symmetric 3×3 M by its adjugate (no allocation, no pivoting: M is
/// positive definite). Returns non-finite values if M is singular.
#[inline]
pub fn solve_sym3(m: &Matrix3<f64>, b: &Vector3<f64>) -> Vector3<f64> {
    let (a, bb, c) = (m[(0, 0)], m[(0, 1)], m[(0, 2)]);
    let (d, e, f) = (m[(1, 1)], m[(1, 2)], m[(2, 2)]);
    let c00 = d * f - e * e;
    let c01 = c * e - bb * f;
    let c02 = bb * e - c * d;
    let c11 = a * f - c * c;
    let c12 = bb * c - a * e;
    let c22 = a * d - bb * bb;
    let det = a * c00 + bb * c01 + c * c02;
    let inv = 1.0 / det;
    Vector3::new(
        (c00 * b[0] + c01 * b[1] + c02 * b[2]) * inv,
        (c01 * b[0] + c11 * b[1] + c12 * b[2]) * inv,
        (c02 * b[0] + c12 * b[1] + c22 * b[2]) * inv,
    )
}
