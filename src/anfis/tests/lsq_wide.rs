//! G formed from the split Kronecker product (`lsq_wide.rs`) equals G formed whole: the
//! normal equations to 1e-12 of their scale and the consequents to 1e-9 relative.

use crate::anfis::lsq::normal_equations_with;
use crate::anfis::solve::{self, SolveMethod};
use crate::anfis::synth::fused_like;
use crate::anfis::{MfKind, TrainParams};

fn compare(rows: usize, inputs: usize, mfs: usize) -> (f64, f64) {
    let data = fused_like(rows, inputs, 1);
    let model = TrainParams {
        mfs: vec![mfs],
        mf_kind: MfKind::Gauss,
        ..TrainParams::default()
    }
    .check()
    .unwrap()
    .initial_model(&data)
    .unwrap();
    let whole = normal_equations_with(&model, &data.x, &data.y, usize::MAX);
    let wide = normal_equations_with(&model, &data.x, &data.y, 0);
    let p = whole.aty.len();
    let scale = (0..p).map(|i| whole.ata[(i, i)]).fold(0.0f64, f64::max);
    let mut ne = 0.0f64;
    for j in 0..p {
        for i in 0..p {
            ne = ne.max((whole.ata[(i, j)] - wide.ata[(i, j)]).abs() / scale);
        }
        ne = ne.max((whole.aty[j] - wide.aty[j]).abs() / scale);
    }
    let (a, how_a) = solve::solve(&model, &data.x, &data.y, &whole).unwrap();
    let (b, how_b) = solve::solve(&model, &data.x, &data.y, &wide).unwrap();
    assert_eq!(
        (how_a, how_b),
        (SolveMethod::Cholesky, SolveMethod::Cholesky)
    );
    let top = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let theta = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - y).abs() / top)
        .fold(0.0, f64::max);
    eprintln!(
        "{rows} rows, {mfs}^{inputs} rules: normal equations {ne:.2e}, consequents {theta:.2e}"
    );
    (ne, theta)
}

#[test]
fn split_g_equals_whole_g() {
    // 81 rules, Q = 1296: above WIDE_Q.
    let (ne, theta) = compare(2000, 4, 3);
    assert!(ne < 1e-12 && theta < 1e-9, "{ne:e} {theta:e}");
}

#[test]
#[ignore = "about 20 s: 729 rules on 16823 rows, the P = 5103 system twice"]
fn split_g_equals_whole_g_at_729_rules() {
    let (ne, theta) = compare(16823, 6, 3);
    assert!(ne < 1e-12 && theta < 1e-9, "{ne:e} {theta:e}");
}

#[test]
#[ignore = "about 10 s: 729 rules on 6000 rows, solved on 1 and 2 threads"]
fn wide_normal_equations_do_not_depend_on_the_thread_count() {
    let data = fused_like(6000, 6, 1);
    let model = TrainParams {
        mfs: vec![3],
        ..TrainParams::default()
    }
    .check()
    .unwrap()
    .initial_model(&data)
    .unwrap();
    let run = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| solve::least_squares(&model, &data.x, &data.y).unwrap())
    };
    let (a, b) = (run(1), run(2));
    assert_eq!(a.1, SolveMethod::Cholesky);
    let bits = |t: &[f64]| t.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert!(bits(&a.0) == bits(&b.0), "1 and 2 threads differ");
}
