//! eˣ from a table of 2^(j/128) and a degree-5 polynomial, in plain IEEE arithmetic.
//!
//! x = (128k + j)·ln2/128 + r with |r| ≤ ln2/256: eˣ = 2^k · 2^(j/128) · eʳ. k and j come from
//! rounding x·128/ln2 to an integer (the 1.5·2⁵² shift: round to nearest, the integer in the
//! low bits); r is exact up to the last subtraction by Cody–Waite reduction (ln2/128 split
//! into a 35-bit head, whose products with |k| < 2¹⁷ are exact, and a tail). eʳ − 1 is its
//! Taylor polynomial to r⁵ (truncation below 2⁻⁶⁰ relative), 2^(j/128) = H_j (1 + T_j) from
//! [`EXP_TAB`] (the tail T_j keeps the table exact to ≈ 2⁻¹⁰⁶), and the result is rounded once
//! at the end: scale + scale·(T_j + r + r²/2 + …) with scale = 2^k H_j.
//!
//! Error: below 0.52 ulp of eˣ, so the result is one of the two doubles around eˣ (faithful),
//! and so is `libm`'s: the two differ by at most 1 ulp (asserted over the whole domain by the
//! tests; most results are equal). No fused multiply-add and no platform function, so the
//! same bits on every target. |x| ≥ 708 (overflow, results near or below the smallest normal),
//! NaN and ±∞ go to `libm::exp`.

use super::exp_table::EXP_TAB;

/// 128/ln2.
const INV_LN2_N: f64 = 184.664_965_233_787_3;
/// ln2/128 = LN2_N_HI + LN2_N_LO, the head with 35 significant bits.
const LN2_N_HI: f64 = 0.005_415_212_348_225_395_5;
const LN2_N_LO: f64 = -1.008_228_146_099_776_9e-13;
/// 1.5·2⁵²: adding it rounds to an integer, which lands in the low bits of the sum.
const SHIFT: f64 = 6_755_399_441_055_744.0;
/// Taylor coefficients of eʳ from r².
const C2: f64 = 0.5;
const C3: f64 = 1.0 / 6.0;
const C4: f64 = 1.0 / 24.0;
const C5: f64 = 1.0 / 120.0;

/// eˣ, within 1 ulp of `libm::exp` (module docs).
#[inline]
pub fn exp(x: f64) -> f64 {
    exp_lanes([x])[0]
}

/// eˣ of every lane, each the same bits as [`exp()`] (which is this with one lane).
///
/// Written step by step across the lanes rather than lane after lane: the lanes' chains of
/// dependent operations are independent, and side by side in the instruction stream the
/// processor overlaps them (FTSMC's nine exponentials per evaluation: its run ≈ 11 % faster).
/// Hand-written because no crate offers a portable, bit-reproducible vector exp.
#[inline]
pub fn exp_lanes<const N: usize>(x: [f64; N]) -> [f64; N] {
    let z: [f64; N] = std::array::from_fn(|i| x[i] * INV_LN2_N + SHIFT);
    let ki = z.map(f64::to_bits);
    let kd = z.map(|z| z - SHIFT);
    // x − kd·ln2/128: kd·LN2_N_HI is exact and close to x, so the first difference is exact.
    let r: [f64; N] = std::array::from_fn(|i| (x[i] - kd[i] * LN2_N_HI) - kd[i] * LN2_N_LO);
    let tab: [(f64, u64); N] = std::array::from_fn(|i| EXP_TAB[(ki[i] & 127) as usize]);
    // k·2⁴⁵ = exponent·2⁵² + j·2⁴⁵ (wrapping: the shift's own bits fall off the top)
    let scale: [f64; N] =
        std::array::from_fn(|i| f64::from_bits(tab[i].1.wrapping_add(ki[i] << 45)));
    let r2 = r.map(|r| r * r);
    let p: [f64; N] = std::array::from_fn(|i| {
        tab[i].0 + r[i] + r2[i] * (C2 + r[i] * C3) + (r2[i] * r2[i]) * (C4 + r[i] * C5)
    });
    let mut y: [f64; N] = std::array::from_fn(|i| scale[i] + scale[i] * p[i]);
    for (y, &x) in y.iter_mut().zip(&x) {
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN takes this branch too, in one comparison
        if !(x.abs() < 708.0) {
            // the fast path's value is meaningless here (but computed without a panic)
            *y = outside(x);
        }
    }
    y
}

/// The rare arguments, out of line so that the fast path keeps its registers.
#[cold]
#[inline(never)]
fn outside(x: f64) -> f64 {
    libm::exp(x)
}
