//! Least squares for the consequents: the structured normal equations equal A^T A and
//! A^T y of the explicit design matrix, the solution satisfies the normal equations,
//! and a known solution is reconstructed (proptest).

use crate::anfis::lsq;
use crate::anfis::scaling::Scaling;
use crate::anfis::solve::{self, SolveMethod};
use crate::anfis::{MfKind, Model};
use faer::Mat;
use proptest::prelude::*;

fn model(mfs: &[usize], kind: MfKind) -> (Model, Vec<[f64; 2]>) {
    let n = mfs.len();
    let names: Vec<String> = (1..=n).map(|i| format!("x{i}")).collect();
    let ranges: Vec<[f64; 2]> = (0..n)
        .map(|i| [-2.0 * i as f64, 3.0 + 10.0 * i as f64])
        .collect();
    (
        Model::grid(&names, &ranges, mfs, kind, "y", [0.0, 1.0]).unwrap(),
        ranges,
    )
}

fn rows(ranges: &[[f64; 2]], u: &[f64]) -> Vec<f64> {
    u.chunks_exact(ranges.len())
        .flat_map(|row| {
            row.iter()
                .zip(ranges)
                .map(|(u, r)| r[0] + u * (r[1] - r[0]))
        })
        .collect()
}

/// `n` uniform numbers in [0, 1) from a fixed seed.
fn uniform(n: usize, seed: u64) -> Vec<f64> {
    use rand::{RngExt, SeedableRng};
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
    (0..n).map(|_| rng.random::<f64>()).collect()
}

fn case() -> impl Strategy<Value = (Vec<usize>, Vec<f64>, Vec<f64>, bool)> {
    proptest::collection::vec(1usize..=3, 1..=3).prop_flat_map(|mfs| {
        let n = mfs.len();
        let p: usize = mfs.iter().product::<usize>() * (n + 1);
        (
            Just(mfs),
            proptest::collection::vec(0.0f64..1.0, 120 * n),
            proptest::collection::vec(-2.0f64..2.0, p),
            any::<bool>(),
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 32,
        // The same cases every run (determinism): a failure is the code's, not the draw's.
        rng_seed: proptest::test_runner::RngSeed::Fixed(1),
        ..ProptestConfig::default()
    })]

    #[test]
    fn structured_normal_equations_equal_explicit((mfs, u, theta, bell) in case()) {
        let kind = if bell { MfKind::GBell } else { MfKind::Gauss };
        let (m, ranges) = model(&mfs, kind);
        let x = rows(&ranges, &u);
        let y: Vec<f64> = theta.iter().cycle().take(x.len() / mfs.len()).copied().collect();
        let ne = lsq::normal_equations(&m, &x, &y);
        let a = solve::design_matrix(&m, &x, &Scaling::from_model(&m));
        let ata = a.transpose() * &a;
        let ym = Mat::<f64>::from_fn(y.len(), 1, |i, _| y[i]);
        let aty = a.transpose() * &ym;
        let scale = (0..ata.nrows()).map(|i| ata[(i, i)]).fold(0.0f64, f64::max);
        for i in 0..ata.nrows() {
            prop_assert!((ne.aty[i] - aty[(i, 0)]).abs() < 1e-11 * (1.0 + aty[(i, 0)].abs()));
            for j in 0..ata.ncols() {
                prop_assert!((ne.ata[(i, j)] - ata[(i, j)]).abs() < 1e-12 * scale, "({i},{j})");
            }
        }
    }

    #[test]
    fn least_squares_reconstructs_a_known_solution((mfs, u, theta, bell) in case()) {
        let kind = if bell { MfKind::GBell } else { MfKind::Gauss };
        let (mut m, ranges) = model(&mfs, kind);
        let x = rows(&ranges, &u);
        m.set_consequents(theta.clone()).unwrap();
        let y = m.eval_batch(&x).unwrap();
        let (got, _) = solve::least_squares(&m, &x, &y).unwrap();
        let mut fitted = m.clone();
        fitted.set_consequents(got).unwrap();
        // The fit reproduces the outputs (the consequents themselves are only unique when
        // A has full column rank, which random grids need not give).
        let pred = fitted.eval_batch(&x).unwrap();
        for (p, t) in pred.iter().zip(&y) {
            // Tolerance: the 1e-10 relative ridge biases nearly rank-deficient fits slightly.
            prop_assert!((p - t).abs() < 1e-5 * (1.0 + t.abs()), "{p} vs {t}");
        }
    }
}

#[test]
fn solution_satisfies_the_normal_equations() {
    let (m, ranges) = model(&[2, 3], MfKind::Gauss);
    let u = uniform(400, 400);
    let x = rows(&ranges, &u);
    let y: Vec<f64> = x
        .chunks_exact(2)
        .map(|r| (r[0] * 0.7).sin() + 0.01 * r[1] * r[1])
        .collect();
    let (theta, how) = solve::least_squares(&m, &x, &y).unwrap();
    assert_eq!(how, SolveMethod::Cholesky);
    // In input units: A^T (A theta - y) = 0 relative to |A^T| |y|.
    let a = solve::design_matrix(&m, &x, &Scaling::identity(2));
    let th = Mat::<f64>::from_fn(theta.len(), 1, |i, _| theta[i]);
    let ym = Mat::<f64>::from_fn(y.len(), 1, |i, _| y[i]);
    let resid = &a * &th - &ym;
    let g = a.transpose() * &resid;
    let aty = a.transpose() * &ym;
    let scale = (0..aty.nrows())
        .map(|i| aty[(i, 0)].abs())
        .fold(0.0f64, f64::max);
    for i in 0..g.nrows() {
        assert!(g[(i, 0)].abs() < 1e-8 * scale, "row {i}: {}", g[(i, 0)]);
    }
    // And it beats any perturbation.
    let sse = |t: &[f64]| {
        let mut mm = m.clone();
        mm.set_consequents(t.to_vec()).unwrap();
        mm.eval_batch(&x)
            .unwrap()
            .iter()
            .zip(&y)
            .map(|(p, y)| (p - y).powi(2))
            .sum::<f64>()
    };
    let best = sse(&theta);
    for k in 0..theta.len() {
        let mut t = theta.clone();
        t[k] += 1e-3;
        assert!(sse(&t) > best);
    }
}

#[test]
fn qr_fallback_gives_the_least_squares_fit() {
    let (m, ranges) = model(&[2, 2], MfKind::Gauss);
    // Independent inputs, then strongly dependent ones (x2 a sawtooth of x1): near
    // rank deficiency, where the ridge decides the answer and both paths must agree.
    let dependent: Vec<f64> = (0..300)
        .map(|i| ((i * 7919) % 1000) as f64 / 1000.0)
        .collect();
    for u in [uniform(300, 300), dependent] {
        qr_matches_cholesky(&m, &rows(&ranges, &u));
    }
}

fn qr_matches_cholesky(m: &Model, x: &[f64]) {
    let (m, x) = (m.clone(), x.to_vec());
    let y: Vec<f64> = x
        .chunks_exact(2)
        .map(|r| (r[0] * 0.9).cos() * r[1])
        .collect();
    let (chol, how) = solve::least_squares(&m, &x, &y).unwrap();
    assert_eq!(how, SolveMethod::Cholesky);
    // Break the normal equations so that Cholesky must fail.
    let mut ne = lsq::normal_equations(&m, &x, &y);
    ne.ata = -&ne.ata;
    assert!(solve::solve_cholesky(&ne).is_none());
    let (qr, how) = solve::solve(&m, &x, &y, &ne).unwrap();
    assert_eq!(how, SolveMethod::QrFallback);
    for (a, b) in chol.iter().zip(&qr) {
        assert!((a - b).abs() < 1e-4 * (1.0 + a.abs()), "{a} vs {b}");
    }
}

#[test]
fn constant_outputs_solve_the_smaller_least_squares() {
    use crate::anfis::OutputKind;
    let (lin, ranges) = model(&[2, 3], MfKind::Tri);
    let m = lin.clone().with_output(OutputKind::Constant);
    let u = uniform(400, 401);
    let x = rows(&ranges, &u);
    let y: Vec<f64> = x
        .chunks_exact(2)
        .map(|r| (r[0] * 0.7).sin() + 0.01 * r[1] * r[1])
        .collect();
    // The normal equations have one unknown per rule, not n + 1.
    let ne = lsq::normal_equations(&m, &x, &y);
    assert_eq!(ne.ata.nrows(), m.n_rules());
    let (theta, how) = solve::least_squares(&m, &x, &y).unwrap();
    assert_eq!(how, SolveMethod::Cholesky);
    assert_eq!(
        theta.len(),
        m.n_rules() * 3,
        "the model's layout, n + 1 per rule"
    );
    assert!(theta.chunks_exact(3).all(|c| c[0] == 0.0 && c[1] == 0.0));
    // The constants are the least-squares fit of y by the normalised firing strengths:
    // the gradient A^T (A b - y) of the explicit wbar design matrix vanishes.
    let a = solve::design_matrix(&m, &x, &Scaling::identity(0));
    assert_eq!(a.ncols(), m.n_rules());
    let b = Mat::<f64>::from_fn(m.n_rules(), 1, |j, _| theta[3 * j + 2]);
    let ym = Mat::<f64>::from_fn(y.len(), 1, |i, _| y[i]);
    let g = a.transpose() * (&a * &b - &ym);
    let aty = a.transpose() * &ym;
    let scale = (0..aty.nrows())
        .map(|i| aty[(i, 0)].abs())
        .fold(0.0f64, f64::max);
    for i in 0..g.nrows() {
        assert!(g[(i, 0)].abs() < 1e-8 * scale, "rule {i}: {}", g[(i, 0)]);
    }
    // A linear model fits at least as well (it has the constant model as a special case).
    let mut fit = m.clone();
    fit.set_consequents(theta).unwrap();
    let (tl, _) = solve::least_squares(&lin, &x, &y).unwrap();
    let mut fl = lin.clone();
    fl.set_consequents(tl).unwrap();
    let sse = |mm: &Model| -> f64 {
        mm.eval_batch(&x)
            .unwrap()
            .iter()
            .zip(&y)
            .map(|(p, y)| (p - y).powi(2))
            .sum()
    };
    assert!(sse(&fl) <= sse(&fit) + 1e-9);
    // Slopes in a constant model are refused.
    let mut bad = fit.consequents().to_vec();
    bad[0] = 0.5;
    let e = fit.set_consequents(bad).unwrap_err().to_string();
    assert!(
        e.contains("consequents[0][0]") && e.contains("constant"),
        "{e}"
    );
}
