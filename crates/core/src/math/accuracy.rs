//! The table-driven [`super::exp()`] and [`super::ln()`] against `libm` over the whole range of
//! doubles: random bit patterns (every sign, exponent and mantissa, NaN and ∞ included),
//! dense grids over the range where results are normal, every binade's subnormal and tiny
//! inputs, the reduction's interval boundaries, the fallbacks' edges. At most 1 ulp apart
//! everywhere (both are faithful), with identical special values.

use super::{exp, ln};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// ulps between two results: 0 for equal bits or two NaNs, the distance on the ordered line
/// of doubles otherwise (u64::MAX when one is NaN and the other not).
fn ulps(a: f64, b: f64) -> u64 {
    if a.is_nan() || b.is_nan() {
        return if a.is_nan() && b.is_nan() {
            0
        } else {
            u64::MAX
        };
    }
    let key = |x: f64| {
        let b = x.to_bits() as i64;
        if b < 0 {
            i64::MIN - b
        } else {
            b
        }
    };
    key(a).abs_diff(key(b))
}

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
}

/// Checks f against g on every x; returns (max ulps, points, points with different bits).
fn compare(
    name: &str,
    f: fn(f64) -> f64,
    g: fn(f64) -> f64,
    xs: impl Iterator<Item = f64>,
) -> (u64, usize, usize) {
    let (mut worst, mut n, mut differ) = (0, 0, 0);
    for x in xs {
        let (a, b) = (f(x), g(x));
        let d = ulps(a, b);
        assert!(d <= 1, "{name}({x:e}) = {a:e}, libm {b:e}: {d} ulps apart");
        if d > 0 {
            differ += 1;
        }
        worst = worst.max(d);
        n += 1;
    }
    (worst, n, differ)
}

/// Every binade from the smallest subnormal up to 2^1023, `per` points each, both signs.
fn binades(per: u64, seed: u64) -> impl Iterator<Item = f64> {
    let mut rng = Rng(seed);
    (0..2047u64).flat_map(move |e| {
        let mant: Vec<u64> = (0..per).map(|_| rng.next() >> 12).collect();
        mant.into_iter().flat_map(move |m| {
            let x = f64::from_bits((e << 52) | m);
            [x, -x]
        })
    })
}

fn specials() -> Vec<f64> {
    let mut v = vec![
        0.0,
        -0.0,
        1.0,
        -1.0,
        2.0,
        0.5,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        -f64::NAN,
        f64::MAX,
        f64::MIN,
        f64::MIN_POSITIVE,
        -f64::MIN_POSITIVE,
        f64::EPSILON,
        5e-324,
        -5e-324,
        708.0,
        -708.0,
        709.782_712_893_384,
        709.782_712_893_385,
        -745.133_219_101_941_1,
        -745.2,
        core::f64::consts::LN_2,
        core::f64::consts::E,
    ];
    // each side of the fast paths' edges, a few ulps at a time
    for edge in [708.0f64, -708.0, 1.0 - 0.007_812_5, 1.0 + 0.007_812_5, 1.0] {
        for d in -4i64..=4 {
            v.push(f64::from_bits((edge.to_bits() as i64 + d) as u64));
        }
    }
    v
}

#[test]
fn exp_is_within_one_ulp_of_libm_everywhere() {
    let mut rng = Rng(1);
    let random = (0..400_000).map(|_| f64::from_bits(rng.next()));
    let (w1, n1, d1) = compare("exp", exp, libm::exp, random);
    // the range with normal results, densely (step ≈ 1.3e-3, not a multiple of ln2/128)
    let grid = (0..1_200_000).map(|i| -745.5 + i as f64 * 0.001_267_953_1);
    let (w2, n2, d2) = compare("exp", exp, libm::exp, grid);
    // |x| ≤ 2 at random, where the controllers' arguments mostly are
    let mut rng = Rng(2);
    let small =
        (0..400_000).map(|_| (rng.next() >> 11) as f64 * (4.0 / 9_007_199_254_740_992.0) - 2.0);
    let (w3, n3, d3) = compare("exp", exp, libm::exp, small);
    // every binade (tiny, subnormal, huge inputs), the reduction's steps k·ln2/128 ± a few ulps
    let (w4, n4, d4) = compare("exp", exp, libm::exp, binades(40, 3));
    let steps = (-70_000i64..70_000).step_by(7).flat_map(|k| {
        let x = k as f64 * (core::f64::consts::LN_2 / 128.0);
        (-2i64..=2).map(move |d| f64::from_bits((x.to_bits() as i64 + d) as u64))
    });
    let (w5, n5, d5) = compare("exp", exp, libm::exp, steps);
    let (w6, n6, d6) = compare("exp", exp, libm::exp, specials().into_iter());
    let n = n1 + n2 + n3 + n4 + n5 + n6;
    let d = d1 + d2 + d3 + d4 + d5 + d6;
    let worst = [w1, w2, w3, w4, w5, w6].into_iter().max().unwrap_or(0);
    assert!(worst <= 1 && n > 2_000_000, "{worst} ulps over {n} points");
    // where they differ, `libm` is the one off (see `closer_to_correctly_rounded_than_libm`)
    assert!(d * 5 < n, "{d} of {n} differ");
    assert_eq!(exp(0.0), 1.0);
    assert_eq!(exp(-0.0), 1.0);
    assert_eq!(exp(f64::NEG_INFINITY), 0.0);
    assert_eq!(exp(f64::INFINITY), f64::INFINITY);
    assert!(exp(f64::NAN).is_nan());
}

#[test]
fn ln_is_within_one_ulp_of_libm_everywhere() {
    let mut rng = Rng(4);
    let random = (0..400_000).map(|_| f64::from_bits(rng.next()));
    let (w1, n1, d1) = compare("ln", ln, libm::log, random);
    let mut rng = Rng(5);
    let positive = (0..400_000).map(|_| f64::from_bits(rng.next() >> 1));
    let (w2, n2, d2) = compare("ln", ln, libm::log, positive);
    // (0, 4] densely, around 1 especially (both sides of the near-1 fallback)
    let grid = (1..1_000_000).map(|i| i as f64 * 4e-6);
    let (w3, n3, d3) = compare("ln", ln, libm::log, grid);
    let near1 = (-200_000i64..200_000).map(|i| 1.0 + i as f64 * 1.1e-7);
    let (w4, n4, d4) = compare("ln", ln, libm::log, near1);
    let (w5, n5, d5) = compare("ln", ln, libm::log, binades(40, 6));
    // each table interval's edges in many binades, a few ulps either side
    let edges = (0u64..128).flat_map(|i| {
        (-60i64..60).step_by(3).flat_map(move |e| {
            let edge = (0x3fe6_a000_0000_0000u64 + (i << 45)) as i64 + (e << 52);
            (-3i64..=3).map(move |d| f64::from_bits((edge + d) as u64))
        })
    });
    let (w6, n6, d6) = compare("ln", ln, libm::log, edges);
    let (w7, n7, d7) = compare("ln", ln, libm::log, specials().into_iter());
    let n = n1 + n2 + n3 + n4 + n5 + n6 + n7;
    let d = d1 + d2 + d3 + d4 + d5 + d6 + d7;
    let worst = [w1, w2, w3, w4, w5, w6, w7].into_iter().max().unwrap_or(0);
    assert!(worst <= 1 && n > 2_000_000, "{worst} ulps over {n} points");
    assert!(d * 5 < n, "{d} of {n} differ");
    assert_eq!(ln(1.0), 0.0);
    assert_eq!(ln(0.0), f64::NEG_INFINITY);
    assert_eq!(ln(f64::INFINITY), f64::INFINITY);
    assert!(ln(-1.0).is_nan() && ln(f64::NAN).is_nan() && ln(-0.0) == f64::NEG_INFINITY);
}

#[test]
fn the_tables_are_what_their_names_say() {
    // 2^(j/128) = H_j (1 + T_j): H_j within an ulp of libm's exp2 (the tail is the rest)
    for (j, &(t, h)) in super::exp_table::EXP_TAB.iter().enumerate() {
        let hj = f64::from_bits(h.wrapping_add((j as u64) << 45));
        assert!(ulps(hj, libm::exp2(j as f64 / 128.0)) <= 1 && t.abs() < 1.2e-16);
    }
    // invc ≈ 1/(the interval's centre), 20 significant bits; hi + lo = −ln(invc)
    for (i, &(invc, hi, lo)) in super::ln_table::LN_TAB.iter().enumerate() {
        let a = f64::from_bits(0x3fe6_a000_0000_0000 + ((i as u64) << 45));
        let b = f64::from_bits(0x3fe6_a000_0000_0000 + ((i as u64 + 1) << 45));
        assert!((invc * (a + b) / 2.0 - 1.0).abs() < 2e-6, "{i}");
        assert_eq!(
            invc.to_bits() & ((1 << 33) - 1),
            0,
            "{i}: more than 20 bits"
        );
        assert!(ulps(hi, -libm::log(invc)) <= 1 && lo.abs() <= hi.abs() * 1.2e-16);
    }
}
/// Natively, against glibc's (nearly correctly rounded) exp and log: these differ from them
/// far less often than `libm`'s do (measured: 0.11 % against 9.8 % for exp on [−20, 20],
/// 0.03 % against 5 % for ln), i.e. where they and `libm` disagree, `libm` is the one off.
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn closer_to_correctly_rounded_than_libm() {
    let mut rng = Rng(7);
    let (mut mine, mut theirs) = ([0; 2], [0; 2]);
    for _ in 0..200_000 {
        let x = (rng.next() >> 11) as f64 * (40.0 / 9_007_199_254_740_992.0) - 20.0;
        mine[0] += usize::from(exp(x) != x.exp());
        theirs[0] += usize::from(libm::exp(x) != x.exp());
        let y = x.abs();
        mine[1] += usize::from(ln(y) != y.ln());
        theirs[1] += usize::from(libm::log(y) != y.ln());
    }
    for k in 0..2 {
        assert!(
            mine[k] * 20 < theirs[k] && mine[k] < 1_000,
            "{mine:?} {theirs:?}"
        );
    }
}

/// The lane kernels give every lane exactly what the one-lane function gives it, whatever the
/// other lanes hold: inputs from every binade and the special values, mixed in groups of nine
/// (a NaN, ∞, zero, subnormal or near-1 lane beside normal ones takes its own branch alone).
#[test]
fn every_lane_is_the_scalar_function() {
    use super::{exp_lanes, ln_lanes};
    let mut xs: Vec<f64> = binades(3, 7).collect();
    let mut rng = Rng(9);
    for s in specials() {
        let at = (rng.next() % xs.len() as u64) as usize;
        xs.insert(at, s);
    }
    let mut checked = 0;
    for chunk in xs.chunks_exact(9) {
        let x: [f64; 9] = std::array::from_fn(|i| chunk[i]);
        let (e, l) = (exp_lanes(x), ln_lanes(x));
        for i in 0..9 {
            let xi = x[i];
            assert_eq!(ulps(e[i], exp(xi)), 0, "exp lane {i} of {x:?}");
            assert_eq!(ulps(l[i], ln(xi)), 0, "ln lane {i} of {x:?}");
            checked += 1;
        }
    }
    assert!(checked > 12_000, "{checked}");
}
