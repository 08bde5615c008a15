//! Helpers shared by the integration tests (native and wasm32).
#![allow(dead_code, clippy::unwrap_used)]

use serde_json::Value;

pub const DYNAMICS_JSON: &str = include_str!("../reference/dynamics.json");
pub const PAPER_PRESET_JSON: &str = include_str!("../reference/paper-preset.json");

pub fn json(text: &str) -> Value {
    serde_json::from_str(text).expect("reference JSON parses")
}

pub fn v3(v: &Value) -> [f64; 3] {
    let a = v.as_array().expect("array of 3");
    [
        a[0].as_f64().unwrap(),
        a[1].as_f64().unwrap(),
        a[2].as_f64().unwrap(),
    ]
}

/// A small deterministic generator (the same sequence natively and in the browser).
pub struct Lcg(pub u64);

impl Lcg {
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
    pub fn v3(&mut self, lo: f64, hi: f64) -> [f64; 3] {
        [self.range(lo, hi), self.range(lo, hi), self.range(lo, hi)]
    }
}

pub fn rel_close(a: f64, b: f64, rel: f64, abs: f64) -> bool {
    (a - b).abs() <= rel * b.abs() + abs
}

/// FNV-1a over the bits of t, θ, θ̇, e, ė, τ, s and z of every logged sample.
pub fn fingerprint(run: &smclab_core::Run) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut add = |x: f64| {
        for b in x.to_bits().to_le_bytes() {
            h ^= b as u64;
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    };
    for k in 0..run.len() {
        add(run.t[k]);
        for sig in [&run.q, &run.dq, &run.e, &run.de, &run.tau, &run.s, &run.z] {
            for v in sig[k] {
                add(v);
            }
        }
    }
    h
}
