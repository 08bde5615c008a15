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
use wide::{bytemuck, f64x2, u64x2};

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
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN takes this branch too, in one comparison
    if !(x.abs() < 708.0) {
        return outside(x);
    }
    let z = x * INV_LN2_N;
    let kd = z + SHIFT;
    let ki = kd.to_bits();
    let kd = kd - SHIFT;
    // x − kd·ln2/128: kd·LN2_N_HI is exact and close to x, so the first difference is exact.
    let r = (x - kd * LN2_N_HI) - kd * LN2_N_LO;
    let (tail, hbits) = EXP_TAB[(ki & 127) as usize];
    // k·2⁴⁵ = exponent·2⁵² + j·2⁴⁵ (wrapping: the shift's own bits fall off the top)
    let scale = f64::from_bits(hbits.wrapping_add(ki << 45));
    let r2 = r * r;
    let p = tail + r + r2 * (C2 + r * C3) + (r2 * r2) * (C4 + r * C5);
    scale + scale * p
}

/// eˣ of every lane, each the same bits as [`exp()`].
///
/// The lanes go in pairs through `exp_pair` (an odd one through [`exp()`]): two lanes per
/// instruction, and the pairs' independent chains side by side for the processor to overlap
/// (FTSMC's nine exponentials per evaluation).
#[inline]
pub fn exp_lanes<const N: usize>(x: [f64; N]) -> [f64; N] {
    let mut y = [0.0; N];
    for k in 0..N / 2 {
        let v = exp_pair(f64x2::new([x[2 * k], x[2 * k + 1]])).to_array();
        (y[2 * k], y[2 * k + 1]) = (v[0], v[1]);
    }
    if N % 2 == 1 {
        y[N - 1] = exp(x[N - 1]);
    }
    for (y, &x) in y.iter_mut().zip(&x) {
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN takes this branch too, in one comparison
        if !(x.abs() < 708.0) {
            // the pair's value is meaningless here (but computed without a panic)
            *y = outside(x);
        }
    }
    y
}

/// [`exp()`]'s fast path on two lanes at once: the same operations, each lane-wise IEEE
/// arithmetic (SSE2 natively, simd128 in wasm where enabled, two scalars otherwise; `wide`
/// never fuses a multiply and an add unless asked), so each lane has the scalar's bits. The
/// table lookups are per lane. Hand-written because no crate offers a bit-reproducible
/// vector exp (`wide`'s own `exp` is a different, less accurate algorithm).
#[inline]
fn exp_pair(x: f64x2) -> f64x2 {
    let z = x * f64x2::splat(INV_LN2_N) + f64x2::splat(SHIFT);
    let ki: u64x2 = bytemuck::cast(z);
    let kd = z - f64x2::splat(SHIFT);
    let r = (x - kd * f64x2::splat(LN2_N_HI)) - kd * f64x2::splat(LN2_N_LO);
    let k = ki.to_array();
    let (t0, t1) = (
        EXP_TAB[(k[0] & 127) as usize],
        EXP_TAB[(k[1] & 127) as usize],
    );
    let tail = f64x2::new([t0.0, t1.0]);
    let scale: f64x2 = bytemuck::cast(u64x2::new([t0.1, t1.1]) + (ki << 45u32));
    let r2 = r * r;
    let p = tail
        + r
        + r2 * (f64x2::splat(C2) + r * f64x2::splat(C3))
        + (r2 * r2) * (f64x2::splat(C4) + r * f64x2::splat(C5));
    scale + scale * p
}

/// The rare arguments, out of line so that the fast path keeps its registers.
#[cold]
#[inline(never)]
fn outside(x: f64) -> f64 {
    libm::exp(x)
}
