//! Criterion benchmarks of the ANFIS engine on the synthetic fused-size set
//! (16823 x 6, 2 gaussmf per input, 64 rules): one hybrid epoch and its phases, run by
//! `anfis::bench::Phases` (the figures `anfis-osl bench anfis` reports); and 729 rules on
//! 2000 rows (the dual form).

use anfis_osl::anfis::bench::{self, FUSED_ROWS, Phases};
use criterion::{Criterion, criterion_group, criterion_main};

fn epoch(c: &mut Criterion) {
    let data = bench::fused_like(FUSED_ROWS, 6, 1);
    let phases = Phases::new(data, 2).expect("a grid model of the synthetic data");
    let mut g = c.benchmark_group("anfis_16823x6_64rules");
    g.sample_size(10);
    g.bench_function("hybrid_epoch", |b| b.iter(|| phases.hybrid_epoch()));
    g.bench_function("form_normal_equations", |b| {
        b.iter(|| phases.form_normal_equations())
    });
    g.bench_function("solve_cholesky", |b| b.iter(|| phases.solve_cholesky()));
    g.bench_function("forward_error_gradient", |b| {
        b.iter(|| phases.forward_error_gradient())
    });
    g.bench_function("forward_only", |b| b.iter(|| phases.forward_only()));
    g.finish();
}

/// 729 rules (3 gaussmf on 6 inputs) on 2000 rows: the dual form (`bench anfis --rows 2000
/// --mfs 3`), one hybrid epoch and its gradient pass.
fn epoch_729(c: &mut Criterion) {
    let data = bench::fused_like(2000, 6, 1);
    let phases = Phases::new(data, 3).expect("a grid model of the synthetic data");
    let mut g = c.benchmark_group("anfis_2000x6_729rules");
    g.sample_size(10);
    g.bench_function("hybrid_epoch", |b| b.iter(|| phases.hybrid_epoch()));
    g.bench_function("forward_error_gradient", |b| {
        b.iter(|| phases.forward_error_gradient())
    });
    g.finish();
}

criterion_group!(benches, epoch, epoch_729);
criterion_main!(benches);
