//! `cargo bench -p smclab-core --bench scenario_json`: reading a scenario file of 15 000 and
//! 150 000 unknown keys (≈ 0.17 and 1.7 MB, issue 12) with `Scenario::from_json_lenient`; the
//! per-key work is linear, so the second takes about ten times the first.

#![allow(clippy::unwrap_used)]
use criterion::{criterion_group, criterion_main, Criterion};
use smclab_core::Scenario;
use std::hint::black_box;

fn many_unknown_keys(n: usize) -> String {
    let mut text = String::from("{");
    for i in 0..n {
        if i > 0 {
            text.push(',');
        }
        text.push_str(&format!("\"k{i}\":1"));
    }
    text.push('}');
    text
}

fn unknown_keys(c: &mut Criterion) {
    let mut g = c.benchmark_group("from_json_lenient_unknown_keys");
    g.sample_size(10);
    for n in [15_000, 150_000] {
        let text = many_unknown_keys(n);
        g.bench_function(format!("{n}"), |b| {
            b.iter(|| Scenario::from_json_lenient(black_box(&text)).1.len())
        });
    }
    g.finish();
}

criterion_group!(benches, unknown_keys);
criterion_main!(benches);
