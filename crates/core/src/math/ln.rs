//! ln x from a table of 128 intervals and a degree-8 polynomial, in plain IEEE arithmetic.
//!
//! x = 2^k z with z ∈ [0.707, 1.414) (bit-level, no arithmetic). z's interval i gives
//! invc ≈ 1/z with 20 significant bits and −ln(invc) = hi + lo from [`LN_TAB`], so
//! ln x = k ln2 − ln(invc) + ln(1 + r), r = z·invc − 1, |r| ≤ 2⁻⁸. r is formed without
//! rounding error where it matters and without a division: z = z_hi + z_lo with z_hi of 33
//! bits, so z_hi·invc is exact and so is z_hi·invc − 1 (Sterbenz); z_lo·invc < 2⁻³¹ is the
//! rounded part. k·ln2 uses a 42-bit head of ln2 (exact products for |k| ≤ 1074); the head
//! sums are carried as hi + lo by error-free two-sums, and ln(1 + r) − r is its Taylor
//! polynomial −r²/2 + r³/3 − … + r⁸/8 (truncation < 2⁻⁷⁰). The result is rounded once at the
//! end.
//!
//! Error: below 0.52 ulp of ln x, faithful, as is `libm`'s: the two differ by at most 1 ulp
//! (asserted by the tests, densely over the whole range of doubles). Near 1
//! (|x − 1| < 2⁻⁷, where ln x is small and this reduction loses its relative accuracy), at
//! x ≤ 0, subnormal x, NaN and +∞ it is `libm::log`. No fused multiply-add, no platform
//! function: the same bits on every target.

use super::ln_table::LN_TAB;

/// The bits of 0.70703125: interval 0 starts here; every interval spans 2⁴⁵ units of the bits.
const OFF: u64 = 0x3fe6_a000_0000_0000;
/// ln2 = LN2_HI + LN2_LO, the head with 42 significant bits.
const LN2_HI: f64 = 0.693_147_180_559_890_3;
const LN2_LO: f64 = 5.497_923_018_708_371e-14;
/// The smallest normal's bits, and +∞'s.
const MIN_NORMAL: u64 = 0x0010_0000_0000_0000;
const INF: u64 = 0x7ff0_0000_0000_0000;

/// ln x, within 1 ulp of `libm::log` (module docs).
#[inline]
pub fn ln(x: f64) -> f64 {
    ln_lanes([x])[0]
}

/// ln x of every lane, each the same bits as [`ln()`] (which is this with one lane), step by
/// step across the lanes so that their independent chains overlap. (Not in `wide` pairs as
/// `exp_lanes` is: SSE2 has no 64-bit arithmetic shift or integer-to-float conversion, so the
/// reduction stays per lane, and with only the arithmetic after it in pairs FTSMC measured no
/// faster; docs/benchmarks.md, 2026-12-22.)
#[inline]
pub fn ln_lanes<const N: usize>(x: [f64; N]) -> [f64; N] {
    let ix = x.map(f64::to_bits);
    let tmp = ix.map(|ix| ix.wrapping_sub(OFF));
    let tab: [(f64, f64, f64); N] =
        std::array::from_fn(|i| LN_TAB[((tmp[i] >> 45) & 127) as usize]);
    let kd = tmp.map(|t| ((t as i64) >> 52) as f64); // arithmetic shift: x < 0.707 gives k < 0
    let iz: [u64; N] = std::array::from_fn(|i| ix[i].wrapping_sub(tmp[i] & (0xfff << 52)));
    let z = iz.map(f64::from_bits);
    let z_hi = iz.map(|iz| f64::from_bits(iz & !0xf_ffff)); // the top 33 bits
    let r_hi: [f64; N] = std::array::from_fn(|i| z_hi[i] * tab[i].0 - 1.0); // exact
    let r_lo: [f64; N] = std::array::from_fn(|i| (z[i] - z_hi[i]) * tab[i].0);
    let r: [f64; N] = std::array::from_fn(|i| r_hi[i] + r_lo[i]);
    // k·ln2_hi + logc_hi = w + w_err (|k ln2_hi| ≥ ln2 > |logc_hi| unless k = 0)
    let a = kd.map(|k| k * LN2_HI);
    let w: [f64; N] = std::array::from_fn(|i| a[i] + tab[i].1);
    let w_err: [f64; N] = std::array::from_fn(|i| (a[i] - w[i]) + tab[i].1);
    // w + r_hi = hi + e (|w| ≥ |r_hi|: |w| > 2⁻⁷ away from 1, |r| ≤ 2⁻⁸)
    let hi: [f64; N] = std::array::from_fn(|i| w[i] + r_hi[i]);
    let e: [f64; N] = std::array::from_fn(|i| (w[i] - hi[i]) + r_hi[i]);
    let lo: [f64; N] =
        std::array::from_fn(|i| e[i] + w_err[i] + tab[i].2 + kd[i] * LN2_LO + r_lo[i]);
    // ln(1 + r) − r
    let p: [f64; N] = std::array::from_fn(|i| {
        let (r, r2) = (r[i], r[i] * r[i]);
        r2 * ((-0.5 + r * (1.0 / 3.0))
            + r2 * ((-0.25 + r * 0.2) + r2 * ((-1.0 / 6.0 + r * (1.0 / 7.0)) + r2 * -0.125)))
    });
    let mut y: [f64; N] = std::array::from_fn(|i| hi[i] + (lo[i] + p[i]));
    for (y, &x) in y.iter_mut().zip(&x) {
        // x not a positive normal finite number (sign bit set, zero, subnormal, ∞, NaN), or
        // near 1 (the fast path's value is meaningless there, but computed without a panic)
        if x.to_bits().wrapping_sub(MIN_NORMAL) >= INF - MIN_NORMAL || (x - 1.0).abs() < 0.007_812_5
        {
            *y = outside(x);
        }
    }
    y
}

/// The rare arguments, out of line so that the fast path keeps its registers.
#[cold]
#[inline(never)]
fn outside(x: f64) -> f64 {
    libm::log(x)
}
