//! Criterion benchmarks of the ANFIS engine on the synthetic fused-size set
//! (16823 x 6, 2 gaussmf per input, 64 rules): one hybrid epoch and its phases.

use anfis_osl::anfis::{Control, TrainParams, grad, lsq, synth};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn epoch(c: &mut Criterion) {
    let data = synth::fused_like(synth::FUSED_ROWS, 6, 1);
    let params = TrainParams {
        epochs: 1,
        ..TrainParams::default()
    }
    .check()
    .expect("valid parameters");
    let model = params.initial_model(&data).expect("grid model");
    let mut g = c.benchmark_group("anfis_16823x6_64rules");
    g.sample_size(10);
    g.bench_function("hybrid_epoch", |b| {
        b.iter(|| params.fit_from(model.clone(), &data, None, |_| Control::Continue))
    });
    g.bench_function("form_normal_equations", |b| {
        b.iter(|| lsq::normal_equations(black_box(&model), &data.x, &data.y))
    });
    let ne = lsq::normal_equations(&model, &data.x, &data.y);
    g.bench_function("solve_cholesky", |b| {
        b.iter(|| lsq::solve_cholesky(black_box(&ne)))
    });
    g.bench_function("forward_error_gradient", |b| {
        b.iter(|| grad::pass(black_box(&model), &data.x, &data.y, false))
    });
    g.bench_function("forward_only", |b| {
        b.iter(|| grad::sse(black_box(&model), &data.x, &data.y))
    });
    g.finish();
}

criterion_group!(benches, epoch);
criterion_main!(benches);
