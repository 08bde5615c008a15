//! Scalar helpers shared by the controllers and the plant.
//!
//! Every transcendental function the simulation evaluates goes through this module, never
//! through `f64::sin` and friends, which call the platform's C library (glibc natively,
//! another implementation in the browser) and may differ in the last bit. With basic
//! arithmetic being IEEE-exact everywhere (and Rust never fusing a·b + c into one rounding
//! unless asked), a scenario gives the same run, bit for bit, natively and in wasm32: a share
//! link opened in the browser reproduces the CLI's numbers digit for digit.
//!
//! sin, cos and pow are the pure-Rust `libm` crate's; eˣ and ln x, which FTSMC evaluates four
//! times per joint and stage, are this project's own table-driven versions ([`exp()`] in
//! `exp.rs`, [`ln()`] in `ln.rs`, their tables written by `scripts/math-tables.py`), within
//! 1 ulp of `libm`'s at a fraction of the cost; cbrt is the classic algorithm below.
//! [`exp_lanes`], [`ln_lanes`] and [`logistic_pairs_from`] take several arguments at once, so
//! that their independent chains overlap: exp and the logistic forms two lanes at a time in
//! `wide::f64x2` (lane-wise IEEE arithmetic), ln step by step across the lanes (its scalar
//! function is its one-lane case). Each lane is the scalar function's bits.

#[cfg(test)]
mod accuracy;
mod exp;
mod exp_table;
mod ln;
mod ln_table;
pub use exp::{exp, exp_lanes};
pub use ln::{ln, ln_lanes};

/// sin x
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// (sin x, cos x)
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// xʸ
#[inline]
pub fn pow(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

/// ∛x, FreeBSD/musl's classic algorithm (error < 0.667 ulp): a bit-level first guess, a
/// polynomial refinement to ~23 bits and one Newton step, in plain arithmetic (`libm`'s
/// correctly rounded cbrt costs about four times as much and NFTSMC takes one per joint and
/// stage).
#[inline]
#[allow(clippy::excessive_precision)] // the reference implementation's digits
pub fn cbrt(x: f64) -> f64 {
    const B1: u32 = 715_094_163; // (1023 − 1023/3 − 0.03306235651)·2²⁰
    const B2: u32 = 696_219_795; // (1023 − 1023/3 − 54/3 − 0.03306235651)·2²⁰
    const P0: f64 = 1.875_951_824_271_770_096_43;
    const P1: f64 = -1.884_979_795_433_771_698_75;
    const P2: f64 = 1.621_429_720_105_354_466_14;
    const P3: f64 = -0.758_397_934_778_766_047_437;
    const P4: f64 = 0.145_996_192_886_612_446_982;
    let mut ui = x.to_bits();
    let mut hx = ((ui >> 32) as u32) & 0x7fff_ffff;
    if hx >= 0x7ff0_0000 {
        return x + x; // NaN, ±∞
    }
    if hx < 0x0010_0000 {
        // zero or subnormal: scale by 2⁵⁴
        ui = (x * f64::from_bits(0x4350_0000_0000_0000)).to_bits();
        hx = ((ui >> 32) as u32) & 0x7fff_ffff;
        if hx == 0 {
            return x;
        }
        hx = hx / 3 + B2;
    } else {
        hx = hx / 3 + B1;
    }
    ui &= 1u64 << 63;
    ui |= (hx as u64) << 32;
    let mut t = f64::from_bits(ui);
    let r = (t * t) * (t / x);
    t *= (P0 + r * (P1 + r * P2)) + ((r * r) * r) * (P3 + r * P4);
    t = f64::from_bits((t.to_bits().wrapping_add(0x8000_0000)) & 0xffff_ffff_c000_0000);
    let s = t * t;
    let r = x / s;
    let w = t + t;
    let r = (r - t) / (w + r);
    t + t * r
}

/// xⁿ for a non-negative integer n, by repeated squaring written out here (so it is the same
/// sequence of multiplications on every platform).
#[inline]
pub fn powi(x: f64, n: u32) -> f64 {
    let (mut base, mut n, mut acc) = (x, n, 1.0);
    while n > 0 {
        if n & 1 == 1 {
            acc *= base;
        }
        base *= base;
        n >>= 1;
    }
    acc
}

/// sgn with sgn(0) = 0 (EQUATIONS.md: "sgn(0) = 0"); NaN maps to 0 as well.
#[inline]
pub fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// The switching function of SMC and NFTSMC: sgn(s) for φ = 0 (the paper), and with a boundary
/// layer φ > 0 (beyond the paper) sat(s/φ) = clamp(s/φ, −1, 1), continuous, so the switching
/// term becomes a high-gain linear feedback inside |s| < φ.
#[inline]
pub fn switching(s: f64, phi: f64) -> f64 {
    if phi > 0.0 {
        (s / phi).clamp(-1.0, 1.0)
    } else {
        sgn(s)
    }
}

/// sig(x)^p := sgn(x)·|x|^p, the real odd power (never complex for negative x).
#[inline]
pub fn sig(x: f64, p: f64) -> f64 {
    sgn(x) * pow(x.abs(), p)
}

/// 1 / (1 + exp(x)), computed without overflow for any finite or infinite x.
#[inline]
pub fn inv_one_plus_exp(x: f64) -> f64 {
    if x > 0.0 {
        let em = exp(-x);
        em / (1.0 + em)
    } else {
        1.0 / (1.0 + exp(x))
    }
}

/// exp(x) / (1 + exp(x))², computed without overflow (equals 1 / (4 cosh²(x/2))).
#[inline]
pub fn exp_over_one_plus_exp_sq(x: f64) -> f64 {
    let em = exp(-x.abs()); // the expression is even in x
    em / ((1.0 + em) * (1.0 + em))
}

/// Both logistic forms of x at the cost of one exp: (1/(1+eˣ), eˣ/(1+eˣ)²).
#[inline]
pub fn logistic_pair(x: f64) -> (f64, f64) {
    logistic_pair_from(x, exp(-x.abs()))
}

/// [`logistic_pair`] of x given em = exp(−|x|) (computed by the caller, e.g. with other
/// exponentials in one [`exp_lanes`]).
#[inline]
pub fn logistic_pair_from(x: f64, em: f64) -> (f64, f64) {
    let inv = 1.0 / (1.0 + em);
    let lo = if x > 0.0 { em * inv } else { inv };
    (lo, em * inv * inv)
}

/// [`logistic_pair_from`] of every lane, two lanes at a time (`wide::f64x2`: lane-wise IEEE
/// arithmetic and a bitwise select, so each lane has the scalar function's bits).
#[inline]
pub fn logistic_pairs_from<const N: usize>(x: [f64; N], em: [f64; N]) -> [(f64, f64); N] {
    use wide::f64x2;
    let mut out = [(0.0, 0.0); N];
    let one = f64x2::splat(1.0);
    for k in 0..N / 2 {
        let (i, j) = (2 * k, 2 * k + 1);
        let (xv, e) = (f64x2::new([x[i], x[j]]), f64x2::new([em[i], em[j]]));
        let inv = one / (one + e);
        let lo = xv
            .simd_gt(f64x2::splat(0.0))
            .select(e * inv, inv)
            .to_array();
        let q = (e * inv * inv).to_array();
        (out[i], out[j]) = ((lo[0], q[0]), (lo[1], q[1]));
    }
    if N % 2 == 1 {
        out[N - 1] = logistic_pair_from(x[N - 1], em[N - 1]);
    }
    out
}

/// Component-wise helpers on `[f64; 3]`.
#[inline]
pub fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn sgn_of_zero_is_zero() {
        assert_eq!(sgn(0.0), 0.0);
        assert_eq!(sgn(-0.0), 0.0);
        assert_eq!(sgn(f64::NAN), 0.0);
        assert_eq!(sgn(-3.0), -1.0);
        assert_eq!(sgn(1e-300), 1.0);
    }

    #[test]
    fn portable_functions_agree_with_std_to_an_ulp_or_two() {
        let close = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * b.abs().max(1e-300);
        for k in -200..200 {
            let x = k as f64 * 0.0731;
            assert!(close(sin(x), x.sin()) || (sin(x) - x.sin()).abs() < 1e-16);
            let (s, c) = sin_cos(x);
            assert!((s - x.sin()).abs() < 1e-15 && (c - x.cos()).abs() < 1e-15);
            assert!(close(exp(x / 10.0), (x / 10.0).exp()));
            assert!(close(cbrt(x), x.cbrt()));
            if x > 0.0 {
                assert!(close(pow(x, 0.6), x.powf(0.6)) && close(ln(x), x.ln()));
            }
        }
        let mut x = 1e-310;
        while x < 1e300 {
            for v in [x, -x, x * 1.7, x * 2.9] {
                let (a, b) = (cbrt(v), libm::cbrt(v));
                assert!(
                    (a - b).abs() <= f64::EPSILON * b.abs(),
                    "cbrt({v}) = {a}, want {b}"
                );
            }
            x *= 3.3;
        }
        assert_eq!(cbrt(0.0), 0.0);
        assert_eq!(cbrt(-8.0), -2.0);
        assert!(cbrt(f64::NAN).is_nan() && cbrt(f64::INFINITY) == f64::INFINITY);
        for n in 0..12 {
            assert!(close(powi(1.37, n), 1.37f64.powi(n as i32)));
        }
        assert_eq!(powi(-2.0, 3), -8.0);
    }

    #[test]
    fn sig_is_real_for_negative_base() {
        let v = sig(-8.0, 1.0 / 3.0);
        assert!((v + 2.0).abs() < 1e-12, "{v}");
        assert_eq!(sig(0.0, 0.5), 0.0);
    }

    #[test]
    fn logistic_forms_match_direct_formula_and_never_overflow() {
        for &x in &[-30.0, -2.0, -0.3, 0.0, 0.7, 5.0, 30.0] {
            let e: f64 = f64::exp(x);
            assert!((inv_one_plus_exp(x) - 1.0 / (1.0 + e)).abs() < 1e-15);
            assert!((exp_over_one_plus_exp_sq(x) - e / ((1.0 + e) * (1.0 + e))).abs() < 1e-15);
        }
        for &x in &[
            -1e308,
            -800.0,
            800.0,
            1e308,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ] {
            assert!(inv_one_plus_exp(x).is_finite());
            assert!(exp_over_one_plus_exp_sq(x).is_finite());
        }
        for &x in &[-30.0, -2.0, -0.3, 0.0, 0.7, 5.0, 30.0, 800.0, -800.0] {
            let (a, b) = logistic_pair(x);
            assert!(
                (a - inv_one_plus_exp(x)).abs() < 1e-16
                    && (b - exp_over_one_plus_exp_sq(x)).abs() < 1e-16
            );
        }
        assert_eq!(inv_one_plus_exp(800.0), 0.0);
        assert_eq!(inv_one_plus_exp(-800.0), 1.0);
    }

    #[test]
    fn logistic_pairs_are_each_the_scalar_pair() {
        let xs = [
            -800.0,
            -30.0,
            -2.0,
            -0.3,
            -0.0,
            0.0,
            1e-300,
            0.7,
            5.0,
            30.0,
            800.0,
            f64::NAN,
            f64::INFINITY,
            -f64::INFINITY,
            2.5e-3,
            -7.1,
        ];
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
        for shift in 0..xs.len() {
            let x: [f64; 5] = std::array::from_fn(|i| xs[(i + shift) % xs.len()]);
            let em = x.map(|x| exp(-x.abs()));
            for (i, (lo, q)) in logistic_pairs_from(x, em).into_iter().enumerate() {
                let (l1, q1) = logistic_pair(x[i]);
                assert!(same(lo, l1) && same(q, q1), "lane {i} of {x:?}");
            }
        }
    }
}
