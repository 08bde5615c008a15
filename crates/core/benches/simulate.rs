//! `cargo bench -p smclab-core`: one 30 s paper run per controller (30 000 ode3 steps, 90 001
//! closed-loop evaluations), logging every column (the tuner's runs) and only what the metrics
//! read (`sim::Logging::Metrics`: sweeps, the auto-tuner, `smclab run` without `--trace`), and
//! one evaluation of the model (M, h, G).

#![allow(clippy::unwrap_used)]
use criterion::{criterion_group, criterion_main, Criterion};
use smclab_core::model::{Puma560, Trig};
use smclab_core::{simulate, simulate_metrics, ControllerId, Scenario};
use std::hint::black_box;

fn paper_runs(c: &mut Criterion) {
    let scn = Scenario::paper();
    let mut g = c.benchmark_group("paper_30s");
    g.sample_size(20);
    for id in ControllerId::ALL {
        g.bench_function(id.as_str(), |b| {
            b.iter(|| simulate(black_box(&scn), id).map(|r| r.len()))
        });
    }
    g.finish();
    let mut g = c.benchmark_group("paper_30s_metrics");
    g.sample_size(20);
    for id in ControllerId::ALL {
        g.bench_function(id.as_str(), |b| {
            b.iter(|| simulate_metrics(black_box(&scn), id).map(|r| r.len()))
        });
    }
    g.finish();
}

fn model_eval(c: &mut Criterion) {
    let m = Puma560::nominal();
    let q = [0.3, -0.8, 0.5];
    let dq = [0.4, -0.2, 0.9];
    c.bench_function("model_m_h_g", |b| {
        b.iter(|| {
            let t = Trig::new(black_box(&q));
            (
                m.mass_matrix(&t),
                m.coriolis(&t, black_box(&dq)),
                m.gravity(&t),
            )
        })
    });
}

criterion_group!(benches, paper_runs, model_eval);
criterion_main!(benches);
