//! A small seeded generator of Gaussian numbers, the same bits on every platform.
//!
//! Hand-written rather than `rand_pcg`/`rand_chacha` + `rand_distr`: the generator is SplitMix64
//! (Steele, Lea & Flood 2014; integer arithmetic only, so identical on native and wasm32), and
//! the normal transform is Box–Muller through `crate::math` (pure-Rust `libm`), whereas
//! `rand_distr`'s normal sampler evaluates `f64::exp`/`ln` of the platform (glibc natively,
//! another implementation in the browser), which may differ in the last bit, and its value
//! stability across versions is not promised. Fifteen lines with a fixed sequence are the
//! portable choice for a share link that must give the same run in the browser and the CLI.

use crate::math::sin_cos;
// ln through `libm` itself (not `math::ln`): the seeded sequences recorded in the tests stay.
use libm::log as ln;

/// SplitMix64 with a Box–Muller transform (two normals per pair of uniforms).
#[derive(Clone, Debug, PartialEq)]
pub struct Gauss {
    state: u64,
    spare: Option<f64>,
}

impl Gauss {
    pub fn new(seed: u64) -> Self {
        Gauss {
            state: seed,
            spare: None,
        }
    }

    /// The next 64 random bits (SplitMix64).
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in (0, 1]: 53 random bits, never 0 (ln is taken of it).
    pub fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) + 1) as f64 / (1u64 << 53) as f64
    }

    /// A standard normal number: Box–Muller, r = √(−2 ln u1), (r cos 2πu2, r sin 2πu2).
    pub fn normal(&mut self) -> f64 {
        if let Some(x) = self.spare.take() {
            return x;
        }
        let r = (-2.0 * ln(self.uniform())).sqrt();
        let (s, c) = sin_cos(2.0 * std::f64::consts::PI * self.uniform());
        self.spare = Some(r * s);
        r * c
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn splitmix64_reference_values_and_normal_moments() {
        // SplitMix64 from seed 0: the first outputs of the reference implementation.
        let mut g = Gauss::new(0);
        assert_eq!(g.next_u64(), 0xe220_a839_7b1d_cdaf);
        assert_eq!(g.next_u64(), 0x6e78_9e6a_a1b9_65f4);
        let mut g = Gauss::new(42);
        let n = 200_000;
        let xs: Vec<f64> = (0..n).map(|_| g.normal()).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n as f64;
        assert!(
            mean.abs() < 0.01 && (var - 1.0).abs() < 0.01,
            "{mean} {var}"
        );
        let tail = xs.iter().filter(|x| x.abs() > 1.96).count() as f64 / n as f64;
        assert!((tail - 0.05).abs() < 0.003, "{tail}");
        assert!(xs.iter().all(|x| x.is_finite()));
        assert_ne!(Gauss::new(1).normal(), Gauss::new(2).normal());
    }
}
