//! The dual form of the consequents' least squares solves the normal equations' ridge
//! problem: its consequents leave a residual of the normal equations below 1e-9, and the
//! fitted outputs equal the normal equations' to 1e-9 relative. The consequents themselves
//! agree only to about 1e-5: with fewer rows than consequents the ridged system's condition
//! number is near 1 / RIDGE, so neither solution fixes them closer.

use crate::anfis::dual;
use crate::anfis::lsq::normal_equations;
use crate::anfis::scaling::Scaling;
use crate::anfis::solve::{self, SolveMethod};
use crate::anfis::synth::fused_like;
use crate::anfis::{MfKind, TrainParams};

fn max_rel(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() / scale)
        .fold(0.0, f64::max)
}

/// |(A^T A + lambda I) theta - A^T y| / |A^T y| (max norms), theta in scaled coordinates.
fn residual(ne: &crate::anfis::scaling::NormalEq, theta: &[f64]) -> f64 {
    let p = theta.len();
    let trace: f64 = (0..p).map(|i| ne.ata[(i, i)]).sum();
    let lambda = solve::RIDGE * trace / p as f64;
    let r: Vec<f64> = (0..p)
        .map(|i| {
            (0..p).map(|j| ne.ata[(i, j)] * theta[j]).sum::<f64>() + lambda * theta[i] - ne.aty[i]
        })
        .collect();
    let max = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    max(&r) / max(&ne.aty)
}

fn compare(rows: usize, inputs: usize, mfs: usize) -> (f64, f64, f64) {
    let data = fused_like(rows, inputs, 1);
    let params = TrainParams {
        mfs: vec![mfs],
        mf_kind: MfKind::Gauss,
        ..TrainParams::default()
    }
    .check()
    .unwrap();
    let model = params.initial_model(&data).unwrap();
    let ne = normal_equations(&model, &data.x, &data.y);
    let (primal, how) = solve::solve(&model, &data.x, &data.y, &ne).unwrap();
    assert_eq!(how, SolveMethod::Cholesky);
    let de = dual::gram(&model, &data.x);
    let mut theta = dual::solve(&model, &data.x, &data.y, de).unwrap();
    let primal_scaled = solve::solve_cholesky(&ne).unwrap();
    let res = residual(&ne, &theta);
    eprintln!(
        "ridge residual: primal {:.2e}, dual {res:.2e}",
        residual(&ne, &primal_scaled),
    );
    Scaling::from_model(&model).unscale(&mut theta);
    let out = |t: &[f64], x: &[f64]| {
        let mut m = model.clone();
        m.set_consequents(t.to_vec()).unwrap();
        m.eval_batch(x).unwrap()
    };
    let other = fused_like(rows, inputs, 2);
    eprintln!(
        "consequents {:.2e}, outputs on other rows {:.2e}",
        max_rel(&theta, &primal),
        max_rel(&out(&theta, &other.x), &out(&primal, &other.x))
    );
    let fitted = max_rel(&out(&theta, &data.x), &out(&primal, &data.x));
    (res, fitted, max_rel(&theta, &primal))
}

#[test]
fn dual_matches_the_normal_equations() {
    // 81 rules x 5 = 405 consequents on 300 rows.
    let (res, fitted, theta) = compare(300, 4, 3);
    assert!(
        res < 1e-9 && fitted < 1e-9 && theta < 1e-4,
        "{res:e} {fitted:e} {theta:e}"
    );
}

#[test]
#[ignore = "about 10 s: 729 rules, the P = 5103 normal equations"]
fn dual_matches_the_normal_equations_at_729_rules() {
    let (res, fitted, theta) = compare(2000, 6, 3);
    assert!(
        res < 1e-9 && fitted < 1e-9 && theta < 1e-4,
        "{res:e} {fitted:e} {theta:e}"
    );
}

#[test]
#[ignore = "a few seconds: 729 rules on 2000 rows, twice"]
fn dual_does_not_depend_on_the_thread_count() {
    let data = fused_like(2000, 6, 1);
    let params = TrainParams {
        mfs: vec![3],
        ..TrainParams::default()
    }
    .check()
    .unwrap();
    let model = params.initial_model(&data).unwrap();
    assert!(dual::uses_dual(&model, data.rows()));
    let run = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| solve::least_squares(&model, &data.x, &data.y).unwrap())
    };
    let (a, b) = (run(1), run(2));
    assert_eq!(a.1, SolveMethod::Dual);
    let bits = |t: &[f64]| t.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a.0), bits(&b.0));
}
